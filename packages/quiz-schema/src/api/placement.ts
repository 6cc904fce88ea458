// A quiz placed in a course (an LTI resource link), the instructor's settings for it, and students' extra time.
import { z } from "zod";
import { AttemptSummarySchema } from "../quiz/attempt.ts";
import { storableText } from "../text.ts";

const instant = z.iso.datetime({ offset: true });

/**
 * An instructor's overrides of the quiz's own settings for one placement. A missing key keeps the quiz's value;
 * null means "none" (no attempt limit, no time limit, no due date).
 */
/**
 * When students (and the LMS) see their scores: `hold` until staff release them (the default), or `auto`, as
 * soon as every question of an attempt is graded.
 */
export const ReleasePolicySchema = z.enum(["hold", "auto"]);
export type ReleasePolicy = z.infer<typeof ReleasePolicySchema>;

/**
 * When a student's released results show the answer key (the correct options and the explanations): `never`;
 * `after_last_attempt`, once the student can start no other attempt (all used, or the due date passed); or
 * `after_due_date` (the default), once the due date has passed, and where there is none, after the last attempt.
 * Never while one of the student's attempts is still running. A quiz file's `revealAnswersAfterRelease: false`
 * means `never`, whatever the placement says.
 */
export const RevealAnswersSchema = z.enum(["never", "after_last_attempt", "after_due_date"]);
export type RevealAnswers = z.infer<typeof RevealAnswersSchema>;

export const PlacementOverridesSchema = z.object({
  attemptsAllowed: z.number().int().min(1).max(100).nullable().optional(),
  timeLimitMinutes: z.number().int().min(1).max(10_080).nullable().optional(),
  dueAt: instant.nullable().optional(),
  releasePolicy: ReleasePolicySchema.optional(),
  revealAnswers: RevealAnswersSchema.optional(),
  /** TAs grade without seeing who answered: the grading pages show each student's alias only (off by default). */
  anonymousGrading: z.boolean().optional(),
});
export type PlacementOverrides = z.output<typeof PlacementOverridesSchema>;

/** The settings that apply, after overrides. */
export const EffectiveSettingsSchema = z.object({
  attemptsAllowed: z.number().int().nullable(),
  timeLimitMinutes: z.number().int().nullable(),
  dueAt: z.iso.datetime().nullable(),
  releasePolicy: ReleasePolicySchema,
  revealAnswers: RevealAnswersSchema,
  anonymousGrading: z.boolean(),
});
export type EffectiveSettings = z.output<typeof EffectiveSettingsSchema>;

export const AccommodationInputSchema = z.object({
  /** Added to the time limit of this student's attempts, running ones included; the due date still caps it. */
  extraTimeMinutes: z.number().int().min(0).max(10_080).default(0),
  /** Added to the attempts this student may start. */
  extraAttempts: z.number().int().min(0).max(100).default(0),
  note: storableText(z.string().max(500)).default(""),
});
export type AccommodationInput = z.output<typeof AccommodationInputSchema>;

export const AccommodationSchema = AccommodationInputSchema.extend({
  userId: z.uuid(),
  displayName: z.string(),
  updatedAt: z.iso.datetime(),
});
export type Accommodation = z.output<typeof AccommodationSchema>;

export const PlacementSchema = z.object({
  id: z.uuid(),
  title: z.string(),
  quiz: z.object({
    id: z.string(),
    title: z.string(),
    description: z.string(),
    questionCount: z.number().int(),
    maxScore: z.number(),
  }),
  settings: EffectiveSettingsSchema,
  /** Only for instructors and TAs: what this placement overrides. */
  overrides: PlacementOverridesSchema.optional(),
  /** Only for students: their own accommodation and attempts. */
  me: z
    .object({
      extraTimeMinutes: z.number().int(),
      extraAttempts: z.number().int(),
      attemptsLeft: z.number().int().nullable(),
      attempts: z.array(AttemptSummarySchema),
    })
    .optional(),
});
export type Placement = z.output<typeof PlacementSchema>;

export const PlacementListSchema = z.object({ placements: z.array(PlacementSchema) });
export type PlacementList = z.output<typeof PlacementListSchema>;

export const AccommodationListSchema = z.object({ accommodations: z.array(AccommodationSchema) });

export const ReleaseRequestSchema = z.object({
  /** Release only these attempts; all submitted, fully graded attempts of the placement when omitted. */
  attemptIds: z.array(z.uuid()).max(10_000).optional(),
});
export type ReleaseRequest = z.output<typeof ReleaseRequestSchema>;

export const ReleaseResultSchema = z.object({
  released: z.array(z.uuid()),
  /** Attempts that could not be released yet, with the reason (e.g. a question still waits for grading). */
  notReleased: z.array(z.object({ attemptId: z.uuid(), reason: z.string() })),
});
export type ReleaseResult = z.output<typeof ReleaseResultSchema>;
