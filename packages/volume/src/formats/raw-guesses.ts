// Guesses for a headerless raw file's layout, for a form the user confirms: what the file name says (Open SciVis
// names like `foot_256x256x256_uint8.raw`, or a size, type, byte order and spacing anywhere in the name), and what
// the byte count allows (perfect cubes, square slices of common sizes, other near-cubic factorings). When some bytes
// are given, the byte order of 16-bit data and float-versus-integer for 32-bit data are judged from them.
import { BYTES_PER_VOXEL, type Vec3, type VoxelType } from "../volume.ts";

export interface RawGuess {
  dims: Vec3;
  type: VoxelType;
  endian: "little" | "big";
  spacing: Vec3;
  /** Bytes to skip before the voxels. */
  headerBytes: number;
  /** Why this guess, for the form: "the file name says 256x256x178 uint8". */
  reason: string;
}

export interface RawNameHints {
  dims?: Vec3;
  type?: VoxelType;
  endian?: "little" | "big";
  spacing?: Vec3;
}

const TYPE_WORDS: [RegExp, VoxelType][] = [
  [/^(uint8|u8|uchar|ubyte|byte|8bit|8bits)$/, "uint8"],
  [/^(int8|i8|s8|char|sbyte)$/, "int8"],
  [/^(uint16|u16|ushort|16bit|16bits)$/, "uint16"],
  [/^(int16|i16|s16|short)$/, "int16"],
  [/^(uint32|u32|uint)$/, "uint32"],
  [/^(int32|i32|s32|int)$/, "int32"],
  [/^(float32|f32|float|single)$/, "float32"],
  [/^(float64|f64|double)$/, "float64"],
];

/** What a file name says about the layout: `head_256x256x178_uint16_be_0.5x0.5x1.raw`. */
export function rawNameHints(fileName: string): RawNameHints {
  const base = (fileName.split(/[\\/]/).pop() ?? fileName).toLowerCase().replace(/\.(raw|dat|bin|img|vol)(\.gz)?$/, "");
  const out: RawNameHints = {};
  const triples = [...base.matchAll(/(\d+(?:\.\d+)?)[x×](\d+(?:\.\d+)?)[x×](\d+(?:\.\d+)?)/g)];
  for (const t of triples) {
    const v = [Number(t[1]), Number(t[2]), Number(t[3])] as const;
    const whole = v.every(Number.isInteger) && !/\./.test(t[0]);
    if (whole && !out.dims) out.dims = [v[0], v[1], v[2]];
    else if (!whole && !out.spacing && v.every((s) => s > 0)) out.spacing = [v[0], v[1], v[2]];
  }
  for (const token of base.split(/[_\-.\s]+/)) {
    const type = TYPE_WORDS.find(([re]) => re.test(token))?.[1];
    if (type && !out.type) out.type = type;
  }
  // "big" alone is too common a word ("big.raw"): byte order needs "be", "msb" or "big-endian".
  if (/(^|[_\-.\s])(be|msb|big[_-]?endian)($|[_\-.\s])/.test(base)) out.endian = "big";
  else if (/(^|[_\-.\s])(le|lsb|little[_-]?endian)($|[_\-.\s])/.test(base)) out.endian = "little";
  return out;
}

const TYPES_BY_SIZE: Record<number, VoxelType[]> = {
  1: ["uint8", "int8"],
  2: ["uint16", "int16"],
  4: ["float32", "uint32", "int32"],
  8: ["float64"],
};

const isPow2 = (n: number) => n > 0 && (n & (n - 1)) === 0;
const round = (n: number) => isPow2(n) || n % 16 === 0 || n % 10 === 0;

/** Near-cubic factorings x*y*z = n, best first, with a score and a description. */
function factorings(n: number): { dims: Vec3; score: number; why: string }[] {
  const out: { dims: Vec3; score: number; why: string }[] = [];
  if (!Number.isSafeInteger(n) || n < 8) return out;
  const c = Math.round(Math.cbrt(n));
  if (c * c * c === n) out.push({ dims: [c, c, c], score: 56 + (isPow2(c) ? 5 : 0), why: `a ${c}³ cube` });
  // Square slices: s x s, n / s² of them.
  for (let s = 8; s * s <= n && s <= 4096; s++) {
    if (n % (s * s) !== 0) continue;
    const z = n / (s * s);
    if (z < 2 || z === s) continue;
    const shape = Math.abs(Math.log2(z / s));
    out.push({
      dims: [s, s, z],
      score: 50 + (isPow2(s) ? 8 : round(s) ? 4 : 0) - 6 * shape,
      why: `${z} slices of ${s}x${s}`,
    });
  }
  // Rectangular slices of round sizes (x and y both round, neither far from the cube root).
  for (let x = 8; x <= 4096 && x * 8 * 2 <= n; x++) {
    if (!round(x) || n % x !== 0) continue;
    for (let y = 8; y <= 4096 && x * y * 2 <= n; y++) {
      if (y === x || !round(y) || (n / x) % y !== 0) continue;
      const z = n / x / y;
      const shape = Math.abs(Math.log2(x / c)) + Math.abs(Math.log2(y / c)) + Math.abs(Math.log2(z / c));
      if (shape > 3) continue;
      out.push({
        dims: [x, y, z],
        score: 40 + (isPow2(x) ? 4 : 0) + (isPow2(y) ? 4 : 0) - 4 * shape,
        why: `${z} slices of ${x}x${y}`,
      });
    }
  }
  return out.sort((a, b) => b.score - a.score).slice(0, 12);
}

