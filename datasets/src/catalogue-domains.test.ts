// The catalogue's domain field against what each entry's own credit and description say about where the data came
// from: an industrial scan, a simulation or a synthetic signal is never filed under Medical, and a medical entry is a
// scan. The evidence is the provenance text (who made it, what it shows), never the domain field itself, so a wrong
// domain cannot make its own test pass.
import { beforeAll, describe, expect, it } from "vitest";
import type { DatasetEntry } from "@volumevisual/quiz-schema";
import { loadCatalogue, type Catalogue } from "./catalogue.ts";
import { cataloguePaths } from "./paths.ts";

/** Words in a title or description that name a machine or object scanned for industry, not anatomy. */
const INDUSTRIAL_WORDS = /\b(industrial|engine|car part|teapot|machine|turbine|casting)\b/i;
/** Words that name computed data: simulations, generators and test signals. */
const COMPUTED_WORDS =
  /\b(simulation|simulated|synthetic|procedural|generator|test signal|regenerated|computed|CFD|gauss functions)\b/i;
/** Acknowledged makers whose volumes are industrial scans or simulations, never clinical or biological. */
const NON_MEDICAL_SOURCES =
  /\b(General Electric|Daimler|NASA|NOAA|Sandia|Lawrence Livermore|Roger A\. Crawfis|Marschner|C-SAFE|Miranda code)\b/i;
/** Words that say the data is a scan (the only way a volume can be medical). */
const SCAN_WORDS = /\b(CT|MRI|scan|scanned|segmentation|angiography|tomography|X-ray|Visible Human)\b/i;

const provenance = (d: DatasetEntry) =>
  [d.title, d.description, d.credit.acknowledgement, d.credit.source].join(" \u2022 ");

export function nonMedicalEvidence(d: DatasetEntry): string | undefined {
  const text = provenance(d);
  return (text.match(INDUSTRIAL_WORDS) ?? text.match(COMPUTED_WORDS) ?? text.match(NON_MEDICAL_SOURCES))?.[0];
}

let catalogue: Catalogue;
beforeAll(async () => {
  catalogue = await loadCatalogue(cataloguePaths());
});

describe("catalogue domains", () => {
  it("never files an industrial, simulated or synthetic source under Medical", () => {
    const wrong = catalogue.manifest.datasets
      .filter((d) => d.domain === "medical" && nonMedicalEvidence(d) !== undefined)
      .map((d) => `${d.id} ("${nonMedicalEvidence(d)}")`);
    expect(wrong).toEqual([]);
  });

  it("files only scans under Medical", () => {
    const unscanned = catalogue.manifest.datasets
      .filter((d) => d.domain === "medical" && !SCAN_WORDS.test(provenance(d)))
      .map((d) => d.id);
    expect(unscanned).toEqual([]);
  });

  it("recognises the industrial scans the catalogue ships from their provenance alone", () => {
    const byId = new Map(catalogue.manifest.datasets.map((d) => [d.id, d]));
    // The three industrial CTs: an engine block (General Electric), a car part (Daimler), the SIGGRAPH teapot.
    expect(nonMedicalEvidence(byId.get("engine")!)).toBe("Engine");
    expect(nonMedicalEvidence(byId.get("zeiss")!)).toBe("Car part");
    expect(nonMedicalEvidence(byId.get("boston-teapot")!)).toBe("Teapot");
    // A clinical scan carries no such evidence.
    expect(nonMedicalEvidence(byId.get("chest-ct")!)).toBeUndefined();
    expect(nonMedicalEvidence(byId.get("foot")!)).toBeUndefined();
  });
});
