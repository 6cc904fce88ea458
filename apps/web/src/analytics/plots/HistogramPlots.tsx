// The score histogram per group (histogram-layout.ts), small multiples on one count scale.
import type { GroupStatistics } from "@volumevisual/quiz-schema";
import { PlotFigure } from "../PlotFigure.tsx";
import { binLabel, histogramLayout } from "./histogram-layout.ts";
import { groupMark } from "./group-marks.ts";

export function HistogramPlots({ groups }: { groups: readonly GroupStatistics[] }) {
  const maxCount = Math.max(1, ...groups.flatMap((g) => g.test.histogram.map((b) => b.count)));
  const bins = groups[0]?.test.histogram ?? [];
  const summary = groups
    .map((g) => {
      const top = [...g.test.histogram].sort((a, b) => b.count - a.count)[0];
      return `${g.label}: ${g.test.n} rows, most in ${top ? binLabel(top) : "no bin"}`;
    })
    .join("; ");
  return (
    <PlotFigure
      title="Score distribution"
      summary={`Counts of totals in bins of percent of the maximum. ${summary}.`}
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>Score distribution (rows per bin)</caption>
          <thead>
            <tr>
              <th scope="col">Percent of the maximum</th>
              {groups.map((g) => (
                <th key={g.key} scope="col">
                  {g.label}
                </th>
              ))}
            </tr>
          </thead>
          <tbody>
            {bins.map((b, i) => (
              <tr key={binLabel(b)}>
                <th scope="row">{binLabel(b)}</th>
                {groups.map((g) => (
                  <td key={g.key} className="vv-stats__num">
                    {g.test.histogram[i]?.count ?? 0}
                  </td>
                ))}
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <div className="vv-stats__multiples">
        {groups.map((g, gi) => {
          const l = histogramLayout(g.test.histogram, { maxCount, top: 22 });
          return (
            <svg
              key={g.key}
              viewBox={`0 0 ${l.width} ${l.height}`}
              width={l.width}
              height={l.height}
              aria-hidden="true"
            >
              <text className="vv-stats__svg-title" x={l.width / 2} y={12} textAnchor="middle">
                {g.label}
              </text>
              {l.yTicks.map((t) => (
                <g key={t.label} className="vv-stats__tick">
                  <line x1={30} x2={l.width - 4} y1={t.y} y2={t.y} />
                  <text x={26} y={t.y + 4} textAnchor="end">
                    {t.label}
                  </text>
                </g>
              ))}
              {l.bars.map((b) => (
                <rect key={b.label} x={b.x} y={b.y} width={b.width} height={b.height} fill={groupMark(gi).color}>
                  <title>{`${b.label}: ${b.count}`}</title>
                </rect>
              ))}
              {l.bars
                .filter((_, i) => i % 2 === 0)
                .map((b) => (
                  <text key={b.label} className="vv-stats__tick" x={b.x} y={l.baseY + 14}>
                    {b.label.split("-")[0]}%
                  </text>
                ))}
            </svg>
          );
        })}
      </div>
    </PlotFigure>
  );
}
