// One attempt: read or resume it, save answers, submit; and for staff, the full review, scoring and release.
import {
  chosenVariantId,
  AttemptSummarySchema,
  AttemptViewSchema,
  QuestionIdSchema,
  QuestionScoreSchema,
  ReleaseReplySchema,
  SaveAnswerRequestSchema,
  SavedAnswerSchema,
  ScoreInputSchema,
  StaffAttemptViewSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { releaseAttempts } from "../dashboard/release.ts";
import { defineRoute } from "../http/api-route.ts";
import { isStaff } from "../quiz/access.ts";
import { answerRecord } from "../quiz/answers-read.ts";
import { quizForAttempt } from "../quiz/attempt-questions.ts";
import { attemptSummary, attemptView, readAttemptFor } from "../quiz/attempts.ts";
import { scoreQuestion } from "../quiz/grading.ts";
import { questionCounts } from "../quiz/placements.ts";
import { scoresOf } from "../quiz/score-views.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { saveAnswer } from "../quiz/save-answer.ts";
import { submitAttempt, submitReasonFor } from "../quiz/submit.ts";
import { conflict } from "../http/errors.ts";
import "./api-schemas.ts";

const ALL = ["student", "ta", "instructor"] as const;
const STAFF = ["ta", "instructor"] as const;
const Attempt = z.object({ attemptId: z.uuid() });
const AttemptQuestion = z.object({ attemptId: z.uuid(), questionId: QuestionIdSchema });

export function attemptRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId",
    tag: "attempts",
    summary: "An attempt as its student sees it: questions without keys, saved answers, results once released",
    description: "Resumes on any device. Staff of the course may read it too (they see what the student sees).",
    access: ALL,
    params: Attempt,
    responses: { 200: AttemptViewSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const a = await readAttemptFor(db(), auth, params.attemptId);
      return { status: 200 as const, body: await attemptView(db(), a, isStaff(auth)) };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/attempts/:attemptId/answers/:questionId",
    tag: "attempts",
    summary: "Save an answer (idempotent, versioned)",
    description:
      "`version` is a per-question counter the client increments on every change. A higher version replaces the " +
      "stored answer; the same version and answer again is a success (a retry); a lower version, or the same " +
      "version with another answer, is 409 stale_version / version_conflict. 409 attempt_closed once submitted " +
      "or past the deadline.",
    access: ["student"],
    params: AttemptQuestion,
    body: SaveAnswerRequestSchema,
    responses: { 200: SavedAnswerSchema },
    errors: [404, 409],
    handler: async ({ auth, params, body }) => ({
      status: 200 as const,
      body: await saveAnswer(db(), auth, params.attemptId, params.questionId, body),
    }),
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/attempts/:attemptId/submit",
    tag: "attempts",
    summary: "Submit the attempt (idempotent); staff may close a student's attempt",
    access: ALL,
    params: Attempt,
    responses: { 200: AttemptSummarySchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const a = await readAttemptFor(db(), auth, params.attemptId);
      if (a.status === "in_progress")
        await submitAttempt(db(), a.id, submitReasonFor(isStaff(auth), a.deadlineAt, new Date()));
      return { status: 200 as const, body: attemptSummary(await readAttemptFor(db(), auth, a.id), isStaff(auth)) };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId/review",
    tag: "grading",
    summary: "The attempt with the full quiz (keys, rubrics, reference parameters), answers and scores (staff only)",
    access: STAFF,
    params: Attempt,
    responses: { 200: StaffAttemptViewSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const a = await readAttemptFor(db(), auth, params.attemptId);
      const [{ quiz }, answers, scores, student, counts] = await Promise.all([
        quizVersion(db(), a.quizVersionId),
        db().answer.findMany({ where: { attemptId: a.id }, orderBy: { questionId: "asc" } }),
        scoresOf(db(), a.id),
        db().user.findUniqueOrThrow({ where: { id: a.userId }, select: { id: true, displayName: true } }),
        questionCounts(db(), [a.id]),
      ]);
      const variants: Record<string, string> = {};
      for (const q of quiz.questions) {
        const id = chosenVariantId(q, a.seed);
        if (id !== null) variants[q.id] = id;
      }
      return {
        status: 200 as const,
        body: {
          attempt: { ...attemptSummary(a, true), student, questions: counts(a.id) },
          quiz: quizForAttempt(quiz, a.seed),
          variants,
          answers: answers.map(answerRecord),
          scores,
        },
      };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/attempts/:attemptId/scores/:questionId",
    tag: "grading",
    summary: "Score a question of a submitted attempt by hand (overrides the automatic grader)",
    access: STAFF,
    params: AttemptQuestion,
    body: ScoreInputSchema,
    responses: { 200: QuestionScoreSchema },
    errors: [404, 409],
    handler: async ({ auth, params, body }) => {
      const a = await readAttemptFor(db(), auth, params.attemptId);
      if (a.status !== "submitted") throw conflict("Only submitted attempts can be scored.", "not_submitted");
      return { status: 200 as const, body: await scoreQuestion(db(), auth, a.id, params.questionId, body) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/attempts/:attemptId/release",
    tag: "grading",
    summary: "Release this attempt's scores to its student (and to the LMS)",
    access: STAFF,
    params: Attempt,
    description: "Instructors; TAs where the course lets them (403 `release_not_allowed` otherwise).",
    responses: { 200: ReleaseReplySchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const a = await readAttemptFor(db(), auth, params.attemptId);
      return { status: 200 as const, body: await releaseAttempts(db(), ctx.log, auth, a.resourceLinkId, [a.id]) };
    },
  });
  return router;
}
