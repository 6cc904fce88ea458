// The pure parts of opening a user's own volume in the browser (local-worker.ts runs them off the main thread):
// the memory limit and the downsampling it offers, the default transfer function and isovalue read from the
// histogram, and the data set view that lets a local volume stand where a catalogue entry does
// (data/dataset-deps.ts answers it through local-deps.ts).
import {
  DEFAULT_LIGHTING,
  DEFAULT_VIEW,
  type DatasetRepresentative,
  type DatasetSimilarity,
  type DatasetStats,
  type DatasetView,
  type TransferFunction,
} from "@volumevisual/quiz-schema";
import {
  BYTES_PER_VOXEL,
  createVolume,
  suggestTransferFunction,
  transferLevels,
  voxelArray,
  voxelCount,
  type Vec3,
  type Volume,
} from "@volumevisual/volume";

/** Ids of local data sets: never a catalogue id (those are lower-case words joined by hyphens). */
export const LOCAL_PREFIX = "local:";
export const isLocalId = (id: string | null | undefined): id is string => !!id && id.startsWith(LOCAL_PREFIX);
export const localId = (sha256Hex: string) => `${LOCAL_PREFIX}${sha256Hex.slice(0, 16)}`;

/**
 * The largest volume the browser path holds without asking: 512^3 uint16. Above it the tab would need several
 * copies of the voxels (the worker's, the page's, the GPU upload's) and may crash, so the user is offered a
 * downsampled copy instead.
 */
export const LOCAL_VOLUME_MAX_BYTES = 512 * 512 * 512 * 2;

export const volumeBytes = (dims: Vec3, type: Volume["type"]) => voxelCount(dims) * BYTES_PER_VOXEL[type];

export const formatBytes = (bytes: number): string =>
  bytes >= 1024 ** 3
    ? `${(bytes / 1024 ** 3).toFixed(1)} GiB`
    : bytes >= 1024 ** 2
      ? `${(bytes / 1024 ** 2).toFixed(1)} MiB`
      : bytes >= 1024
        ? `${(bytes / 1024).toFixed(1)} KiB`
        : `${bytes} B`;

/** How many times to halve each axis so the volume fits `maxBytes` (0 when it fits already). */
export function halvingsToFit(dims: Vec3, type: Volume["type"], maxBytes = LOCAL_VOLUME_MAX_BYTES): number {
  let d = [...dims] as [number, number, number];
  let k = 0;
  while (volumeBytes(d, type) > maxBytes && d.some((n) => n > 1)) {
    d = d.map((n) => Math.max(1, Math.floor(n / 2))) as [number, number, number];
    k++;
  }
  return k;
}

/**
 * Halves every axis by averaging 2x2x2 blocks (a trailing odd sample is dropped; an axis of 1 stays 1). The
 * spacing doubles, so the box keeps its physical size. Integer types round to the nearest.
 */
export function downsampleByTwo(volume: Volume): Volume {
  const [nx, ny, nz] = volume.dims;
  const half = (n: number) => Math.max(1, Math.floor(n / 2));
  const [mx, my, mz] = [half(nx), half(ny), half(nz)];
  const fx = nx > 1 ? 2 : 1;
  const fy = ny > 1 ? 2 : 1;
  const fz = nz > 1 ? 2 : 1;
  const out = voxelArray(volume.type, mx * my * mz);
  const src = volume.data;
  const integer = !volume.type.startsWith("float");
  const count = fx * fy * fz;
  for (let z = 0; z < mz; z++)
    for (let y = 0; y < my; y++)
      for (let x = 0; x < mx; x++) {
        let sum = 0;
        for (let dz = 0; dz < fz; dz++)
          for (let dy = 0; dy < fy; dy++)
            for (let dx = 0; dx < fx; dx++) sum += src[x * fx + dx + nx * (y * fy + dy + ny * (z * fz + dz))] as number;
        const mean = sum / count;
        out[x + mx * (y + my * z)] = integer ? Math.round(mean) : mean;
      }
  return createVolume({
    dims: [mx, my, mz],
    spacing: [volume.spacing[0] * fx, volume.spacing[1] * fy, volume.spacing[2] * fz],
    origin: volume.origin,
    type: volume.type,
    data: out,
  });
}

/**
 * The catalogue importer's suggested transfer function (packages/volume suggestTransferFunction), from the
 * histogram alone: the volume opens before its similarity map exists, and its transfer function must not change
 * when the map arrives. Colored as the data set view's domain ("scientific"), as a course volume of the same file is.
 */
export function localTransferFunction(counts: readonly number[]): TransferFunction {
  return suggestTransferFunction(transferLevels(counts), "scientific");
}

/** The starting isovalue: the most representative isosurface, else the middle of the range. */
export function localIsovalue(
  similarity: Pick<DatasetSimilarity, "isovalues" | "selectionOrder">,
  range: Vec3 | readonly [number, number],
): number {
  const first = similarity.selectionOrder[0];
  return first !== undefined ? (similarity.isovalues[first] as number) : (range[0] + range[1]) / 2;
}

export interface LocalViewInit {
  id: string;
  /** The file (or folder) name the user opened. */
  name: string;
  volume: Pick<Volume, "dims" | "spacing" | "type" | "range">;
  fileBytes: number;
  stats: DatasetStats;
  /** Null while the similarity map is still being computed: the view then says it is building. */
  similarity: DatasetSimilarity | null;
  representatives: DatasetRepresentative[] | null;
  /** Said under the data set's description: downsampling, a DICOM series' ignored files. */
  notes: string[];
  spacingUnit?: "mm" | "unit";
}

/** A DatasetView for a local volume: the shape the study store already knows, with `local:` URLs nobody fetches. */
export function localDatasetView(init: LocalViewInit): DatasetView {
  const base = `${init.id}/value`;
  const [dx, dy, dz] = init.volume.dims;
  const defaults: DatasetView["defaults"] = {
    transferFunction: localTransferFunction(init.stats.histogram.counts),
    view: { ...DEFAULT_VIEW, rotation: [0, 0, 0, 1] },
    samplingRate: 1,
    lighting: { ...DEFAULT_LIGHTING },
    isovalue: localIsovalue(init.similarity ?? { isovalues: [], selectionOrder: [] }, init.volume.range),
    background: "#ffffff",
  };
  return {
    id: init.id,
    title: init.name,
    domain: "scientific",
    set: "study",
    dims: [dx, dy, dz],
    spacing: [init.volume.spacing[0], init.volume.spacing[1], init.volume.spacing[2]],
    spacingUnit: init.spacingUnit ?? "unit",
    description: `Your own volume, opened from ${init.name}. It stays in this browser: nothing was uploaded.`,
    url: init.id,
    defaultVariable: "value",
    credit: { acknowledgement: "Your own data.", license: "Yours.", source: "This browser (My volumes)." },
    paper: null,
    notes: init.notes,
    defaults,
    variables: [
      {
        id: "value",
        name: "Value",
        unit: "",
        type: init.volume.type,
        range: [init.volume.range[0], init.volume.range[1]],
        fileBytes: init.fileBytes,
        fileName: init.name,
        defaults,
        urls: {
          volume: `${base}/volume`,
          renderParams: `${base}/render-params`,
          stats: `${base}/stats`,
          similarity: `${base}/similarity`,
          similarityImage: "",
        },
        build:
          init.similarity && init.representatives
            ? {
                state: "built",
                builtAt: new Date(0).toISOString(),
                isovalues: init.similarity.isovalues.length,
                representatives: init.representatives,
              }
            : { state: "building", stage: "similarity", fraction: 0 },
      },
    ],
  };
}
