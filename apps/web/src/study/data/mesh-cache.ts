// Isosurface meshes already on the client, by data set, variable and isovalue: stepping back along the isovalue
// slider shows a surface at once. Bounded by triangle count, least recently used first out.
import type { IsoMesh } from "@volumevisual/renderer";

export interface CachedMesh {
  mesh: IsoMesh;
  source: "prebuilt" | "worker";
}

export class MeshCache {
  private readonly entries = new Map<string, CachedMesh>();
  constructor(private readonly maxIndices = 30_000_000) {}

  static key(dataset: string, variable: string, isovalue: number): string {
    return `${dataset}/${variable}/${isovalue}`;
  }

  get(key: string): CachedMesh | undefined {
    const hit = this.entries.get(key);
    if (hit) {
      this.entries.delete(key);
      this.entries.set(key, hit);
    }
    return hit;
  }

  set(key: string, value: CachedMesh): void {
    this.entries.delete(key);
    this.entries.set(key, value);
    let total = 0;
    for (const v of this.entries.values()) total += v.mesh.indices.length;
    for (const [k, v] of this.entries) {
      if (total <= this.maxIndices || this.entries.size <= 1) break;
      this.entries.delete(k);
      total -= v.mesh.indices.length;
    }
  }

  has(key: string): boolean {
    return this.entries.has(key);
  }

  get size(): number {
    return this.entries.size;
  }
}
