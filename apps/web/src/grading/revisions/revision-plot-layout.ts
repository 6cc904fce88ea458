// The revisions of an answer over time as a small plot: one stem per save at its time, as tall as the number of
// settings (or, for text, characters) it changed, so a TA sees at a glance whether the answer grew step by step or
// arrived in one jump before submit. Pure, for its test; RevisionPlot.tsx draws it.
import type { AnswerRevision } from "@volumevisual/quiz-schema";
import { scaleLinear, scaleTime } from "d3";

export const PLOT = { width: 320, height: 96, left: 8, right: 8, top: 8, bottom: 22 } as const;

export interface PlotStem {
  index: number;
  x: number;
  /** Top of the stem; the base is `baseY`. */
  y: number;
  /** How much this save changed: settings for parameters, characters for text, 1 for a changed choice. */
  size: number;
}

export interface PlotLayout {
  stems: PlotStem[];
  baseY: number;
  ticks: { x: number; label: string }[];
  /** The plot in one sentence, for its text alternative. */
  summary: string;
}

/** How much one revision changed, as the plot's height. */
export function changeSize(r: Pick<AnswerRevision, "changes">): number {
  const text = r.changes.find((c) => c.setting === "text");
  if (text) return Math.abs(Number.parseInt(text.detail, 10)) || 0;
  return r.changes.length;
}

const hm = new Intl.DateTimeFormat("en-GB", { hour: "2-digit", minute: "2-digit", hour12: false });

export function revisionPlotLayout(revisions: readonly Pick<AnswerRevision, "savedAt" | "changes">[]): PlotLayout {
  const times = revisions.map((r) => new Date(r.savedAt));
  const first = times[0] ?? new Date(0);
  const last = times.at(-1) ?? first;
  const span = last.getTime() - first.getTime();
  // A single save, or saves within the same second, sit in the middle.
  const x = scaleTime()
    .domain(span > 0 ? [first, last] : [new Date(first.getTime() - 1000), new Date(first.getTime() + 1000)])
    .range([PLOT.left, PLOT.width - PLOT.right]);
  const sizes = revisions.map(changeSize);
  const max = Math.max(1, ...sizes);
  const baseY = PLOT.height - PLOT.bottom;
  const y = scaleLinear()
    .domain([0, max])
    .range([baseY - 2, PLOT.top]);
  const stems = revisions.map((_, i) => ({ index: i, x: x(times[i]!), y: y(sizes[i]!), size: sizes[i]! }));
  const ticks = x.ticks(4).map((t) => ({ x: x(t), label: hm.format(t) }));
  const biggest = sizes.indexOf(Math.max(...sizes));
  const minutes = Math.round(span / 60_000);
  const summary =
    revisions.length === 0
      ? "No saves."
      : `${revisions.length} saves over ${minutes} min; the largest change is save ${biggest + 1} (${sizes[biggest]}).`;
  return { stems, baseY, ticks, summary };
}
