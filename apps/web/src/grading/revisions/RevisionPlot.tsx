// The revisions over time (revision-plot-layout.ts): a stem per save, the selected one highlighted, the flagged
// last save marked. Clicking a stem selects that save; the slider beside it is the keyboard's way.
import { useId } from "react";
import type { AnswerRevision } from "@volumevisual/quiz-schema";
import { PLOT, revisionPlotLayout } from "./revision-plot-layout.ts";

export function RevisionPlot({
  revisions,
  selected,
  flaggedLast,
  onSelect,
}: {
  revisions: readonly AnswerRevision[];
  selected: number;
  flaggedLast: boolean;
  onSelect: (index: number) => void;
}) {
  const titleId = useId();
  const descId = useId();
  const l = revisionPlotLayout(revisions);
  return (
    <svg
      className="vv-revisions__plot"
      role="img"
      aria-labelledby={titleId}
      aria-describedby={descId}
      viewBox={`0 0 ${PLOT.width} ${PLOT.height}`}
      width={PLOT.width}
      height={PLOT.height}
    >
      <title id={titleId}>Saves over time, each as tall as what it changed</title>
      <desc id={descId}>{l.summary}</desc>
      <line className="vv-revisions__axis" x1={PLOT.left} x2={PLOT.width - PLOT.right} y1={l.baseY} y2={l.baseY} />
      {l.ticks.map((t) => (
        <text key={t.x} className="vv-revisions__tick" x={t.x} y={PLOT.height - 6} textAnchor="middle">
          {t.label}
        </text>
      ))}
      {l.stems.map((s) => {
        const flagged = flaggedLast && s.index === revisions.length - 1;
        return (
          <g
            key={s.index}
            className="vv-revisions__stem"
            data-selected={s.index === selected}
            data-flagged={flagged || undefined}
            onClick={() => onSelect(s.index)}
          >
            <line x1={s.x} x2={s.x} y1={l.baseY} y2={s.y} />
            <circle cx={s.x} cy={s.y} r={s.index === selected ? 5 : 3.5} />
            {/* A wider invisible target, so a stem is easy to hit with a mouse. */}
            <rect x={s.x - 5} y={PLOT.top - 4} width={10} height={l.baseY - PLOT.top + 4} fill="transparent" />
          </g>
        );
      })}
    </svg>
  );
}
