// The viewer as the app and the grader use it (packages/renderer/README.md, "Viewer"): one context for both
// panels, frames only on demand, recovery from a lost context, shader failures as structured errors, axes, exact
// background.
import { AXIS_COLORS, syntheticVolume, type RgbaImage } from "@volumevisual/renderer/core";
import { createHeadlessRenderer } from "@volumevisual/renderer/headless";
import { expect, test } from "../../fixtures.ts";
import { SIZE, baseParams, irScenes } from "./scenes.ts";

const volume = syntheticVolume("sphere", { size: 24 });
const params = baseParams(volume, {
  transferFunction: {
    colorNodes: [{ value: 0, color: "#ffffff" }],
    opacityNodes: [
      { value: 0.3, opacity: 0 },
      { value: 1, opacity: 0.3 },
    ],
  },
});
const same = (a: RgbaImage, b: RgbaImage) =>
  Buffer.from(a.pixels as Uint8ClampedArray).equals(Buffer.from(b.pixels as Uint8ClampedArray));

test("both panels come from one context and equal the panels drawn alone", async ({ page }) => {
  const scene = irScenes()[0]!;
  const renderer = await createHeadlessRenderer({ page, ...SIZE });
  const source = { volume: scene.volume, mesh: scene.mesh };
  const [dvr, ir] = await renderer.renderImages(scene.params, source, "both");
  const [dvrAlone] = await renderer.renderImages(scene.params, source, "dvr");
  const [irAlone] = await renderer.renderImages(scene.params, source, "ir");
  expect(same(dvr!, dvrAlone!)).toBe(true);
  expect(same(ir!, irAlone!)).toBe(true);
  expect(same(dvr!, ir!)).toBe(false);
  const contexts = await page.evaluate(() => document.querySelectorAll("canvas").length);
  expect(contexts).toBe(1);
  const png = await renderer.render(scene.params, source, "both");
  expect(png.subarray(1, 4).toString()).toBe("PNG");
  expect(png.readUInt32BE(16)).toBe(2 * SIZE.width);
  expect(png.readUInt32BE(20)).toBe(SIZE.height);
});

test("the viewer draws only when asked: DOM panels, invalidate, no frame loop", async ({ page }) => {
  await createHeadlessRenderer({ page, ...SIZE });
  const counts = await page.evaluate((p) => window.volumeVisualHarness!.domPanelFrames(p, 300), params);
  expect(counts.first).toBe(1);
  expect(counts.idle).toBe(0);
  // Two changes in one task coalesce into one frame.
  expect(counts.second).toBe(1);
  expect(counts.sizes).toEqual([
    [100, 100],
    [100, 100],
  ]);
});

test("a lost WebGL context is recovered: the same image after restoring", async ({ page }) => {
  const renderer = await createHeadlessRenderer({ page, ...SIZE });
  const [before] = await renderer.renderImages(params, { volume }, "dvr");
  await page.evaluate(() => window.volumeVisualHarness!.loseContext());
  await expect(renderer.renderImages(params, { volume }, "dvr")).rejects.toThrow(/context is lost/);
  await page.evaluate(() => window.volumeVisualHarness!.restoreContext());
  const [after] = await renderer.renderImages(params, { volume }, "dvr");
  expect(same(before!, after!)).toBe(true);
});

test("a shader that fails to compile is a structured error naming the chunk and line", async ({ page }) => {
  await createHeadlessRenderer({ page, ...SIZE });
  const error = (await page.evaluate(() => window.volumeVisualHarness!.compileBrokenShader())) as {
    name: string;
    program: string;
    stage: string;
    message: string;
    diagnostics: { line: number; source?: { file: string; line: number }; message: string }[];
    excerpt: string;
  } | null;
  expect(error).not.toBeNull();
  expect(error!.name).toBe("ShaderCompileError");
  expect(error!.program).toBe("dvr");
  expect(error!.stage).toBe("fragment");
  expect(error!.diagnostics[0]!.source).toEqual({ file: "lighting", line: 8 });
  expect(error!.diagnostics[0]!.message).toMatch(/lightDirection/);
  expect(error!.message).toMatch(/dvr fragment shader failed to compile at lighting:8/);
  expect(error!.excerpt).toMatch(/^> +\d+: .*lightDirection/m);
});

test("the background is exact and the axes show in their colors only when on", async ({ page }) => {
  const renderer = await createHeadlessRenderer({ page, ...SIZE });
  const bg = baseParams(volume, { ...params, background: "#336699" });
  const [off] = await renderer.renderImages(bg, { volume }, "dvr");
  expect(Array.from(off!.pixels.slice(0, 4))).toEqual([0x33, 0x66, 0x99, 255]);
  const [on] = await renderer.renderImages({ ...bg, axes: true }, { volume }, "dvr");
  const count = (img: RgbaImage, rgb: readonly number[]) => {
    let n = 0;
    for (let i = 0; i < img.pixels.length; i += 4) {
      if (rgb.every((c, k) => Math.abs(img.pixels[i + k]! - Math.round(c * 255)) <= 1)) n++;
    }
    return n;
  };
  for (const color of Object.values(AXIS_COLORS)) {
    expect(count(off!, color)).toBe(0);
    expect(count(on!, color)).toBeGreaterThan(10);
  }
});
