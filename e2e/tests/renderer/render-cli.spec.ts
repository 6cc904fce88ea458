// The render CLI (packages/renderer/README.md, "Headless"): `npm run render` renders any importable file and
// shipped data sets to PNG files, one browser for many parameter files, migrating old parameters, and says plainly
// what is wrong with a bad call.
import { execFile } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { promisify } from "node:util";
import { defaultRenderParams } from "@volumevisual/quiz-schema";
import { syntheticVolume } from "@volumevisual/renderer/core";
import { expect, test } from "../../fixtures.ts";

const run = promisify(execFile);
const repo = fileURLToPath(new URL("../../../", import.meta.url));
const cli = (args: string[]) =>
  run(process.execPath, ["--import", "tsx", "packages/renderer/scripts/render.ts", ...args], { cwd: repo });
const pngSize = (file: string) => {
  const png = readFileSync(file);
  expect(png.subarray(1, 4).toString()).toBe("PNG");
  return [png.readUInt32BE(16), png.readUInt32BE(20)];
};

test("renders an importable file with several parameter files, old and new, in one run", async () => {
  const dir = mkdtempSync(join(tmpdir(), "vv-render-"));
  const volume = syntheticVolume("sphere", { size: 20 });
  const nrrd = `NRRD0004\ntype: uint8\ndimension: 3\nsizes: 20 20 20\nspacings: 1 1 1.5\nencoding: raw\n\n`;
  writeFileSync(join(dir, "sphere.nrrd"), Buffer.concat([Buffer.from(nrrd), Buffer.from(volume.data as Uint8Array)]));
  writeFileSync(
    join(dir, "current.json"),
    JSON.stringify(defaultRenderParams({ dataset: { id: "anything" }, valueRange: [0, 255] })),
  );
  // The paper tool's own saved view (version 0), as its transfunc files hold it.
  writeFileSync(
    join(dir, "paper.json"),
    JSON.stringify({
      dataset: "Sphere",
      transfunc: "20 20 20 2 0 0 0 1 0 0 1",
      color: "2\n7 0 0 255\n505 255 128 0\n",
      opacity: "2\n0 7 150\n0.8 505 0\n",
      isovalue: 128,
    }),
  );
  const { stderr } = await cli([
    "--volume",
    join(dir, "sphere.nrrd"),
    "--params",
    join(dir, "current.json"),
    "--params",
    join(dir, "paper.json"),
    "--mode",
    "both",
    "--out",
    `${dir}/`,
    "--width",
    "48",
    "--height",
    "40",
  ]);
  expect(stderr).toMatch(/20 x 20 x 20 uint8, spacing 1 x 1 x 1.5/);
  expect(pngSize(join(dir, "current.png"))).toEqual([96, 40]);
  expect(pngSize(join(dir, "paper.png"))).toEqual([96, 40]);
});

test("renders a shipped data set by id", async () => {
  const dir = mkdtempSync(join(tmpdir(), "vv-render-"));
  const params = defaultRenderParams({ dataset: { id: "foot" }, valueRange: [0, 255] });
  writeFileSync(join(dir, "foot.json"), JSON.stringify(params));
  await cli([
    "--dataset",
    "foot",
    "--params",
    join(dir, "foot.json"),
    "--out",
    join(dir, "foot.png"),
    "--width",
    "32",
    "--height",
    "32",
  ]);
  expect(pngSize(join(dir, "foot.png"))).toEqual([32, 32]);
});

test("a bad call says what is wrong and exits 2", async () => {
  const failure = (await cli(["--params", "x.json", "--mode", "mip", "--out", "x.png"]).catch((e: unknown) => e)) as {
    code: number;
    stderr: string;
  };
  expect(failure.code).toBe(2);
  expect(failure.stderr).toMatch(/--mode must be dvr, ir or both, not "mip"/);
  expect(failure.stderr).toMatch(/usage: npm run render/);
});
