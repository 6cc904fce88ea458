// "Place a quiz" for instructors, on their home page: any installed quiz the course may place (shipped, or the
// course's own published ones), with the title students see and an optional due date. What an LMS's deep linking
// does (apps/api routes/lti-content.ts), for a course without an LMS: the demo course, or VolumeVisual run standalone.
import { PLACEMENT_TITLE_MAX, type PlaceableQuiz, type Placement } from "@volumevisual/quiz-schema";
import { useEffect, useId, useState, type FormEvent } from "react";
import { dueInstant } from "./due-input.ts";
import { fetchPlaceableQuizzes, placeQuiz } from "./place-quiz-api.ts";
import "../shell/fields.css";
import "./place-quiz.css";

type Choices = { kind: "loading" } | { kind: "failed"; message: string } | { kind: "ready"; quizzes: PlaceableQuiz[] };

const messageOf = (err: unknown) => (err instanceof Error ? err.message : String(err));

function optionText(q: PlaceableQuiz): string {
  const placed = q.placements === 0 ? "" : q.placements === 1 ? " · placed once" : ` · placed ${q.placements} times`;
  return `${q.title} (${q.questionCount} ${q.questionCount === 1 ? "question" : "questions"}, ${q.maxScore} points${placed})`;
}

export interface PlaceQuizFormProps {
  /** A placement was made: the page lists it. */
  onPlaced: (placement: Placement) => void;
}

export function PlaceQuizForm({ onPlaced }: PlaceQuizFormProps) {
  const id = useId();
  const [choices, setChoices] = useState<Choices>({ kind: "loading" });
  const [quizId, setQuizId] = useState("");
  const [title, setTitle] = useState("");
  const [due, setDue] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const [placed, setPlaced] = useState<Placement | null>(null);
  const [reload, setReload] = useState(0);

  useEffect(() => {
    const abort = new AbortController();
    fetchPlaceableQuizzes(abort.signal).then(
      (list) => setChoices({ kind: "ready", quizzes: list.quizzes }),
      (err: unknown) => {
        if (!abort.signal.aborted) setChoices({ kind: "failed", message: messageOf(err) });
      },
    );
    return () => abort.abort();
  }, [reload]);

  const quizzes = choices.kind === "ready" ? choices.quizzes : [];
  const chosen = quizzes.find((q) => q.id === quizId) ?? null;
  const shipped = quizzes.filter((q) => q.origin === "shipped");
  const own = quizzes.filter((q) => q.origin === "course");
  const zone = Intl.DateTimeFormat().resolvedOptions().timeZone;

  async function submit(event: FormEvent) {
    event.preventDefault();
    setError(null);
    setPlaced(null);
    const dueAt = dueInstant(due);
    if (dueAt === null) {
      setError("The due date is not a date: pick one with the date field, or leave it empty.");
      return;
    }
    setBusy(true);
    try {
      const placement = await placeQuiz({ quizId, title, ...(dueAt !== undefined && { dueAt }) });
      setPlaced(placement);
      setTitle("");
      setDue("");
      setReload((n) => n + 1);
      onPlaced(placement);
    } catch (err) {
      setError(messageOf(err));
    } finally {
      setBusy(false);
    }
  }

  return (
    <form className="vv-place-quiz" aria-labelledby={`${id}-heading`} onSubmit={(e) => void submit(e)}>
      <h3 id={`${id}-heading`}>Place a quiz in this course</h3>
      <p className="vv-muted">
        Students of the course then find it on their home page and take it here. Scores stay in VolumeVisual: a
        placement made here has no LMS gradebook column.
      </p>
      {choices.kind === "loading" && <p role="status">Loading the quizzes you can place…</p>}
      {choices.kind === "failed" && (
        <p className="vv-notice vv-notice--error" role="alert">
          The quizzes could not be listed: {choices.message}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => setReload((n) => n + 1)}>
            Try again
          </button>
        </p>
      )}
      {choices.kind === "ready" && (
        <div className="vv-place-quiz__fields">
          <div className="vv-field">
            <label className="vv-field__label" htmlFor={`${id}-quiz`}>
              Quiz
            </label>
            <select
              id={`${id}-quiz`}
              className="vv-input"
              value={quizId}
              onChange={(e) => setQuizId(e.target.value)}
              required
            >
              <option value="">Choose a quiz…</option>
              {shipped.length > 0 && (
                <optgroup label="Shipped with VolumeVisual">
                  {shipped.map((q) => (
                    <option key={q.id} value={q.id}>
                      {optionText(q)}
                    </option>
                  ))}
                </optgroup>
              )}
              {own.length > 0 && (
                <optgroup label="This course's published quizzes">
                  {own.map((q) => (
                    <option key={q.id} value={q.id}>
                      {optionText(q)}
                    </option>
                  ))}
                </optgroup>
              )}
            </select>
          </div>
          {chosen?.description && <p className="vv-place-quiz__description vv-muted">{chosen.description}</p>}
          <div className="vv-field">
            <label className="vv-field__label" htmlFor={`${id}-title`}>
              Title students see (optional)
            </label>
            <input
              id={`${id}-title`}
              className="vv-input"
              value={title}
              onChange={(e) => setTitle(e.target.value)}
              maxLength={PLACEMENT_TITLE_MAX}
              placeholder={chosen?.title ?? "The quiz's own title"}
            />
          </div>
          <div className="vv-field">
            <label className="vv-field__label" htmlFor={`${id}-due`}>
              Due date (optional)
            </label>
            <input
              id={`${id}-due`}
              className="vv-input"
              type="datetime-local"
              value={due}
              onChange={(e) => setDue(e.target.value)}
              aria-describedby={`${id}-zone`}
            />
            <span id={`${id}-zone`} className="vv-field__hint">
              Your time zone ({zone}). Empty: the quiz&apos;s own setting. Attempts close at the due date.
            </span>
          </div>
          {error && (
            <p className="vv-notice vv-notice--error" role="alert">
              {error}
            </p>
          )}
          {placed && (
            <p className="vv-notice vv-notice--info" role="status">
              Placed &ldquo;{placed.title}&rdquo;. Students of the course now see it on their home page.
            </p>
          )}
          <p>
            <button type="submit" className="vv-button vv-button--primary" disabled={busy || quizId === ""}>
              {busy ? "Placing…" : "Place quiz"}
            </button>
          </p>
        </div>
      )}
    </form>
  );
}
