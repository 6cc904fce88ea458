// What the headless harness page offers to the Node side (window.volumeVisualHarness), shared by both so the
// calls type-check end to end. Large data travels as HTTP bodies the Node side serves through page.route, not
// through evaluate() arguments.
import type { RenderParams, View } from "@volumevisual/quiz-schema";
import type { Vec3, VoxelType } from "@volumevisual/volume";
import type { ShaderPatch } from "../src/shaders/patch.ts";

export const HARNESS_ORIGIN = "http://volumevisual-harness.invalid";

/** "superimposed": one panel, the isosurface inside the direct volume rendering (depth-correct). */
export type HeadlessMode = "dvr" | "ir" | "both" | "superimposed";

export interface HarnessInit {
  width: number;
  height: number;
  jitterSeed?: number | null;
  skipEmptySpace?: boolean;
  volumeFormat?: "r32f" | "r16f";
  opacityCorrection?: boolean;
  /** Draw with the shipped shaders changed by these (the image tests' negative controls); default none. */
  shaderPatches?: ShaderPatch[];
}

export interface VolumeMeta {
  /** Path under HARNESS_ORIGIN that serves the raw samples (little-endian, x fastest). */
  url: string;
  dims: Vec3;
  spacing: Vec3;
  origin: Vec3;
  type: VoxelType;
  range: readonly [number, number];
}

export interface MeshMeta {
  /** Path serving positions (float32 xyz), normals (float32 xyz) and indices (uint32), concatenated. */
  url: string;
  vertexCount: number;
  indexCount: number;
}

export interface HarnessRenderResult {
  /** Per panel (one, or DVR then IR for "both"): RGBA rows from the top, base64. */
  panels: { width: number; height: number; rgba?: string }[];
  /** The whole canvas as a PNG data URL, when asked for. */
  png?: string;
  ms: number;
}

export interface HarnessApi {
  init(options: HarnessInit): { floatLinear: boolean; norm16: boolean; max3DTextureSize: number };
  loadVolume(meta: VolumeMeta): Promise<{ format: string; lossy: boolean }>;
  /** A mesh for the IR panel; null computes none (the panel shows only the background). */
  loadMesh(meta: MeshMeta | null): Promise<void>;
  /** Marching cubes in the page for the current volume at `isovalue` (data units); the vertex count. */
  extractIsosurface(isovalue: number): Promise<number>;
  /** Renders at `size` per panel (default: init's); "both" puts DVR left and IR right. */
  render(
    params: RenderParams,
    mode: HeadlessMode,
    output: { rgba: boolean; png: boolean },
    size?: { width: number; height: number },
  ): HarnessRenderResult;
  loseContext(): Promise<void>;
  restoreContext(): Promise<void>;
  /** Compiles a deliberately broken fragment shader through the viewer's own path; the structured error. */
  compileBrokenShader(): unknown;
  /**
   * A second viewer driven the way the web app drives one: two DOM elements as panels, frames only through
   * invalidate(). Counts the frames of a first setParams, of an idle wait, and of a second setParams.
   */
  controller: ControllerProbe;
  /** supportsWebGL2(), and what createViewer() does on this page (its error's name when it refuses). */
  probeWebGL2(): { supported: boolean; viewerError: string | null };
  domPanelFrames(
    params: RenderParams,
    idleMs: number,
  ): Promise<{ first: number; idle: number; second: number; sizes: [number, number][] }>;
}

/** A camera controller on a 200 x 200 element at the page's top-left, for driving with real input events. */
export interface ControllerProbe {
  attach(view: View): void;
  view(): View;
  sources(): string[];
  /** Touch gestures as pointer events (Chromium's touch emulation has no pinch): finger paths in element pixels. */
  touch(fingers: [number, number][][]): void;
}

/** The page's global as the Node side sees it (works without the DOM typings). */
export interface HarnessGlobal {
  volumeVisualHarness: HarnessApi;
}

declare global {
  interface Window {
    volumeVisualHarness?: HarnessApi;
  }
}
