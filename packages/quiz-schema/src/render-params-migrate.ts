// The one place where stored RenderParams of any version become the current version, as quiz/migrate.ts is for quizzes
// and answers (ARCHITECTURE.md, "Quizzes, attempts and sessions"). Frozen fixtures of every older version live in
// fixtures/render-params/ and must keep migrating; render-params-migrate.test.ts replays them.
import type { z } from "zod";
import {
  RENDER_PARAMS_VERSION,
  RenderParamsSchema,
  type RenderParams,
  type RenderParamsInput,
} from "./render-params.ts";
import {
  RenderParamsV0Schema,
  V0FormatError,
  V0_SLIDER_DEFAULTS,
  parseV0ColorNodes,
  parseV0OpacityNodes,
  parseV0View,
  v0ValueFromPixel,
  type RenderParamsV0,
} from "./render-params-v0.ts";

export interface MigrateOptions {
  /**
   * The data set's [min, max] in data units. Version 0 stored the isovalue on a 0-255 scale of the normalized
   * volume, so migrating it needs the range; current versions ignore this.
   */
  valueRange?: readonly [number, number];
  /** The data set this snapshot belongs to, when the old name does not map onto a catalogue id by itself. */
  dataset?: { id: string; variable?: string };
}

export type MigrationErrorCode = "invalid" | "newer_version" | "needs_value_range";

export class RenderParamsMigrationError extends Error {
  override name = "RenderParamsMigrationError";
  constructor(
    readonly code: MigrationErrorCode,
    message: string,
  ) {
    super(message);
  }
}

export type MigrationResult =
  { success: true; data: RenderParams; fromVersion: number } | { success: false; error: RenderParamsMigrationError };

/** Current RenderParams from a snapshot of any version; throws RenderParamsMigrationError when it cannot. */
export function migrateRenderParams(input: unknown, options: MigrateOptions = {}): RenderParams {
  const result = safeMigrateRenderParams(input, options);
  if (!result.success) throw result.error;
  return result.data;
}

/** As migrateRenderParams, but returns the failure instead of throwing it (for request handlers). */
export function safeMigrateRenderParams(input: unknown, options: MigrateOptions = {}): MigrationResult {
  try {
    const version = versionOf(input);
    if (version > RENDER_PARAMS_VERSION) {
      throw new RenderParamsMigrationError(
        "newer_version",
        `schemaVersion ${version} was written by a newer VolumeVisual (this one reads up to ${RENDER_PARAMS_VERSION})`,
      );
    }
    const current = version === 0 ? fromV0(parseWith(RenderParamsV0Schema, input), options) : input;
    return { success: true, data: parseWith(RenderParamsSchema, current), fromVersion: version };
  } catch (err) {
    if (err instanceof RenderParamsMigrationError) return { success: false, error: err };
    if (err instanceof V0FormatError)
      return { success: false, error: new RenderParamsMigrationError("invalid", err.message) };
    throw err;
  }
}

function versionOf(input: unknown): number {
  if (typeof input !== "object" || input === null || Array.isArray(input)) {
    throw new RenderParamsMigrationError("invalid", "render parameters must be an object");
  }
  const version = (input as { schemaVersion?: unknown }).schemaVersion;
  if (version === undefined) {
    // The paper's tool wrote no version; its snapshots are recognised by its view file.
    if ("transfunc" in input) return 0;
    throw new RenderParamsMigrationError("invalid", "schemaVersion is missing");
  }
  if (typeof version !== "number" || !Number.isInteger(version) || version < 0) {
    throw new RenderParamsMigrationError("invalid", "schemaVersion must be a whole number");
  }
  return version;
}

function parseWith<T extends z.ZodType>(schema: T, value: unknown): z.output<T> {
  const result = schema.safeParse(value);
  if (result.success) return result.data;
  const detail = result.error.issues
    .slice(0, 5)
    .map((issue) => `${issue.path.map(String).join(".") || "(root)"}: ${issue.message}`)
    .join("; ");
  throw new RenderParamsMigrationError("invalid", detail);
}

const clamp = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x));
const hex = (rgb: readonly number[]) =>
  `#${rgb
    .map((c) =>
      Math.round(clamp(c, 0, 255))
        .toString(16)
        .padStart(2, "0"),
    )
    .join("")}`;

