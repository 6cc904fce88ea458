// Placing a quiz in a course from the web app: what the LTI deep-linking picker does (routes/lti-content.ts), for
// a course that has no LMS to deep link from. The placement is a resource link like any other; its id is ours
// ("app-<uuid>"), so it can never collide with the opaque ids an LMS sends, and the course is the session's.
import { randomUUID } from "node:crypto";
import type { NewPlacement, PlaceableQuiz } from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Config } from "../config.ts";
import type { Db } from "../db/client.ts";
import { conflict, notFound, unprocessable } from "../http/errors.ts";
import { findContent, quizChoices, type QuizRefusal } from "../lti/content.ts";
import type { PlacementRow } from "./access.ts";

/** The prefix of the resource link ids of placements made in the web app. */
export const APP_PLACEMENT_PREFIX = "app-";

export async function placeableQuizzes(db: Db, courseId: string): Promise<PlaceableQuiz[]> {
  const choices = await quizChoices(db, courseId);
  const [own, placed] = await Promise.all([
    db.quiz.findMany({ where: { courseId, id: { in: choices.map((c) => c.id) } }, select: { id: true } }),
    db.resourceLink.groupBy({ by: ["quizId"], where: { courseId, kind: "quiz" }, _count: { _all: true } }),
  ]);
  const ownIds = new Set(own.map((q) => q.id));
  const counts = new Map(placed.map((p) => [p.quizId, p._count._all]));
  return choices.map((c) => ({
    ...c,
    origin: ownIds.has(c.id) ? ("course" as const) : ("shipped" as const),
    placements: counts.get(c.id) ?? 0,
  }));
}

export async function placeQuiz(
  db: Db,
  config: Pick<Config, "DATASETS_ROOT" | "DATA_DIR">,
  auth: Auth,
  input: NewPlacement,
  now = new Date(),
): Promise<PlacementRow> {
  const refusal: { reason?: QuizRefusal } = {};
  const content = await findContent(db, config, { quizId: input.quizId }, auth.courseId, refusal);
  // Another course's quiz is "not found", as everywhere: its id tells this course nothing.
  if (!content || content.kind !== "quiz") {
    if (refusal.reason === "unpublished")
      throw conflict("This quiz has no published version yet: publish it first, then place it.", "quiz_unpublished");
    throw notFound("No installed quiz has this id (it may have been archived).");
  }
  if (input.dueAt !== undefined && input.dueAt !== null && new Date(input.dueAt).getTime() <= now.getTime())
    throw unprocessable("The due date has passed: choose a later one, or none.", "due_date_past");
  const settings = input.dueAt === undefined ? {} : { dueAt: input.dueAt };
  const row = await db.resourceLink.create({
    data: {
      courseId: auth.courseId,
      resourceLinkId: `${APP_PLACEMENT_PREFIX}${randomUUID()}`,
      kind: "quiz",
      title: input.title,
      quizId: content.quizId,
      settings,
    },
    select: { id: true, courseId: true, title: true, quizId: true, settings: true },
  });
  return { ...row, quizId: content.quizId };
}
