export type { HexColor } from "./color.ts";
export { HexColorSchema } from "./color.ts";
export type {
  ColorNode,
  Cutting,
  Lighting,
  OpacityNode,
  RenderParams,
  RenderParamsInput,
  TransferFunction,
  View,
} from "./render-params.ts";
export {
  ColorNodeSchema,
  CuttingSchema,
  LightingSchema,
  OpacityNodeSchema,
  RENDER_PARAMS_VERSION,
  RenderParamsSchema,
  TransferFunctionSchema,
  ViewSchema,
} from "./render-params.ts";
export type { DefaultRenderParamsInit } from "./render-params-defaults.ts";
export {
  DEFAULT_CUTTING,
  DEFAULT_LIGHTING,
  DEFAULT_VIEW,
  defaultRenderParams,
  defaultTransferFunction,
} from "./render-params-defaults.ts";
export type { MigrateOptions, MigrationErrorCode, MigrationResult } from "./render-params-migrate.ts";
export {
  RenderParamsMigrationError,
  datasetRefFromV0Name,
  migrateRenderParams,
  safeMigrateRenderParams,
} from "./render-params-migrate.ts";
export type { RenderParamsV0 } from "./render-params-v0.ts";
export { RenderParamsV0Schema } from "./render-params-v0.ts";
export type { CourseRole, DevSignInInfo, DevSignInRequest, SessionInfo } from "./api/session.ts";
export { CourseRoleSchema, DevSignInInfoSchema, DevSignInRequestSchema, SessionInfoSchema } from "./api/session.ts";
export type {
  Accommodation,
  AccommodationInput,
  EffectiveSettings,
  Placement,
  PlacementList,
  PlacementOverrides,
  ReleasePolicy,
  ReleaseRequest,
  ReleaseResult,
  RevealAnswers,
} from "./api/placement.ts";
export {
  AccommodationInputSchema,
  AccommodationListSchema,
  AccommodationSchema,
  EffectiveSettingsSchema,
  PlacementListSchema,
  PlacementOverridesSchema,
  PlacementSchema,
  ReleasePolicySchema,
  ReleaseRequestSchema,
  ReleaseResultSchema,
  RevealAnswersSchema,
} from "./api/placement.ts";
export type {
  GradingFailureReason,
  GradingJobView,
  GradingStatus,
  QuestionCounts,
  QuestionScore,
  Regrade,
  RegradeItem,
  RegradeList,
  NewRegrade,
  RetryResult,
  ScoreChange,
  ScoreHistory,
  ScoreInput,
  ScoreSource,
  ScoreStatus,
  StaffAttempt,
  StaffAttemptList,
  StaffAttemptView,
} from "./api/grading.ts";
export {
  GradingFailureReasonSchema,
  GradingJobStateSchema,
  GradingJobViewSchema,
  GradingStatusSchema,
  QuestionCountsSchema,
  QuestionScoreSchema,
  RegradeItemSchema,
  RegradeListSchema,
  NewRegradeSchema,
  RegradeSchema,
  RetryResultSchema,
  ScoreChangeSchema,
  ScoreHistorySchema,
  ScoreInputSchema,
  ScoreSourceSchema,
  ScoreStatusSchema,
  StaffAttemptListSchema,
  StaffAttemptSchema,
  StaffAttemptViewSchema,
  StudentRefSchema,
} from "./api/grading.ts";
export type { AnswerRecord, AnswerValue, AnswerValueInput, SaveAnswerRequest, SavedAnswer } from "./quiz/answer.ts";
export {
  ANSWER_SCHEMA_VERSION,
  AnswerRecordSchema,
  AnswerValueSchema,
  AnswerVersionSchema,
  answerProblem,
  lockedGroupsChanged,
  MultipleChoiceAnswerSchema,
  ParameterAnswerSchema,
  SaveAnswerRequestSchema,
  SavedAnswerSchema,
  SingleChoiceAnswerSchema,
  TextAnswerSchema,
} from "./quiz/answer.ts";
export type {
  AttemptResults,
  AttemptStatus,
  AttemptSummary,
  AttemptView,
  CriterionResult,
  GradedImages,
  GradingState,
  QuestionResult,
  SubmitReason,
} from "./quiz/attempt.ts";
export {
  AttemptResultsSchema,
  AttemptStatusSchema,
  AttemptSummarySchema,
  AttemptViewSchema,
  CriterionResultSchema,
  GradedImagesSchema,
  GradingStateSchema,
  QuestionResultSchema,
  SubmitReasonSchema,
} from "./quiz/attempt.ts";
export type { CriterionId, FigureId, OptionId, QuestionId, QuizId } from "./quiz/ids.ts";
export { CriterionIdSchema, FigureIdSchema, OptionIdSchema, QuestionIdSchema, QuizIdSchema } from "./quiz/ids.ts";
export { quizJsonSchema } from "./quiz/json-schema.ts";
export type { Migrated } from "./quiz/migrate.ts";
export { migrateAnswerValue, migrateQuiz, safeMigrateQuiz } from "./quiz/migrate.ts";
export type { AttemptOrder, StudentQuiz } from "./quiz/project.ts";
export { attemptOrder, mulberry32, StudentQuizSchema, toStudentQuestion, toStudentQuiz } from "./quiz/project.ts";
export type {
  GradedAspect,
  MultipleChoiceQuestion,
  Option,
  ParameterTask,
  PartialCredit,
  Question,
  QuestionInput,
  QuestionKind,
  SingleChoiceQuestion,
  StudentMultipleChoice,
  StudentParameterTask,
  StudentQuestion,
  StudentSingleChoice,
  StudentTextQuestion,
  TextQuestion,
} from "./quiz/question.ts";
export {
  GradedAspectSchema,
  MultipleChoiceQuestionSchema,
  OptionSchema,
  ParameterTaskSchema,
  PartialCreditSchema,
  QuestionSchema,
  SingleChoiceQuestionSchema,
  StudentMultipleChoiceSchema,
  StudentParameterTaskSchema,
  StudentQuestionSchema,
  StudentSingleChoiceSchema,
  StudentTextQuestionSchema,
  TextQuestionSchema,
} from "./quiz/question.ts";
export type { Quiz, QuizInput, QuizSettings } from "./quiz/quiz.ts";
export { QUIZ_SCHEMA_VERSION, QuizSchema, QuizSettingsSchema } from "./quiz/quiz.ts";
export type {
  Box,
  CuttingBoxCriterion,
  ImageSsimCriterion,
  LightingOnCriterion,
  ManualCriterion,
  ParameterRangeCriterion,
  Rubric,
  RubricCriterion,
  RubricParameter,
  ScreenDirection,
  TfColorCriterion,
  TfOpacityCriterion,
  ViewDirectionCriterion,
  ViewRangeCriterion,
  VolumeAxis,
} from "./quiz/rubric.ts";
export {
  BoxSchema,
  RubricCriterionSchema,
  RubricParameterSchema,
  RubricSchema,
  ScreenDirectionSchema,
  VolumeAxisSchema,
} from "./quiz/rubric.ts";
export type {
  ControlGroup,
  Controls,
  DatasetRef,
  Figure,
  PanelMode,
  RenderMode,
  Scene,
  StudentFigure,
} from "./quiz/scene.ts";
export {
  ControlsSchema,
  DatasetRefSchema,
  FigureSchema,
  PanelModeSchema,
  RenderModeSchema,
  sameDataset,
  SceneSchema,
  StudentFigureSchema,
} from "./quiz/scene.ts";
export { multipleChoiceFraction, scoreChoice } from "./quiz/score-choice.ts";
export { taskMode } from "./quiz/task-mode.ts";
export type {
  DatasetCredit,
  DatasetDefaults,
  DatasetEntry,
  DatasetEntryInput,
  DatasetManifest,
  DatasetVariable,
  PaperRelation,
} from "./dataset-manifest.ts";
export {
  DATASET_MANIFEST_VERSION,
  DatasetCreditSchema,
  DatasetDefaultsSchema,
  DatasetEntryFieldsSchema,
  DatasetEntrySchema,
  DatasetIdSchema,
  DatasetManifestSchema,
  DatasetVariableSchema,
  PaperRelationSchema,
  VoxelTypeSchema,
  datasetDefaults,
  datasetRenderParams,
  datasetVariable,
} from "./dataset-manifest.ts";
export type {
  DatasetBuild,
  DatasetBuildingError,
  DatasetBuildProgress,
  DatasetBuildStatus,
  DatasetCatalogue,
  DatasetRepresentative,
  DatasetSimilarity,
  DatasetStats,
  DatasetVariableView,
  DatasetView,
} from "./api/datasets.ts";
export {
  DatasetBuildingErrorSchema,
  DatasetBuildProgressSchema,
  DatasetBuildSchema,
  DatasetBuildStatusSchema,
  DatasetCatalogueSchema,
  DatasetRepresentativeSchema,
  DatasetSimilaritySchema,
  DatasetStatsSchema,
  DatasetVariableViewSchema,
  DatasetViewSchema,
} from "./api/datasets.ts";
export type { RenderImageMode, RenderQuery, RenderRequest } from "./api/render.ts";
export {
  RENDER_MAX_PIXELS,
  RENDER_MAX_SAMPLING_RATE,
  RENDER_MAX_SIDE,
  RenderImageModeSchema,
  RenderQuerySchema,
  RenderRequestSchema,
  fitRenderSize,
  renderPixels,
} from "./api/render.ts";
export {
  DISPLAY_NAME_MAX,
  hasUnstorableCharacter,
  replaceUnstorable,
  storableText,
  truncateText,
  UNSTORABLE_MESSAGE,
} from "./text.ts";
export type {
  GradingComment,
  GradingCommentList,
  NewRubricItem,
  RescorePreview,
  RescoreRow,
  RubricAnswer,
  RubricItem,
  RubricItemChange,
  RubricItemEdit,
  RubricItemEditResult,
  RubricItemVersion,
  RubricScoreInput,
  RubricScoreResult,
  RubricState,
} from "./api/rubric-items.ts";
export {
  AttemptIdListQuerySchema,
  GradingCommentListSchema,
  GradingCommentSchema,
  NewGradingCommentSchema,
  NewRubricItemSchema,
  RescorePreviewSchema,
  RescoreRowSchema,
  RubricAnswerSchema,
  RubricItemChangeSchema,
  RubricItemEditResultSchema,
  RubricItemEditSchema,
  RubricItemPreviewQuerySchema,
  RubricItemSchema,
  RubricItemVersionSchema,
  RubricOrderSchema,
  RubricScoreInputSchema,
  RubricScoreResultSchema,
  RubricStateSchema,
  rubricPoints,
} from "./api/rubric-items.ts";
export type { AllAtOnce, AnswerRevision, AnswerRevisionList, RevisionChange } from "./api/revisions.ts";
export {
  AllAtOnceSchema,
  AnswerRevisionListSchema,
  AnswerRevisionSchema,
  RevisionChangeSchema,
} from "./api/revisions.ts";
export type {
  EscalateRegradeRequest,
  NewRegradeRequest,
  RegradeRequest,
  RegradeRequestList,
  RegradeRequestQueue,
  RegradeRequestScore,
  RegradeRequestStatus,
  ResolveRegradeRequest,
  StaffRegradeRequest,
} from "./api/regrade-requests.ts";
export {
  EscalateRegradeRequestSchema,
  NewRegradeRequestSchema,
  REGRADE_MESSAGE_MAX,
  RegradeRequestListSchema,
  RegradeRequestQueueSchema,
  RegradeRequestSchema,
  RegradeRequestScoreSchema,
  RegradeRequestStatusSchema,
  ResolveRegradeRequestSchema,
  StaffRegradeRequestSchema,
} from "./api/regrade-requests.ts";
export type {
  AnswerGroup,
  CheckedValue,
  GradingAnswer,
  GradingStudent,
  GroupScoreInput,
  GroupScoreResult,
  QuestionQueue,
  QueueItem,
} from "./api/grading-queue.ts";
export {
  AnswerGroupSchema,
  CheckedValueSchema,
  GradingAnswerSchema,
  GradingStudentSchema,
  GroupScoreInputSchema,
  GroupScoreResultSchema,
  QuestionQueueSchema,
  QueueItemSchema,
} from "./api/grading-queue.ts";
export type {
  GradingOverview,
  OverviewCell,
  OverviewCellState,
  OverviewQuestion,
  OverviewStudent,
  QuestionReleaseResult,
  ReleasePermission,
  ReleaseReply,
  TaReleaseSetting,
} from "./api/grading-overview.ts";
export {
  GradingOverviewQuerySchema,
  GradingOverviewSchema,
  OverviewCellSchema,
  OverviewCellStateSchema,
  OverviewQuestionSchema,
  OverviewStudentSchema,
  QuestionReleaseResultSchema,
  ReleaseAuditSchema,
  ReleasePermissionSchema,
  ReleaseReplySchema,
  REVIEWED_STATES,
  TaReleaseSettingSchema,
} from "./api/grading-overview.ts";
export type { GradeDeliveryList, GradeDeliveryStudent } from "./api/grade-deliveries.ts";
export {
  DeliveryOutcomeSchema,
  GradeDeliveryListSchema,
  GradeDeliveryRetrySchema,
  GradeDeliveryStudentSchema,
} from "./api/grade-deliveries.ts";
export type {
  LikertItem,
  Survey,
  SurveyAnswers,
  SurveyAnswerValue,
  SurveyCategory,
  SurveyInput,
  SurveyItem,
} from "./survey/survey.ts";
export {
  LIKERT_LABELS,
  LikertItemSchema,
  SurveyAnswersSchema,
  SurveyAnswerValueSchema,
  SurveyCategoryIdSchema,
  SurveyCategorySchema,
  SurveyChoiceItemSchema,
  SurveyIdSchema,
  SurveyItemIdSchema,
  SurveyItemSchema,
  SurveySchema,
  SurveyTextItemSchema,
} from "./survey/survey.ts";
export type {
  PlacementSurvey,
  PlacementSurveyInput,
  SurveyCatalogue,
  SurveyPosition,
  SurveyResponseInput,
  SurveyView,
} from "./api/survey.ts";
export {
  PlacementSurveyInputSchema,
  PlacementSurveySchema,
  SurveyCatalogueSchema,
  SurveyPositionSchema,
  SurveyResponseInputSchema,
  SurveyViewSchema,
} from "./api/survey.ts";
export type {
  AttemptChoice,
  CriterionStatistics,
  GroupingOption,
  GroupStatistics,
  OptionStatistics,
  ParameterDistribution,
  PlacementStatistics,
  QuestionStatistics,
  StatisticsQuery,
  StatisticsTable,
  StudentTagInput,
  StudentTags,
  SurveyReport,
  TestStatistics,
  TypeStatistics,
} from "./api/statistics.ts";
export {
  AttemptChoiceSchema,
  CriterionStatisticsSchema,
  GroupingIdSchema,
  GroupingOptionSchema,
  GroupStatisticsSchema,
  HistogramSchema,
  OptionStatisticsSchema,
  ParameterDistributionSchema,
  PlacementStatisticsSchema,
  QuestionStatisticsSchema,
  QuestionTypeSchema,
  StatisticsQuerySchema,
  StatisticsTableSchema,
  StudentTagInputSchema,
  StudentTagsSchema,
  SurveyCategoryStatisticsSchema,
  SurveyGroupReportSchema,
  SurveyItemStatisticsSchema,
  SurveyReportSchema,
  TestStatisticsSchema,
  TypeStatisticsSchema,
} from "./api/statistics.ts";
