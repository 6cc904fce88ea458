// The CPU reference of direct volume rendering: the same equations as shaders/dvr.frag.glsl, written plainly in
// float64 TypeScript with none of the GPU path's shortcuts (no empty-space skipping, no texture hardware), so the
// image tests compare the WebGL image against an independent computation (e2e/tests/renderer/reference.spec.ts).
import type { RenderParams } from "@volumevisual/quiz-schema";
import type { Volume } from "@volumevisual/volume";
import { cameraMatrices, clippedBox, objectToIndex, volumeBox, type Viewport } from "../core/camera.ts";
import { GRADIENT_FULL_NORMAL, shade } from "../core/lighting.ts";
import { transform4 } from "../core/mat4.ts";
import { intersectBox, pixelRay } from "../core/rays.ts";
import { EARLY_TERMINATION_ALPHA, pixelJitter, raySegments, sampleOffset, stepLength } from "../core/sampling.ts";
import { buildTransferTable, hexToRgb, lookupTransfer, type TransferTableOptions } from "../core/transfer-table.ts";
import { gradientAt, normalizeVoxels, trilinear, type NormalizedVoxels } from "./voxels.ts";

export interface ReferenceOptions {
  /** A seed turns on the deterministic jitter, as the viewer's `jitterSeed` does. */
  jitterSeed?: number;
  transferTable?: TransferTableOptions;
  /**
   * An opaque surface inside the volume (superimposed panels): rays end at its depth and composite over its color
   * instead of the background. Rows from the bottom; depth 1 where there is no surface (rasterizeIsosurface).
   */
  surface?: { depth: Float64Array; rgb: Float64Array };
}

export interface ReferenceImage {
  width: number;
  height: number;
  /** RGBA, 8 bits a channel, rows from the top. */
  pixels: Uint8ClampedArray;
}

/** A fixed-point color buffer clamps the fragment's color, blends, clamps again and rounds (GLSL ES 3.0, 4.1.7). */
export const toByte = (x: number): number => Math.round(Math.min(1, Math.max(0, x)) * 255);

export function renderDvrReference(
  volume: Volume | NormalizedVoxels,
  params: RenderParams,
  viewport: Viewport,
  options: ReferenceOptions = {},
): ReferenceImage {
  const voxels = "values" in volume ? volume : normalizeVoxels(volume);
  const spacing = "spacing" in volume ? volume.spacing : ([1, 1, 1] as const);
  const box = volumeBox(voxels.dims, spacing);
  const cam = cameraMatrices(params.view, viewport);
  const clip = clippedBox(box, params.cutting);
  const toIndex = objectToIndex(box);
  const step = stepLength(box, params.samplingRate);
  const table = buildTransferTable(params.transferFunction, params.samplingRate, options.transferTable);
  const background = hexToRgb(params.background);
  const lit = params.lighting.enabled;
  const light = cam.lightDirObject;
  const surface = options.surface;
  const rgba = new Float64Array(4);
  const { width, height } = viewport;
  const pixels = new Uint8ClampedArray(width * height * 4);

  for (let py = 0; py < height; py++) {
    for (let px = 0; px < width; px++) {
      const ray = pixelRay(cam, viewport, px, py);
      const [t0, t1] = intersectBox(ray.origin, ray.dir, clip.min, clip.max);
      const tEnter = Math.max(t0, 0);
      let tExit = Math.min(t1, ray.length);
      let behind = background;
      const surfaceDepth = surface ? surface.depth[py * width + px]! : 1;
      if (surface && surfaceDepth < 1) {
        const ndcX = (2 * (px + 0.5)) / width - 1;
        const ndcY = (2 * (py + 0.5)) / height - 1;
        const hit = transform4(cam.clipToObject, ndcX, ndcY, 2 * surfaceDepth - 1, 1);
        const t =
          (hit[0] / hit[3] - ray.origin[0]) * ray.dir[0] +
          (hit[1] / hit[3] - ray.origin[1]) * ray.dir[1] +
          (hit[2] / hit[3] - ray.origin[2]) * ray.dir[2];
        tExit = Math.min(tExit, t);
        const i = (py * width + px) * 3;
        behind = [surface.rgb[i]!, surface.rgb[i + 1]!, surface.rgb[i + 2]!];
      }
      const seg = raySegments(tExit - tEnter, step);
      const jitter = options.jitterSeed === undefined ? 0.5 : pixelJitter(px, py, options.jitterSeed);
      const eye: [number, number, number] = [-ray.dir[0], -ray.dir[1], -ray.dir[2]];
      let r = 0;
      let g = 0;
      let b = 0;
      let a = 0;
      for (let k = 0; k < seg.count; k++) {
        const t = tEnter + sampleOffset(k, seg, step, jitter);
        const x = (ray.origin[0] + ray.dir[0] * t) * toIndex.scale[0] + toIndex.offset[0];
        const y = (ray.origin[1] + ray.dir[1] * t) * toIndex.scale[1] + toIndex.offset[1];
        const z = (ray.origin[2] + ray.dir[2] * t) * toIndex.scale[2] + toIndex.offset[2];
        lookupTransfer(table, trilinear(voxels, x, y, z), rgba);
        let sa = rgba[3]!;
        if (sa <= 0) continue;
        let sr = rgba[0]!;
        let sg = rgba[1]!;
        let sb = rgba[2]!;
        if (k === seg.count - 1 && seg.lastFraction < 1) {
          const corrected = 1 - Math.pow(1 - sa, seg.lastFraction);
          const f = corrected / sa;
          sr *= f;
          sg *= f;
          sb *= f;
          sa = corrected;
        }
        if (lit) {
          const [gx, gy, gz] = gradientAt(voxels, box.spacing, x, y, z);
          const gl = Math.max(Math.hypot(gx, gy, gz), GRADIENT_FULL_NORMAL);
          const [kd, ks] = shade([gx / gl, gy / gl, gz / gl], light, eye, params.lighting);
          sr = sr * kd + sa * ks;
          sg = sg * kd + sa * ks;
          sb = sb * kd + sa * ks;
        }
        const w = 1 - a;
        r += w * sr;
        g += w * sg;
        b += w * sb;
        a += w * sa;
        if (a >= EARLY_TERMINATION_ALPHA) break;
      }
      const o = ((height - 1 - py) * width + px) * 4;
      pixels[o] = toByte(Math.min(1, Math.max(0, r)) + (1 - a) * behind[0]);
      pixels[o + 1] = toByte(Math.min(1, Math.max(0, g)) + (1 - a) * behind[1]);
      pixels[o + 2] = toByte(Math.min(1, Math.max(0, b)) + (1 - a) * behind[2]);
      pixels[o + 3] = 255;
    }
  }
  return { width, height, pixels };
}
