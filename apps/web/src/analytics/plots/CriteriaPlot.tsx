// Rubric criterion pass rates of one parameter task: a bar per criterion (all of its points, then some of them),
// and in words the criterion most answers miss (criteria-words.ts).
import type { QuestionStatistics } from "@volumevisual/quiz-schema";
import { useId } from "react";
import { formatPoints } from "../../lib/format/numbers.ts";
import { fixed2, percentOf } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";
import { mostMissedWords } from "./criteria-words.ts";

const W = 460;
const ROW = 24;
const LABEL = 200;

export function CriteriaPlot({ question, label }: { question: QuestionStatistics; label: string }) {
  const criteria = question.criteria ?? [];
  const words = mostMissedWords(label, criteria);
  const height = criteria.length * ROW + 6;
  const span = W - LABEL - 60;
  const hatch = useId().replace(/:/g, "");
  return (
    <PlotFigure
      title={`${label}: rubric criteria earned`}
      summary={`${words} ${criteria.map((c) => `${c.label}: ${percentOf(c.passRate)} earned all`).join("; ")}.`}
      note={
        <>
          <strong className="vv-stats__finding">{words}</strong> Solid: all of the criterion&apos;s points; hatched:
          some of them.
        </>
      }
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>{label}: rubric criteria</caption>
          <thead>
            <tr>
              <th scope="col">Criterion</th>
              <th scope="col">Points</th>
              <th scope="col">Answers</th>
              <th scope="col">All points</th>
              <th scope="col">Some points</th>
              <th scope="col">Pass rate</th>
              <th scope="col">Mean (percent)</th>
            </tr>
          </thead>
          <tbody>
            {criteria.map((c) => (
              <tr key={c.criterionId}>
                <th scope="row">{c.label}</th>
                <td className="vv-stats__num">{formatPoints(c.maxPoints)}</td>
                <td className="vv-stats__num">{c.n}</td>
                <td className="vv-stats__num">{c.full}</td>
                <td className="vv-stats__num">{c.partial}</td>
                <td className="vv-stats__num">{percentOf(c.passRate)}</td>
                <td className="vv-stats__num">{fixed2(c.meanPercent)}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <svg viewBox={`0 0 ${W} ${height}`} width={W} height={height} aria-hidden="true">
        <defs>
          <pattern id={hatch} width={6} height={6} patternUnits="userSpaceOnUse" patternTransform="rotate(45)">
            <rect width={6} height={6} className="vv-stats__partial-bg" />
            <line x1={0} y1={0} x2={0} y2={6} className="vv-stats__partial-line" />
          </pattern>
        </defs>
        {criteria.map((c, i) => {
          const y = i * ROW + 3;
          const full = c.n ? (c.full / c.n) * span : 0;
          const partial = c.n ? (c.partial / c.n) * span : 0;
          return (
            <g key={c.criterionId} className="vv-stats__criterion">
              <text x={LABEL - 6} y={y + 14} textAnchor="end">
                {c.label.length > 30 ? `${c.label.slice(0, 29)}…` : c.label}
              </text>
              <rect className="vv-stats__track" x={LABEL} y={y} width={span} height={ROW - 6} />
              <rect className="vv-stats__full" x={LABEL} y={y} width={full} height={ROW - 6} />
              <rect fill={`url(#${hatch})`} x={LABEL + full} y={y} width={partial} height={ROW - 6} />
              <text x={LABEL + span + 4} y={y + 14}>
                {percentOf(c.passRate)}
              </text>
            </g>
          );
        })}
      </svg>
    </PlotFigure>
  );
}
