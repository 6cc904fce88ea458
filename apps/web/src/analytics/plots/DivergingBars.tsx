// The Likert items of one survey group as diverging stacked bars (diverging-layout.ts): disagreement left of the
// neutral midpoint, agreement right. Points as asked, so a reverse-coded item is marked as such in its label.
import type { SurveyReport } from "@volumevisual/quiz-schema";
import { LIKERT_LABELS } from "@volumevisual/quiz-schema";
import { fixed2 } from "../format.ts";
import { PlotFigure } from "../PlotFigure.tsx";
import { divergingSegments, likertCounts } from "./diverging-layout.ts";

type Item = SurveyReport["groups"][number]["items"][number];

const W = 640;
const LABEL = 150;
const ROW = 20;
const SPAN = W - LABEL - 20;
const MID = LABEL + SPAN / 2;

export function DivergingBars({ items, groupLabel }: { items: readonly Item[]; groupLabel: string }) {
  const likert = items.filter((i) => i.kind === "likert");
  const height = likert.length * ROW + 34;
  const agree = (it: Item) => {
    const c = likertCounts(it.counts);
    const n = c.reduce((a, b) => a + b, 0);
    return n ? Math.round(((c[3]! + c[4]!) / n) * 100) : 0;
  };
  return (
    <PlotFigure
      title={`Survey answers per statement, ${groupLabel}`}
      summary={likert.map((it) => `${it.label}: ${agree(it)}% agree`).join("; ")}
      note={
        <span className="vv-stats__likert-key">
          {LIKERT_LABELS.map((l, k) => (
            <span key={l}>
              <span className={`vv-stats__key vv-stats__likert--${k + 1}`} aria-hidden="true" /> {l}
            </span>
          ))}{" "}
          · disagreement left of the midline, agreement right, neutral split across it; ↺ reverse-coded (agreeing is the
          worse rating)
        </span>
      }
      table={() => (
        <table className="vv-admin__table vv-stats__table">
          <caption>Survey answers per statement, {groupLabel} (as asked, before reverse coding)</caption>
          <thead>
            <tr>
              <th scope="col">Statement</th>
              {LIKERT_LABELS.map((l) => (
                <th key={l} scope="col">
                  {l}
                </th>
              ))}
              <th scope="col">Not applicable</th>
              <th scope="col">Mean (after reverse coding)</th>
            </tr>
          </thead>
          <tbody>
            {likert.map((it) => (
              <tr key={it.itemId}>
                <th scope="row">
                  {it.label}
                  {it.reverse && " (reverse-coded)"}
                </th>
                {likertCounts(it.counts).map((c, k) => (
                  <td key={k} className="vv-stats__num">
                    {c}
                  </td>
                ))}
                <td className="vv-stats__num">{it.notApplicable}</td>
                <td className="vv-stats__num">{fixed2(it.mean)}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    >
      <svg viewBox={`0 0 ${W} ${height}`} width="100%" style={{ maxWidth: W }} aria-hidden="true">
        {[-1, -0.5, 0, 0.5, 1].map((t) => (
          <g key={t} className="vv-stats__tick">
            <line x1={MID + (t * SPAN) / 2} x2={MID + (t * SPAN) / 2} y1={4} y2={height - 18} />
            <text x={MID + (t * SPAN) / 2} y={height - 4} textAnchor="middle">
              {Math.abs(t * 100)}%
            </text>
          </g>
        ))}
        {likert.map((it, i) => {
          const y = i * ROW + 6;
          return (
            <g key={it.itemId}>
              <text className="vv-stats__tick" x={LABEL - 6} y={y + 12} textAnchor="end">
                {it.reverse ? "↺ " : ""}
                {it.label}
              </text>
              {divergingSegments(likertCounts(it.counts)).map((s) => (
                <rect
                  key={s.point}
                  className={`vv-stats__likert--${s.point}`}
                  x={MID + (s.start * SPAN) / 2}
                  y={y}
                  width={(s.width * SPAN) / 2}
                  height={ROW - 5}
                >
                  <title>{`${it.label}, ${s.label}: ${s.count}`}</title>
                </rect>
              ))}
            </g>
          );
        })}
        <line className="vv-stats__zero" x1={MID} x2={MID} y1={2} y2={height - 18} />
      </svg>
    </PlotFigure>
  );
}
