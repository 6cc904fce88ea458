// What the LMS has been sent of each student's grade for one placement (LTI Assignment and Grade Services), as
// GET /api/placements/:id/grade-deliveries answers (apps/api/src/lti/deliveries.ts) and the grading overview's
// grade-delivery panel reads it.
import { z } from "zod";

export const DeliveryOutcomeSchema = z.enum(["sent", "unchanged", "superseded", "failed"]);

export const GradeDeliveryStudentSchema = z.object({
  student: z.object({ id: z.uuid(), displayName: z.string() }),
  attemptId: z.uuid(),
  /** The grade as the outbox holds it (AGS score fields). */
  scoreGiven: z.number().nullable(),
  scoreMaximum: z.number(),
  activityProgress: z.string(),
  gradingProgress: z.string(),
  /** delivered: the LMS has it; waiting: not tried yet; retrying: the LMS failed, another try is due; no_lms: not an LMS course. */
  state: z.enum(["delivered", "waiting", "retrying", "no_lms"]),
  tries: z.number().int(),
  lastError: z.string().nullable(),
  nextAttemptAt: z.iso.datetime().nullable(),
  deliveredAt: z.iso.datetime().nullable(),
  history: z.array(
    z.object({
      outcome: DeliveryOutcomeSchema,
      at: z.iso.datetime(),
      httpStatus: z.number().int().nullable(),
      message: z.string(),
    }),
  ),
});
export type GradeDeliveryStudent = z.infer<typeof GradeDeliveryStudentSchema>;

export const GradeDeliveryListSchema = z.object({
  lms: z.object({
    connected: z.boolean(),
    platform: z.string().nullable(),
    lineItemUrl: z.string().nullable(),
  }),
  students: z.array(GradeDeliveryStudentSchema),
});
export type GradeDeliveryList = z.infer<typeof GradeDeliveryListSchema>;

/** POST .../grade-deliveries/retry: how many undelivered grades were made due now. */
export const GradeDeliveryRetrySchema = z.object({ queued: z.number().int() });
