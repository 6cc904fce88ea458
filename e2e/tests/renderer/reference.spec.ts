// The WebGL image matches the CPU reference (reference/dvr.ts, reference/isosurface.ts) on small volumes made in
// code, measured over the pixels either image covers (agreement.ts). The limits come from what SwiftShader and the
// float64 reference reach (test-results/renderer/image-tests.json): DVR differs by rounding only, so its largest
// error is asserted; isosurfaces may differ at the silhouette, where one rasterizer's edge pixel is the other's
// background, so their limits are on the covered mean, SSIM and how many pixels are off, and each must cover the
// fraction of the image worked out on paper (scenes.ts). negative-controls.spec.ts keeps two real shader bugs that
// must fail these limits.
import {
  coverageMask,
  maskFraction,
  multiplyQuat,
  quatFromAxisAngle,
  renderDvrReference,
  renderIsosurfaceReference,
  syntheticVolume,
} from "@volumevisual/renderer/core";
import { marchingCubes } from "@volumevisual/volume";
import { createHeadlessRenderer } from "@volumevisual/renderer/headless";
import { expect, test } from "../../fixtures.ts";
import { DVR_LIMITS, background, brokenLimits, compareToReference, coveredColors, type Limits } from "./agreement.ts";
import { record } from "./report.ts";
import { SIZE, baseParams, dvrScenes, irScenes } from "./scenes.ts";

// Isosurfaces from meshes made in code, measured: SSIM over the covered pixels >= 0.991, mean error <= 0.48 levels,
// at most 6 pixels off (silhouette pixels one rasterizer covers and the other not, hence no limit on the largest
// error).
const IR_LIMITS: Limits = { ssimMin: 0.985, meanErrorMax: 1, maxErrorMax: 255, pixelsOffMax: 12 };
// Marching cubes' bumpy Marschner-Lobb surface, measured: SSIM 0.996, mean error 0.8 levels, 137 of its 1,526
// covered pixels off, 119 of them by 2-6 levels, the rest at its many small silhouettes and folds (the GPU image is
// the same whether it draws the worker's mesh or this process's).
const MARCHING_CUBES_LIMITS: Limits = { ssimMin: 0.99, meanErrorMax: 1.5, maxErrorMax: 255, pixelsOffMax: 200 };
// An outline drawn by two rasterizers against the exact shape worked out on paper: measured within 5 px of 9,216
// (0.05%); allowed 0.2% (18 px, a tenth of a pixel along the outlines' 110-170 px).
const COVERAGE_TOLERANCE = 0.002;

for (const scene of dvrScenes()) {
  test(`DVR matches the CPU reference: ${scene.name}`, async ({ page }) => {
    const renderer = await createHeadlessRenderer({
      page,
      ...SIZE,
      jitterSeed: scene.jitterSeed ?? null,
      ...(scene.volumeFormat ? { volumeFormat: scene.volumeFormat } : {}),
    });
    const [gpu] = await renderer.renderImages(scene.params, { volume: scene.volume }, "dvr");
    const cpu = renderDvrReference(
      scene.volume,
      scene.params,
      SIZE,
      scene.jitterSeed === undefined ? {} : { jitterSeed: scene.jitterSeed },
    );
    const c = compareToReference(gpu!, cpu, scene.params);
    record(`DVR: ${scene.name}`, c);
    expect(brokenLimits(c, DVR_LIMITS)).toEqual([]);
    // Not a blank image: the scene shows something, over a good part of the image.
    expect(new Set(Array.from(cpu.pixels.filter((_, i) => i % 4 === 1))).size).toBeGreaterThan(20);
    expect(c.covered.b).toBeGreaterThan(0.05);
  });
}

