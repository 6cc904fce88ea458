// The value a `parameter-range` criterion compares, read from RenderParams: one definition for the grader
// (apps/api grading/criteria.ts) and for the rubric editor's pickers (apps/web authoring/rubric/), so that what
// the editor proposes is what the grader checks.
import type { RenderParams } from "../render-params.ts";
import type { RubricParameter } from "./rubric.ts";

/** `cutting.<axis>.width` is max - min. */
export function parameterValue(p: RenderParams, name: RubricParameter): number {
  const [group, field, part] = name.split(".") as [string, string | undefined, string | undefined];
  if (group === "samplingRate") return p.samplingRate;
  if (group === "isovalue") return p.isovalue;
  if (group === "lighting") return p.lighting[field as "ambient" | "diffuse" | "specular" | "shininess" | "contrast"];
  if (group === "view") return p.view[field as "translateX" | "translateY"];
  const [min, max] = p.cutting[field as "x" | "y" | "z"];
  return part === "min" ? min : part === "max" ? max : max - min;
}
