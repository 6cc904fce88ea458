// Moodle's item statistics per question for one group: n, mean, facility, the sample SD (Moodle's), the
// discrimination index and discriminative efficiency, with Moodle's flags as words and a mark, never color alone.
import type { QuestionStatistics } from "@volumevisual/quiz-schema";
import { TableHead } from "../../lib/dom/TableHead.tsx";
import { formatPoints } from "../../lib/format/numbers.ts";
import { fixed2, NONE } from "../format.ts";
import { isLowDe } from "../plots/scatter-layout.ts";
import { questionLabel } from "./paper-tables.ts";

const FLAG_WORDS: Record<QuestionStatistics["flags"][number], string> = {
  "low-discriminative-efficiency": "discriminative efficiency below 15%",
  "negative-discrimination": "negative discrimination",
  "too-easy": "very easy (facility above 95%)",
  "too-hard": "very hard (facility below 5%)",
};

export const KIND_WORDS: Record<QuestionStatistics["kind"], string> = {
  "single-choice": "single choice",
  "multiple-choice": "multiple choice",
  text: "text",
  "parameter-task": "parameter task",
};

const pct = (n: number | null) => (n === null ? NONE : `${fixed2(n)}%`);

export function flagWords(q: QuestionStatistics): string[] {
  const flags = [...q.flags];
  if (isLowDe(q) && !flags.includes("low-discriminative-efficiency")) flags.push("low-discriminative-efficiency");
  return flags.map((f) => FLAG_WORDS[f]);
}

export function ItemStatisticsTable({
  questions,
  groupLabel,
}: {
  questions: readonly QuestionStatistics[];
  groupLabel: string;
}) {
  return (
    <div className="vv-admin__scroll">
      <table className="vv-admin__table vv-stats__table" data-table="items">
        <caption>
          Item statistics, {groupLabel} <span className="vv-muted">(SD: sample, n − 1, as Moodle)</span>
        </caption>
        <TableHead
          columns={[
            "Question",
            "Kind",
            "n",
            "Mean (points)",
            "Facility",
            "SD (sample)",
            "Discrimination index",
            "Discriminative efficiency",
            "Pending",
            "Flags",
          ]}
        />
        <tbody>
          {questions.map((q, i) => {
            const words = flagWords(q);
            return (
              <tr key={q.questionId} data-question={q.questionId}>
                <th scope="row">
                  {questionLabel(i)}
                  {q.title !== questionLabel(i) && <span className="vv-muted"> {q.title}</span>}
                </th>
                <td>{KIND_WORDS[q.kind]}</td>
                <td className="vv-stats__num">{q.n}</td>
                <td className="vv-stats__num">
                  {fixed2(q.mean)} <span className="vv-muted">/ {formatPoints(q.maxPoints)}</span>
                </td>
                <td className="vv-stats__num">{pct(q.facility)}</td>
                <td className="vv-stats__num">{fixed2(q.sdSample)}</td>
                <td className="vv-stats__num">{pct(q.discrimination)}</td>
                <td className="vv-stats__num">{pct(q.discriminativeEfficiency)}</td>
                <td className="vv-stats__num">{q.pending}</td>
                <td>
                  {words.length === 0 ? (
                    <span className="vv-muted">none</span>
                  ) : (
                    <ul className="vv-stats__flags">
                      {words.map((w) => (
                        <li key={w}>
                          <span aria-hidden="true">⚠ </span>
                          {w}
                        </li>
                      ))}
                    </ul>
                  )}
                </td>
              </tr>
            );
          })}
        </tbody>
      </table>
    </div>
  );
}
