// The shipped catalogue: valid, complete, honest about stand-ins, and every file reads back to what its entry
// records, bit-exact with the published originals where those are known.
import { createHash } from "node:crypto";
import { readFile } from "node:fs/promises";
import { resolve } from "node:path";
import { datasetRenderParams, RenderParamsSchema } from "@volumevisual/quiz-schema";
import { importVolumeFile } from "@volumevisual/volume/node";
import { beforeAll, describe, expect, it } from "vitest";
import { loadCatalogue, type Catalogue } from "./catalogue.ts";
import { PAPER_QUIZ, PAPER_STUDY } from "./paper-table.ts";
import { cataloguePaths, datasetsRoot } from "./paths.ts";
import { renderReadme } from "./readme.ts";

// sha512 of the voxels as Open SciVis Datasets publishes them (klacansky.com/open-scivis-datasets/<id>/<id>.json).
const PUBLISHED_SHA512: Record<string, string> = {
  bonsai:
    "b34156a0ffc80ffaf84d069f3d05a40fdd999a35f05492829a2b0c13403a3147e73712b1d10c2cc34da66a59540a1632dae6adc96f3ebf3efa5d4d6c10598997",
  aneurism:
    "31f1232cbf75b0182f172375e46cc57fe013c0edaae292f2358e2477052ca974faae92efd803a2d229172b851b5ddaa461129872b89bd6ce45d43bfe595eed43",
  engine:
    "f17228483b1b5edb90146eac90ba979531629a2880d9e7a0493a98290da8af6ac2cf80f2c567a3d08695dc7dd854916c861dad8856b2d5721501954e913de13f",
  tooth:
    "5ee3d77ae951e129d29062a4fd4d8730fd8670bdaf4d01ddf907848072180cbfea8ab897880147d2a79dc7f1d1806a34b32853074eca88f6758e01382469f9f6",
  neghip:
    "d00f95d1f4cb1da2f3260a722059527ace73514cd57e1c31b6724d18468fd81002f5da704a0c3c7ccf06a329a975dede38cfacf13387dea9ffd8d7542cae62d0",
};

let catalogue: Catalogue;
beforeAll(async () => {
  catalogue = await loadCatalogue(cataloguePaths());
});

describe("the shipped catalogue", () => {
  it("has at least 20 data sets, split into study and quiz sets as the paper does", () => {
    const ds = catalogue.manifest.datasets;
    expect(ds.length).toBeGreaterThanOrEqual(20);
    const quiz = ds.filter((d) => d.set === "quiz").map((d) => d.id);
    expect(quiz).toEqual(expect.arrayContaining(["bonsai", "lobster", "foot", "tornado", "combustion-oh", "mri-head"]));
    expect(ds.filter((d) => d.set === "study").length).toBeGreaterThan(quiz.length);
    expect(ds.find((d) => d.id === "climate")?.variables.map((v) => v.id)).toEqual(["salt", "temp"]);
    expect(ds.find((d) => d.id === "mri-brain-stroke")?.variables.map((v) => v.id)).toEqual(["t1", "t2", "flair"]);
  });

  it("covers the paper's data sets that exist as the same data or a stand-in, in the paper's set, named honestly", () => {
    const related = catalogue.manifest.datasets.filter((d) => d.paper);
    for (const d of related) {
      for (const name of d.paper!.for) {
        expect([...PAPER_STUDY, ...PAPER_QUIZ]).toContain(name);
        // A stand-in never carries the paper's name.
        if (d.paper!.kind === "stand-in") expect(d.title.toLowerCase()).not.toBe(name.toLowerCase());
      }
      // Quiz data stays out of the study set (students meet it first in a quiz).
      if (d.paper!.for.every((n) => PAPER_QUIZ.includes(n))) expect(d.set).toBe("quiz");
    }
    const covered = new Set(related.flatMap((d) => d.paper!.for));
    for (const name of [
      "Argon Bubble",
      "Buckyball",
      "Climate (SALT)",
      "Climate (TEMP)",
      "Frog",
      "Skull",
      "Visible Woman",
      "Bonsai",
      "Combustion (OH)",
      "Foot",
      "Lobster",
      "Tornado",
      "UNC Brain",
    ])
      expect(covered).toContain(name);
  });

  it("credits every data set in datasets/README.md, which is up to date with the entries", async () => {
    const readme = await readFile(resolve(datasetsRoot, "README.md"), "utf8");
    expect(readme, "run `npm run datasets -- readme`").toBe(renderReadme(catalogue));
    for (const d of catalogue.manifest.datasets) {
      expect(readme).toContain(`\`${d.id}\``);
      expect(readme).toContain(d.credit.acknowledgement);
      expect(readme).toContain(d.credit.license);
    }
  });

  it("gives every data set and variable defaults that are valid RenderParams", () => {
    for (const d of catalogue.manifest.datasets) {
      for (const v of d.variables) {
        const params = datasetRenderParams(d, v.id);
        expect(RenderParamsSchema.safeParse(params).success).toBe(true);
        expect(params.isovalue).toBeGreaterThanOrEqual(v.range[0]);
        expect(params.isovalue).toBeLessThanOrEqual(v.range[1]);
      }
    }
  });

  it(
    "ships files that hash to their entries and read back with the recorded grid, type and range",
    { timeout: 120_000 },
    async () => {
      for (const d of catalogue.manifest.datasets) {
        for (const v of d.variables) {
          const path = catalogue.fileOf(v);
          const bytes = await readFile(path);
          expect(createHash("sha256").update(bytes).digest("hex"), v.file).toBe(v.fileSha256);
          const volume = await importVolumeFile(path);
          expect([d.id, ...volume.dims]).toEqual([d.id, ...d.dims]);
          expect(volume.type).toBe(v.type);
          expect(volume.range).toEqual(v.range);
          for (let k = 0; k < 3; k++) expect(volume.spacing[k]).toBeCloseTo(d.spacing[k]!, 5);
          const published = PUBLISHED_SHA512[d.id];
          if (published) {
            const voxels = new Uint8Array(volume.data.buffer, volume.data.byteOffset, volume.data.byteLength);
            expect(createHash("sha512").update(voxels).digest("hex"), `${d.id} voxels`).toBe(published);
          }
        }
      }
    },
  );
});
