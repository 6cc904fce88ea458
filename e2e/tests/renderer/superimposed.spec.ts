// The superimposed panel (the paper's future work): the isosurface inside the direct volume rendering with correct
// depth. The WebGL image (the surface drawn first, rays ending at its depth texture) must match the CPU reference
// (reference/superimposed.ts: the rasterized surface, then rays stopped at its depth) over the pixels either image
// covers, with limits measured as reference.spec.ts's (agreement.ts).
import {
  compareImages,
  quatFromAxisAngle,
  renderDvrReference,
  renderIsosurfaceReference,
  renderSuperimposedReference,
  syntheticVolume,
} from "@volumevisual/renderer/core";
import { createHeadlessRenderer } from "@volumevisual/renderer/headless";
import { marchingCubes } from "@volumevisual/volume";
import { expect, test } from "../../fixtures.ts";
import { brokenLimits, compareToReference, type Limits } from "./agreement.ts";
import { record } from "./report.ts";
import { SIZE, baseParams } from "./scenes.ts";

// Measured: SSIM over the covered pixels >= 0.9953, mean error <= 0.29 levels; pixels off where the surface's
// outline or a fold is drawn differently by the two rasterizers (4 on the sphere, 84 on marching cubes' Marschner-Lobb
// surface; each scene's limit below), so no limit on the largest error.
const LIMITS: Omit<Limits, "pixelsOffMax"> = { ssimMin: 0.99, meanErrorMax: 1, maxErrorMax: 255 };

const sphere = syntheticVolume("sphere", { size: 32 });
const ml = syntheticVolume("marschner-lobb", { size: 36 });
const haze = {
  colorNodes: [
    { value: 0, color: "#2040ff" },
    { value: 1, color: "#ffb000" },
  ],
  // A translucent shell only: the core, where the surface lies, is transparent to the volume.
  opacityNodes: [
    { value: 0.15, opacity: 0 },
    { value: 0.35, opacity: 0.15 },
    { value: 0.55, opacity: 0 },
  ],
};
const scenes = [
  {
    name: "sphere: a translucent shell around its core's isosurface, unshaded volume, perspective",
    volume: sphere,
    pixelsOffMax: 10,
    params: baseParams(sphere, {
      transferFunction: haze,
      isovalue: 150,
      lighting: { enabled: false, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 },
      view: {
        rotation: quatFromAxisAngle([1, 1, 0], 0.5),
        translateX: 0,
        translateY: 0,
        scale: 1.2,
        projection: "perspective",
      },
    }),
  },
  {
    name: "Marschner-Lobb: shaded volume, cut, orthographic, the surface through the cut",
    volume: ml,
    pixelsOffMax: 150,
    params: baseParams(ml, {
      transferFunction: {
        colorNodes: [
          { value: 0.2, color: "#1b9e77" },
          { value: 0.8, color: "#d95f02" },
        ],
        opacityNodes: [
          { value: 0, opacity: 0 },
          { value: 0.55, opacity: 0.08 },
          { value: 1, opacity: 0.02 },
        ],
      },
      isovalue: ml.range[0] + 0.35 * (ml.range[1] - ml.range[0]),
      background: "#ffffff",
      cutting: { x: [0, 1], y: [0, 0.65], z: [0.1, 1] },
      view: {
        rotation: quatFromAxisAngle([1, 0.4, 0], -0.9),
        translateX: 0,
        translateY: 0,
        scale: 1,
        projection: "orthographic",
      },
    }),
  },
];

for (const scene of scenes) {
  test(`superimposed matches the CPU reference: ${scene.name}`, async ({ page }) => {
    const mesh = marchingCubes(scene.volume, scene.params.isovalue);
    const renderer = await createHeadlessRenderer({ page, ...SIZE });
    const [gpu] = await renderer.renderImages(scene.params, { volume: scene.volume, mesh }, "superimposed");
    const cpu = renderSuperimposedReference(scene.volume, mesh, scene.params, SIZE);
    const c = compareToReference(gpu!, cpu, scene.params);
    record(`superimposed: ${scene.name}`, c);
    const limits = { ...LIMITS, pixelsOffMax: scene.pixelsOffMax };
    expect(brokenLimits(c, limits)).toEqual([]);

    // It shows both techniques: unlike the volume alone and unlike the surface alone (negative controls).
    const dvrOnly = compareToReference(gpu!, renderDvrReference(scene.volume, scene.params, SIZE), scene.params);
    const irOnly = compareToReference(
      gpu!,
      renderIsosurfaceReference(scene.volume, mesh, scene.params, SIZE),
      scene.params,
    );
    record(`superimposed against the volume alone: ${scene.name}`, dvrOnly);
    record(`superimposed against the surface alone: ${scene.name}`, irOnly);
    expect(brokenLimits(dvrOnly, limits)).not.toEqual([]);
    expect(brokenLimits(irOnly, limits)).not.toEqual([]);
  });
}

test("superimposed: volume in front of the surface hides it, none behind it shows", async ({ page }) => {
  // Opaque volume beyond the core: the surface is never seen through it, so the panel equals the plain DVR there.
  const params = baseParams(sphere, {
    transferFunction: { colorNodes: [{ value: 0, color: "#ffffff" }], opacityNodes: [{ value: 0, opacity: 1 }] },
    isovalue: 200,
  });
  const mesh = marchingCubes(sphere, params.isovalue);
  const renderer = await createHeadlessRenderer({ page, ...SIZE });
  const [over] = await renderer.renderImages(params, { volume: sphere, mesh }, "superimposed");
  const [plain] = await renderer.renderImages(params, { volume: sphere, mesh }, "dvr");
  const c = compareImages(over!, plain!);
  expect(c.maxAbsError).toBeLessThanOrEqual(1);
});
