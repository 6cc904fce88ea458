// After a representative's mesh is on screen, the representatives beside it on the isovalue axis are fetched into
// the mesh cache one at a time, so the next step along the similarity map's diagonal shows at once: the coarse
// levels of both neighbours first (small, data/mesh-levels.ts), then their full meshes. A newer data set's load
// aborts it (the signal); a failure is left for the step itself to report.
import type { DatasetRepresentative } from "@volumevisual/quiz-schema";
import type { DatasetDeps } from "./dataset-deps.ts";
import type { MeshCache } from "./mesh-cache.ts";
import { levelKey, type MeshLevel } from "./mesh-levels.ts";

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
  const neighbours = [sorted[at + 1], sorted[at - 1]].filter((r): r is DatasetRepresentative => r !== undefined);
  const queue: [DatasetRepresentative, MeshLevel][] = [
    ...neighbours.filter((r) => r.coarse).map((r): [DatasetRepresentative, MeshLevel] => [r, "coarse"]),
    ...neighbours.map((r): [DatasetRepresentative, MeshLevel] => [r, "full"]),
  ];
  for (const [rep, level] of queue) {
    const key = levelKey(keyOf(rep), level);
    // A full mesh in the cache makes its coarse level useless.
    if (signal.aborted || cache.has(key) || cache.has(keyOf(rep))) continue;
    try {
      const mesh = await deps.fetchMesh(rep, () => undefined, signal, level);
      if (!signal.aborted && !cache.has(key)) cache.set(key, { mesh, source: "prebuilt" });
    } catch {
      return;
    }
  }
}
