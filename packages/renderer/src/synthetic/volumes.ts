// Small volumes made in code, for the image tests, the benchmark and the built-in "synthetic:" data sets. Each one
// probes something: the sphere a smooth radial gradient, Marschner-Lobb fine detail (the standard test signal for
// reconstruction, Marschner and Lobb 1994), the slab pure absorption through a homogeneous region with sharp
// faces, the ramp the transfer function's mapping along one axis.
import { createVolume, type Vec3, type Volume, type VoxelType } from "@volumevisual/volume";

export const SYNTHETIC_KINDS = ["sphere", "marschner-lobb", "slab", "ramp"] as const;
export type SyntheticKind = (typeof SYNTHETIC_KINDS)[number];

export interface SyntheticOptions {
  /** Samples per axis (or per axis each); default 32. */
  size?: number | Vec3;
  spacing?: Vec3;
  /** Voxel type of the stored values; each kind has a default that exercises a different texture format. */
  type?: "uint8" | "uint16" | "int16" | "float32";
}

const DEFAULT_TYPE: Record<SyntheticKind, NonNullable<SyntheticOptions["type"]>> = {
  sphere: "uint8",
  "marschner-lobb": "float32",
  slab: "uint16",
  ramp: "int16",
};

/** Values in [0, 1] at normalized coordinates in [-1, 1]^3. */
const FIELDS: Record<SyntheticKind, (x: number, y: number, z: number) => number> = {
  sphere: (x, y, z) => Math.max(0, 1 - Math.hypot(x, y, z)),
  "marschner-lobb": (x, y, z) => {
    const fM = 6;
    const alpha = 0.25;
    const rho = Math.cos(2 * Math.PI * fM * Math.cos((Math.PI * Math.hypot(x, y)) / 2));
    return (1 - Math.sin((Math.PI * z) / 2) + alpha * (1 + rho)) / (2 * (1 + alpha));
  },
  slab: (_x, _y, z) => (Math.abs(z) <= 1 / 3 ? 1 : 0),
  ramp: (x) => (x + 1) / 2,
};

export function syntheticVolume(kind: SyntheticKind, options: SyntheticOptions = {}): Volume {
  const size = options.size ?? 32;
  const dims: Vec3 = typeof size === "number" ? [size, size, size] : size;
  const type: VoxelType = options.type ?? DEFAULT_TYPE[kind];
  const n = dims[0] * dims[1] * dims[2];
  const data =
    type === "uint8"
      ? new Uint8Array(n)
      : type === "uint16"
        ? new Uint16Array(n)
        : type === "int16"
          ? new Int16Array(n)
          : new Float32Array(n);
  // Integer types use most of their range, offset for int16 so that negative values are exercised.
  const [scale, offset] =
    type === "uint8" ? [255, 0] : type === "uint16" ? [60000, 1000] : type === "int16" ? [60000, -30000] : [1, 0];
  const field = FIELDS[kind];
  let i = 0;
  for (let z = 0; z < dims[2]; z++) {
    const nz = (2 * z) / (dims[2] - 1) - 1;
    for (let y = 0; y < dims[1]; y++) {
      const ny = (2 * y) / (dims[1] - 1) - 1;
      for (let x = 0; x < dims[0]; x++) {
        const nx = (2 * x) / (dims[0] - 1) - 1;
        const v = field(nx, ny, nz) * scale + offset;
        data[i++] = type === "float32" ? v : Math.round(v);
      }
    }
  }
  return createVolume({ dims, data, type, spacing: options.spacing ?? [1, 1, 1] });
}

/** "synthetic:marschner-lobb?size=64" -> its kind and size (64 when unnamed, clamped to 2-256); null for other ids. */
export function parseSyntheticId(id: string): { kind: SyntheticKind; size: number } | null {
  const m = /^synthetic:([a-z-]+)(?:\?size=(\d{1,3}))?$/.exec(id);
  if (!m || !(SYNTHETIC_KINDS as readonly string[]).includes(m[1]!)) return null;
  return { kind: m[1] as SyntheticKind, size: m[2] ? Math.min(256, Math.max(2, Number(m[2]))) : 64 };
}

/** "synthetic:sphere", "synthetic:marschner-lobb?size=64" -> the volume; null for other ids. */
export function syntheticFromId(id: string): Volume | null {
  const spec = parseSyntheticId(id);
  return spec ? syntheticVolume(spec.kind, { size: spec.size }) : null;
}
