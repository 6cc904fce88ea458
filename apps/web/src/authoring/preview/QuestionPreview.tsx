// The open question as the student will see it: the player's own Q&A panel (quiz/player/QaPanel.tsx) fed with
// what the server would send a student (toStudentQuestion of the parsed question), so the preview cannot show
// what a student would not see. Below it, what a student sees after release (per-option feedback of the options
// chosen in the preview, the correct options, the explanation), through RichText as the results page shows them.
import {
  QuestionSchema,
  toStudentQuestion,
  type Question,
  type QuestionInput,
  type StudentQuestion,
} from "@volumevisual/quiz-schema";
import { useEffect, useMemo, useState } from "react";
import { useLatest } from "../../lib/dom/use-latest.ts";
import { QaPanel } from "../../quiz/player/QaPanel.tsx";
import { useQuiz } from "../../quiz/state/quiz-slice.ts";
import { QuizSessionProvider } from "../../quiz/state/session-context.tsx";
import { StudyStoreProvider } from "../../study/store/context.tsx";
import { createPreviewStore, PreviewSession, showInPreview } from "./preview-session.ts";
import { RichTextLazy } from "./RichTextLazy.tsx";
import "../../quiz/quiz.css";

/** A question for the preview: images rendered on the server need an attempt, so the preview leaves them out. */
function forPreview(q: Question): StudentQuestion {
  const s = toStudentQuestion(q);
  const figures: StudentQuestion["figures"] = [];
  return s.kind === "parameter-task" ? { ...s, figures, referenceImage: "none" } : { ...s, figures };
}

export interface QuestionPreviewProps {
  questions: readonly QuestionInput[];
  index: number;
  revealAnswers: boolean;
  onStep: (delta: -1 | 1) => void;
  imageBase?: string | undefined;
}

export function QuestionPreview({ questions, index, revealAnswers, onStep, imageBase }: QuestionPreviewProps) {
  const step = useLatest(onStep);
  const [preview] = useState(() => {
    const store = createPreviewStore();
    return { store, session: new PreviewSession(store, (d) => step.current(d)) };
  });

  const parsed = useMemo(() => questions.map((q) => QuestionSchema.safeParse(q)), [questions]);
  const current = parsed[index];
  const valid = parsed.flatMap((p) => (p.success ? [forPreview(p.data)] : []));
  const question = current?.success ? current.data : null;

  useEffect(() => {
    if (question) showInPreview(preview.store, valid, question.id);
  });
  useEffect(() => () => preview.session.dispose(), [preview]);

  if (!current) return null;
  return (
    <section className="vv-author-preview" aria-labelledby="preview-heading">
      <h2 id="preview-heading">Preview: as the student sees it</h2>
      {question ? (
        <StudyStoreProvider store={preview.store}>
          <QuizSessionProvider session={preview.session}>
            <PreviewPanel questionId={question.id} />
            <AfterRelease question={question} revealAnswers={revealAnswers} imageBase={imageBase} />
          </QuizSessionProvider>
        </StudyStoreProvider>
      ) : (
        <p className="vv-notice" role="status">
          The preview shows once this question has no issues ({current.error?.issues.length ?? 0} now; they are listed
          beside the fields).
        </p>
      )}
      {question && (question.figures.length > 0 || question.kind === "parameter-task") && (
        <p className="vv-muted">
          Images rendered on the server (figures, a reference image) are not in the preview; the parameter task editor
          shows the reference.
        </p>
      )}
    </section>
  );
}

function PreviewPanel({ questionId }: { questionId: string }) {
  const shown = useQuiz((s) => s.view?.quiz.questions.find((q) => q.id === questionId) ?? null);
  if (!shown) return null;
  // A panel of its own per question: the player moves the focus to a question's heading when it changes within
  // one panel, which here would take the focus away from the field the author is editing.
  return <QaPanel key={shown.id} question={shown} />;
}

function AfterRelease(props: { question: Question; revealAnswers: boolean; imageBase: string | undefined }) {
  const { question: q, revealAnswers, imageBase } = props;
  const answer = useQuiz((s) => s.answers[q.id]);
  const rich = (source: string) => <RichTextLazy source={source} {...(imageBase !== undefined && { imageBase })} />;
  const choice = q.kind === "single-choice" || q.kind === "multiple-choice";
  const chosen =
    answer?.kind === "single-choice"
      ? [answer.optionId].filter((x): x is string => x !== null)
      : answer?.kind === "multiple-choice"
        ? answer.optionIds
        : [];
  const correct = q.kind === "single-choice" ? [q.correct] : q.kind === "multiple-choice" ? q.correct : [];
  const feedback = choice ? q.options.filter((o) => chosen.includes(o.id) && o.feedback) : [];
  if (!choice && !q.explanation) return null;
  return (
    <section className="vv-author-preview__after" aria-labelledby="after-release">
      <h3 id="after-release">After release, the student also sees</h3>
      {choice && chosen.length === 0 && <p className="vv-muted">Choose options above to see their feedback.</p>}
      {feedback.map((o) => (
        <div key={o.id} className="vv-author-preview__feedback">
          <p className="vv-author-preview__label">Feedback on “{o.text}”</p>
          {rich(o.feedback ?? "")}
        </div>
      ))}
      {choice && revealAnswers && (
        <p>
          Correct:{" "}
          {q.options
            .filter((o) => correct.includes(o.id))
            .map((o) => `“${o.text}”`)
            .join(", ") || "none"}
        </p>
      )}
      {revealAnswers && q.explanation && (
        <div className="vv-author-preview__feedback">
          <p className="vv-author-preview__label">Explanation</p>
          {rich(q.explanation)}
        </div>
      )}
      {!revealAnswers && (
        <p className="vv-muted">The quiz does not reveal correct options and explanations after release.</p>
      )}
    </section>
  );
}
