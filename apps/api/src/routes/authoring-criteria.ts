// Live points for the rubric editor: what named settings (the reference, the starting state) earn on each criterion
// of a drafted parameter task, scored by the grader's own criterion code (grading/criteria.ts), so the editor shows
// exactly what the grader will give. Only criteria that need no image are scored: image similarity needs a render
// ("Test this question" does that) and a manual criterion needs a person. Nothing is rendered or stored here, and
// the draft need not be saved, so the route reads no course data; instructors only, since a draft's rubric is
// never for students or TAs.
import {
  CriterionScoresRequestSchema,
  CriterionScoresSchema,
  ParameterTaskSchema,
  QUIZ_SCHEMA_VERSION,
  QuizSchema,
  type CriterionScores,
  type DraftIssue,
  type ParameterTask,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import type { z } from "zod";
import type { AppContext } from "../context.ts";
import { checkCriterion } from "../grading/criteria.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";

if (!named.get(CriterionScoresSchema)) named.add(CriterionScoresSchema, { id: "CriterionScores" });

export const NEEDS_RENDERING = "needs a rendering: run Test this question";
export const JUDGED_BY_PERSON = "judged by a person";

const toIssues = (error: z.ZodError, drop = 0): DraftIssue[] =>
  error.issues.map((i) => ({
    path: i.path.slice(drop).filter((p): p is string | number => typeof p !== "symbol"),
    message: i.message,
  }));

/**
 * The rules QuizSchema states across a question's fields (the points sum, a label giving away a threshold, the
 * reference's data set), for a question that parses on its own: it is checked inside a one-question quiz and the
 * issues' paths are made relative to the question.
 */
function crossFieldIssues(question: unknown): DraftIssue[] {
  const quiz = { schemaVersion: QUIZ_SCHEMA_VERSION, id: "draft", title: "draft", questions: [question] };
  const parsed = QuizSchema.safeParse(quiz);
  return parsed.success ? [] : toIssues(parsed.error, 2);
}

export function criterionScores(q: ParameterTask, settings: Record<string, RenderParams>): CriterionScores["scores"] {
  return Object.fromEntries(
    Object.entries(settings).map(([name, params]) => [
      name,
      q.rubric.criteria.map((c) => {
        const row = { criterionId: c.id, maxPoints: c.points };
        if (c.kind === "image-ssim") return { ...row, points: null, detail: NEEDS_RENDERING };
        if (c.kind === "manual") return { ...row, points: null, detail: JUDGED_BY_PERSON };
        const check = checkCriterion(c, params);
        return { ...row, points: check.points, detail: check.comment };
      }),
    ]),
  );
}

export function authoringCriteriaRoutes(ctx: AppContext): Router {
  const router = Router();
  defineRoute(ctx, router, {
    method: "post",
    path: "/authoring/criterion-scores",
    tag: "authoring",
    summary: "What settings earn on each criterion of a drafted parameter task",
    description:
      "Scores each named setting on every criterion of the question's rubric that needs no image, with the grader's " +
      "own criterion code. `image-ssim` and `manual` criteria give null points. A question that does not parse as " +
      "a parameter task is answered 200 with its issues and no scores; rules across fields (the points sum, a " +
      "label that gives a threshold away) come back as issues beside the scores.",
    access: ["instructor"],
    body: CriterionScoresRequestSchema,
    responses: { 200: CriterionScoresSchema },
    errors: [400],
    handler: ({ body }) => {
      const parsed = ParameterTaskSchema.safeParse(body.question);
      if (!parsed.success) return { status: 200 as const, body: { scores: {}, issues: toIssues(parsed.error) } };
      return {
        status: 200 as const,
        body: { scores: criterionScores(parsed.data, body.settings), issues: crossFieldIssues(body.question) },
      };
    },
  });
  return router;
}
