// Records each image comparison in test-results/renderer/image-tests.json (the measured numbers that the limits of
// the image tests are set from) and prints it.
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import type { CoveredComparison, ImageComparison } from "@volumevisual/renderer/core";

const file = join(dirname(fileURLToPath(import.meta.url)), "../../../test-results/renderer/image-tests.json");

export function record(
  name: string,
  c: ImageComparison | (CoveredComparison & { pixelsOff?: number }),
  extra: Record<string, unknown> = {},
): void {
  mkdirSync(dirname(file), { recursive: true });
  let all: Record<string, unknown>;
  try {
    all = JSON.parse(readFileSync(file, "utf8")) as Record<string, unknown>;
  } catch {
    all = {};
  }
  const covered = "covered" in c ? c.covered : null;
  const row = {
    over: covered ? "the pixels either image covers" : "the whole image",
    ssim: Number(c.ssim.toFixed(5)),
    meanAbsError: c.meanAbsError.map((e) => Number(e.toFixed(3))),
    maxAbsError: c.maxAbsError,
    ...("pixelsOff" in c && { pixelsOff: c.pixelsOff }),
    ...(covered && {
      covered: {
        gpu: Number(covered.a.toFixed(4)),
        cpu: Number(covered.b.toFixed(4)),
        either: Number(covered.either.toFixed(4)),
      },
    }),
    ...extra,
  };
  all[name] = row;
  writeFileSync(file, JSON.stringify(all, null, 2));
  console.log(
    `[renderer] ${name}: over ${row.over}: SSIM ${row.ssim}, mean |error| ${row.meanAbsError.join("/")} of 255, ` +
      `max ${row.maxAbsError}${covered ? `, covered ${(100 * covered.either).toFixed(1)}%` : ""}`,
  );
}
