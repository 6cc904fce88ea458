// Instructor authoring: the course's own quizzes (a draft edited in the browser, published as immutable versions),
// the course's images for question texts, "Test this question" and "Score past answers", the question bank across
// an instructor's courses, and import and export. Only instructors (LMS instructors and content developers) reach
// these routes; TAs and students never see a draft.
import { z } from "zod";
import { RenderParamsSchema } from "../render-params.ts";
import { QuizIdSchema } from "../quiz/ids.ts";
import { QuizSchema } from "../quiz/quiz.ts";
import { RenderModeSchema } from "../quiz/scene.ts";
import { storableText } from "../text.ts";

const instant = z.iso.datetime({ offset: true });
const title = storableText(z.string().trim().min(1, "give the quiz a title").max(200, "at most 200 characters"));

/** A place in a draft that keeps it from being published, as QuizSchema reports it. */
export const DraftIssueSchema = z.object({
  /** The path in the draft, e.g. ["questions", 2, "rubric", "criteria", 0, "points"]. */
  path: z.array(z.union([z.string(), z.number()])),
  message: z.string(),
});
export type DraftIssue = z.output<typeof DraftIssueSchema>;

export const PublishedVersionSchema = z.object({
  id: z.uuid(),
  number: z.number().int().positive(),
  publishedAt: instant,
  publishedBy: z.string().nullable(),
  note: z.string(),
  questionCount: z.number().int(),
  maxScore: z.number(),
});
export type PublishedVersion = z.output<typeof PublishedVersionSchema>;

/** One row of the course's quiz list. */
export const CourseQuizSummarySchema = z.object({
  id: z.string(),
  title: z.string(),
  /** Questions in the draft. */
  questionCount: z.number().int(),
  /** The newest published version; null before the first publish. */
  published: PublishedVersionSchema.nullable(),
  /** The draft differs from the newest published version (or nothing is published yet). */
  unpublishedChanges: z.boolean(),
  /** The draft cannot be published as it is. */
  issueCount: z.number().int(),
  /** Placements (LMS links) of the quiz in the course. */
  placements: z.number().int(),
  draftUpdatedAt: instant.nullable(),
});
export type CourseQuizSummary = z.output<typeof CourseQuizSummarySchema>;

/** A shipped quiz an instructor may place as it is or duplicate into the course to edit. */
export const ShippedQuizSummarySchema = z.object({
  id: z.string(),
  title: z.string(),
  questionCount: z.number().int(),
  maxScore: z.number(),
});
export type ShippedQuizSummary = z.output<typeof ShippedQuizSummarySchema>;

export const CourseQuizListSchema = z.object({
  quizzes: z.array(CourseQuizSummarySchema),
  shipped: z.array(ShippedQuizSummarySchema),
});
export type CourseQuizList = z.output<typeof CourseQuizListSchema>;

/** Create an empty quiz (one starter question), or a copy of a quiz the instructor may read. */
export const NewCourseQuizSchema = z.object({
  title,
  /** Duplicate this quiz: a shipped one, or one of the course's own (its draft). */
  copyOf: z.string().max(64).optional(),
});
export type NewCourseQuiz = z.output<typeof NewCourseQuizSchema>;

export const RenameCourseQuizSchema = z.object({ title });
export type RenameCourseQuiz = z.output<typeof RenameCourseQuizSchema>;

/**
 * The draft as the editor holds it: a QuizInput (quiz.ts) that may not be valid yet. The server stores any JSON
 * object of this shape's size and reports what keeps it from being published.
 */
export const QuizDraftContentSchema = z
  .record(z.string(), z.unknown())
  .refine((d) => JSON.stringify(d).length <= 2_000_000, "the draft is larger than 2 MB");
export type QuizDraftContent = z.output<typeof QuizDraftContentSchema>;

export const CourseQuizDraftSchema = z.object({
  id: z.string(),
  title: z.string(),
  draft: QuizDraftContentSchema,
  issues: z.array(DraftIssueSchema),
  /** The draft's version for optimistic concurrency: a save names the one it edited. */
  draftUpdatedAt: instant,
  published: PublishedVersionSchema.nullable(),
  unpublishedChanges: z.boolean(),
});
export type CourseQuizDraft = z.output<typeof CourseQuizDraftSchema>;

