// Facility against discrimination per question (scatter-layout.ts), the low discriminative efficiency flag a
// triangle and listed in words under the plot.
import type { QuestionStatistics } from "@volumevisual/quiz-schema";
import { fixed2 } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";
import { LOW_DE, scatterLayout } from "./scatter-layout.ts";
import { markPath } from "./group-marks.ts";

export function ScatterPlot({
  questions,
  groupLabel,
}: {
  questions: readonly QuestionStatistics[];
  groupLabel: string;
}) {
  const l = scatterLayout(questions);
  const flagged = l.points.filter((p) => p.lowDe).map((p) => p.label);
  return (
    <PlotFigure
      title={`Difficulty against discrimination, ${groupLabel}`}
      summary={`Facility index across, discrimination index up. ${
        flagged.length
          ? `Discriminative efficiency below ${LOW_DE}%: ${flagged.join(", ")}.`
          : `No question below ${LOW_DE}% discriminative efficiency.`
      }${l.notDrawn.length ? ` Not placed (no discrimination index): ${l.notDrawn.join(", ")}.` : ""}`}
      note={
        <>
          ● discriminative efficiency {LOW_DE}% or more · <span aria-hidden="true">▲</span> below {LOW_DE}%
          (Moodle&apos;s flag)
          {flagged.length > 0 && `: ${flagged.join(", ")}`}
          {l.notDrawn.length > 0 && ` · not placed (every mark the same, or no answers): ${l.notDrawn.join(", ")}`}
        </>
      }
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>Facility and discrimination, {groupLabel}</caption>
          <thead>
            <tr>
              <th scope="col">Question</th>
              <th scope="col">Facility</th>
              <th scope="col">Discrimination index</th>
              <th scope="col">Discriminative efficiency below {LOW_DE}%</th>
            </tr>
          </thead>
          <tbody>
            {l.points.map((p) => (
              <tr key={p.label}>
                <th scope="row">{p.label}</th>
                <td className="vv-stats__num">{fixed2(p.facility)}%</td>
                <td className="vv-stats__num">{fixed2(p.discrimination)}%</td>
                <td>{p.lowDe ? "yes" : "no"}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <svg viewBox={`0 0 ${l.width} ${l.height}`} width={l.width} height={l.height} aria-hidden="true">
        {l.xTicks.map((t) => (
          <g key={t.label} className="vv-stats__tick">
            <line x1={t.x} x2={t.x} y1={l.top} y2={l.baseY} />
            <text x={t.x} y={l.baseY + 14} textAnchor="middle">
              {t.label}
            </text>
          </g>
        ))}
        {l.yTicks.map((t) => (
          <g key={t.label} className="vv-stats__tick">
            <line x1={l.left} x2={l.right} y1={t.y} y2={t.y} />
            <text x={l.left - 4} y={t.y + 4} textAnchor="end">
              {t.label}
            </text>
          </g>
        ))}
        <line className="vv-stats__zero" x1={l.left} x2={l.right} y1={l.zeroY} y2={l.zeroY} />
        <text className="vv-stats__tick" x={(l.left + l.right) / 2} y={l.height - 4} textAnchor="middle">
          facility index →
        </text>
        {l.points.map((p) => (
          <g key={p.label} className={p.lowDe ? "vv-stats__point vv-stats__point--flagged" : "vv-stats__point"}>
            <path d={markPath(p.lowDe ? "triangle" : "circle", p.cx, p.cy, 4)} />
            <text x={p.cx + 6} y={p.cy - 4}>
              {p.label}
            </text>
          </g>
        ))}
      </svg>
    </PlotFigure>
  );
}
