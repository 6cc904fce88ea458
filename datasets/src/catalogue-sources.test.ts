// The volumes converted for the catalogue from VTK's sample data and Open SciVis previews (frog tissue labels, small
// head MRI, iron protein, MRI woman, shockwave, silicium): each shipped file holds exactly the voxels of the copy it
// was made from, and the label volume opens with defaults made for labels rather than intensities.
import { createHash } from "node:crypto";
import { datasetRenderParams, datasetVariable, type DatasetEntry } from "@volumevisual/quiz-schema";
import { evaluateTransfer } from "@volumevisual/renderer/core";
import type { Volume } from "@volumevisual/volume";
import { beforeAll, describe, expect, it } from "vitest";
import { loadCatalogue, type Catalogue } from "./catalogue.ts";
import { loadDatasetVolume } from "./load-volume.ts";
import { cataloguePaths } from "./paths.ts";

// sha256 of the source payloads, x fastest: the zlib-inflated frogtissue.zraw, HeadMRVolume.raw, the 68^3 bytes after
// ironProt.vtk's LOOKUP_TABLE line, and the decoded Open SciVis .raw files (pyvista/vtk-data @ 126ee90; Open SciVis
// Datasets, see each entry's credit). Computed from those files, not from ours.
const SOURCE_SHA256: Record<string, string> = {
  "frog-tissue-labels": "c8e8ece072131691d0f9a7718883c26d7cd1d5854372408ac5d3c954ed48c196",
  "head-mr-small": "714ff5b2db59d3867675d0f2419c24a71ed234985b39dc1ea83ee7d72110de4b",
  "iron-protein": "e55377a16495bebf926293ad9b79205b6c47ce45f73186dfeb79c980de58899f",
  "mri-woman": "3d435003e0fa2432b4e9f83b9dd4203ab48f4cb2afa2cd129ea2fa30acc5e8e1",
  shockwave: "f9242924c30b24be8866b34532795276e998fb92b4728d56feab4c17dedc83e2",
  silicium: "cbb1ca167f0e6d5a9a9a2e0205c01df92e7a0cab7c6ef164445c0bf8e72e1ec8",
};

/** Grid and spacing as the sources' headers (or Open SciVis metadata) state them. */
const SOURCE_GRID: Record<string, { dims: number[]; spacing: number[]; type: string }> = {
  "frog-tissue-labels": { dims: [500, 470, 136], spacing: [1, 1, 1.5], type: "uint8" },
  "head-mr-small": { dims: [48, 62, 42], spacing: [4, 4, 4], type: "uint8" },
  "iron-protein": { dims: [68, 68, 68], spacing: [1, 1, 1], type: "uint8" },
  "mri-woman": { dims: [256, 256, 109], spacing: [1, 1, 1.5], type: "uint16" },
  shockwave: { dims: [64, 64, 512], spacing: [1, 1, 1], type: "uint8" },
  silicium: { dims: [98, 34, 34], spacing: [1, 1, 1], type: "uint8" },
};

const voxelHash = (v: Volume) =>
  createHash("sha256")
    .update(new Uint8Array(v.data.buffer, v.data.byteOffset, v.data.byteLength))
    .digest("hex");

let catalogue: Catalogue;
const volumes = new Map<string, Volume>();
beforeAll(async () => {
  catalogue = await loadCatalogue(cataloguePaths());
  for (const id of Object.keys(SOURCE_SHA256)) volumes.set(id, await loadDatasetVolume(catalogue, id, "value"));
}, 120_000);

const entry = (id: string): DatasetEntry => {
  const e = catalogue.get(id);
  if (!e) throw new Error(`the catalogue has no "${id}"`);
  return e;
};

describe("volumes converted from VTK's sample data and Open SciVis previews", () => {
  it("ship exactly the sources' voxels, on the sources' grid", () => {
    for (const [id, sha] of Object.entries(SOURCE_SHA256)) {
      const v = volumes.get(id)!;
      expect([id, voxelHash(v)]).toEqual([id, sha]);
      const grid = SOURCE_GRID[id]!;
      expect([id, [...v.dims], v.type]).toEqual([id, grid.dims, grid.type]);
      expect([id, [...entry(id).spacing]]).toEqual([id, grid.spacing]);
    }
  });

  it("are each a single gzip NRRD, the format's own compression", () => {
    for (const id of Object.keys(SOURCE_SHA256)) {
      const v = datasetVariable(entry(id))!;
      expect(v.file).toBe(`${id}/value.nrrd`);
    }
    // Compressed, not merely wrapped: well under the voxel bytes (MRI woman's noisy low bits compress least).
    const ratio = (id: string) => datasetVariable(entry(id))!.fileBytes / volumes.get(id)!.data.byteLength;
    expect(ratio("frog-tissue-labels")).toBeLessThan(0.01);
    expect(ratio("shockwave")).toBeLessThan(0.03);
    expect(ratio("mri-woman")).toBeLessThan(0.65);
  });
});

describe("the frog tissue label volume", () => {
  const LABELS = 29;

  it("holds tissue numbers, the skeleton (13) the largest", () => {
    const counts = new Uint32Array(256);
    for (const x of volumes.get("frog-tissue-labels")!.data as Uint8Array) counts[x]!++;
    expect([...counts.keys()].filter((k) => counts[k]! > 0)).toEqual([
      0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 20, 21, 23, 24, 25, 26, 27, 29,
    ]);
    expect(counts[13]).toBe(440722);
    expect(entry("frog-tissue-labels").variables[0]!.range).toEqual([0, LABELS]);
    expect(entry("frog-tissue-labels").description).toMatch(/label/i);
  });

  it("opens with one flat colour per label, the outside transparent, and an isovalue between two labels", () => {
    const params = datasetRenderParams(entry("frog-tissue-labels"));
    const at = (label: number) => evaluateTransfer(params.transferFunction, label / LABELS);
    expect(at(0)[3]).toBe(0);
    for (let k = 1; k <= 15; k++) {
      // Flat across the label's own values, whatever a sample a little off the label reads.
      const [lo, mid, hi] = [k - 0.4, k, k + 0.4].map((x) => at(x).slice(0, 3));
      expect([k, lo]).toEqual([k, mid]);
      expect([k, hi]).toEqual([k, mid]);
      expect(at(k)[3]).toBeGreaterThan(0);
      if (k > 1) expect([k, at(k).slice(0, 3)]).not.toEqual([k, at(k - 1).slice(0, 3)]);
    }
    // A surface at a whole label value would be the boundary of nothing in particular; 12.5 wraps labels 13 and up.
    expect(params.isovalue).toBe(12.5);
  });
});
