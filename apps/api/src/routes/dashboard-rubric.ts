// Rubric items of text questions and the comment library, for the grading dashboard (apps/api/src/dashboard/
// rubric-items.ts, rubric-rescore.ts, comments.ts). TAs and instructors apply items, create them while grading and
// use comments; only instructors change an existing item (edit, remove, reorder) and so re-score the answers that
// have it ("Only instructors change settings and rubrics"). Students never reach these routes.
import {
  AttemptIdListQuerySchema,
  GradingCommentListSchema,
  GradingCommentSchema,
  NewGradingCommentSchema,
  NewRubricItemSchema,
  QuestionIdSchema,
  RescorePreviewSchema,
  RubricItemEditResultSchema,
  RubricItemEditSchema,
  RubricItemPreviewQuerySchema,
  RubricItemSchema,
  RubricOrderSchema,
  RubricScoreInputSchema,
  RubricScoreResultSchema,
  RubricStateSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { createComment, deleteComment, listComments, useComment } from "../dashboard/comments.ts";
import {
  createItem,
  deleteItem,
  reorderItems,
  rubricState,
  scoreWithItems,
  textQuestion,
} from "../dashboard/rubric-items.ts";
import { editItem, previewRescore } from "../dashboard/rubric-rescore.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";
import { placementFor } from "../quiz/access.ts";

const STAFF = ["ta", "instructor"] as const;
const INSTRUCTOR = ["instructor"] as const;
const PlacementQuestion = z.object({ placementId: z.uuid(), questionId: QuestionIdSchema });
const PlacementItem = z.object({ placementId: z.uuid(), itemId: z.uuid() });
const PlacementComment = z.object({ placementId: z.uuid(), commentId: z.uuid() });

for (const [schema, id] of [
  [RubricStateSchema, "RubricState"],
  [RubricItemSchema, "RubricItem"],
  [RubricScoreResultSchema, "RubricScoreResult"],
  [RescorePreviewSchema, "RescorePreview"],
  [RubricItemEditResultSchema, "RubricItemEditResult"],
  [GradingCommentListSchema, "GradingCommentList"],
  [GradingCommentSchema, "GradingComment"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

export function dashboardRubricRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();
  const items = "/placements/:placementId/questions/:questionId/rubric-items";
  const item = "/placements/:placementId/rubric-items/:itemId";

  defineRoute(ctx, router, {
    method: "get",
    path: items,
    tag: "grading",
    summary: "A text question's rubric items (with versions) and which of them the answers named have",
    description: "`attemptIds`: comma-separated attempts of this placement (up to 200), e.g. a group of answers.",
    access: STAFF,
    params: PlacementQuestion,
    query: AttemptIdListQuerySchema,
    responses: { 200: RubricStateSchema },
    errors: [400, 404],
    handler: async ({ auth, params, query }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await rubricState(db(), auth, p, params.questionId, query.attemptIds) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: items,
    tag: "grading",
    summary: "Add a rubric item to a text question (also while grading); it comes last",
    access: STAFF,
    params: PlacementQuestion,
    body: NewRubricItemSchema,
    responses: { 201: RubricItemSchema },
    errors: [400, 404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 201 as const, body: await createItem(db(), auth, p, params.questionId, body) };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: `${items}/order`,
    tag: "grading",
    summary: "Put a text question's rubric items in a new order (the first ten are the keys 1-9 and 0)",
    access: INSTRUCTOR,
    params: PlacementQuestion,
    body: RubricOrderSchema,
    responses: { 200: RubricStateSchema },
    errors: [400, 404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await textQuestion(db(), p, params.questionId);
      await reorderItems(db(), p, params.questionId, body.itemIds);
      return { status: 200 as const, body: await rubricState(db(), auth, p, params.questionId, []) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/questions/:questionId/rubric-scores",
    tag: "grading",
    summary: "Score answers of a text question with exactly these rubric items, an adjustment and feedback",
    description:
      "Points are the items' points plus the adjustment, kept within 0 and the question's points; every answer " +
      "named gets the same (a group at once).",
    access: STAFF,
    params: PlacementQuestion,
    body: RubricScoreInputSchema,
    responses: { 200: RubricScoreResultSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await textQuestion(db(), p, params.questionId);
      return { status: 200 as const, body: { scores: await scoreWithItems(db(), auth, p, params.questionId, body) } };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: `${item}/rescore-preview`,
    tag: "grading",
    summary: "Preview an edit of a rubric item: every answer that has it, old to new points; nothing changes yet",
    access: INSTRUCTOR,
    params: PlacementItem,
    query: RubricItemPreviewQuerySchema,
    responses: { 200: RescorePreviewSchema },
    errors: [400, 404],
    handler: async ({ auth, params, query }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await previewRescore(db(), p, params.itemId, query) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: `${item}/versions`,
    tag: "grading",
    summary: "Edit a rubric item (a new version) and re-score every answer that has it, as previewed",
    description: "`expectedVersion` is the preview's; an item changed since is refused with 409.",
    access: INSTRUCTOR,
    params: PlacementItem,
    body: RubricItemEditSchema,
    responses: { 200: RubricItemEditResultSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await editItem(db(), auth, p, params.itemId, body) };
    },
  });
  defineRoute(ctx, router, {
    method: "delete",
    path: item,
    tag: "grading",
    summary: "Remove a rubric item: no longer offered; answers that have it keep it and its points",
    access: INSTRUCTOR,
    params: PlacementItem,
    responses: { 204: null },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await deleteItem(db(), p, params.itemId);
      return { status: 204 as const, body: undefined };
    },
  });

  const comments = "/placements/:placementId/questions/:questionId/comments";
  defineRoute(ctx, router, {
    method: "get",
    path: comments,
    tag: "grading",
    summary: "A question's reusable grading comments, most used first",
    access: STAFF,
    params: PlacementQuestion,
    responses: { 200: GradingCommentListSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: { comments: await listComments(db(), p, params.questionId) } };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: comments,
    tag: "grading",
    summary: "Save a reusable grading comment for a question",
    access: STAFF,
    params: PlacementQuestion,
    body: NewGradingCommentSchema,
    responses: { 201: GradingCommentSchema },
    errors: [400, 404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 201 as const, body: await createComment(db(), auth.userId, p, params.questionId, body.text) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/comments/:commentId/use",
    tag: "grading",
    summary: "Count one use of a grading comment (a grader inserted it)",
    access: STAFF,
    params: PlacementComment,
    responses: { 200: GradingCommentSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await useComment(db(), p, params.commentId) };
    },
  });
  defineRoute(ctx, router, {
    method: "delete",
    path: "/placements/:placementId/comments/:commentId",
    tag: "grading",
    summary: "Delete a grading comment from the question's library",
    access: STAFF,
    params: PlacementComment,
    responses: { 204: null },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await deleteComment(db(), p, params.commentId);
      return { status: 204 as const, body: undefined };
    },
  });
  return router;
}
