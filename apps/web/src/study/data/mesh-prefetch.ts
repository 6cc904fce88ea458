// After a representative's mesh is on screen, the representatives beside it on the isovalue axis are fetched into
// the mesh cache one at a time, so the next step along the similarity map's diagonal shows at once. A newer data
// set's load aborts it (the signal); a failure is left for the step itself to report.
import type { DatasetRepresentative } from "@volumevisual/quiz-schema";
import type { DatasetDeps } from "./dataset-deps.ts";
import type { MeshCache } from "./mesh-cache.ts";

export async function prefetchNeighbours(
  deps: Pick<DatasetDeps, "fetchMesh">,
  cache: MeshCache,
  representatives: readonly DatasetRepresentative[],
  shown: DatasetRepresentative,
  keyOf: (rep: DatasetRepresentative) => string,
  signal: AbortSignal,
): Promise<void> {
  const sorted = [...representatives].sort((a, b) => a.isovalue - b.isovalue);
  const at = sorted.findIndex((r) => r.isovalue === shown.isovalue);
  if (at < 0) return;
  for (const rep of [sorted[at + 1], sorted[at - 1]]) {
    if (!rep || signal.aborted || cache.has(keyOf(rep))) continue;
    try {
      const mesh = await deps.fetchMesh(rep, () => undefined, signal);
      if (!signal.aborted && !cache.has(keyOf(rep))) cache.set(keyOf(rep), { mesh, source: "prebuilt" });
    } catch {
      return;
    }
  }
}
