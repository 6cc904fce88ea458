// The whole test's figures per group, Moodle's and PrairieLearn's, both standard deviations named: rows are the
// figures, columns the groups, so groups compare across a row.
import type { GroupStatistics, TestStatistics } from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";
import { fixed2, NONE } from "../format.ts";

const pct = (n: number | null) => (n === null ? NONE : `${fixed2(n)}%`);

const ROWS: { name: string; cell: (t: TestStatistics) => string }[] = [
  { name: "Rows counted (n)", cell: (t) => String(t.n) },
  { name: "Students", cell: (t) => String(t.students) },
  { name: "Maximum score", cell: (t) => formatPoints(t.maxScore) },
  { name: "Mean (points)", cell: (t) => fixed2(t.mean) },
  { name: "Mean (percent)", cell: (t) => pct(t.meanPercent) },
  { name: "Median (points)", cell: (t) => fixed2(t.median) },
  {
    name: "Lowest – highest",
    cell: (t) => (t.min === null || t.max === null ? NONE : `${fixed2(t.min)} – ${fixed2(t.max)}`),
  },
  { name: "SD, population (÷ n, the paper's)", cell: (t) => fixed2(t.sdPopulation) },
  { name: "SD, sample (÷ n − 1, Moodle's)", cell: (t) => fixed2(t.sdSample) },
  { name: "Cronbach's alpha (internal consistency)", cell: (t) => pct(t.cronbachAlpha) },
  { name: "Error ratio", cell: (t) => pct(t.errorRatio) },
  { name: "Standard error (points)", cell: (t) => fixed2(t.standardError) },
  {
    name: "Mean percent per fifth of the class, lowest first",
    cell: (t) => t.fifths.map((f) => fixed2(f)).join(" · "),
  },
  { name: "Answers not scored yet (left out)", cell: (t) => String(t.pendingAnswers) },
];

export function TestFigures({ groups }: { groups: readonly GroupStatistics[] }) {
  return (
    <div className="vv-admin__scroll">
      <table className="vv-admin__table vv-stats__table" data-table="test">
        <caption>Figures per group</caption>
        <thead>
          <tr>
            <td />
            {groups.map((g) => (
              <th key={g.key} scope="col">
                {g.label}
              </th>
            ))}
          </tr>
        </thead>
        <tbody>
          {ROWS.map((r) => (
            <tr key={r.name}>
              <th scope="row">{r.name}</th>
              {groups.map((g) => (
                <td key={g.key} className="vv-stats__num">
                  {r.cell(g.test)}
                </td>
              ))}
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}