for (const scene of irScenes()) {
  test(`IR matches the CPU reference: ${scene.name}`, async ({ page }) => {
    const renderer = await createHeadlessRenderer({ page, ...SIZE });
    const [gpu] = await renderer.renderImages(scene.params, { volume: scene.volume, mesh: scene.mesh }, "ir");
    const cpu = renderIsosurfaceReference(scene.volume, scene.mesh, scene.params, SIZE);
    const c = compareToReference(gpu!, cpu, scene.params);
    record(`IR: ${scene.name}`, c, { expectedCoverage: scene.coverage });
    expect(brokenLimits(c, IR_LIMITS)).toEqual([]);
    // The surface covers what it must, in both images: an empty or misplaced surface fails here, not only in SSIM.
    expect(Math.abs(c.covered.a - scene.coverage)).toBeLessThanOrEqual(COVERAGE_TOLERANCE);
    expect(Math.abs(c.covered.b - scene.coverage)).toBeLessThanOrEqual(COVERAGE_TOLERANCE);
    // Lit, not a flat silhouette: more than one shade (the box shows two: under the headlight its z faces get
    // |N.L| = cos 0.6, and its x and y faces, the inside of one seen through the cut, both sin 0.6 / √2).
    expect(coveredColors(gpu!, scene.params)).toBeGreaterThanOrEqual(2);
  });
}

test("IR from marching cubes in the page's worker matches the CPU reference of the same mesh", async ({ page }) => {
  const volume = syntheticVolume("marschner-lobb", { size: 28 });
  const isovalue = volume.range[0] + 0.5 * (volume.range[1] - volume.range[0]);
  const params = baseParams(volume, {
    isovalue,
    background: "#f0f0f0",
    view: {
      rotation: quatFromAxisAngle([1, 0, 0], -1),
      translateX: 0,
      translateY: 0,
      scale: 1,
      projection: "perspective",
    },
  });
  const renderer = await createHeadlessRenderer({ page, ...SIZE });
  const [gpu] = await renderer.renderImages(params, { volume }, "ir");
  const mesh = marchingCubes(volume, isovalue);
  const cpu = renderIsosurfaceReference(volume, mesh, params, SIZE);
  const c = compareToReference(gpu!, cpu, params);
  record("IR: Marschner-Lobb isosurface by marching cubes (worker)", c);
  expect(brokenLimits(c, MARCHING_CUBES_LIMITS)).toEqual([]);
  // The worker's surface is the one marching cubes gives here: the same pixels covered, and not a blank panel.
  expect(c.covered.a).toBeGreaterThan(0.1);
  expect(Math.abs(c.covered.a - c.covered.b)).toBeLessThanOrEqual(COVERAGE_TOLERANCE);
});

test("empty-space skipping changes no pixel", async ({ page }) => {
  const scene = dvrScenes()[2]!;
  const skipping = await createHeadlessRenderer({ page, ...SIZE, skipEmptySpace: true });
  const [a] = await skipping.renderImages(scene.params, { volume: scene.volume }, "dvr");
  const plain = await createHeadlessRenderer({ page, ...SIZE, skipEmptySpace: false });
  const [b] = await plain.renderImages(scene.params, { volume: scene.volume }, "dvr");
  expect(maskFraction(coverageMask(a!, { background: background(scene.params) }))).toBeGreaterThan(0.05);
  expect(Buffer.from(a!.pixels).equals(Buffer.from(b!.pixels))).toBe(true);
});

test("the comparison notices a small mistake: the reference three degrees off", async ({ page }) => {
  const scene = dvrScenes()[2]!;
  const renderer = await createHeadlessRenderer({ page, ...SIZE });
  const [gpu] = await renderer.renderImages(scene.params, { volume: scene.volume }, "dvr");
  const [x, y, z, w] = scene.params.view.rotation;
  const turn = quatFromAxisAngle([0, 1, 0], (3 * Math.PI) / 180);
  const off = { ...scene.params, view: { ...scene.params.view, rotation: multiplyQuat(turn, [x, y, z, w]) } };
  const c = compareToReference(gpu!, renderDvrReference(scene.volume, off, SIZE), scene.params);
  record("negative control: reference rotated by 3 degrees", c);
  expect(brokenLimits(c, DVR_LIMITS)).not.toEqual([]);
});
