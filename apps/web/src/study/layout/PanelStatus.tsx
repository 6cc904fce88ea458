// What a panel says while it cannot show the current data set yet (store/load-state.ts): each part's progress in
// words and as a bar, including the server's build of the similarity map and meshes (503 with progress), and what
// went wrong when something did.
import { formatBytes, formatPercent } from "../state/format.ts";
import { useStudy } from "../store/context.tsx";
import { byteFraction, stageLabel } from "../store/load-state.ts";
import { isLocalId } from "../local/local-process.ts";

interface Line {
  text: string;
  fraction: number | null;
}

function Progress({ fraction }: { fraction: number | null }) {
  return (
    <div className={`vv-progress ${fraction === null ? "vv-progress--indeterminate" : ""}`} aria-hidden="true">
      <div className="vv-progress__bar" style={{ width: `${Math.round((fraction ?? 0) * 100)}%` }} />
    </div>
  );
}

export function PanelStatus({ technique }: { technique: "dvr" | "ir" }) {
  const load = useStudy((s) => s.load);
  const title = useStudy((s) => s.dataset?.title ?? null);
  const isovalue = useStudy((s) => s.params?.isovalue ?? null);
  const retry = useStudy((s) => s.openDataset);
  const renderer = useStudy((s) => s.renderer);

  let error: string | null = load.error;
  const lines: Line[] = [];
  if (!error && renderer.state === "error") error = `The renderer failed: ${renderer.message}`;
  if (!error && renderer.state === "lost")
    lines.push({ text: "The graphics context was lost; restoring…", fraction: null });
  if (!error) {
    if (load.params === "loading") lines.push({ text: "Loading the data set…", fraction: null });
    const v = load.volume;
    if (v.status === "error") error = `The volume could not be loaded: ${v.error ?? "unknown error"}`;
    else if (v.status === "loading") {
      const f = byteFraction(v.progress);
      const got = v.progress ? formatBytes(v.progress.received) : "";
      const total = v.progress?.total ? ` of ${formatBytes(v.progress.total)}` : "";
      lines.push({
        text:
          v.progress && f !== null && f >= 1 ? "Reading the volume…" : `Loading the volume (compressed) ${got}${total}`,
        fraction: f,
      });
    }
    if (technique === "ir" && !error) {
      const m = load.mesh;
      const d = load.derived;
      if (m.status === "error") error = `The isosurface could not be made: ${m.error ?? "unknown error"}`;
      else if (m.status === "loading" && m.isovalue === isovalue) {
        const f = byteFraction(m.progress);
        lines.push({
          text:
            m.source === "worker"
              ? "Extracting the isosurface (marching cubes)…"
              : m.level === "coarse"
                ? "Showing a simplified isosurface; loading the full one…"
                : "Loading the isosurface…",
          fraction: m.source === "worker" ? null : f,
        });
      }
      if (d.status === "building" && v.status !== "loading")
        lines.push({
          text: `Preparing ${isLocalId(load.datasetId) ? "in this browser" : "on the server"}: ${stageLabel(d.stage)}${d.fraction ? `, ${formatPercent(d.fraction)}` : ""}`,
          fraction: d.fraction,
        });
    }
  }
  if (!error && lines.length === 0) return null;
  return (
    <div className="vv-panel-status" role="status" data-state={error ? "error" : "loading"}>
      {title && <p className="vv-panel-status__title">{title}</p>}
      {error ? (
        <>
          <p className="vv-panel-status__error">{error}</p>
          {load.datasetId && !load.error?.startsWith("There is no data set") && (
            <button
              type="button"
              className="vv-button vv-button--small"
              onClick={() =>
                void retry({ id: load.datasetId!, ...(load.variableId ? { variable: load.variableId } : {}) })
              }
            >
              Try again
            </button>
          )}
        </>
      ) : (
        lines.map((l) => (
          <div key={l.text.replace(/[\d.,]+/g, "")} className="vv-panel-status__line">
            <span>{l.text}</span>
            <Progress fraction={l.fraction} />
          </div>
        ))
      )}
    </div>
  );
}
