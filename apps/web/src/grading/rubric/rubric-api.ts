// The rubric panel's and the comment library's calls (apps/api routes/dashboard-rubric.ts). Every reply is parsed
// with the shared schemas here; a reply that is not ok becomes an HttpError with the server's code and message.
import {
  GradingCommentListSchema,
  GradingCommentSchema,
  RescorePreviewSchema,
  RubricItemEditResultSchema,
  RubricItemSchema,
  RubricScoreResultSchema,
  RubricStateSchema,
  type NewRubricItem,
  type RubricItemChange,
  type RubricItemEdit,
  type RubricScoreInput,
} from "@volumevisual/quiz-schema";
import { errorOf } from "../../lib/http/http-error.ts";
import { callJson } from "../../lib/http/call-json.ts";

const enc = encodeURIComponent;

async function callNoContent(method: string, url: string): Promise<void> {
  const res = await fetch(url, { method, credentials: "same-origin" });
  if (!res.ok) throw await errorOf(res);
}

const question = (placementId: string, questionId: string) =>
  `/api/placements/${enc(placementId)}/questions/${enc(questionId)}`;
const itemUrl = (placementId: string, itemId: string) =>
  `/api/placements/${enc(placementId)}/rubric-items/${enc(itemId)}`;

export const fetchRubric = (placementId: string, questionId: string, attemptIds: readonly string[]) =>
  callJson(
    RubricStateSchema,
    "GET",
    `${question(placementId, questionId)}/rubric-items?attemptIds=${attemptIds.map(enc).join(",")}`,
  );

export const createRubricItem = (placementId: string, questionId: string, item: NewRubricItem) =>
  callJson(RubricItemSchema, "POST", `${question(placementId, questionId)}/rubric-items`, item);

export const scoreWithItems = (placementId: string, questionId: string, input: RubricScoreInput) =>
  callJson(RubricScoreResultSchema, "POST", `${question(placementId, questionId)}/rubric-scores`, input);

export const reorderRubricItems = (placementId: string, questionId: string, itemIds: string[]) =>
  callJson(RubricStateSchema, "PUT", `${question(placementId, questionId)}/rubric-items/order`, { itemIds });

export function previewRubricEdit(placementId: string, itemId: string, change: RubricItemChange) {
  const q = new URLSearchParams();
  if (change.points !== undefined) q.set("points", String(change.points));
  if (change.description !== undefined) q.set("description", change.description);
  return callJson(RescorePreviewSchema, "GET", `${itemUrl(placementId, itemId)}/rescore-preview?${q.toString()}`);
}

export const applyRubricEdit = (placementId: string, itemId: string, edit: RubricItemEdit) =>
  callJson(RubricItemEditResultSchema, "POST", `${itemUrl(placementId, itemId)}/versions`, edit);

export const deleteRubricItem = (placementId: string, itemId: string) =>
  callNoContent("DELETE", itemUrl(placementId, itemId));

export const fetchComments = (placementId: string, questionId: string) =>
  callJson(GradingCommentListSchema, "GET", `${question(placementId, questionId)}/comments`);

export const createComment = (placementId: string, questionId: string, text: string) =>
  callJson(GradingCommentSchema, "POST", `${question(placementId, questionId)}/comments`, { text });

export const countCommentUse = (placementId: string, commentId: string) =>
  callJson(GradingCommentSchema, "POST", `/api/placements/${enc(placementId)}/comments/${enc(commentId)}/use`);

export const deleteComment = (placementId: string, commentId: string) =>
  callNoContent("DELETE", `/api/placements/${enc(placementId)}/comments/${enc(commentId)}`);
