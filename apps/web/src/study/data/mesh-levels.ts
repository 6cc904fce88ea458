// A representative's isosurface in two levels: its coarse level of detail first when it has one (a large mesh
// simplified to a triangle budget on the server: packages/volume/src/mesh/coarse-mesh.ts), which SwiftShader or a
// slow GPU draws at once, then the full mesh in its place when that has streamed in. Both are kept in the mesh
// cache, so a step back to a representative shows what was fetched before without asking again.
import type { DatasetRepresentative } from "@volumevisual/quiz-schema";
import type { IsoMesh } from "@volumevisual/renderer";
import type { DatasetDeps } from "./dataset-deps.ts";
import type { ByteProgress } from "./http.ts";
import type { MeshCache } from "./mesh-cache.ts";

export type MeshLevel = "coarse" | "full";

/** The cache key of a level; the full mesh keeps the plain key (MeshCache.key). */
export const levelKey = (key: string, level: MeshLevel): string => (level === "full" ? key : `${key}#coarse`);

const isAbort = (err: unknown) => err instanceof DOMException && err.name === "AbortError";

/**
 * Shows `rep`'s mesh through `show`, coarse first when the representative has a coarse level and its full mesh is
 * not in the cache yet. `show` answers false when the mesh is no longer wanted (a newer isovalue or data set): the
 * full mesh is then not fetched. A coarse level that fails to load is skipped (the full mesh still comes); a full
 * mesh that fails rejects.
 */
export async function loadRepresentativeMesh(
  deps: Pick<DatasetDeps, "fetchMesh">,
  cache: MeshCache,
  rep: DatasetRepresentative,
  key: string,
  show: (mesh: IsoMesh, level: MeshLevel) => boolean,
  onProgress: (p: ByteProgress) => void,
  signal?: AbortSignal,
): Promise<void> {
  const full = cache.get(key);
  if (full) {
    show(full.mesh, "full");
    return;
  }
  if (rep.coarse) {
    let coarse = cache.get(levelKey(key, "coarse"))?.mesh ?? null;
    if (!coarse) {
      try {
        coarse = await deps.fetchMesh(rep, () => undefined, signal, "coarse");
        cache.set(levelKey(key, "coarse"), { mesh: coarse, source: "prebuilt" });
      } catch (err) {
        if (isAbort(err)) throw err;
        coarse = null;
      }
    }
    if (coarse && !show(coarse, "coarse")) return;
  }
  const mesh = await deps.fetchMesh(rep, onProgress, signal, "full");
  cache.set(key, { mesh, source: "prebuilt" });
  show(mesh, "full");
}