export const SaveDraftSchema = z.object({
  draft: QuizDraftContentSchema,
  /** The draftUpdatedAt the editor loaded; a save over a newer draft (another tab) is refused with 409. */
  baseUpdatedAt: instant,
});
export type SaveDraft = z.output<typeof SaveDraftSchema>;

export const PublishRequestSchema = z.object({
  note: storableText(z.string().max(1000)).default(""),
  /** Publish although a parameter task's last "Test this question" found its rubric unfair (or it was never run). */
  acceptUntestedOrUnfair: z.boolean().default(false),
});
export type PublishRequest = z.output<typeof PublishRequestSchema>;

/** Why a publish was refused with 409 `rubric_unfair`: the questions whose tests failed or are missing. */
export const PublishBlockersSchema = z.object({
  questions: z.array(
    z.object({
      questionId: z.string(),
      reason: z.enum(["untested", "unfair", "stale"]),
      message: z.string(),
    }),
  ),
});
export type PublishBlockers = z.output<typeof PublishBlockersSchema>;

export const QuizVersionListSchema = z.object({ versions: z.array(PublishedVersionSchema) });
export type QuizVersionList = z.output<typeof QuizVersionListSchema>;

/** A published version's content, for the difference page (quiz-schema quiz/diff.ts compares two). */
export const QuizVersionContentSchema = z.object({ version: PublishedVersionSchema, content: QuizSchema });
export type QuizVersionContent = z.output<typeof QuizVersionContentSchema>;

// ── reference and preview images of a draft ──

/** Render parameters the way a draft question would show them (the instructor's reference or a figure). */
export const DraftRenderRequestSchema = z.object({
  params: RenderParamsSchema,
  mode: RenderModeSchema,
  size: z.union([z.literal(256), z.literal(512)]).default(512),
});
export type DraftRenderRequest = z.output<typeof DraftRenderRequestSchema>;

// ── live criterion scores ──

/** The drafted question and the settings to score on every criterion that needs no rendering. */
export const CriterionScoresRequestSchema = z.object({
  question: z.unknown(),
  /** e.g. { reference: ..., start: ... }: names the editor chooses. */
  settings: z.record(z.string().max(40), RenderParamsSchema).refine((r) => Object.keys(r).length <= 8, "at most 8"),
});
export type CriterionScoresRequest = z.output<typeof CriterionScoresRequestSchema>;

export const CriterionScoresSchema = z.object({
  /** Per setting name, per criterion id: the points, or null where the criterion needs an image or a person. */
  scores: z.record(
    z.string(),
    z.array(
      z.object({
        criterionId: z.string(),
        points: z.number().nullable(),
        maxPoints: z.number(),
        detail: z.string(),
      }),
    ),
  ),
  issues: z.array(DraftIssueSchema),
});
export type CriterionScores = z.output<typeof CriterionScoresSchema>;

// ── "Test this question" and "Score past answers" ──

export const QuestionTestKindSchema = z.enum(["validity", "past_answers"]);
export type QuestionTestKind = z.infer<typeof QuestionTestKindSchema>;

export const NewQuestionTestSchema = z.object({
  kind: QuestionTestKindSchema,
  questionId: z.string().max(64),
  /** The drafted parameter task exactly as it is now in the editor (it need not be saved). */
  question: z.unknown(),
});
export type NewQuestionTest = z.output<typeof NewQuestionTestSchema>;

/** The groups of the validity set, in the order the table shows them. */
export const TestAnswerGroupSchema = z.enum(["reference", "broken", "perturbed", "start", "random", "past"]);
export type TestAnswerGroup = z.infer<typeof TestAnswerGroupSchema>;

export const QuestionTestRowSchema = z.object({
  group: TestAnswerGroupSchema,
  /** What the answer is, e.g. "cutting broken", "rotated 5 degrees", or a student's alias for past answers. */
  label: z.string(),
  points: z.number(),
  maxPoints: z.number(),
  /** Automatic points only (manual criteria excluded), as a percent of the automatic maximum. */
  percent: z.number(),
  criteria: z.array(z.object({ criterionId: z.string(), points: z.number(), maxPoints: z.number() })),
  /** For past answers: the score the answer has now, to compare. */
  currentPoints: z.number().nullable().optional(),
  /** Set where this row breaks a fairness rule, e.g. "the reference earns 84%, under 90%". */
  warning: z.string().nullable(),
  /** The grader's image of this answer (a GradingImage hash), when kept. */
  imageHash: z.string().nullable().optional(),
});
export type QuestionTestRow = z.output<typeof QuestionTestRowSchema>;