/** "Climate (SALT)" -> { id: "climate", variable: "salt" }; "Argon Bubble" -> { id: "argon-bubble" }. */
export function datasetRefFromV0Name(name: string): { id: string; variable?: string } {
  const slug = (s: string) =>
    s
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, "-")
      .replace(/^-|-$/g, "");
  const m = /^(.*?)\s*\(([^)]+)\)\s*$/.exec(name);
  return m ? { id: slug(m[1]!), variable: slug(m[2]!) } : { id: slug(name) };
}

/**
 * The paper tool's opacity is per its own sample step: at sampling rate 1 it takes maxDim/2 samples across the
 * box, two voxels apart along the longest side. Ours is per half voxel, a quarter of that, so the same image needs
 * A = 1 - (1 - A0)^(1/4) (paper eq. 1 with s0/s = 1/4).
 */
export const V0_STEPS_PER_OURS = 1 / 4;

function fromV0(v0: RenderParamsV0, options: MigrateOptions): RenderParamsInput {
  if (!options.valueRange) {
    throw new RenderParamsMigrationError(
      "needs_value_range",
      "a version 0 snapshot stores its isovalue on a 0-255 scale: pass the data set's valueRange to migrate it",
    );
  }
  const [min, max] = options.valueRange;
  const view = parseV0View(v0.transfunc);
  const given = Object.fromEntries(Object.entries(v0.sliders ?? {}).filter(([, v]) => v !== undefined));
  const s = { ...V0_SLIDER_DEFAULTS, sampleRate: view.sampleRate, ...given } as typeof V0_SLIDER_DEFAULTS & {
    sampleRate: number;
  };

  // The tool sized the box as dims / max(dims) (longest side 1); ours has a bounding sphere of radius 1. Its model
  // transform was scale * (R^T p + t): build_rotmatrix transposes, so its quaternion is the inverse rotation.
  const maxDim = Math.max(...view.dims);
  const radius = 0.5 * Math.hypot(...view.dims.map((d) => d / maxDim));
  const [qx, qy, qz, qw] = view.quaternion;

  const span = (lo: number, hi: number, axis: string): [number, number] => {
    const a = clamp(lo, 0, 1);
    const b = clamp(hi, 0, 1);
    if (a > b) throw new RenderParamsMigrationError("invalid", `sliders: ${axis} min ${lo} exceeds max ${hi}`);
    return [a, b];
  };

  return {
    schemaVersion: RENDER_PARAMS_VERSION,
    dataset: options.dataset ?? datasetRefFromV0Name(v0.dataset),
    transferFunction: {
      colorNodes: parseV0ColorNodes(v0.color).map((n) => ({ value: v0ValueFromPixel(n.cx), color: hex(n.rgb) })),
      opacityNodes: parseV0OpacityNodes(v0.opacity).map((n) => ({
        value: v0ValueFromPixel(n.cx),
        opacity: 1 - Math.pow(1 - clamp(n.opacity, 0, 1), V0_STEPS_PER_OURS),
      })),
    },
    samplingRate: clamp(s.sampleRate, 0.1, 16),
    lighting: {
      enabled: true,
      ambient: clamp(s.ambient, 0, 1),
      diffuse: clamp(s.diffuse, 0, 1),
      specular: clamp(s.specular, 0, 1),
      shininess: clamp(s.shiness, 1, 256),
      contrast: clamp(s.contrast, 0, 1),
    },
    cutting: {
      x: span(s.sliceX_min, s.sliceX, "x"),
      y: span(s.sliceY_min, s.sliceY, "y"),
      z: span(s.sliceZ_min, s.sliceZ, "z"),
    },
    view: {
      rotation: [-qx, -qy, -qz, qw],
      translateX: clamp(view.translateX / radius, -2, 2),
      translateY: clamp(view.translateY / radius, -2, 2),
      scale: clamp(view.scale * radius, 0.05, 20),
      projection: s.orthogonal ? "orthographic" : "perspective",
    },
    isovalue: min + ((v0.isovalue ?? 127.5) / 255) * (max - min),
    axes: s.showAxis,
    background: "#ffffff",
  };
}
