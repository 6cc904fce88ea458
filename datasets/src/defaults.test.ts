// The study set opens looking like a picture someone chose (docs/defaults-gallery.md shows them all): a volume whose
// data fills its grid stays inside the panel, the engine's sharp metal surfaces are jittered rather than ringed, and
// the chest CT shows its ribcage clearly instead of a brown haze of soft tissue.
import { datasetRenderParams, type DatasetEntry, type View } from "@volumevisual/quiz-schema";
import { boxFitsViewport, projectedBoxBounds, volumeBox } from "@volumevisual/renderer/core";
import { beforeAll, describe, expect, it } from "vitest";
import { loadCatalogue, type Catalogue } from "./catalogue.ts";
import { cataloguePaths } from "./paths.ts";

/** Simulations and test signals with data (not air) up to every face of the grid: their whole box is the picture. */
const FILLS_ITS_GRID = ["climate", "blunt-fin", "marschner-lobb", "miranda", "richtmyer-meshkov"];
/** The preview's panel (square: a wider or taller panel only has more room along its longer side). */
const PANEL = { width: 256, height: 256 };

let catalogue: Catalogue;
beforeAll(async () => {
  catalogue = await loadCatalogue(cataloguePaths());
});
const entry = (id: string): DatasetEntry => {
  const e = catalogue.get(id);
  if (!e) throw new Error(`no ${id} in the catalogue`);
  return e;
};

function opacityAt(e: DatasetEntry, t: number): number {
  const nodes = e.defaults.transferFunction.opacityNodes;
  for (let i = 1; i < nodes.length; i++) {
    const a = nodes[i - 1]!;
    const b = nodes[i]!;
    if (t <= b.value) return a.opacity + ((t - a.value) / (b.value - a.value || 1)) * (b.opacity - a.opacity);
  }
  return nodes.at(-1)!.opacity;
}

describe("the study set's defaults", () => {
  it.each(FILLS_ITS_GRID)("%s: the default view keeps the whole box inside the panel", (id) => {
    const e = entry(id);
    expect(e.set).toBe("study");
    const box = volumeBox(e.dims, e.spacing);
    for (const v of e.variables) {
      const view: View = datasetRenderParams(e, v.id).view;
      const b = projectedBoxBounds(view, box, PANEL);
      expect(boxFitsViewport(view, box, PANEL, 0.02), `${id}/${v.id}: box at ${JSON.stringify(b)}`).toBe(true);
    }
  });

  it("catches a view that runs off the panel (climate as it shipped before, at scale 1.63)", () => {
    const e = entry("climate");
    const box = volumeBox(e.dims, e.spacing);
    const old: View = { ...e.defaults.view, rotation: [-0.219915, 0.0212417, 0.372943, 0.901166], scale: 1.63109 };
    expect(boxFitsViewport(old, box, PANEL, 0)).toBe(false);
    const b = projectedBoxBounds(old, box, PANEL);
    expect(b.left).toBeLessThan(0);
  });

  it("jitters the engine's rays (its metal surfaces ring at a sampling rate of 1 otherwise)", () => {
    expect(entry("engine").defaults.jitter).toBe(true);
    expect(entry("engine").defaults.samplingRate).toBe(1);
    // Jitter is for the interactive views only: it is no render parameter, so grading never sees it.
    expect(Object.keys(datasetRenderParams(entry("engine"), "value"))).not.toContain("jitter");
  });

  it("shows the chest CT's bones, not a haze: air and lungs clear, soft tissue faint, bone opaque", () => {
    const chest = entry("chest-ct");
    for (const t of [0, 0.05, 0.1, 0.15]) expect(opacityAt(chest, t), `air at ${t}`).toBe(0);
    for (const t of [0.25, 0.35, 0.45, 0.5])
      expect(opacityAt(chest, t), `soft tissue at ${t}`).toBeLessThanOrEqual(0.01);
    for (const t of [0.6, 0.7, 0.85, 1]) expect(opacityAt(chest, t), `bone at ${t}`).toBeGreaterThanOrEqual(0.5);
  });
});
