// Byte-level helpers shared by the importers: typed arrays from a byte range in either byte order, header text,
// ASCII number lists, and the size limit every importer checks before it allocates.
import { VolumeError } from "../errors.ts";
import { BYTES_PER_VOXEL, voxelArray, type VoxelArray, type VoxelType } from "../volume.ts";

export const HOST_LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

/** The default ceiling on a volume's voxel bytes: a browser tab cannot hold much more than this comfortably. */
export const DEFAULT_MAX_BYTES = 2 ** 31;

export function allocateVoxels(type: VoxelType, count: number): VoxelArray {
  return voxelArray(type, count);
}

/** Throws `too_large` when `count` voxels of `type` exceed `maxBytes` (or are not a sane count at all). */
export function checkVoxelBudget(format: string, dims: readonly number[], type: VoxelType, maxBytes: number): number {
  const count = dims.reduce((a, b) => a * b, 1);
  const bytes = count * BYTES_PER_VOXEL[type];
  if (!Number.isSafeInteger(bytes) || bytes > maxBytes) {
    throw new VolumeError(
      "too_large",
      format,
      `sizes ${dims.join(" ")} of ${type} need ${bytes} bytes, more than the limit of ${maxBytes}`,
    );
  }
  return count;
}

/**
 * Copies `count` voxels of `type` starting at `offset` into a fresh, aligned typed array, swapping bytes when the
 * data's byte order differs from the host's. Throws `truncated` when the bytes run out.
 */
export function readVoxels(
  format: string,
  bytes: Uint8Array,
  offset: number,
  type: VoxelType,
  count: number,
  littleEndian: boolean,
  what: string,
): VoxelArray {
  const size = BYTES_PER_VOXEL[type];
  const need = count * size;
  const have = Math.max(0, bytes.length - offset);
  if (have < need) {
    throw new VolumeError("truncated", format, `${what} need ${need} bytes, the file holds ${have}`);
  }
  const out = allocateVoxels(type, count);
  const outBytes = new Uint8Array(out.buffer);
  outBytes.set(bytes.subarray(offset, offset + need));
  if (size > 1 && littleEndian !== HOST_LITTLE_ENDIAN) swapBytes(outBytes, size);
  return out;
}

export function swapBytes(bytes: Uint8Array, size: number): void {
  if (size === 2) {
    for (let i = 0; i + 1 < bytes.length; i += 2) {
      const a = bytes[i] as number;
      bytes[i] = bytes[i + 1] as number;
      bytes[i + 1] = a;
    }
  } else if (size === 4) {
    for (let i = 0; i + 3 < bytes.length; i += 4) {
      const a = bytes[i] as number;
      const b = bytes[i + 1] as number;
      bytes[i] = bytes[i + 3] as number;
      bytes[i + 1] = bytes[i + 2] as number;
      bytes[i + 2] = b;
      bytes[i + 3] = a;
    }
  } else if (size === 8) {
    for (let i = 0; i + 7 < bytes.length; i += 8) {
      for (let j = 0; j < 4; j++) {
        const a = bytes[i + j] as number;
        bytes[i + j] = bytes[i + 7 - j] as number;
        bytes[i + 7 - j] = a;
      }
    }
  }
}

/** Decodes bytes as Latin-1 (every byte one character), which is what text headers of binary formats are. */
export function latin1(bytes: Uint8Array, start = 0, end = bytes.length): string {
  let out = "";
  const stop = Math.min(end, bytes.length);
  for (let i = start; i < stop; i += 8192) {
    out += String.fromCharCode(...bytes.subarray(i, Math.min(i + 8192, stop)));
  }
  return out;
}

/** Index of the first occurrence of an ASCII `needle` at or after `from`, or -1. */
export function indexOfAscii(bytes: Uint8Array, needle: string, from = 0, limit = bytes.length): number {
  const first = needle.charCodeAt(0);
  const stop = Math.min(limit, bytes.length) - needle.length;
  outer: for (let i = from; i <= stop; i++) {
    if (bytes[i] !== first) continue;
    for (let j = 1; j < needle.length; j++) if (bytes[i + j] !== needle.charCodeAt(j)) continue outer;
    return i;
  }
  return -1;
}

/**
 * Parses whitespace-separated numbers (ASCII encodings) into a typed array of `type`. Throws `truncated` when the
 * text holds fewer than `count` numbers and `bad_header` on something that is not a number.
 */
export function parseAsciiVoxels(
  format: string,
  text: string,
  type: VoxelType,
  count: number,
  what: string,
): VoxelArray {
  // Each value takes at least one character and a separator: refuse a short text before allocating for it.
  if (text.length < 2 * count - 1) {
    throw new VolumeError(
      "truncated",
      format,
      `${what} need ${count} values, the file holds ${text.length} characters, too few for them`,
    );
  }
  const out = allocateVoxels(type, count);
  const re = /[^\s]+/g;
  let n = 0;
  for (let m = re.exec(text); m !== null && n < count; m = re.exec(text)) {
    const v = Number(m[0]);
    if (Number.isNaN(v) && !/^[+-]?nan$/i.test(m[0])) {
      throw new VolumeError("bad_header", format, `${what}: "${m[0].slice(0, 20)}" is not a number`);
    }
    out[n++] = v;
  }
  if (n < count) throw new VolumeError("truncated", format, `${what} need ${count} values, the file holds ${n}`);
  return out;
}

/** Parses a list of exactly `n` finite numbers, e.g. "1 0.5 2", or throws `bad_header` naming the field. */
export function parseNumbers(format: string, field: string, text: string, n: number): number[] {
  const parts = text
    .trim()
    .split(/[\s,]+/)
    .filter(Boolean);
  const values = parts.map(Number);
  if (values.length < n || values.slice(0, n).some((v) => !Number.isFinite(v))) {
    throw new VolumeError("bad_header", format, `${field} must be ${n} numbers, got "${text.trim().slice(0, 60)}"`);
  }
  return values.slice(0, n);
}

/** Parses `n` whole numbers >= `min`, or throws `bad_header` naming the field. */
export function parseIntegers(format: string, field: string, text: string, n: number, min = 1): number[] {
  const values = parseNumbers(format, field, text, n);
  if (values.some((v) => !Number.isInteger(v) || v < min)) {
    throw new VolumeError(
      "bad_header",
      format,
      `${field} must be ${n} whole numbers of at least ${min}, got "${text.trim().slice(0, 60)}"`,
    );
  }
  return values;
}

export const isGzip = (bytes: Uint8Array) => bytes[0] === 0x1f && bytes[1] === 0x8b;
