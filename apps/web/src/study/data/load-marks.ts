// Performance marks on the way from opening /study/<id> to its first DVR frame, beside the frame marks
// (layout/frame-marks.ts), so the bench (e2e/bench/study-first-hour.spec.ts) and the browser's profiler show where
// the time goes: catalogue in, volume bytes in, volume decoded, viewer (WebGL context) made, volume handed to the
// viewer. Each carries the data set in `detail` where it has one.
export type LoadMark =
  | "vv:study:catalogue"
  | "vv:study:volume-bytes"
  | "vv:study:volume-decoded"
  | "vv:study:viewer-ready"
  | "vv:study:volume-set";

export function markLoad(name: LoadMark, detail: Record<string, unknown> = {}): void {
  if (typeof performance === "undefined" || typeof performance.mark !== "function") return;
  performance.mark(name, { detail });
}
