// The scenes of the renderer's image tests: small volumes made in code and parameter sets that between them touch
// every branch of the raycaster (shading, jitter, cutting, both projections, zoom and shift, anisotropic voxels,
// every texture path) and the isosurface pass.
import { defaultRenderParams, type RenderParams } from "@volumevisual/quiz-schema";
import { boxMesh, quatFromAxisAngle, sphereMesh, syntheticVolume, type IsoMesh } from "@volumevisual/renderer/core";
import type { Volume } from "@volumevisual/volume";

export const SIZE = { width: 96, height: 96 };

export function baseParams(volume: Volume, over: Partial<RenderParams> = {}): RenderParams {
  return {
    ...defaultRenderParams({ dataset: { id: "synthetic:test" }, valueRange: volume.range }),
    background: "#000000",
    ...over,
  };
}

const unlit = { enabled: false, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 };
const q = (axis: [number, number, number], angle: number) => quatFromAxisAngle(axis, angle);

export interface DvrScene {
  name: string;
  volume: Volume;
  params: RenderParams;
  jitterSeed?: number;
  volumeFormat?: "r16f";
}

export function dvrScenes(): DvrScene[] {
  const sphere = syntheticVolume("sphere", { size: 32 });
  const ml = syntheticVolume("marschner-lobb", { size: 40 });
  const slab = syntheticVolume("slab", { size: [24, 24, 16], spacing: [1, 1, 2.5] });
  const ramp = syntheticVolume("ramp", { size: 32 });
  const warm = {
    colorNodes: [
      { value: 0, color: "#2040ff" },
      { value: 1, color: "#ffb000" },
    ],
    opacityNodes: [
      { value: 0, opacity: 0 },
      { value: 0.2, opacity: 0 },
      { value: 1, opacity: 0.2 },
    ],
  };
  const band = {
    colorNodes: [
      { value: 0.3, color: "#1b9e77" },
      { value: 0.5, color: "#f0f0f0" },
      { value: 0.7, color: "#d95f02" },
    ],
    opacityNodes: [
      { value: 0.38, opacity: 0 },
      { value: 0.5, opacity: 0.5 },
      { value: 0.62, opacity: 0 },
    ],
  };
  return [
    {
      name: "sphere (uint8), unshaded, perspective",
      volume: sphere,
      params: baseParams(sphere, { transferFunction: warm, lighting: unlit }),
    },
    {
      name: "sphere (uint8), shaded, rotated, cut, jittered",
      volume: sphere,
      jitterSeed: 7,
      params: baseParams(sphere, {
        transferFunction: warm,
        cutting: { x: [0.1, 0.9], y: [0, 0.6], z: [0, 1] },
        view: { rotation: q([1, 2, 0], 0.8), translateX: 0, translateY: 0, scale: 1.2, projection: "perspective" },
      }),
    },
    {
      name: "Marschner-Lobb (float32), shaded, sampling rate 2",
      volume: ml,
      params: baseParams(ml, {
        transferFunction: band,
        samplingRate: 2,
        lighting: { enabled: true, ambient: 0.25, diffuse: 0.75, specular: 0.6, shininess: 24, contrast: 0.3 },
        view: { rotation: q([1, 0, 0], -1.1), translateX: 0, translateY: 0, scale: 1, projection: "perspective" },
      }),
    },
    {
      name: "homogeneous slab (uint16), anisotropic voxels, orthographic, sampling rate 0.5",
      volume: slab,
      params: baseParams(slab, {
        background: "#ffffff",
        samplingRate: 0.5,
        lighting: unlit,
        transferFunction: {
          colorNodes: [{ value: 0, color: "#8040c0" }],
          opacityNodes: [
            { value: 0.4, opacity: 0 },
            { value: 0.6, opacity: 0.06 },
          ],
        },
        view: { rotation: q([1, 1, 0], 0.9), translateX: 0, translateY: 0, scale: 1, projection: "orthographic" },
      }),
    },
    {
      name: "ramp (int16), shaded with strong wrap, zoomed and shifted, orthographic",
      volume: ramp,
      params: baseParams(ramp, {
        background: "#203040",
        transferFunction: {
          colorNodes: [
            { value: 0, color: "#440154" },
            { value: 0.25, color: "#3b528b" },
            { value: 0.5, color: "#21918c" },
            { value: 0.75, color: "#5ec962" },
            { value: 1, color: "#fde725" },
          ],
          opacityNodes: [
            { value: 0, opacity: 0.01 },
            { value: 0.5, opacity: 0.02 },
            { value: 0.55, opacity: 0.3 },
            { value: 1, opacity: 0.3 },
          ],
        },
        lighting: { enabled: true, ambient: 0.2, diffuse: 0.8, specular: 0.8, shininess: 64, contrast: 0.8 },
        view: {
          rotation: q([0, 1, 0.3], 2.2),
          translateX: 0.2,
          translateY: -0.1,
          scale: 1.6,
          projection: "orthographic",
        },
      }),
    },
    {
      name: "sphere (uint8) on anisotropic voxels (1 x 1.5 x 2), shaded, orthographic",
      volume: syntheticVolume("sphere", { size: [32, 24, 16], spacing: [1, 1.5, 2] }),
      params: baseParams(sphere, {
        transferFunction: warm,
        lighting: { enabled: true, ambient: 0.2, diffuse: 0.8, specular: 0.6, shininess: 20, contrast: 0 },
        view: { rotation: q([1, -1, 0.5], 0.9), translateX: 0, translateY: 0, scale: 1, projection: "orthographic" },
      }),
    },
    {
      name: "sphere (uint8), shaded, the camera inside the volume (scale 4)",
      volume: sphere,
      params: baseParams(sphere, {
        transferFunction: warm,
        view: { rotation: q([0, 1, 0], 0.4), translateX: 0.05, translateY: 0, scale: 4, projection: "perspective" },
      }),
    },
    {
      name: "Marschner-Lobb (float32) in the half-float fallback texture",
      volume: ml,
      volumeFormat: "r16f",
      params: baseParams(ml, { transferFunction: band, lighting: unlit }),
    },
  ];
}

