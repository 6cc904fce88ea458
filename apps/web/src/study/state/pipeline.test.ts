import { describe, expect, it } from "vitest";
import { PIPELINE_STEPS, pipelineFocus, type ControlId } from "./pipeline.ts";

const CONTROLS: ControlId[] = [
  "dataset",
  "variable",
  "transfer-function",
  "color",
  "cutting",
  "lighting-enabled",
  "lighting",
  "view",
  "projection",
  "axes",
  "sampling-rate",
  "isovalue",
  "view-mode",
];

describe("pipeline focus", () => {
  it("gives the paper's steps in order", () => {
    expect(PIPELINE_STEPS.dvr.map((s) => s.label)).toEqual([
      "Data",
      "Transfer function",
      "Sampling",
      "Compositing",
      "Image",
    ]);
    expect(PIPELINE_STEPS.ir.map((s) => s.label)).toEqual(["Data", "Marching cubes", "Shading", "Image"]);
  });

  it("puts each control in a step of the technique it changes, with a one-line explanation", () => {
    for (const control of CONTROLS) {
      const focus = pipelineFocus(control);
      expect(focus.dvr ?? focus.ir, control).not.toBeNull();
      for (const technique of ["dvr", "ir"] as const) {
        const f = focus[technique];
        if (!f) continue;
        const steps = (PIPELINE_STEPS[technique] as readonly { id: string }[]).map((s) => s.id);
        expect(steps, `${control} ${technique}`).toContain(f.step);
        expect(f.explanation).not.toMatch(/\n/);
        expect(f.explanation.length).toBeLessThan(120);
      }
    }
  });

  it("matches what each control really changes", () => {
    expect(pipelineFocus("sampling-rate")).toMatchObject({ dvr: { step: "sampling" }, ir: null });
    expect(pipelineFocus("isovalue")).toMatchObject({ dvr: null, ir: { step: "marching-cubes" } });
    expect(pipelineFocus("transfer-function")).toMatchObject({ dvr: { step: "transfer" }, ir: { step: "shading" } });
    expect(pipelineFocus("dataset")).toMatchObject({ dvr: { step: "data" }, ir: { step: "data" } });
    expect(pipelineFocus("lighting")).toMatchObject({ dvr: { step: "compositing" }, ir: { step: "shading" } });
  });

  it("describes the view mode the user switched to, superimposed and back to side by side", () => {
    expect(pipelineFocus("view-mode", "superimposed").dvr?.explanation).toMatch(/^Superimposed: /);
    const back = pipelineFocus("view-mode", "side-by-side");
    expect(back.dvr).toEqual({
      step: "compositing",
      explanation: "Side by side: rays blend the whole volume; no isosurface stops them.",
    });
    expect(back.ir).toBeNull();
  });

  it("shows the isovalue reaching the DVR when the surface is superimposed", () => {
    expect(pipelineFocus("isovalue", "superimposed").dvr).toMatchObject({ step: "compositing" });
  });
});
