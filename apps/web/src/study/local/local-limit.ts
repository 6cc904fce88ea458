// The memory limit of the browser path as this page applies it, and the words that state it up front (the panel's
// hint, the drop target, the downsample offer). The limit is LOCAL_VOLUME_MAX_BYTES (local-process.ts); a browser
// may lower it, never raise it, with the localStorage setting `vv.local.maxBytes` (a number of voxel bytes). That
// setting exists for testing: the e2e specs (e2e/tests/study/local-downsample.spec.ts) set it so that a small
// generated file stands for an over-large one, without allocating hundreds of megabytes in CI.
import type { Vec3 } from "@volumevisual/volume";
import { formatBytes, LOCAL_VOLUME_MAX_BYTES } from "./local-process.ts";

export const LOCAL_LIMIT_SETTING = "vv.local.maxBytes";

/** The limit in voxel bytes: the setting when it is a whole number from 1 up to the default, else the default. */
export function localVolumeLimit(storage: Pick<Storage, "getItem"> | null = browserStorage()): number {
  let text: string | null = null;
  try {
    text = storage?.getItem(LOCAL_LIMIT_SETTING) ?? null;
  } catch {
    // Storage can refuse to be read (privacy settings): the default applies.
  }
  const n = text === null || text.trim() === "" ? NaN : Number(text);
  return Number.isInteger(n) && n >= 1 && n < LOCAL_VOLUME_MAX_BYTES ? n : LOCAL_VOLUME_MAX_BYTES;
}

function browserStorage(): Storage | null {
  try {
    return typeof localStorage === "undefined" ? null : localStorage;
  } catch {
    return null;
  }
}

/** "256.0 MiB of voxels (512³ at 16 bits)", or the lowered limit said as such. */
export function describeLimit(maxBytes: number): string {
  return maxBytes === LOCAL_VOLUME_MAX_BYTES
    ? `${formatBytes(maxBytes)} of voxels (512³ at 16 bits)`
    : `${formatBytes(maxBytes)} of voxels (lowered by this browser's ${LOCAL_LIMIT_SETTING} setting)`;
}

/** The grid after `halvings` halvings of every axis, as downsampleByTwo (local-process.ts) makes it. */
export function downsampledDims(dims: readonly number[], halvings: number): Vec3 {
  let d = [dims[0] ?? 1, dims[1] ?? 1, dims[2] ?? 1] as Vec3;
  for (let k = 0; k < halvings; k++) d = d.map((n) => Math.max(1, Math.floor(n / 2))) as unknown as Vec3;
  return d;
}
