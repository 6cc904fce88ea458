// One answer as the grading page shows it (`gradingAnswer`), and what a rubric criterion checks in a parameter answer, as the grading page shows it beside the criterion's points:
// each value of the submitted RenderParams the criterion looks at, with what full points need ("ambient 0.05-0.35:
// submitted 0.21"). Measured with the grader's own functions (grading/criteria.ts), so the value shown is the one
// the grader scored; every rubric kind of packages/quiz-schema/src/quiz/rubric.ts is covered (answer-view.test.ts).
import {
  chosenVariantId,
  questionForAttempt,
  taskMode,
  type CheckedValue,
  type GradingAnswer,
  type RenderParams,
  type RubricCriterion,
  type RubricParameter,
} from "@volumevisual/quiz-schema";
import { axisAngleDeg, cameraDistanceInRadii, evaluateTransfer } from "@volumevisual/renderer/core";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { ciede2000, hexToLab, srgbToLab } from "../grading/ciede2000.ts";
import { opacityStatistic, parameterValue } from "../grading/criteria.ts";
import { notFound } from "../http/errors.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { storedAnswerValue } from "../quiz/answers-read.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { scoresOf } from "../quiz/score-views.ts";
import { gradingSalt, gradingStudent, hidesNames, isReviewed, placementAttempt } from "./queue.ts";

/** A number as the page shows it: at most three decimals, no trailing zeros. */
export const num = (x: number) => String(Math.round(x * 1000) / 1000);
const pct = (x: number) => `${Math.round(x * 1000) / 10}%`;

/** "0.05-0.35", "at least 2", "at most 0.4". */
export function bounds(min: number | undefined, max: number | undefined, f: (x: number) => string = num): string {
  if (min !== undefined && max !== undefined) return `${f(min)}-${f(max)}`;
  if (min !== undefined) return `at least ${f(min)}`;
  return `at most ${f(max!)}`;
}

/** A rubric parameter in the control panel's words, lower case ("ambient", "sampling rate", "x kept width"). */
export function parameterWords(name: RubricParameter): string {
  const [group, field, part] = name.split(".") as [string, string | undefined, string | undefined];
  if (group === "samplingRate") return "sampling rate";
  if (group === "isovalue") return "isovalue";
  if (group === "lighting") return field === "contrast" ? "lighting contrast" : `${field}`;
  if (group === "view") return field === "translateX" ? "horizontal shift" : "vertical shift";
  if (part === "width") return `${field} kept width`;
  return `${field} cutting plane ${part}`;
}

const hex2 = (v: number) =>
  Math.round(Math.min(1, Math.max(0, v)) * 255)
    .toString(16)
    .padStart(2, "0");

/**
 * The answer's values that `c` checks. `similarity` is the grader's measured similarity in the criterion's mode
 * (image criteria), unknown when the grader has not rendered that mode.
 */