/** Mean absolute difference between neighbouring 16-bit samples read in each byte order: smooth data is real. */
function smootherEndian(sample: Uint8Array): "little" | "big" | null {
  const view = new DataView(sample.buffer, sample.byteOffset, sample.byteLength);
  const n = Math.min(Math.floor(sample.length / 2), 65536);
  if (n < 16) return null;
  let le = 0;
  let be = 0;
  for (let i = 1; i < n; i++) {
    le += Math.abs(view.getUint16(2 * i, true) - view.getUint16(2 * i - 2, true));
    be += Math.abs(view.getUint16(2 * i, false) - view.getUint16(2 * i - 2, false));
  }
  if (le === be) return null;
  return le < be ? "little" : "big";
}

/** Whether 32-bit words look like floats (finite, moderate, or zero) more than like integers. */
function looksFloat(sample: Uint8Array, littleEndian: boolean): boolean | null {
  const view = new DataView(sample.buffer, sample.byteOffset, sample.byteLength);
  const n = Math.min(Math.floor(sample.length / 4), 16384);
  if (n < 16) return null;
  let plausible = 0;
  for (let i = 0; i < n; i++) {
    const f = Math.abs(view.getFloat32(4 * i, littleEndian));
    if (f === 0 || (f > 1e-6 && f < 1e7)) plausible++;
  }
  return plausible > 0.95 * n;
}

/**
 * Ranked layouts for a headerless file of `byteLength` bytes named `fileName`; `sample` (the file's first bytes,
 * or all of them) sharpens the byte-order and float guesses. At most `limit` guesses; empty when nothing fits.
 */
export function guessRawLayouts(byteLength: number, fileName: string, sample?: Uint8Array, limit = 8): RawGuess[] {
  const hints = rawNameHints(fileName);
  const spacing: Vec3 = hints.spacing ?? [1, 1, 1];
  const scored: (RawGuess & { score: number })[] = [];
  const endianFor = (type: VoxelType): { endian: "little" | "big"; bonus: number }[] => {
    if (BYTES_PER_VOXEL[type] === 1) return [{ endian: "little", bonus: 0 }];
    if (hints.endian) return [{ endian: hints.endian, bonus: 0 }];
    const judged = sample && BYTES_PER_VOXEL[type] === 2 ? smootherEndian(sample) : null;
    const first = judged ?? "little";
    return [
      { endian: first, bonus: judged ? 4 : 1 },
      { endian: first === "little" ? "big" : "little", bonus: judged ? -10 : 0 },
    ];
  };
  const typeBonus = (type: VoxelType, endian: "little" | "big"): number => {
    if (hints.type === type) return 30;
    if (hints.type) return -30;
    const base = { uint8: 6, int8: -8, uint16: 4, int16: 3, float32: 2, uint32: -4, int32: -5, float64: -4 }[type];
    if (sample && BYTES_PER_VOXEL[type] === 4) {
      const f = looksFloat(sample, endian === "little");
      if (f !== null) return base + (type === "float32" ? (f ? 8 : -8) : f ? -8 : 8);
    }
    return base;
  };
  const push = (dims: Vec3, type: VoxelType, headerBytes: number, score: number, why: string) => {
    for (const { endian, bonus } of endianFor(type)) {
      const order = BYTES_PER_VOXEL[type] > 1 ? `, ${endian} endian` : "";
      scored.push({
        dims,
        type,
        endian,
        spacing,
        headerBytes,
        reason: `${why}, ${type}${order}`,
        score: score + bonus + typeBonus(type, endian),
      });
    }
  };
  const types = hints.type ? [hints.type] : Object.values(TYPES_BY_SIZE).flat();
  if (hints.dims) {
    const voxels = hints.dims[0] * hints.dims[1] * hints.dims[2];
    for (const type of types) {
      const need = voxels * BYTES_PER_VOXEL[type];
      const named = `the file name says ${hints.dims.join("x")}`;
      if (need === byteLength) push(hints.dims, type, 0, 100, named);
      else if (need < byteLength && byteLength - need <= 1 << 20)
        push(hints.dims, type, byteLength - need, 70, `${named} after a ${byteLength - need}-byte header`);
    }
  }
  for (const size of [1, 2, 4, 8]) {
    if (byteLength % size !== 0) continue;
    const forSize = types.filter((t) => BYTES_PER_VOXEL[t] === size);
    if (forSize.length === 0) continue;
    for (const f of factorings(byteLength / size)) for (const type of forSize) push(f.dims, type, 0, f.score, f.why);
  }
  const seen = new Set<string>();
  return scored
    .sort((a, b) => b.score - a.score)
    .filter((g) => {
      const key = `${g.dims.join("x")}/${g.type}/${g.endian}/${g.headerBytes}`;
      if (seen.has(key)) return false;
      seen.add(key);
      return true;
    })
    .slice(0, limit)
    .map(({ score: _score, ...g }) => g);
}
