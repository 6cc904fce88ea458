// A survey attached to a placement: how staff attach it, what a student sees and sends, and the installed surveys
// staff may pick from. Reports are part of the placement's statistics (api/statistics.ts).
import { z } from "zod";
import { SurveyAnswersSchema, SurveyIdSchema, SurveySchema } from "../survey/survey.ts";

const instant = z.iso.datetime({ offset: true });

/** Before the quiz (a student answers it before starting an attempt) or after (once they submitted one). */
export const SurveyPositionSchema = z.enum(["before", "after"]);
export type SurveyPosition = z.infer<typeof SurveyPositionSchema>;

/** What staff set when attaching a survey (PUT /api/placements/{id}/survey). */
export const PlacementSurveyInputSchema = z.object({
  surveyId: SurveyIdSchema,
  position: SurveyPositionSchema,
  /** Before: no attempt starts until the student responded. After: the placement asks until they do. */
  required: z.boolean().default(false),
  /** Answers are stored without any link to the student; cannot change once someone responded. */
  anonymous: z.boolean().default(false),
  /** After this instant nobody may respond or edit; null: open while the placement is. */
  closesAt: instant.nullable().default(null),
});
export type PlacementSurveyInput = z.output<typeof PlacementSurveyInputSchema>;

/** The attached survey as staff see it, with how many responded. */
export const PlacementSurveySchema = z.object({
  surveyId: SurveyIdSchema,
  title: z.string(),
  position: SurveyPositionSchema,
  required: z.boolean(),
  anonymous: z.boolean(),
  closesAt: z.iso.datetime().nullable(),
  responses: z.number().int(),
});
export type PlacementSurvey = z.output<typeof PlacementSurveySchema>;

/** The installed surveys (surveys/*.yaml) staff may attach. */
export const SurveyCatalogueSchema = z.object({
  surveys: z.array(z.object({ id: SurveyIdSchema, title: z.string(), description: z.string(), items: z.number() })),
});
export type SurveyCatalogue = z.output<typeof SurveyCatalogueSchema>;

/** GET /api/placements/{id}/survey for anyone in the course: the survey, its rules and (named) one's own answers. */
export const SurveyViewSchema = z.object({
  /** Null when the placement has no survey. */
  survey: SurveySchema.nullable(),
  position: SurveyPositionSchema.nullable(),
  required: z.boolean(),
  anonymous: z.boolean(),
  closesAt: z.iso.datetime().nullable(),
  /** Whether the signed-in student has responded (from SurveyCompletion, so also for anonymous surveys). */
  responded: z.boolean(),
  /** The survey is open: not closed, and (named) answers may still be edited, (anonymous) not yet sent. */
  open: z.boolean(),
  /** Position "after" and the signed-in student has no submitted attempt yet: it can be read, not yet sent. */
  needsSubmittedAttempt: z.boolean().default(false),
  /** A named survey's own answers; always null for anonymous ones, which nobody can read back. */
  myAnswers: SurveyAnswersSchema.nullable(),
});
export type SurveyView = z.output<typeof SurveyViewSchema>;

/** PUT /api/placements/{id}/survey/response. */
export const SurveyResponseInputSchema = z.object({ answers: SurveyAnswersSchema });
export type SurveyResponseInput = z.output<typeof SurveyResponseInputSchema>;
