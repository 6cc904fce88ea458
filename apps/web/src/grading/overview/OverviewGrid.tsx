// The students x questions grid: one row per student (their latest submitted attempt, its number shown), one column
// per question whose header links to the question's grading page, each cell a link to that page at the student's
// attempt, showing the points and a mark for its state (named in full for screen readers and in the legend).
import type { GradingOverview, OverviewStudent } from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";
import { Link } from "../../router/router.tsx";
import { CELL_WORDS, cellDescription } from "./cell-words.ts";
import { questionGradingPath } from "./overview-api.ts";

function rowStatus(s: OverviewStudent): string {
  if (s.progress === "not_started") return "not started";
  if (!s.attempt) return "attempt running, nothing submitted";
  const parts = [`attempt ${s.attempt.number}`];
  if (s.running) parts.push("another running");
  parts.push(s.attempt.releasedAt ? "released" : "not released");
  return parts.join(", ");
}

export function OverviewGrid(props: { placementId: string; overview: GradingOverview; students: OverviewStudent[] }) {
  const { questions } = props.overview;
  return (
    <div className="vv-admin__scroll vv-overview__scroll">
      <table className="vv-overview__grid">
        <caption className="vv-visually-hidden">
          Students by question: each cell is the points and grading state of the student&apos;s latest submitted attempt
        </caption>
        <thead>
          <tr>
            <th scope="col">Student</th>
            {questions.map((q) => (
              <th key={q.id} scope="col">
                <Link href={questionGradingPath(props.placementId, q.id)} aria-label={`Grade question ${q.number}`}>
                  Q{q.number}
                </Link>
              </th>
            ))}
            <th scope="col">Total</th>
          </tr>
        </thead>
        <tbody>
          {props.students.map((s) => {
            const cells = new Map(s.cells.map((c) => [c.questionId, c]));
            return (
              <tr key={s.key} data-student={s.name}>
                <th scope="row">
                  <span className="vv-overview__name">{s.name}</span>
                  <span className="vv-overview__row-status">{rowStatus(s)}</span>
                </th>
                {questions.map((q) => {
                  const c = cells.get(q.id);
                  if (!c || !s.attempt)
                    return (
                      <td key={q.id} className="vv-overview__cell vv-overview__cell--empty">
                        <span className="vv-visually-hidden">no submitted answer</span>
                      </td>
                    );
                  return (
                    <td key={q.id} className={`vv-overview__cell vv-overview__cell--${c.state}`} data-state={c.state}>
                      <Link
                        href={questionGradingPath(props.placementId, q.id, s.attempt.id)}
                        aria-label={`${s.name}, question ${q.number}: ${cellDescription(c)}`}
                        title={cellDescription(c)}
                      >
                        <span aria-hidden="true">
                          {c.points === null ? "" : formatPoints(c.points)}
                          <span className="vv-overview__mark">{CELL_WORDS[c.state].mark}</span>
                          {c.released && <span className="vv-overview__released">✓</span>}
                        </span>
                      </Link>
                    </td>
                  );
                })}
                <td className="vv-overview__total">
                  {s.attempt
                    ? s.attempt.score !== null
                      ? `${formatPoints(s.attempt.score)} / ${formatPoints(s.attempt.maxScore)}`
                      : `${formatPoints(s.points)} so far`
                    : "—"}
                </td>
              </tr>
            );
          })}
        </tbody>
      </table>
    </div>
  );
}
