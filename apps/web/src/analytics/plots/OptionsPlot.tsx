// How many chose each option of one choice question: a bar per option in percent of those who answered, the
// correct options marked with a check and the word "correct" (and a solid outline), not by color alone.
import type { QuestionStatistics } from "@volumevisual/quiz-schema";
import { fixed2, percentOf } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";

const W = 420;
const ROW = 22;
const LABEL = 190;

export function OptionsPlot({ question, label }: { question: QuestionStatistics; label: string }) {
  const options = question.options ?? [];
  const height = options.length * ROW + 6;
  const correct = options.filter((o) => o.correct).map((o) => o.text);
  return (
    <PlotFigure
      title={`${label}: options chosen`}
      summary={`${options.map((o) => `${o.text}${o.correct ? " (correct)" : ""}: ${o.count}, ${percentOf(o.fraction)}`).join("; ")}.`}
      note={`✓ correct: ${correct.join(", ") || "none"}`}
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>{label}: options chosen</caption>
          <thead>
            <tr>
              <th scope="col">Option</th>
              <th scope="col">Correct</th>
              <th scope="col">Chosen by</th>
              <th scope="col">Share of answers</th>
              <th scope="col">Point-biserial</th>
            </tr>
          </thead>
          <tbody>
            {options.map((o) => (
              <tr key={o.optionId}>
                <th scope="row">{o.text}</th>
                <td>{o.correct ? "yes" : "no"}</td>
                <td className="vv-stats__num">{o.count}</td>
                <td className="vv-stats__num">{percentOf(o.fraction)}</td>
                <td className="vv-stats__num">{fixed2(o.pointBiserial)}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <svg viewBox={`0 0 ${W} ${height}`} width={W} height={height} aria-hidden="true">
        {options.map((o, i) => {
          const y = i * ROW + 3;
          const w = (o.fraction ?? 0) * (W - LABEL - 60);
          return (
            <g
              key={o.optionId}
              className={o.correct ? "vv-stats__option vv-stats__option--correct" : "vv-stats__option"}
            >
              <text x={LABEL - 6} y={y + 13} textAnchor="end">
                {o.correct ? "✓ " : ""}
                {o.text.length > 28 ? `${o.text.slice(0, 27)}…` : o.text}
              </text>
              <rect x={LABEL} y={y} width={Math.max(w, 1)} height={ROW - 6} />
              <text x={LABEL + w + 4} y={y + 13}>
                {percentOf(o.fraction)}
              </text>
            </g>
          );
        })}
      </svg>
    </PlotFigure>
  );
}
