// The saved versions of one answer, for staff (apps/api/src/dashboard/revisions.ts): every version the server
// acknowledged, oldest first, each with what it changed from the one before, and whether the submitted answer
// "appeared all at once" (the rule is apps/api/src/dashboard/revision-diff.ts `allAtOnce`, in words in
// docs/grading.md "Answer revisions").
import { z } from "zod";
import { AnswerValueSchema, AnswerVersionSchema } from "../quiz/answer.ts";
import { QuestionIdSchema } from "../quiz/ids.ts";

/** One setting (or, for a text or choice answer, the answer itself) that differs from the previous revision. */
export const RevisionChangeSchema = z.object({
  /** A stable key: a RenderParams setting ("lighting.diffuse", "cutting.x", "transferFunction.opacity"), or "text"
   * or "choice". */
  setting: z.string(),
  /** The setting's name in words ("Diffuse light"). */
  label: z.string(),
  /** Old to new in words ("0.4 → 0.9", "3 → 4 nodes", "+120 characters"). */
  detail: z.string(),
});
export type RevisionChange = z.output<typeof RevisionChangeSchema>;

export const AnswerRevisionSchema = z.object({
  version: AnswerVersionSchema,
  savedAt: z.iso.datetime(),
  value: AnswerValueSchema,
  /** What this revision changed from the previous one (the first one: from the question's starting state). */
  changes: z.array(RevisionChangeSchema),
});
export type AnswerRevision = z.output<typeof AnswerRevisionSchema>;

/** Why the submitted (latest) answer looks as if it appeared all at once; null when it does not. */
export const AllAtOnceSchema = z.object({
  rule: z.enum(["single-save", "many-settings-at-once", "large-paste"]),
  /** The rule as the TA reads it, with this answer's numbers. */
  message: z.string(),
});
export type AllAtOnce = z.output<typeof AllAtOnceSchema>;

export const AnswerRevisionListSchema = z.object({
  attemptId: z.uuid(),
  questionId: QuestionIdSchema,
  /** Oldest first; the last one is the submitted answer (of a submitted attempt). */
  revisions: z.array(AnswerRevisionSchema),
  allAtOnce: AllAtOnceSchema.nullable(),
});
export type AnswerRevisionList = z.output<typeof AnswerRevisionListSchema>;
