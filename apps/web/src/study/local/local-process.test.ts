import { DatasetViewSchema, type DatasetSimilarity, type DatasetStats } from "@volumevisual/quiz-schema";
import { createVolume } from "@volumevisual/volume";
import { describe, expect, it } from "vitest";
import {
  downsampleByTwo,
  halvingsToFit,
  isLocalId,
  localDatasetView,
  localId,
  localIsovalue,
  localTransferFunction,
  LOCAL_VOLUME_MAX_BYTES,
} from "./local-process.ts";

describe("the memory limit", () => {
  it("is 512^3 uint16, and a volume over it is halved until it fits", () => {
    expect(LOCAL_VOLUME_MAX_BYTES).toBe(268435456);
    expect(halvingsToFit([512, 512, 512], "uint16")).toBe(0);
    expect(halvingsToFit([513, 512, 512], "uint16")).toBe(1);
    expect(halvingsToFit([1024, 1024, 1024], "uint16")).toBe(1);
    expect(halvingsToFit([1024, 1024, 1024], "float32")).toBe(2);
    expect(halvingsToFit([2048, 2048, 1], "uint8", 1024)).toBe(6);
  });
});

describe("downsampleByTwo", () => {
  it("averages 2x2x2 blocks, drops a trailing odd sample, keeps an axis of 1 and doubles the spacing", () => {
    // 3 x 2 x 2: the third column is dropped; the block is x 0-1, y 0-1, z 0-1.
    const data = new Uint8Array([1, 2, 100, 3, 4, 100, 5, 6, 100, 7, 9, 100]);
    const v = downsampleByTwo(createVolume({ dims: [3, 2, 2], spacing: [1, 2, 3], type: "uint8", data }));
    expect(v.dims).toEqual([1, 1, 1]);
    expect(v.spacing).toEqual([2, 4, 6]);
    expect(Array.from(v.data)).toEqual([5]); // (1+2+3+4+5+6+7+9)/8 = 4.625, rounded
    const flat = downsampleByTwo(
      createVolume({ dims: [4, 2, 1], type: "float32", data: new Float32Array([0, 1, 2, 3, 4, 5, 6, 8]) }),
    );
    expect(flat.dims).toEqual([2, 1, 1]);
    expect(flat.spacing).toEqual([2, 2, 1]);
    expect(Array.from(flat.data)).toEqual([2.5, 4.75]);
  });
});

describe("the defaults of a local volume", () => {
  it("is the catalogue importer's suggestion from the histogram alone: clear background, a faint and an opaque layer", () => {
    const counts = new Array<number>(10).fill(0);
    counts[0] = 70; // background: its peak ends after the second bin
    counts[9] = 30;
    // No similarity map yet: the layers at a quarter and then half of the rest of the range above the background.
    expect(localTransferFunction(counts)).toEqual({
      colorNodes: [
        { value: 0, color: "#3b4cc0" },
        { value: 0.2, color: "#3b4cc0" },
        { value: 0.36, color: "#7da0f9" },
        { value: 0.52, color: "#c9d7f0" },
        { value: 0.68, color: "#f6c6ad" },
        { value: 0.84, color: "#e7745b" },
        { value: 1, color: "#b40426" },
      ],
      opacityNodes: [
        { value: 0, opacity: 0 },
        { value: 0.2, opacity: 0 },
        { value: 0.4, opacity: 0.015 },
        { value: 0.62, opacity: 0.02 },
        { value: 0.7, opacity: 0.3 },
        { value: 1, opacity: 0.5 },
      ],
    });
  });

  it("starts at the most representative isovalue, else mid-range", () => {
    expect(localIsovalue({ isovalues: [1, 2, 3], selectionOrder: [2, 0] }, [0, 10])).toBe(3);
    expect(localIsovalue({ isovalues: [], selectionOrder: [] }, [0, 10])).toBe(5);
  });

  it("makes a data set view of the API's shape, with local ids that no catalogue id can be", () => {
    const id = localId("ab".repeat(32));
    expect(id).toBe("local:abababababababab");
    expect(isLocalId(id)).toBe(true);
    expect(isLocalId("fuel")).toBe(false);
    const stats = { histogram: { counts: [5, 5], min: 0, max: 1, nonFinite: 0 } } as DatasetStats;
    const similarity = { isovalues: [0.25, 0.75], selectionOrder: [1, 0] } as DatasetSimilarity;
    const view = localDatasetView({
      id,
      name: "head.nrrd",
      volume: { dims: [4, 5, 6], spacing: [1, 1, 2], type: "uint8", range: [0, 1] },
      fileBytes: 120,
      stats,
      similarity,
      representatives: [],
      notes: ["Downsampled."],
    });
    // The catalogue's schema, but for the id (a catalogue id is lower-case words, never "local:...").
    expect(() => DatasetViewSchema.parse({ ...view, id: "local-check" })).not.toThrow();
    expect(view.variables[0]!.urls.volume).toBe(`${id}/value/volume`);
    expect(view.variables[0]!.defaults.isovalue).toBe(0.75);
    expect(view.defaults).toEqual(view.variables[0]!.defaults);
    expect(view.notes).toEqual(["Downsampled."]);
  });
});