export function checkedValues(
  c: RubricCriterion,
  p: RenderParams,
  similarity?: (mode: "dvr" | "ir") => number | null | undefined,
): CheckedValue[] {
  switch (c.kind) {
    case "parameter-range":
      return [
        {
          name: parameterWords(c.parameter),
          expected: bounds(c.min, c.max),
          submitted: num(parameterValue(p, c.parameter)),
        },
      ];
    case "cutting-box": {
      const axes = ["x", "y", "z"] as const;
      const rows: CheckedValue[] = axes.map((a) => ({
        name: `${a} kept`,
        expected: `${c.mode === "enclose" ? "contains" : "excludes"} ${num(c.box[a][0])}-${num(c.box[a][1])}`,
        submitted: `${num(p.cutting[a][0])}-${num(p.cutting[a][1])}`,
      }));
      if (c.maxKeptFraction !== undefined) {
        const fraction = axes.reduce((f, a) => f * (p.cutting[a][1] - p.cutting[a][0]), 1);
        rows.push({ name: "volume kept", expected: `at most ${pct(c.maxKeptFraction)}`, submitted: pct(fraction) });
      }
      return rows;
    }
    case "tf-color": {
      const [r, g, b] = evaluateTransfer(p.transferFunction, c.value);
      const dE = ciede2000(srgbToLab([r, g, b]), hexToLab(c.target));
      const zero = c.zeroCreditDeltaE ?? c.fullCreditDeltaE;
      return [
        {
          name: `color at ${num(c.value)}`,
          expected: `ΔE ${num(c.fullCreditDeltaE)} or less from ${c.target}${zero > c.fullCreditDeltaE ? ` (none from ΔE ${num(zero)})` : ""}`,
          submitted: `#${hex2(r)}${hex2(g)}${hex2(b)}, ΔE ${Math.round(dE * 10) / 10}`,
        },
      ];
    }
    case "tf-opacity": {
      const words = { max: "highest", min: "lowest", mean: "average" }[c.statistic];
      return [
        {
          name: `${words} opacity over ${num(c.from)}-${num(c.to)}`,
          expected: bounds(c.min, c.max),
          submitted: num(opacityStatistic(p, c.from, c.to, c.statistic)),
        },
      ];
    }
    case "view-range":
      return c.measure === "scale"
        ? [{ name: "view scale", expected: bounds(c.min, c.max), submitted: num(p.view.scale) }]
        : [
            {
              name: "camera distance (radii)",
              expected: bounds(c.min, c.max),
              submitted: num(cameraDistanceInRadii(p.view)),
            },
          ];
    case "view-direction": {
      return [
        {
          name: `${c.volumeAxis} axis from ${c.screen}`,
          expected: `at most ${num(c.maxAngleDeg)}°`,
          submitted: `${Math.round(axisAngleDeg(p.view.rotation, c.volumeAxis, c.screen))}°`,
        },
      ];
    }
    case "lighting-on": {
      const rows: CheckedValue[] = [{ name: "lighting", expected: "on", submitted: p.lighting.enabled ? "on" : "off" }];
      if (c.minDiffuse !== undefined)
        rows.push({ name: "diffuse", expected: `at least ${num(c.minDiffuse)}`, submitted: num(p.lighting.diffuse) });
      return rows;
    }
    case "image-ssim": {
      const s = similarity?.(c.mode);
      return [
        {
          name: `similarity (${c.mode.toUpperCase()})`,
          expected: `full from ${num(c.fullCreditAt)}, none at ${num(c.zeroCreditAt)}`,
          submitted: s === null || s === undefined ? "not measured yet" : s.toFixed(2),
        },
      ];
    }
    case "manual":
      // A person judges it from the rendering itself; no single value stands for it.
      return [];
  }
}

/** One answer of the queue, for staff: the student (alias only where names are hidden), answer, score and checks. */
export async function gradingAnswer(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  attemptId: string,
  questionId: string,
): Promise<GradingAnswer> {
  const a = await placementAttempt(db, placement, attemptId);
  const { questions } = await quizVersion(db, a.quizVersionId);
  const asked = questions.get(questionId);
  if (!asked) throw notFound(`This quiz has no question "${questionId}".`);
  // Staff see the variant the student got: its prompt, reference and rubric, and which one it is.
  const q = questionForAttempt(asked, a.seed);
  const [salt, row, scores, stored] = await Promise.all([
    gradingSalt(db, placement.id),
    db.answer.findUnique({ where: { attemptId_questionId: { attemptId, questionId } } }),
    scoresOf(db, attemptId),
    db.questionScore.findUnique({
      where: { attemptId_questionId: { attemptId, questionId } },
      select: { adjustment: true, reviewedById: true, source: true },
    }),
  ]);
  const score = scores.find((s) => s.questionId === questionId) ?? null;
  const value = row ? storedAnswerValue(row) : null;
  const params = value?.kind === "parameter-task" ? value.params : null;
  const images = score?.images ?? null;
  const similarity = (mode: "dvr" | "ir") => (images?.mode === mode ? images.similarity : undefined);
  return {
    attemptId: a.id,
    attemptNumber: a.number,
    student: gradingStudent(salt, a.userId, a.user.displayName, hidesNames(auth, placement)),
    submittedAt: a.submittedAt?.toISOString() ?? null,
    question: q,
    variantId: chosenVariantId(asked, a.seed),
    answer: row && value ? { version: row.version, savedAt: row.savedAt.toISOString(), value } : null,
    score,
    adjustment: stored?.adjustment ?? 0,
    reviewed: isReviewed(stored ?? null),
    mode: q.kind === "parameter-task" ? taskMode(q) : "dvr",
    checks:
      q.kind === "parameter-task" && params
        ? q.rubric.criteria.map((c) => ({ id: c.id, values: checkedValues(c, params, similarity) }))
        : [],
  };
}
