// Names of the response schemas in /api/openapi.json (components.schemas). Registered once, at module load.
import {
  AccommodationListSchema,
  AccommodationSchema,
  AttemptSummarySchema,
  AttemptViewSchema,
  DatasetBuildStatusSchema,
  DatasetCatalogueSchema,
  DatasetSimilaritySchema,
  DatasetStatsSchema,
  DatasetViewSchema,
  DevSignInInfoSchema,
  GradingStatusSchema,
  PlacementListSchema,
  PlacementSchema,
  PlacementStatisticsSchema,
  PlacementSurveySchema,
  QuestionScoreSchema,
  QuizSchema,
  RegradeListSchema,
  RegradeSchema,
  ReleaseResultSchema,
  RenderParamsSchema,
  RetryResultSchema,
  SavedAnswerSchema,
  ScoreHistorySchema,
  SessionInfoSchema,
  StaffAttemptListSchema,
  StaffAttemptViewSchema,
  SurveyCatalogueSchema,
  SurveyViewSchema,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import { named } from "../http/openapi.ts";

export const MyAttemptListSchema = z.object({ attempts: z.array(AttemptSummarySchema) });

export const QuizListSchema = z.object({
  quizzes: z.array(
    z.object({
      id: z.string(),
      title: z.string(),
      questionCount: z.number().int(),
      maxScore: z.number(),
      archived: z.boolean(),
    }),
  ),
});

/** GET /api/placements/{id}/survey/settings: the attached survey, or null when the placement has none. */
export const AttachedSurveySchema = PlacementSurveySchema.nullable();

export const OpenApiDocumentSchema = z.record(z.string(), z.unknown());

const names: [z.ZodType, string][] = [
  [SessionInfoSchema, "SessionInfo"],
  [DevSignInInfoSchema, "DevSignInInfo"],
  [PlacementSchema, "Placement"],
  [PlacementListSchema, "PlacementList"],
  [AccommodationSchema, "Accommodation"],
  [AccommodationListSchema, "AccommodationList"],
  [AttemptSummarySchema, "AttemptSummary"],
  [MyAttemptListSchema, "MyAttemptList"],
  [AttemptViewSchema, "AttemptView"],
  [SavedAnswerSchema, "SavedAnswer"],
  [StaffAttemptListSchema, "StaffAttemptList"],
  [StaffAttemptViewSchema, "StaffAttemptView"],
  [QuestionScoreSchema, "QuestionScore"],
  [ReleaseResultSchema, "ReleaseResult"],
  [QuizSchema, "Quiz"],
  [QuizListSchema, "QuizList"],
  [OpenApiDocumentSchema, "OpenApiDocument"],
  [GradingStatusSchema, "GradingStatus"],
  [RetryResultSchema, "RetryResult"],
  [ScoreHistorySchema, "ScoreHistory"],
  [RegradeSchema, "Regrade"],
  [RegradeListSchema, "RegradeList"],
  [DatasetCatalogueSchema, "DatasetCatalogue"],
  [DatasetViewSchema, "DatasetView"],
  [DatasetBuildStatusSchema, "DatasetBuildStatus"],
  [DatasetStatsSchema, "DatasetStats"],
  [DatasetSimilaritySchema, "DatasetSimilarity"],
  [RenderParamsSchema, "RenderParams"],
  [PlacementStatisticsSchema, "PlacementStatistics"],
  [SurveyCatalogueSchema, "SurveyCatalogue"],
  [PlacementSurveySchema, "PlacementSurvey"],
  [AttachedSurveySchema, "AttachedSurvey"],
  [SurveyViewSchema, "SurveyView"],
];
for (const [schema, id] of names) if (!named.has(schema)) named.add(schema, { id });
