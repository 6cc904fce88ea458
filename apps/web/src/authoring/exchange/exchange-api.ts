// The reuse calls of the authoring API (apps/api routes/authoring-exchange.ts): the question bank, copying
// questions into a draft, importing a quiz file, and the export addresses. Replies are parsed with the shared
// schemas of packages/quiz-schema api/authoring.ts; a refused import's issues are the error's `details`, parsed
// with ImportIssuesSchema.
import {
  CourseQuizDraftSchema,
  CreatedQuizSchema,
  ImportIssuesSchema,
  QuestionBankSchema,
  type CourseQuizDraft,
  type ImportIssues,
  type QuestionBank,
} from "@volumevisual/quiz-schema";
import { callJson } from "../../lib/http/call-json.ts";
import { HttpError } from "../../lib/http/http-error.ts";

const enc = encodeURIComponent;

export const fetchQuestionBank = (signal?: AbortSignal): Promise<QuestionBank> =>
  callJson(QuestionBankSchema, "GET", "/api/authoring/bank", undefined, signal);

export const copyQuestions = (quizId: string, fromQuizId: string, questionIds: string[]): Promise<CourseQuizDraft> =>
  callJson(CourseQuizDraftSchema, "POST", `/api/authoring/quizzes/${enc(quizId)}/copy-questions`, {
    fromQuizId,
    questionIds,
  });

export type ImportOutcome = { id: string } | { issues: ImportIssues["issues"] };

/** The new quiz's id, or the file's problems with their lines (any other refusal throws). */
export async function importQuizFile(yaml: string, fileName: string): Promise<ImportOutcome> {
  try {
    return await callJson(CreatedQuizSchema, "POST", "/api/authoring/quizzes/import", { yaml, fileName });
  } catch (err) {
    if (err instanceof HttpError && err.status === 422 && err.code === "import_invalid") {
      const parsed = ImportIssuesSchema.safeParse(err.details);
      if (parsed.success) return { issues: parsed.data.issues };
    }
    throw err;
  }
}

export type ExportFormat = "yaml" | "qti.zip" | "moodle.xml";

/** Where a browser downloads an export: the draft, or a published version by its number. */
export const exportUrl = (quizId: string, format: ExportFormat, version?: number): string =>
  `/api/authoring/quizzes/${enc(quizId)}/export.${format}${version === undefined ? "" : `?version=${version}`}`;
