// RenderParams: everything a student can set that changes a rendered image, and everything a grader replays to
// re-render it. The renderer's package README documents the conventions (axes, units, what
// scale 1 means). Persisted snapshots carry `schemaVersion`; parse them with `migrateRenderParams`
// (render-params-migrate.ts), never with the schema directly, so older snapshots keep working.
import { z } from "zod";
import { HexColorSchema } from "./color.ts";

export const RENDER_PARAMS_VERSION = 1;

const unit = z.number().min(0).max(1);

/** A color node of the transfer function, at a value normalized over the data set's range (0 = min, 1 = max). */
export const ColorNodeSchema = z.object({ value: unit, color: HexColorSchema });
/** An opacity node: opacity per reference step (half a voxel) at a normalized value. */
export const OpacityNodeSchema = z.object({ value: unit, opacity: unit });

const byValue = <T extends { value: number }>(nodes: T[]) => [...nodes].sort((a, b) => a.value - b.value);

/**
 * A 1D transfer function (paper section 4.2): color and opacity are set separately, each piecewise linear between
 * its nodes and constant beyond the first and last node.
 */
export const TransferFunctionSchema = z.object({
  colorNodes: z.array(ColorNodeSchema).min(1).max(64).transform(byValue),
  opacityNodes: z.array(OpacityNodeSchema).min(1).max(64).transform(byValue),
});

/** Blinn-Phong with a headlight (paper section 4.2, "Lighting parameters"). */
export const LightingSchema = z.object({
  /** Shading of the direct volume rendering; the isosurface is always shaded with the same coefficients. */
  enabled: z.boolean(),
  ambient: unit,
  diffuse: unit,
  specular: unit,
  /** Blinn-Phong exponent. */
  shininess: z.number().min(1).max(256),
  /** Wrap-lighting amount: 0 is plain Lambert, 1 lets light wrap fully around (paper section 4.2). */
  contrast: unit,
});

const span = z
  .tuple([unit, unit])
  .refine(([min, max]) => min <= max, "min must not exceed max")
  .describe("[min, max] of the kept part, normalized along the axis");

/** Axis-aligned cutting planes: the part of the volume box that is kept, per axis, in [0, 1]. */
export const CuttingSchema = z.object({ x: span, y: span, z: span });

/**
 * The view, composed as in the paper's tool: a point p of the volume box (centered on the origin, sized so that its
 * bounding sphere has radius 1) goes to world = scale * (rotation(p) + [translateX, translateY, 0]), seen by a
 * camera at (0, 0, 2) looking down -z with +y up, through a 60 degree field of view (perspective) or a view of
 * half-size 1 (orthographic) across the panel's shorter side. So at scale 1 the bounding sphere just fits.
 */
export const ViewSchema = z.object({
  /** Unit quaternion [x, y, z, w] rotating the volume about its center; [0, 0, 0, 1] shows +x right, +y up. */
  rotation: z
    .tuple([z.number(), z.number(), z.number(), z.number()])
    .refine((q) => Math.hypot(...q) > 1e-6, "rotation must be a non-zero quaternion")
    .transform((q) => {
      const n = Math.hypot(...q);
      return [q[0] / n, q[1] / n, q[2] / n, q[3] / n] as [number, number, number, number];
    }),
  /** Shift of the rotated volume to the right, in bounding-sphere radii, before scaling (the "translate x" slider). */
  translateX: z.number().min(-2).max(2),
  /** Shift of the rotated volume upwards, in bounding-sphere radii, before scaling (the "translate y" slider). */
  translateY: z.number().min(-2).max(2),
  /** Zoom about the volume's center: 1 fits its bounding sphere to the panel (the "scale" slider). */
  scale: z.number().min(0.05).max(20),
  projection: z.enum(["perspective", "orthographic"]),
});

const datasetRef = z.object({
  id: z.string().min(1).max(100),
  /** For multivariate data sets (e.g. "salt" or "temp"); omitted for single-variable ones. */
  variable: z.string().min(1).max(100).optional(),
});

export const RenderParamsSchema = z.object({
  schemaVersion: z.literal(RENDER_PARAMS_VERSION),
  dataset: datasetRef,
  transferFunction: TransferFunctionSchema,
  /** Samples per reference step: 1 takes a sample every half voxel, s takes s times as many. */
  samplingRate: z.number().min(0.1).max(16),
  lighting: LightingSchema,
  cutting: CuttingSchema,
  view: ViewSchema,
  /** The isosurface's value, in data units. */
  isovalue: z.number(),
  axes: z.boolean(),
  background: HexColorSchema,
});

export type ColorNode = z.output<typeof ColorNodeSchema>;
export type OpacityNode = z.output<typeof OpacityNodeSchema>;
export type TransferFunction = z.output<typeof TransferFunctionSchema>;
export type Lighting = z.output<typeof LightingSchema>;
export type Cutting = z.output<typeof CuttingSchema>;
export type View = z.output<typeof ViewSchema>;
export type RenderParams = z.output<typeof RenderParamsSchema>;
/** What may be written (colors in any case, nodes in any order); parsing normalizes it. */
export type RenderParamsInput = z.input<typeof RenderParamsSchema>;
