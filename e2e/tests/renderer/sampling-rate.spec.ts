// With the opacity correction A = 1 - (1 - A0)^(s0/s) (paper eq. 1; packages/renderer/README.md, "Conventions"),
// the same scene at sampling rates 0.5, 1, 2 and 4 gives nearly the same image (SSIM >= 0.98); without it, it does
// not.
import { compareImages, syntheticVolume, type RgbaImage } from "@volumevisual/renderer/core";
import { createHeadlessRenderer } from "@volumevisual/renderer/headless";
import { expect, test } from "../../fixtures.ts";
import { record } from "./report.ts";
import { SIZE, baseParams } from "./scenes.ts";

const RATES = [0.5, 1, 2, 4];
const volume = syntheticVolume("marschner-lobb", { size: 32 });
const params = (samplingRate: number) =>
  baseParams(volume, {
    samplingRate,
    transferFunction: {
      colorNodes: [
        { value: 0, color: "#2c7bb6" },
        { value: 0.5, color: "#ffffbf" },
        { value: 1, color: "#d7191c" },
      ],
      opacityNodes: [
        { value: 0.2, opacity: 0 },
        { value: 1, opacity: 0.08 },
      ],
    },
    view: { rotation: [0.3, 0.2, 0, 1], translateX: 0, translateY: 0, scale: 1, projection: "perspective" },
  });

for (const corrected of [true, false]) {
  test(`sampling rates 0.5 to 4 ${corrected ? "agree with" : "disagree without"} the opacity correction`, async ({
    page,
  }) => {
    const renderer = await createHeadlessRenderer({ page, ...SIZE, opacityCorrection: corrected });
    const images: RgbaImage[] = [];
    for (const rate of RATES) images.push((await renderer.renderImages(params(rate), { volume }, "dvr"))[0]!);
    const reference = images[1]!;
    const ssims = RATES.map((rate, i) => {
      const c = compareImages(images[i]!, reference);
      record(`sampling rate ${rate} vs 1, opacity ${corrected ? "corrected" : "not corrected"}`, c);
      return c.ssim;
    });
    const worst = Math.min(...ssims);
    if (corrected) expect(worst).toBeGreaterThanOrEqual(0.98);
    else expect(worst).toBeLessThan(0.98);
  });
}
