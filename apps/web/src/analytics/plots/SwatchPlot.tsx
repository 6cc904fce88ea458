// Students' transfer-function colors at a criterion's value as swatches, nearest the target first (swatch-order.ts),
// beside the target and the reference.
import type { ParameterDistribution } from "@volumevisual/quiz-schema";
import { count, fixed2 } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";
import { swatchOrder } from "./swatch-order.ts";

type Of<K extends ParameterDistribution["kind"]> = Extract<ParameterDistribution, { kind: K }>;

export function SwatchPlot({ d, question }: { d: Of<"tf-color">; question: string }) {
  const ordered = swatchOrder(d.values, d.target);
  return (
    <PlotFigure
      title={`${question}: ${d.label}`}
      summary={`The transfer function's color at ${fixed2(d.value)} in ${count(d.values.length, "answer")}, nearest the target ${d.target} first; reference ${d.reference ?? "none"}.`}
      note={`Target ${d.target}${d.reference ? `, reference ${d.reference}` : ""}; answers from nearest the target to farthest.`}
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>
            {question}: {d.label} (colors at {fixed2(d.value)})
          </caption>
          <thead>
            <tr>
              <th scope="col">Color</th>
              <th scope="col">Distance from the target (0-1)</th>
            </tr>
          </thead>
          <tbody>
            {ordered.map((s, i) => (
              <tr key={i}>
                <td>{s.color}</td>
                <td className="vv-stats__num">{fixed2(s.distance)}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <div className="vv-stats__swatches">
        <span className="vv-stats__swatch-key">
          <span className="vv-stats__swatch vv-stats__swatch--big" style={{ background: d.target }} /> target
        </span>
        {d.reference && (
          <span className="vv-stats__swatch-key">
            <span className="vv-stats__swatch vv-stats__swatch--big" style={{ background: d.reference }} /> reference
          </span>
        )}
        <span className="vv-stats__swatch-row">
          {ordered.map((s, i) => (
            <span key={i} className="vv-stats__swatch" style={{ background: s.color }} title={s.color} />
          ))}
        </span>
      </div>
    </PlotFigure>
  );
}