export interface IrScene {
  name: string;
  volume: Volume;
  mesh: IsoMesh;
  params: RenderParams;
  /** The fraction of the image the surface covers, worked out on paper (the comment at each scene). */
  coverage: number;
}

export function irScenes(): IrScene[] {
  const volume = syntheticVolume("sphere", { size: 32 });
  const tf = {
    colorNodes: [
      { value: 0, color: "#3050ff" },
      { value: 1, color: "#ff9020" },
    ],
    opacityNodes: [{ value: 0, opacity: 0.1 }],
  };
  // The 32^3 volume's box spans 31 voxels a side, a diagonal of 31√3: one voxel is k = 2 / (31√3) = 0.037248
  // object units. At 96 x 96 px the shorter side (96 px) spans 60° (f = √3) or, orthographic, 2 object units.
  return [
    {
      // A sphere of radius r = 11 k = 0.40973 at the center, seen from 2 away: its outline is a disc of radius
      // f r / √(4 - r²) = 0.36253 of the half-width, 17.401 px, π 17.401² = 951.3 px = 10.32% of 96². The mesh's
      // outline is the 48-gon inscribed in it, 24 sin(7.5°) / π = 0.99715 of the disc: 10.29%.
      name: "sphere mesh, perspective",
      volume,
      mesh: sphereMesh([15.5, 15.5, 15.5], 11),
      params: baseParams(volume, { transferFunction: tf, isovalue: 180, background: "#102030" }),
      coverage: 0.1029,
    },
    {
      // Cut at y = 0.7 of the box (voxel 21.7; the z cut at voxel 6.2 misses the mesh), the box keeps 23 x 15.7 x 15
      // voxels; drawn two-sided, its inside shows through the cut, so it covers the outline of that solid box. An
      // orthographic view along the unit v (object space) shows a box of sides a, b, c as bc |vx| + ca |vy| + ab |vz|.
      // The view turns 0.6 rad about (1, 1, 0) / √2, so v = the inverse turn of +z = (-sin 0.6 / √2, sin 0.6 / √2,
      // cos 0.6) = (-0.39926, 0.39926, 0.82534): (235.5 + 345) 0.39926 + 361.1 0.82534 = 529.80 voxels², times
      // (48 k)² px per voxel² = 1693.6 px = 18.38% of 96².
      name: "box mesh, cut, rotated, orthographic",
      volume,
      mesh: boxMesh([4, 6, 8], [27, 25, 23]),
      coverage: 0.1838,
      params: baseParams(volume, {
        transferFunction: tf,
        isovalue: 40,
        background: "#ffffff",
        cutting: { x: [0, 1], y: [0, 0.7], z: [0.2, 1] },
        lighting: { enabled: true, ambient: 0.2, diffuse: 0.7, specular: 0.7, shininess: 16, contrast: 0.4 },
        view: { rotation: q([1, 1, 0], 0.6), translateX: 0, translateY: 0, scale: 1, projection: "orthographic" },
      }),
    },
  ];
}
