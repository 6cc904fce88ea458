// The validity table as a small bar plot: each answer's percent of the automatic points, colored by its group, with
// the lines the fairness rules draw (the reference at 90% or more, doing nothing at 70% or less; apps/api
// grading/fairness.ts). The table under it holds the same numbers for screen readers.
import type { QuestionTestRow } from "@volumevisual/quiz-schema";
import { scaleBand, scaleLinear } from "d3";
import { percentText } from "./test-table.ts";

const W = 460;
const LABEL = 170;
const ROW = 15;
const TOP = 18;

const LINES = [
  { at: 90, text: "90%" },
  { at: 70, text: "70%" },
];

export function PercentPlot({ rows }: { rows: readonly QuestionTestRow[] }) {
  const height = TOP + rows.length * ROW + 22;
  const x = scaleLinear()
    .domain([0, 100])
    .range([LABEL, W - 12]);
  const y = scaleBand<number>()
    .domain(rows.map((_, i) => i))
    .range([TOP, TOP + rows.length * ROW])
    .padding(0.2);
  const summary = rows.map((r) => `${r.label}: ${percentText(r.percent)}`).join("; ");
  return (
    <figure className="vv-qt-plot">
      <figcaption>
        Percent of the automatic points per answer. The reference must reach the 90% line; doing nothing must stay at or
        under the 70% line.
      </figcaption>
      <svg viewBox={`0 0 ${W} ${height}`} width="100%" style={{ maxWidth: W }} role="img" aria-label={summary}>
        {rows.map((r, i) => (
          <g
            key={i}
            className={`vv-qt-plot__row vv-qt-plot__row--${r.group}${r.warning ? " vv-qt-plot__row--warn" : ""}`}
          >
            <title>{`${r.label}: ${percentText(r.percent)}`}</title>
            <text x={LABEL - 6} y={y(i)! + y.bandwidth() / 2} dominantBaseline="middle" textAnchor="end">
              {r.label.length > 24 ? `${r.label.slice(0, 23)}…` : r.label}
            </text>
            <rect x={x(0)} y={y(i)} width={Math.max(0, x(Math.min(100, r.percent)) - x(0))} height={y.bandwidth()} />
          </g>
        ))}
        {LINES.map((l) => (
          <g key={l.at} className="vv-qt-plot__rule">
            <line x1={x(l.at)} x2={x(l.at)} y1={TOP - 4} y2={TOP + rows.length * ROW} />
            <text x={x(l.at)} y={TOP - 7} textAnchor="middle">
              {l.text}
            </text>
          </g>
        ))}
        {[0, 50, 100].map((t) => (
          <text key={t} className="vv-qt-plot__tick" x={x(t)} y={height - 6} textAnchor="middle">
            {t}%
          </text>
        ))}
      </svg>
    </figure>
  );
}
