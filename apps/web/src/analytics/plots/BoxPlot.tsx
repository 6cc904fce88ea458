// Students' cutting planes as one interval per answer per axis (box-layout.ts), over the criterion's target box and
// the reference's kept range, with how many answers meet the target as the criterion's mode asks.
import type { ParameterDistribution } from "@volumevisual/quiz-schema";
import { fixed2 } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";
import { AXES, boxLayout } from "./box-layout.ts";

type Of<K extends ParameterDistribution["kind"]> = Extract<ParameterDistribution, { kind: K }>;

const intervalPath = (bars: readonly { y: number; x1: number; x2: number }[], h: number) =>
  bars.map((b) => `M${b.x1.toFixed(1)},${(b.y + h / 2).toFixed(2)}H${b.x2.toFixed(1)}`).join("");

export function BoxPlot({ d, question }: { d: Of<"cutting-box">; question: string }) {
  const l = boxLayout(d);
  const meeting =
    l.meeting === null || !d.target
      ? ""
      : ` ${l.meeting} of ${d.values.length} ${d.target.mode === "enclose" ? "keep the whole target box" : "cut the target box away"}.`;
  return (
    <PlotFigure
      title={`${question}: ${d.label}`}
      summary={`The kept part of the volume per axis, one bar per answer (${d.values.length}).${meeting}`}
      note={
        <>
          One row per answer across x, y and z (0 to 1 of the volume); shaded: the target box (
          {d.target?.mode ?? "none"}
          ); dashed: the reference&apos;s kept range; faint bars miss the target.{meeting}
        </>
      }
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>
            {question}: {d.label} (kept range per axis)
          </caption>
          <thead>
            <tr>
              <th scope="col">Answer</th>
              {AXES.map((a) => (
                <th key={a} scope="col">
                  {a}
                </th>
              ))}
              <th scope="col">Meets the target</th>
            </tr>
          </thead>
          <tbody>
            {d.reference && (
              <tr>
                <th scope="row">Reference</th>
                {AXES.map((a) => (
                  <td key={a} className="vv-stats__num">
                    {fixed2(d.reference![a][0])}–{fixed2(d.reference![a][1])}
                  </td>
                ))}
                <td />
              </tr>
            )}
            {d.target && (
              <tr>
                <th scope="row">Target ({d.target.mode})</th>
                {AXES.map((a) => (
                  <td key={a} className="vv-stats__num">
                    {fixed2(d.target!.box[a][0])}–{fixed2(d.target!.box[a][1])}
                  </td>
                ))}
                <td />
              </tr>
            )}
            {d.values.map((b, i) => (
              <tr key={i}>
                <th scope="row">{i + 1}</th>
                {AXES.map((a) => (
                  <td key={a} className="vv-stats__num">
                    {fixed2(b[a][0])}–{fixed2(b[a][1])}
                  </td>
                ))}
                <td>{l.panels[0]!.bars[i]!.meets === null ? "—" : l.panels[0]!.bars[i]!.meets ? "yes" : "no"}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <svg viewBox={`0 0 ${l.width} ${l.height}`} width={l.width} height={l.height} aria-hidden="true">
        {l.panels.map((p) => (
          <g key={p.axis}>
            <text className="vv-stats__tick" x={p.x0 + l.panelWidth / 2} y={12} textAnchor="middle">
              {p.axis}
            </text>
            <rect className="vv-stats__track" x={p.x0} y={l.top} width={l.panelWidth} height={l.height - l.top - 20} />
            {p.target && (
              <rect
                className="vv-stats__accepted"
                x={p.target.x1}
                y={l.top}
                width={p.target.x2 - p.target.x1}
                height={l.height - l.top - 20}
              />
            )}
            {/* One path per panel and outcome, not a line per student: a class of 500 stays a handful of nodes. */}
            <path
              className="vv-stats__interval"
              d={intervalPath(
                p.bars.filter((b) => b.meets !== false),
                l.barHeight,
              )}
              strokeWidth={Math.max(0.5, l.barHeight * 0.7)}
            />
            <path
              className="vv-stats__interval vv-stats__interval--miss"
              d={intervalPath(
                p.bars.filter((b) => b.meets === false),
                l.barHeight,
              )}
              strokeWidth={Math.max(0.5, l.barHeight * 0.7)}
            />
            {p.reference && (
              <g className="vv-stats__reference">
                <line x1={p.reference.x1} x2={p.reference.x1} y1={l.top} y2={l.height - 20} />
                <line x1={p.reference.x2} x2={p.reference.x2} y1={l.top} y2={l.height - 20} />
              </g>
            )}
            <text className="vv-stats__tick" x={p.x0} y={l.height - 6}>
              0
            </text>
            <text className="vv-stats__tick" x={p.x0 + l.panelWidth} y={l.height - 6} textAnchor="end">
              1
            </text>
          </g>
        ))}
      </svg>
    </PlotFigure>
  );
}
