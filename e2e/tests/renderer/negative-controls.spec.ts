// Two real bugs in the raycaster, kept as negative controls: each is injected into a copy of shaders/dvr.frag.glsl
// (the harness's shaderPatches; a patch that no longer finds its text throws) and must fail the limits that
// reference.spec.ts holds the shipped shader to, on the scenes where it changes the image. Both passed the whole-
// image limits these replaced (SSIM >= 0.99, mean error <= 2 levels) on all eight DVR scenes.
import { compareImages, renderDvrReference } from "@volumevisual/renderer/core";
import { createHeadlessRenderer, type ShaderPatch } from "@volumevisual/renderer/headless";
import { expect, test } from "../../fixtures.ts";
import { DVR_LIMITS, brokenLimits, compareToReference } from "./agreement.ts";
import { record } from "./report.ts";
import { SIZE, dvrScenes } from "./scenes.ts";

const BUGS: { name: string; patches: ShaderPatch[] }[] = [
  {
    // Without jitter each sample sits at its segment's middle (core/sampling.ts); here at its start.
    name: "samples at the start of each segment instead of its middle",
    patches: [{ file: "dvr.frag", find: "float jitter = 0.5;", replace: "float jitter = 0.0;" }],
  },
  {
    // The last segment is shorter than a step, and its opacity must be for its own length (paper eq. 1).
    name: "drops the last segment's opacity correction",
    patches: [{ file: "dvr.frag", find: "float a = 1.0 - pow(1.0 - s.a, lastFraction);", replace: "float a = s.a;" }],
  },
];

// The scenes both bugs show in: Marschner-Lobb (twice), the slab and the ramp, where each breaks every limit. The four
// sphere scenes cannot show them: every ray leaves a sphere through transparent voxels, so its last segment has no
// opacity to correct, and half a step along a smooth sphere moves no pixel beyond rounding (the jittered scene does
// not even take the unjittered branch).
const SHOWN_IN = [2, 3, 4, 7];

for (const bug of BUGS) {
  test(`a raycaster that ${bug.name} fails the image tests`, async ({ page }) => {
    const scenes = dvrScenes();
    const failed: string[] = [];
    for (const scene of scenes) {
      const renderer = await createHeadlessRenderer({
        page,
        ...SIZE,
        jitterSeed: scene.jitterSeed ?? null,
        ...(scene.volumeFormat ? { volumeFormat: scene.volumeFormat } : {}),
        shaderPatches: bug.patches,
      });
      const [gpu] = await renderer.renderImages(scene.params, { volume: scene.volume }, "dvr");
      const cpu = renderDvrReference(
        scene.volume,
        scene.params,
        SIZE,
        scene.jitterSeed === undefined ? {} : { jitterSeed: scene.jitterSeed },
      );
      const c = compareToReference(gpu!, cpu, scene.params);
      const broken = brokenLimits(c, DVR_LIMITS);
      // What the replaced whole-image limits saw of the same image.
      const whole = compareImages(gpu!, cpu);
      record(`negative control (${bug.name}): ${scene.name}`, c, {
        broken,
        wholeImage: {
          ssim: Number(whole.ssim.toFixed(5)),
          meanAbsError: whole.meanAbsError.map((e) => Number(e.toFixed(3))),
        },
      });
      if (broken.length > 0) failed.push(scene.name);
    }
    expect(failed).toEqual(SHOWN_IN.map((i) => scenes[i]!.name));
  });
}
