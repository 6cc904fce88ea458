// The question bank: browse the quizzes of every course where you teach and the shipped ones, by course and quiz,
// preview a question's prompt as students see it, pick questions (or all of a quiz) and copy them to the end of this
// quiz's draft. The server renames a copied id the draft already has ("q1" -> "q1-copy") and copies the images of
// another course that the texts show; the editor gets the new draft through onCopied.
import type { BankQuestion, CourseQuizDraft, QuestionBank } from "@volumevisual/quiz-schema";
import { useEffect, useId, useMemo, useRef, useState } from "react";
import { RichText } from "../../lib/rich-text/RichText.tsx";
import { copyQuestions, fetchQuestionBank } from "../exchange/exchange-api.ts";
import "../exchange/exchange.css";

const KIND: Record<BankQuestion["kind"], string> = {
  "single-choice": "single choice",
  "multiple-choice": "multiple choice",
  text: "text",
  "parameter-task": "parameter task",
};

type Load = { kind: "loading" } | { kind: "done"; bank: QuestionBank } | { kind: "error"; message: string };

const sourceLabel = (s: QuestionBank["sources"][number]) => s.course?.title ?? "Shipped with VolumeVisual";

export function CopyQuestionsDialog(props: {
  quizId: string;
  onCopied: (draft: CourseQuizDraft) => void;
  onClose: () => void;
}) {
  const ref = useRef<HTMLDialogElement>(null);
  const titleId = useId();
  const sourceId = useId();
  const quizSelectId = useId();
  const [load, setLoad] = useState<Load>({ kind: "loading" });
  const [sourceIndex, setSourceIndex] = useState(0);
  const [fromQuizId, setFromQuizId] = useState<string | null>(null);
  const [picked, setPicked] = useState<ReadonlySet<string>>(new Set());
  const [preview, setPreview] = useState<BankQuestion | null>(null);
  const [sending, setSending] = useState(false);
  const [error, setError] = useState<string | null>(null);

  useEffect(() => {
    const d = ref.current;
    if (d && !d.open) d.showModal();
    return () => d?.close();
  }, []);

  const fetchBank = () =>
    fetchQuestionBank()
      .then((bank) => setLoad({ kind: "done", bank }))
      .catch((err: unknown) => setLoad({ kind: "error", message: err instanceof Error ? err.message : String(err) }));
  useEffect(() => {
    void fetchBank();
  }, []);
  const reload = () => {
    setLoad({ kind: "loading" });
    void fetchBank();
  };

  const source = load.kind === "done" ? load.bank.sources[sourceIndex] : undefined;
  const quizzes = useMemo(() => source?.quizzes ?? [], [source]);
  const quiz = quizzes.find((q) => q.id === fromQuizId) ?? quizzes[0];

  const chooseQuiz = (id: string) => {
    setFromQuizId(id);
    setPicked(new Set());
    setPreview(null);
  };
  const toggle = (id: string) =>
    setPicked((old) => {
      const next = new Set(old);
      if (next.has(id)) next.delete(id);
      else next.add(id);
      return next;
    });

  const copy = async () => {
    if (!quiz || picked.size === 0) return;
    setSending(true);
    setError(null);
    try {
      const ids = quiz.questions.map((q) => q.id).filter((id) => picked.has(id));
      props.onCopied(await copyQuestions(props.quizId, quiz.id, ids));
    } catch (err) {
      setError(err instanceof Error ? err.message : String(err));
      setSending(false);
    }
  };

  return (
    <dialog ref={ref} className="vv-dialog vv-exchange-bank" aria-labelledby={titleId} onClose={props.onClose}>
      <h2 id={titleId}>Copy questions from the question bank</h2>
      {load.kind === "loading" && <p role="status">Loading the question bank…</p>}
      {load.kind === "error" && (
        <p className="vv-notice vv-notice--error" role="alert">
          The question bank could not be loaded: {load.message}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={reload}>
            Try again
          </button>
        </p>
      )}
      {load.kind === "done" && (
        <>
          <div className="vv-exchange-bank__pickers">
            <label htmlFor={sourceId}>Course</label>
            <select
              id={sourceId}
              value={sourceIndex}
              onChange={(e) => {
                setSourceIndex(Number(e.target.value));
                setFromQuizId(null);
                setPicked(new Set());
                setPreview(null);
              }}
            >
              {load.bank.sources.map((s, i) => (
                <option key={s.course?.id ?? "shipped"} value={i}>
                  {sourceLabel(s)}
                </option>
              ))}
            </select>
            <label htmlFor={quizSelectId}>Quiz</label>
            <select id={quizSelectId} value={quiz?.id ?? ""} onChange={(e) => chooseQuiz(e.target.value)}>
              {quizzes.map((q) => (
                <option key={q.id} value={q.id}>
                  {q.title}
                </option>
              ))}
            </select>
          </div>
          {!quiz ? (
            <p className="vv-muted">This course has no quiz to copy from.</p>
          ) : quiz.questions.length === 0 ? (
            <p className="vv-muted">“{quiz.title}” has no questions yet.</p>
          ) : (
            <div className="vv-exchange-bank__body">
              <fieldset className="vv-exchange-bank__questions">
                <legend>
                  Questions of “{quiz.title}” ({picked.size} of {quiz.questions.length} chosen)
                </legend>
                <p>
                  <button
                    type="button"
                    className="vv-button vv-button--small"
                    onClick={() =>
                      setPicked(
                        picked.size === quiz.questions.length ? new Set() : new Set(quiz.questions.map((q) => q.id)),
                      )
                    }
                  >
                    {picked.size === quiz.questions.length ? "Choose none" : "Choose all (the whole quiz)"}
                  </button>
                </p>
                <ul>
                  {quiz.questions.map((q) => (
                    <li key={q.id}>
                      <label className="vv-author-check">
                        <input type="checkbox" checked={picked.has(q.id)} onChange={() => toggle(q.id)} />
                        <span>
                          <strong>{q.title ?? q.id}</strong> · {KIND[q.kind]} · {q.points} points
                          <br />
                          <span className="vv-muted">{q.excerpt || "(no prompt yet)"}</span>
                        </span>
                      </label>{" "}
                      <button
                        type="button"
                        className="vv-button vv-button--small"
                        aria-pressed={preview?.id === q.id}
                        aria-label={`Preview ${q.title ?? q.id}`}
                        onClick={() => setPreview(preview?.id === q.id ? null : q)}
                      >
                        Preview
                      </button>
                    </li>
                  ))}
                </ul>
              </fieldset>
              {preview && (
                <section className="vv-exchange-bank__preview" aria-label={`Preview of ${preview.title ?? preview.id}`}>
                  <h3>{preview.title ?? preview.id}</h3>
                  <RichText source={preview.prompt || preview.excerpt} />
                </section>
              )}
            </div>
          )}
          <p className="vv-muted">
            Copies go to the end of this quiz. A question whose id this quiz already has gets a new one (“q1” becomes
            “q1-copy”); images another course&apos;s questions show are copied into this course.
          </p>
        </>
      )}
      {sending && <p role="status">Copying…</p>}
      {error && (
        <p className="vv-notice vv-notice--error" role="alert">
          Nothing was copied: {error}
        </p>
      )}
      <div className="vv-dialog__buttons">
        <button type="button" className="vv-button" onClick={props.onClose}>
          Cancel
        </button>
        <button
          type="button"
          className="vv-button vv-button--primary"
          disabled={sending || picked.size === 0}
          onClick={() => void copy()}
        >
          {picked.size === 0 ? "Copy" : `Copy ${picked.size} question${picked.size === 1 ? "" : "s"}`}
        </button>
      </div>
    </dialog>
  );
}