export const QuestionTestResultSchema = z.object({
  rows: z.array(QuestionTestRowSchema),
  /** Every rule the rubric breaks, in words; empty when it is fair. */
  warnings: z.array(z.string()),
  fair: z.boolean(),
});
export type QuestionTestResult = z.output<typeof QuestionTestResultSchema>;

export const QuestionTestSchema = z.object({
  id: z.uuid(),
  kind: QuestionTestKindSchema,
  questionId: z.string(),
  status: z.enum(["queued", "running", "done", "failed"]),
  done: z.number().int(),
  total: z.number().int(),
  result: QuestionTestResultSchema.nullable(),
  detail: z.string().nullable(),
  createdAt: instant,
  finishedAt: instant.nullable(),
  /** The tested question is no longer the draft's (it was edited since). */
  stale: z.boolean(),
});
export type QuestionTest = z.output<typeof QuestionTestSchema>;

export const QuestionTestListSchema = z.object({ tests: z.array(QuestionTestSchema) });
export type QuestionTestList = z.output<typeof QuestionTestListSchema>;

// ── course images ──

export const COURSE_IMAGE_TYPES = ["image/png", "image/jpeg", "image/webp", "image/gif"] as const;
export const COURSE_IMAGE_MAX_BYTES = 5 * 1024 * 1024;

export const CourseImageSchema = z.object({
  id: z.uuid(),
  /** Where question texts link it: `![alt](url)`. Served to members of the course only. */
  url: z.string(),
  originalName: z.string(),
  contentType: z.enum(COURSE_IMAGE_TYPES),
  bytes: z.number().int(),
  width: z.number().int(),
  height: z.number().int(),
  createdAt: instant,
});
export type CourseImage = z.output<typeof CourseImageSchema>;

export const CourseImageListSchema = z.object({
  images: z.array(CourseImageSchema),
  /** Bytes used of the course's image quota. */
  usedBytes: z.number().int(),
  quotaBytes: z.number().int(),
});
export type CourseImageList = z.output<typeof CourseImageListSchema>;

// ── the question bank and import/export ──

export const BankQuestionSchema = z.object({
  id: z.string(),
  title: z.string().nullable(),
  kind: z.enum(["single-choice", "multiple-choice", "text", "parameter-task"]),
  /** The prompt's first line, as text. */
  excerpt: z.string(),
  /** The whole prompt (Markdown), for the bank's preview; only instructors who may copy the question get it. */
  prompt: z.string(),
  points: z.number(),
});
export type BankQuestion = z.output<typeof BankQuestionSchema>;

/** The quizzes of every course where the instructor teaches, and the shipped ones, to copy from. */
export const QuestionBankSchema = z.object({
  sources: z.array(
    z.object({
      /** null for the shipped quizzes. */
      course: z.object({ id: z.uuid(), title: z.string() }).nullable(),
      quizzes: z.array(z.object({ id: z.string(), title: z.string(), questions: z.array(BankQuestionSchema) })),
    }),
  ),
});
export type QuestionBank = z.output<typeof QuestionBankSchema>;

/** Copy questions of a quiz the instructor may read into this quiz's draft (ids are renamed where they clash). */
export const CopyQuestionsSchema = z.object({
  fromQuizId: z.string().max(64),
  questionIds: z.array(z.string().max(64)).min(1).max(200),
});
export type CopyQuestions = z.output<typeof CopyQuestionsSchema>;

export const ImportYamlSchema = z.object({
  /** The quiz file's text, in the shipped format (quizzes/*.yaml). */
  yaml: z.string().max(2_000_000),
  /** The file's name, for messages. */
  fileName: z.string().max(200).default("quiz.yaml"),
});
export type ImportYaml = z.output<typeof ImportYamlSchema>;

/** Why an import was refused: each problem with its line in the file. */
export const ImportIssuesSchema = z.object({
  issues: z.array(z.object({ line: z.number().int().nullable(), path: z.string(), message: z.string() })),
});
export type ImportIssues = z.output<typeof ImportIssuesSchema>;

export const CreatedQuizSchema = z.object({ id: QuizIdSchema });
export type CreatedQuiz = z.output<typeof CreatedQuizSchema>;
