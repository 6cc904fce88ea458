// A student's request, after release, that staff look again at one question (optionally one criterion), and how
// staff answer it: resolve (a reply, optionally a new score) or escalate to the instructor (apps/api/src/dashboard/
// regrade-requests.ts). Not the staff "regrade" that re-runs the grader (api/grading.ts NewRegradeSchema).
import { z } from "zod";
import { CriterionIdSchema, QuestionIdSchema } from "../quiz/ids.ts";
import { storableText } from "../text.ts";

/** The longest message, reply or escalation note. */
export const REGRADE_MESSAGE_MAX = 2000;

const words = (what: string) =>
  storableText(
    z
      .string()
      .trim()
      .min(1, `${what} is required`)
      .max(REGRADE_MESSAGE_MAX, `${what} may be at most ${REGRADE_MESSAGE_MAX} characters`),
  );

/** `open`: waits for a TA; `escalated`: a TA passed it to the instructor; `resolved`: answered. */
export const RegradeRequestStatusSchema = z.enum(["open", "escalated", "resolved"]);
export type RegradeRequestStatus = z.infer<typeof RegradeRequestStatusSchema>;

export const NewRegradeRequestSchema = z.object({
  questionId: QuestionIdSchema,
  /** One criterion of the question's rubric (a parameter task's criterion, a text answer's rubric item); none for
   * choice questions. */
  criterionId: CriterionIdSchema.nullable().default(null),
  message: words("A message"),
});
export type NewRegradeRequest = z.output<typeof NewRegradeRequestSchema>;

/** A request as its student sees it: no staff notes, no names of staff. */
export const RegradeRequestSchema = z.object({
  id: z.uuid(),
  attemptId: z.uuid(),
  questionId: QuestionIdSchema,
  criterionId: z.string().nullable(),
  /** The criterion's label (or the rubric item's description) when the request names one. */
  criterionLabel: z.string().nullable(),
  message: z.string(),
  status: RegradeRequestStatusSchema,
  createdAt: z.iso.datetime(),
  /** Staff's answer, once resolved. */
  reply: z.string(),
  resolvedAt: z.iso.datetime().nullable(),
  /** The question's points when the request was made, and once it was resolved. */
  oldPoints: z.number().nullable(),
  newPoints: z.number().nullable(),
});
export type RegradeRequest = z.output<typeof RegradeRequestSchema>;

export const RegradeRequestListSchema = z.object({ requests: z.array(RegradeRequestSchema) });
export type RegradeRequestList = z.output<typeof RegradeRequestListSchema>;

const person = z.object({ id: z.uuid(), displayName: z.string() });

/** A request as staff see it in the queue. */
export const StaffRegradeRequestSchema = RegradeRequestSchema.extend({
  student: person,
  attemptNumber: z.number().int(),
  escalationNote: z.string(),
  escalatedBy: person.nullable(),
  escalatedAt: z.iso.datetime().nullable(),
  resolvedBy: person.nullable(),
  /** The question's score now, and the request's criterion's (when it names one the score has). */
  score: z.object({ points: z.number().nullable(), maxPoints: z.number() }),
  criterionScore: z.object({ points: z.number(), maxPoints: z.number() }).nullable(),
});
export type StaffRegradeRequest = z.output<typeof StaffRegradeRequestSchema>;

export const RegradeRequestQueueSchema = z.object({
  counts: z.object({ open: z.number().int(), escalated: z.number().int(), resolved: z.number().int() }),
  /** Open and escalated first (oldest first), then resolved (newest first). */
  requests: z.array(StaffRegradeRequestSchema),
});
export type RegradeRequestQueue = z.output<typeof RegradeRequestQueueSchema>;

/** A new score with the reply: the question's points, or the points of the criterion the request names. */
export const RegradeRequestScoreSchema = z.discriminatedUnion("target", [
  z.object({ target: z.literal("question"), points: z.number().min(0).max(1000) }),
  z.object({ target: z.literal("criterion"), points: z.number().min(0).max(1000) }),
]);
export type RegradeRequestScore = z.output<typeof RegradeRequestScoreSchema>;

export const ResolveRegradeRequestSchema = z.object({
  reply: words("A reply"),
  /** Left out: the score stays as it is. */
  score: RegradeRequestScoreSchema.optional(),
});
export type ResolveRegradeRequest = z.output<typeof ResolveRegradeRequestSchema>;

export const EscalateRegradeRequestSchema = z.object({ note: words("A note for the instructor") });
export type EscalateRegradeRequest = z.output<typeof EscalateRegradeRequestSchema>;
