// The difference between two versions of a quiz (quiz-schema quiz/diff.ts) as an instructor reads it: the quiz's
// own fields, then each question that was added, removed, moved or changed, with every changed field's value
// before and after.
import type { FieldChange, QuestionDiff, QuizDiff } from "@volumevisual/quiz-schema";

const KIND_WORDS: Record<QuestionDiff["kind"], string> = {
  added: "added",
  removed: "removed",
  moved: "moved",
  changed: "changed",
};

function FieldTable({ caption, fields }: { caption: string; fields: readonly FieldChange[] }) {
  return (
    <div className="vv-admin__scroll">
      <table className="vv-admin__table vv-versions__fields">
        <caption className="vv-visually-hidden">{caption}</caption>
        <thead>
          <tr>
            <th scope="col">Field</th>
            <th scope="col">Before</th>
            <th scope="col">After</th>
          </tr>
        </thead>
        <tbody>
          {fields.map((f) => (
            <tr key={f.field}>
              <th scope="row">
                <code>{f.field}</code>
              </th>
              <td className="vv-versions__before">{f.before}</td>
              <td className="vv-versions__after">{f.after}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}

function where(q: QuestionDiff): string {
  if (q.kind === "added") return `now question ${q.after}`;
  if (q.kind === "removed") return `was question ${q.before}`;
  return q.before === q.after ? `question ${q.after}` : `question ${q.before} → ${q.after}`;
}

export function VersionDiff({ diff, fromLabel, toLabel }: { diff: QuizDiff; fromLabel: string; toLabel: string }) {
  const nothing = diff.quiz.length === 0 && diff.questions.length === 0;
  return (
    <div className="vv-versions__diff" data-testid="version-diff">
      <p>
        From <strong>{fromLabel}</strong> to <strong>{toLabel}</strong>:{" "}
        {nothing
          ? "no differences."
          : `${diff.questions.length} question${diff.questions.length === 1 ? "" : "s"} differ, ${diff.unchanged} unchanged.`}
      </p>
      {diff.quiz.length > 0 && (
        <>
          <h3>The quiz</h3>
          <FieldTable caption="Changes to the quiz's own fields" fields={diff.quiz} />
        </>
      )}
      {diff.questions.map((q) => (
        <section
          key={`${q.kind}-${q.id}`}
          className={`vv-versions__question vv-versions__question--${q.kind}`}
          aria-label={`${q.label}: ${KIND_WORDS[q.kind]}`}
        >
          <h3>
            {q.label} <span className="vv-versions__badge">{KIND_WORDS[q.kind]}</span>
            {q.moved && q.kind === "changed" && <span className="vv-versions__badge">moved</span>}{" "}
            <span className="vv-muted">({where(q)})</span>
          </h3>
          {q.fields.length > 0 && <FieldTable caption={`Changes to ${q.label}`} fields={q.fields} />}
        </section>
      ))}
    </div>
  );
}
