// The quiz editor's and the quiz list's calls to the authoring API (apps/api routes under /api/authoring/quizzes).
// Every reply is parsed with the shared schemas of packages/quiz-schema api/authoring.ts, here and nowhere else;
// a refusal becomes an HttpError (lib/http/http-error.ts) whose `details` the callers parse with the schema the
// route documents (publishBlockers, publishIssues below).
import {
  CourseQuizDraftSchema,
  CourseQuizListSchema,
  CreatedQuizSchema,
  DraftIssueSchema,
  PublishBlockersSchema,
  PublishedVersionSchema,
  QuizVersionListSchema,
  type CourseQuizDraft,
  type CourseQuizList,
  type DraftIssue,
  type NewCourseQuiz,
  type PublishBlockers,
  type PublishedVersion,
  type PublishRequest,
  type QuizDraftContent,
  type QuizVersionList,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import { callJson } from "../lib/http/call-json.ts";
import { HttpError } from "../lib/http/http-error.ts";

export { HttpError };

const enc = encodeURIComponent;
const base = "/api/authoring/quizzes";
/** Replies whose body the editor does not read (it reloads what it shows). */
const Ignored = z.unknown();

export const listCourseQuizzes = (signal?: AbortSignal): Promise<CourseQuizList> =>
  callJson(CourseQuizListSchema, "GET", base, undefined, signal);

export async function createCourseQuiz(request: NewCourseQuiz): Promise<string> {
  return (await callJson(CreatedQuizSchema, "POST", base, request)).id;
}

export async function renameCourseQuiz(quizId: string, title: string): Promise<void> {
  await callJson(Ignored, "PATCH", `${base}/${enc(quizId)}`, { title });
}

export async function deleteCourseQuiz(quizId: string): Promise<void> {
  await callJson(Ignored, "DELETE", `${base}/${enc(quizId)}`);
}

export const fetchDraft = (quizId: string, signal?: AbortSignal): Promise<CourseQuizDraft> =>
  callJson(CourseQuizDraftSchema, "GET", `${base}/${enc(quizId)}`, undefined, signal);

export const saveDraft = (
  quizId: string,
  draft: QuizDraftContent,
  baseUpdatedAt: string,
  options: { keepalive?: boolean } = {},
): Promise<CourseQuizDraft> =>
  options.keepalive
    ? keepaliveSave(quizId, draft, baseUpdatedAt)
    : callJson(CourseQuizDraftSchema, "PUT", `${base}/${enc(quizId)}/draft`, { draft, baseUpdatedAt });

/** A save sent as the page goes away: `keepalive` lets it outlive the page (small drafts only, as browsers allow). */
async function keepaliveSave(quizId: string, draft: QuizDraftContent, baseUpdatedAt: string) {
  const res = await fetch(`${base}/${enc(quizId)}/draft`, {
    method: "PUT",
    credentials: "same-origin",
    keepalive: true,
    headers: { "content-type": "application/json" },
    body: JSON.stringify({ draft, baseUpdatedAt }),
  });
  if (!res.ok) throw new HttpError(res.status, `The server answered ${res.status}.`);
  return CourseQuizDraftSchema.parse(await res.json());
}

export const publishQuiz = (quizId: string, request: PublishRequest): Promise<PublishedVersion> =>
  callJson(PublishedVersionSchema, "POST", `${base}/${enc(quizId)}/publish`, request);

export const fetchVersions = (quizId: string, signal?: AbortSignal): Promise<QuizVersionList> =>
  callJson(QuizVersionListSchema, "GET", `${base}/${enc(quizId)}/versions`, undefined, signal);

/** The questions whose rubric tests keep a publish back (409 `rubric_unfair`), or null for any other error. */
export function publishBlockers(err: unknown): PublishBlockers | null {
  if (!(err instanceof HttpError) || err.status !== 409 || err.code !== "rubric_unfair") return null;
  const parsed = PublishBlockersSchema.safeParse(err.details);
  return parsed.success ? parsed.data : { questions: [] };
}

const IssuesDetailsSchema = z.object({ issues: z.array(DraftIssueSchema) });

/** The draft's issues a publish was refused for (422), or null for any other error. */
export function publishIssues(err: unknown): DraftIssue[] | null {
  if (!(err instanceof HttpError) || err.status !== 422) return null;
  const parsed = IssuesDetailsSchema.safeParse(err.details);
  if (parsed.success) return parsed.data.issues;
  const list = z.array(DraftIssueSchema).safeParse(err.details);
  return list.success ? list.data : [];
}

/** A save refused because another tab or window saved this draft after this one loaded it. */
export const isStaleDraft = (err: unknown): boolean => err instanceof HttpError && err.status === 409;
