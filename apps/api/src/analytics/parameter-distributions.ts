// The students' settings of a parameter task against the reference, for the statistics page's "which parameter do
// students get wrong" plots (ParameterDistributionSchema in packages/quiz-schema/src/api/statistics.ts). Values are
// read the way the grader reads them (grading/criteria.ts), so a swatch or a point is what the rubric judged.
import {
  ANSWER_SCHEMA_VERSION,
  migrateAnswerValue,
  RENDER_PARAMS_VERSION,
  type Box,
  type ParameterDistribution,
  type ParameterTask,
  type RenderParams,
  type RubricParameter,
} from "@volumevisual/quiz-schema";
import { parameterName, parameterValue, tfColorAt } from "../grading/criteria.ts";

/**
 * A counted answer as stored: either the Answer row's `{ value, schemaVersion }` (read through the one migration
 * path, quiz-schema migrate.ts), or the value JSON alone, taken to be of the current ANSWER_SCHEMA_VERSION.
 */
export type StoredAnswerInput = unknown;

/**
 * One entry per thing the task measures: the isovalue when the panel shows an isosurface (IR or switch), each
 * parameter a `parameter-range` criterion constrains (its accepted range from the first such criterion), each
 * `cutting-box` criterion, each `tf-color` criterion. Unreadable answers and answers that are not parameter
 * answers are skipped, so `values` may be shorter than `answers`.
 */
export function parameterDistributions(question: ParameterTask, answers: StoredAnswerInput[]): ParameterDistribution[] {
  const params = answers.map(readParams).filter((p): p is RenderParams => p !== null);
  const reference = question.reference;
  const out: ParameterDistribution[] = [];
  const ranges = new Map<RubricParameter, { min: number | null; max: number | null }>();
  for (const c of question.rubric.criteria)
    if (c.kind === "parameter-range" && !ranges.has(c.parameter))
      ranges.set(c.parameter, { min: c.min ?? null, max: c.max ?? null });

  const numberEntry = (parameter: RubricParameter): ParameterDistribution => ({
    kind: "number",
    parameter,
    label: labelOf(parameter),
    reference: parameterValue(reference, parameter),
    accepted: ranges.get(parameter) ?? null,
    values: params.map((p) => parameterValue(p, parameter)),
  });

  const showsIsosurface = question.scene.panel !== "dvr";
  if (showsIsosurface || ranges.has("isovalue")) out.push(numberEntry("isovalue"));
  for (const parameter of ranges.keys()) if (parameter !== "isovalue") out.push(numberEntry(parameter));

  for (const c of question.rubric.criteria) {
    if (c.kind === "cutting-box")
      out.push({
        kind: "cutting-box",
        criterionId: c.id,
        label: c.label,
        reference: keptBox(reference),
        target: { box: c.box, mode: c.mode },
        values: params.map(keptBox),
      });
    else if (c.kind === "tf-color")
      out.push({
        kind: "tf-color",
        criterionId: c.id,
        label: c.label,
        value: c.value,
        target: c.target,
        reference: colorAt(reference, c.value),
        values: params.map((p) => colorAt(p, c.value)),
      });
  }
  return out;
}

function readParams(answer: StoredAnswerInput): RenderParams | null {
  // Statistics pass answers already read (quiz/answers-read.ts), once per group: parsing them again costs about
  // 0.3 ms each, seconds for a large class, so a value in the parsed form is taken as it is.
  if (isParsedAnswer(answer)) return answer.params;
  const row = isStoredRow(answer) ? answer : { value: answer, schemaVersion: ANSWER_SCHEMA_VERSION };
  try {
    const value = migrateAnswerValue(row.value, row.schemaVersion);
    return value.kind === "parameter-task" ? value.params : null;
  } catch {
    return null;
  }
}

function isStoredRow(a: unknown): a is { value: unknown; schemaVersion: number } {
  return (
    typeof a === "object" &&
    a !== null &&
    !("kind" in a) &&
    "value" in a &&
    "schemaVersion" in a &&
    typeof a.schemaVersion === "number"
  );
}

/**
 * A parameter answer in the form RenderParamsSchema gives (the fields read here present, nodes sorted, colors in
 * lower case); anything else goes through the migration path.
 */
function isParsedAnswer(a: unknown): a is { kind: "parameter-task"; params: RenderParams } {
  if (typeof a !== "object" || a === null || !("kind" in a) || a.kind !== "parameter-task" || !("params" in a))
    return false;
  const p = a.params as Partial<Record<keyof RenderParams, unknown>> | null;
  if (typeof p !== "object" || p === null || p.schemaVersion !== RENDER_PARAMS_VERSION) return false;
  const tf = p.transferFunction as { colorNodes?: unknown; opacityNodes?: unknown } | undefined;
  const cutting = p.cutting as Record<string, unknown> | undefined;
  const lighting = p.lighting as Record<string, unknown> | undefined;
  const view = p.view as Record<string, unknown> | undefined;
  const span = (s: unknown) =>
    Array.isArray(s) && s.length === 2 && typeof s[0] === "number" && typeof s[1] === "number" && s[0] <= s[1];
  return (
    typeof p.isovalue === "number" &&
    typeof p.samplingRate === "number" &&
    sortedNodes(tf?.colorNodes, (n) => typeof n["color"] === "string" && /^#[0-9a-f]{6}$/.test(n["color"])) &&
    sortedNodes(tf?.opacityNodes, (n) => typeof n["opacity"] === "number") &&
    cutting !== undefined &&
    span(cutting["x"]) &&
    span(cutting["y"]) &&
    span(cutting["z"]) &&
    lighting !== undefined &&
    ["ambient", "diffuse", "specular", "shininess", "contrast"].every((k) => typeof lighting[k] === "number") &&
    view !== undefined &&
    typeof view["translateX"] === "number" &&
    typeof view["translateY"] === "number"
  );
}

function sortedNodes(nodes: unknown, ok: (n: Record<string, unknown>) => boolean): boolean {
  if (!Array.isArray(nodes) || nodes.length === 0) return false;
  let last = -Infinity;
  for (const n of nodes as unknown[]) {
    if (typeof n !== "object" || n === null) return false;
    const node = n as Record<string, unknown>;
    if (typeof node["value"] !== "number" || node["value"] < last || !ok(node)) return false;
    last = node["value"];
  }
  return true;
}

/** "The lower X cutting plane" -> "Lower X cutting plane": the control panel's words, as a column label. */
function labelOf(parameter: RubricParameter): string {
  const words = parameterName(parameter).replace(/^The /, "");
  return words.charAt(0).toUpperCase() + words.slice(1);
}

const keptBox = (p: RenderParams): Box => ({ x: [...p.cutting.x], y: [...p.cutting.y], z: [...p.cutting.z] });

/** #rrggbb of the transfer function's color at `value`, each channel rounded to the nearest of 0-255. */
function colorAt(p: RenderParams, value: number): string {
  return `#${tfColorAt(p, value)
    .map((c) =>
      Math.round(Math.min(1, Math.max(0, c)) * 255)
        .toString(16)
        .padStart(2, "0"),
    )
    .join("")}`;
}
