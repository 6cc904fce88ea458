import { mkdtempSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { loadCatalogueEntry, loadCatalogueVolume } from "./catalogue.ts";

// A one-entry catalogue in a temporary folder: the shipped foot entry pointed at a 3 x 2 x 2 NRRD.
const root = mkdtempSync(join(tmpdir(), "vv-catalogue-"));
const foot = JSON.parse(readFileSync(new URL("../../../../datasets/catalogue/foot.json", import.meta.url), "utf8")) as {
  id: string;
  dims: number[];
  variables: { file: string; fileBytes: number; range: number[] }[];
};
const nrrd = Buffer.concat([
  Buffer.from("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3 2 2\nencoding: raw\n\n"),
  Buffer.from([0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 250]),
]);
mkdirSync(join(root, "catalogue"));
mkdirSync(join(root, "volumes", "tiny"), { recursive: true });
writeFileSync(join(root, "volumes", "tiny", "value.nrrd"), nrrd);
writeFileSync(
  join(root, "catalogue", "tiny.json"),
  JSON.stringify({
    ...foot,
    id: "tiny",
    dims: [3, 2, 2],
    variables: [{ ...foot.variables[0], file: "tiny/value.nrrd", fileBytes: nrrd.length, range: [0, 250] }],
  }),
);

describe("catalogue volumes for headless rendering", () => {
  it("reads the entry and its volume from the catalogue at the root it is given", async () => {
    expect((await loadCatalogueEntry(root, "tiny")).id).toBe("tiny");
    const volume = await loadCatalogueVolume(root, "tiny");
    expect(volume.dims).toEqual([3, 2, 2]);
    expect(Array.from(volume.data)).toEqual([0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 250]);
    expect(await loadCatalogueVolume(root, "tiny", "value")).toBe(volume);
  });

  it("says which data set or variable is missing", async () => {
    await expect(loadCatalogueVolume(root, "nope")).rejects.toMatchObject({ code: "unknown_dataset" });
    await expect(loadCatalogueVolume(root, "../etc")).rejects.toMatchObject({ code: "unknown_dataset" });
    await expect(loadCatalogueVolume(root, "tiny", "salt")).rejects.toThrow(/has no variable "salt" \(it has value\)/);
  });
});
