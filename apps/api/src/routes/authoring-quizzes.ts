// The course's own quizzes for instructors (apps/api/src/authoring/): the list beside the shipped quizzes, create
// or duplicate, the draft with its issues, saving it (409 over a newer save), rename, delete (archive when used),
// publish (422 invalid, 409 untested or unfair rubrics unless confirmed, 409 nothing changed) and the published
// versions. Every route is scoped to the session's course: another course's quiz is a 404.
import {
  CourseQuizDraftSchema,
  CourseQuizListSchema,
  CreatedQuizSchema,
  NewCourseQuizSchema,
  PublishedVersionSchema,
  PublishRequestSchema,
  QuizVersionContentSchema,
  QuizVersionListSchema,
  RenameCourseQuizSchema,
  SaveDraftSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import {
  courseQuizOr404,
  createCourseQuiz,
  deleteCourseQuiz,
  listCourseQuizzes,
  renameCourseQuiz,
} from "../authoring/course-quizzes.ts";
import { draftView, saveDraft } from "../authoring/draft.ts";
import { publishCourseQuiz } from "../authoring/publish.ts";
import { inBackground, prepareQuizVersionImages } from "../quiz/images/quiz-image-service.ts";
import { listVersions, versionContent } from "../authoring/versions.ts";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";

const INSTRUCTOR = ["instructor"] as const;
const QuizParams = z.object({ quizId: z.string().min(1).max(64) });
const VersionParams = QuizParams.extend({ number: z.coerce.number().int().positive().max(1_000_000) });

for (const [schema, id] of [
  [CourseQuizListSchema, "CourseQuizList"],
  [CourseQuizDraftSchema, "CourseQuizDraft"],
  [CreatedQuizSchema, "CreatedQuiz"],
  [PublishedVersionSchema, "PublishedVersion"],
  [QuizVersionListSchema, "QuizVersionList"],
  [QuizVersionContentSchema, "QuizVersionContent"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

export function authoringQuizRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();
  const quiz = "/authoring/quizzes/:quizId";

  defineRoute(ctx, router, {
    method: "get",
    path: "/authoring/quizzes",
    tag: "authoring",
    summary: "The course's own quizzes (not deleted) and the shipped ones to place or duplicate",
    access: INSTRUCTOR,
    responses: { 200: CourseQuizListSchema },
    handler: async ({ auth }) => ({ status: 200 as const, body: await listCourseQuizzes(db(), auth) }),
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/authoring/quizzes",
    tag: "authoring",
    summary: "Create a quiz in the course: empty (one starter question) or a copy",
    description:
      "`copyOf`: a shipped quiz (its current version), one of this course (its draft), or one of another course " +
      "where you also teach (its draft); anything else is 404.",
    access: INSTRUCTOR,
    body: NewCourseQuizSchema,
    responses: { 201: CreatedQuizSchema },
    errors: [400, 404],
    handler: async ({ auth, body }) => ({ status: 201 as const, body: await createCourseQuiz(db(), auth, body) }),
  });
  defineRoute(ctx, router, {
    method: "get",
    path: quiz,
    tag: "authoring",
    summary: "A course quiz's draft, with what keeps it from being published",
    access: INSTRUCTOR,
    params: QuizParams,
    responses: { 200: CourseQuizDraftSchema },
    errors: [404],
    handler: async ({ auth, params }) => ({
      status: 200 as const,
      body: await draftView(db(), await courseQuizOr404(db(), auth, params.quizId)),
    }),
  });
  defineRoute(ctx, router, {
    method: "put",
    path: `${quiz}/draft`,
    tag: "authoring",
    summary: "Save the draft over the one you loaded",
    description:
      "409 `draft_conflict` when `baseUpdatedAt` is not the stored draftUpdatedAt (another tab saved in between); " +
      "409 `quiz_archived` for a deleted quiz kept for its links. The draft's `id` is always the quiz's.",
    access: INSTRUCTOR,
    params: QuizParams,
    body: SaveDraftSchema,
    responses: { 200: CourseQuizDraftSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => ({
      status: 200 as const,
      body: await saveDraft(db(), auth, params.quizId, body),
    }),
  });
  defineRoute(ctx, router, {
    method: "patch",
    path: quiz,
    tag: "authoring",
    summary: "Rename a course quiz (its row and its draft)",
    access: INSTRUCTOR,
    params: QuizParams,
    body: RenameCourseQuizSchema,
    responses: { 200: CourseQuizDraftSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => {
      await renameCourseQuiz(db(), auth, params.quizId, body.title);
      return { status: 200 as const, body: await draftView(db(), await courseQuizOr404(db(), auth, params.quizId)) };
    },
  });
  defineRoute(ctx, router, {
    method: "delete",
    path: quiz,
    tag: "authoring",
    summary: "Delete a course quiz; one that LMS links use is archived instead",
    description:
      "Archived: it leaves the lists and takes no new links; the links that have it keep opening their version.",
    access: INSTRUCTOR,
    params: QuizParams,
    responses: { 204: null },
    errors: [404],
    handler: async ({ auth, params }) => {
      await deleteCourseQuiz(db(), auth, params.quizId);
      return { status: 204 as const, body: undefined };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: `${quiz}/publish`,
    tag: "authoring",
    summary: "Publish the draft as the next version",
    description:
      "201 with the new version; 200 when the draft equals an earlier version, which becomes current again. " +
      "422 `draft_invalid` with `details.issues` (DraftIssue[]); 422 `dataset_not_in_course` with `details.issues` " +
      "where a question names a volume not shared to the quiz's course; 409 `rubric_unfair` with `details` " +
      "(PublishBlockers) unless `acceptUntestedOrUnfair`; 409 `nothing_changed` when the draft is the current version.",
    access: INSTRUCTOR,
    params: QuizParams,
    body: PublishRequestSchema,
    responses: { 200: PublishedVersionSchema, 201: PublishedVersionSchema },
    errors: [400, 404, 409, 422],
    handler: async ({ auth, params, body }) => {
      const { created, version } = await publishCourseQuiz(db(), auth, params.quizId, body);
      // Its students' reference images and figures are rendered now, not when the first of them opens a question.
      inBackground(ctx, "rendering a published quiz's images ahead", () =>
        prepareQuizVersionImages(ctx, version.id, "published"),
      );
      return created ? { status: 201 as const, body: version } : { status: 200 as const, body: version };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: `${quiz}/versions`,
    tag: "authoring",
    summary: "The published versions of a course quiz, newest first",
    access: INSTRUCTOR,
    params: QuizParams,
    responses: { 200: QuizVersionListSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const row = await courseQuizOr404(db(), auth, params.quizId);
      return { status: 200 as const, body: { versions: await listVersions(db(), row.id) } };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: `${quiz}/versions/:number`,
    tag: "authoring",
    summary: "One published version's content (answer keys included)",
    access: INSTRUCTOR,
    params: VersionParams,
    responses: { 200: QuizVersionContentSchema },
    errors: [400, 404],
    handler: async ({ auth, params }) => {
      const row = await courseQuizOr404(db(), auth, params.quizId);
      return { status: 200 as const, body: await versionContent(db(), row.id, params.number) };
    },
  });
  return router;
}
