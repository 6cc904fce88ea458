// The visualization pipeline made visible (the paper's reviewer in section 5.4 asked for it):
// each technique's steps, and which step the control being changed belongs to, with one line on what that step
// does with it. Pure data, so the strip, the tour and the tests share it.
import type { ViewMode } from "./url-state.ts";

export type Technique = "dvr" | "ir";

export const PIPELINE_STEPS = {
  dvr: [
    { id: "data", label: "Data" },
    { id: "transfer", label: "Transfer function" },
    { id: "sampling", label: "Sampling" },
    { id: "compositing", label: "Compositing" },
    { id: "image", label: "Image" },
  ],
  ir: [
    { id: "data", label: "Data" },
    { id: "marching-cubes", label: "Marching cubes" },
    { id: "shading", label: "Shading" },
    { id: "image", label: "Image" },
  ],
} as const satisfies Record<Technique, readonly { id: string; label: string }[]>;

export type DvrStep = (typeof PIPELINE_STEPS.dvr)[number]["id"];
export type IrStep = (typeof PIPELINE_STEPS.ir)[number]["id"];
export type PipelineStep = DvrStep | IrStep;

/** Every control of the study component that changes a rendering. */
export type ControlId =
  | "dataset"
  | "variable"
  | "transfer-function"
  | "color"
  | "cutting"
  | "lighting-enabled"
  | "lighting"
  | "view"
  | "projection"
  | "axes"
  | "sampling-rate"
  | "isovalue"
  | "view-mode";

export interface StepFocus<S extends PipelineStep = PipelineStep> {
  step: S;
  /** One line: what this step does with the control's value. */
  explanation: string;
}

export interface PipelineFocus {
  dvr: StepFocus<DvrStep> | null;
  ir: StepFocus<IrStep> | null;
}

type Table = Record<ControlId, { dvr: StepFocus<DvrStep> | null; ir: StepFocus<IrStep> | null }>;

const TABLE: Table = {
  dataset: {
    dvr: { step: "data", explanation: "A 3D grid of scalar values: the volume the rays will sample." },
    ir: { step: "data", explanation: "The same grid of scalar values: marching cubes reads it cell by cell." },
  },
  variable: {
    dvr: { step: "data", explanation: "Another scalar field on the same grid: new values for every voxel." },
    ir: { step: "data", explanation: "Another scalar field on the same grid: a different surface for each isovalue." },
  },
  "transfer-function": {
    dvr: {
      step: "transfer",
      explanation: "Maps each scalar value to a color and an opacity; transparent values add nothing to the image.",
    },
    ir: {
      step: "shading",
      explanation: "The surface takes the transfer function's color at the normalized isovalue.",
    },
  },
  color: {
    dvr: { step: "transfer", explanation: "The color the transfer function gives to the values around this point." },
    ir: { step: "shading", explanation: "If this color reaches the isovalue, the surface is painted with it." },
  },
  cutting: {
    dvr: { step: "sampling", explanation: "Rays only take samples inside the kept box, so the cut part adds nothing." },
    ir: { step: "shading", explanation: "Fragments of the surface outside the kept box are discarded as it is drawn." },
  },
  "lighting-enabled": {
    dvr: {
      step: "compositing",
      explanation: "With lighting, each sample is shaded by its gradient (Blinn-Phong) before it is blended.",
    },
    ir: { step: "shading", explanation: "The surface is always lit: unlit, it would be a flat silhouette." },
  },
  lighting: {
    dvr: {
      step: "compositing",
      explanation: "Each sample is shaded by its gradient with Blinn-Phong, then blended front to back.",
    },
    ir: { step: "shading", explanation: "Blinn-Phong with the same coefficients, using the surface's normals." },
  },
  view: {
    dvr: { step: "sampling", explanation: "One ray per pixel leaves the camera; the view decides where it goes." },
    ir: { step: "image", explanation: "The triangles are projected to the screen from the camera's position." },
  },
  projection: {
    dvr: { step: "sampling", explanation: "Perspective rays fan out from the eye; orthographic rays are parallel." },
    ir: { step: "image", explanation: "Perspective makes far parts smaller; orthographic keeps sizes." },
  },
  axes: {
    dvr: { step: "image", explanation: "Axes are drawn over the finished image: red x, green y, blue z." },
    ir: { step: "image", explanation: "Axes are drawn over the finished image: red x, green y, blue z." },
  },
  "sampling-rate": {
    dvr: {
      step: "sampling",
      explanation: "Samples per half voxel along each ray; opacity is corrected so the overall brightness stays.",
    },
    ir: null,
  },
  isovalue: {
    dvr: null,
    ir: {
      step: "marching-cubes",
      explanation: "Marching cubes finds where the data crosses the isovalue and builds triangles there.",
    },
  },
  "view-mode": {
    dvr: {
      step: "compositing",
      explanation: "Superimposed: rays stop at the opaque isosurface, which shows through what lies in front.",
    },
    ir: null,
  },
};

/** The step of each technique that `control` belongs to; null where the control does not touch the technique. */
export function pipelineFocus(control: ControlId, viewMode: ViewMode = "side-by-side"): PipelineFocus {
  const entry = TABLE[control];
  // The table's view-mode line describes superimposing; going back to side by side must not keep saying so.
  if (control === "view-mode" && viewMode === "side-by-side")
    return {
      ...entry,
      dvr: { step: "compositing", explanation: "Side by side: rays blend the whole volume; no isosurface stops them." },
    };
  if (control === "isovalue" && viewMode === "superimposed")
    return {
      ...entry,
      dvr: {
        step: "compositing",
        explanation: "The isosurface inside the volume moves: rays now stop at the new one.",
      },
    };
  return entry;
}
