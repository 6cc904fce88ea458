// The last hour's grading times as a small plot (timings-layout.ts): a bar per phase, solid to the median and
// lighter to the 95th percentile, on one axis. Screen readers get the numbers, the longest included, as its
// description.
import type { GradingStatus } from "@volumevisual/quiz-schema";
import { useId } from "react";
import { timingsLayout } from "./timings-layout.ts";

export function TimingsPlot({
  lastHour,
  answers,
}: {
  lastHour: NonNullable<GradingStatus["lastHour"]>;
  answers: number;
}) {
  const titleId = useId();
  const descId = useId();
  const l = timingsLayout(lastHour);
  const half = l.barHeight / 2;
  return (
    <figure className="vv-grading__plot">
      <svg
        role="img"
        aria-labelledby={titleId}
        aria-describedby={descId}
        viewBox={`0 0 ${l.width} ${l.height}`}
        width={l.width}
        height={l.height}
      >
        <title id={titleId}>Grading time per answer in the last hour</title>
        <desc id={descId}>{l.summary}</desc>
        {l.ticks.map((t) => (
          <g key={t.x} className="vv-grading__tick">
            <line x1={t.x} x2={t.x} y1={0} y2={l.axisY} />
            <text x={t.x} y={l.axisY + 14} textAnchor="middle">
              {t.label}
            </text>
          </g>
        ))}
        {l.rows.map((r) => (
          <g key={r.key} data-phase={r.key}>
            <text className="vv-grading__phase" x={0} y={r.y - 3}>
              {r.label}
            </text>
            <text className="vv-grading__values" x={0} y={r.y + 11}>
              {r.values}
            </text>
            <rect className="vv-grading__p95" x={r.x0} y={r.y - half} width={r.x95 - r.x0} height={l.barHeight} />
            <rect className="vv-grading__p50" x={r.x0} y={r.y - half} width={r.x50 - r.x0} height={l.barHeight} />
          </g>
        ))}
      </svg>
      <figcaption>
        <span className="vv-grading__key vv-grading__key--p50" aria-hidden="true" /> median (p50): half the answers took
        less · <span className="vv-grading__key vv-grading__key--p95" aria-hidden="true" /> 95th percentile (p95): all
        but 1 in 20 took less · over the {answers} {answers === 1 ? "answer" : "answers"} graded in the last hour.
      </figcaption>
    </figure>
  );
}
