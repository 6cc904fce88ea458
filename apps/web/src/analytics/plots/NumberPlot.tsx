// Students' values of one number parameter against the reference (number-layout.ts): a histogram of the values,
// the reference a dashed line and the rubric's accepted range shaded, and how many answers fall inside it.
import type { ParameterDistribution } from "@volumevisual/quiz-schema";
import { count, fixed2 } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";
import { numberLayout } from "./number-layout.ts";

type Of<K extends ParameterDistribution["kind"]> = Extract<ParameterDistribution, { kind: K }>;

const range = (a: { min: number | null; max: number | null }) =>
  `${a.min === null ? "any" : fixed2(a.min)} to ${a.max === null ? "any" : fixed2(a.max)}`;

export function NumberPlot({ d, question }: { d: Of<"number">; question: string }) {
  const l = numberLayout(d.values, d.reference, d.accepted);
  const inside =
    l.inside === null ? "" : ` ${l.inside} of ${d.values.length} inside the accepted range ${range(d.accepted!)}.`;
  return (
    <PlotFigure
      title={`${question}: ${d.label}`}
      summary={`${count(d.values.length, "answer")}; reference ${fixed2(d.reference)}.${inside}`}
      note={
        <>
          Bars: answers per value · <span className="vv-stats__key vv-stats__key--ref" aria-hidden="true" /> dashed
          line: the reference ({fixed2(d.reference)}){d.accepted && <> · shaded: accepted {range(d.accepted)}.</>}
          {inside}
        </>
      }
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>
            {question}: {d.label} (answers per value)
          </caption>
          <thead>
            <tr>
              <th scope="col">From</th>
              <th scope="col">To</th>
              <th scope="col">Answers</th>
            </tr>
          </thead>
          <tbody>
            {l.bins
              .filter((b) => b.count > 0)
              .map((b) => (
                <tr key={b.from}>
                  <td className="vv-stats__num">{fixed2(b.from)}</td>
                  <td className="vv-stats__num">{fixed2(b.to)}</td>
                  <td className="vv-stats__num">{b.count}</td>
                </tr>
              ))}
          </tbody>
        </table>
      )}
    >
      <svg viewBox={`0 0 ${l.width} ${l.height}`} width={l.width} height={l.height} aria-hidden="true">
        {l.accepted && (
          <rect
            className="vv-stats__accepted"
            x={l.accepted.x0}
            y={l.top}
            width={Math.max(1, l.accepted.x1 - l.accepted.x0)}
            height={l.baseY - l.top}
          />
        )}
        {l.bins.map((b) => (
          <rect key={b.from} className="vv-stats__bin" x={b.x} y={b.y} width={b.width} height={b.height} />
        ))}
        {l.referenceX !== null && (
          <line className="vv-stats__reference" x1={l.referenceX} x2={l.referenceX} y1={l.top} y2={l.baseY} />
        )}
        {l.xTicks.map((t) => (
          <text key={t.label} className="vv-stats__tick" x={t.x} y={l.baseY + 14} textAnchor="middle">
            {t.label}
          </text>
        ))}
      </svg>
    </PlotFigure>
  );
}
