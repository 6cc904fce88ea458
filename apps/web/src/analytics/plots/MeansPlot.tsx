// Per-question means with ± one population SD by group (means-layout.ts); each group its color and shape, bars cut
// at 0 or 100 end in an arrowhead-free open cap and are said so in the table.
import type { GroupStatistics } from "@volumevisual/quiz-schema";
import { fixed2, toPercent } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";
import { groupMark, markPath } from "./group-marks.ts";
import { meansLayout } from "./means-layout.ts";

export function MeansPlot({ groups }: { groups: readonly GroupStatistics[] }) {
  const l = meansLayout(groups);
  const lowest = groups.map((g) => {
    const qs = g.questions.map((q, i) => ({ i, m: q.meanPercent })).filter((x) => x.m !== null);
    const worst = qs.sort((a, b) => a.m! - b.m!)[0];
    return `${g.label}: lowest mean Q${worst ? worst.i + 1 : "?"} at ${fixed2(worst?.m ?? null)}`;
  });
  return (
    <PlotFigure
      title="Mean score per question, ± one SD"
      summary={`Percent of each question's points; error bars one population SD. ${lowest.join("; ")}.`}
      note={
        <>
          {groups.map((g, gi) => (
            <span key={g.key} className="vv-stats__legend-item">
              <svg width={14} height={14} aria-hidden="true">
                <path
                  d={markPath(groupMark(gi).shape, 7, 7, 4)}
                  fill={groupMark(gi).color}
                  stroke={groupMark(gi).color}
                />
              </svg>{" "}
              {g.label}
            </span>
          ))}{" "}
          · error bars: population SD, as the paper; bars are cut at 0 and 100.
        </>
      }
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>Mean score per question (percent) ± population SD</caption>
          <thead>
            <tr>
              <th scope="col">Question</th>
              {groups.map((g) => (
                <th key={g.key} scope="col">
                  {g.label}
                </th>
              ))}
            </tr>
          </thead>
          <tbody>
            {l.columns.map((c, qi) => (
              <tr key={c.label}>
                <th scope="row">{c.label}</th>
                {groups.map((g) => {
                  const q = g.questions[qi];
                  return (
                    <td key={g.key} className="vv-stats__num">
                      {fixed2(q?.meanPercent ?? null)} ± {fixed2(q ? toPercent(q.sdPopulation, q.maxPoints) : null)}
                    </td>
                  );
                })}
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <svg viewBox={`0 0 ${l.width} ${l.height}`} width="100%" style={{ maxWidth: l.width }} aria-hidden="true">
        {l.yTicks.map((t) => (
          <g key={t.label} className="vv-stats__tick">
            <line x1={32} x2={l.width - 4} y1={t.y} y2={t.y} />
            <text x={28} y={t.y + 4} textAnchor="end">
              {t.label}
            </text>
          </g>
        ))}
        {l.columns.map((c) => (
          <text key={c.label} className="vv-stats__tick" x={c.x} y={l.baseY + 16} textAnchor="middle">
            {c.label}
          </text>
        ))}
        {l.points.map((p) => {
          const m = groupMark(p.groupIndex);
          return (
            <g key={`${p.groupIndex}/${p.question}`} stroke={m.color} fill={m.color}>
              <line x1={p.cx} x2={p.cx} y1={p.yLow} y2={p.yHigh} strokeWidth={1.5} />
              {!p.cutHigh && <line x1={p.cx - 3} x2={p.cx + 3} y1={p.yHigh} y2={p.yHigh} />}
              {!p.cutLow && <line x1={p.cx - 3} x2={p.cx + 3} y1={p.yLow} y2={p.yLow} />}
              <path d={markPath(m.shape, p.cx, p.cy, 3.5)} />
              <title>{`${p.group}, ${p.question}: ${fixed2(p.mean)} ± ${fixed2(p.sd)}`}</title>
            </g>
          );
        })}
      </svg>
    </PlotFigure>
  );
}
