// How stored scores, grader images and grading jobs read in the API: QuestionScore rows become the shared
// QuestionScoreSchema, with the grader's images as URLs that name their content and the latest grading job.
import {
  CriterionResultSchema,
  GradingFailureReasonSchema,
  type GradedImages,
  type GradingJobView,
  type QuestionScore,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import type { Db } from "../db/client.ts";

type Tx = Parameters<Parameters<Db["$transaction"]>[0]>[0];

export const parseCriteria = (json: unknown) => z.array(CriterionResultSchema).catch([]).parse(json);

/** What QuestionScore.images holds: the GradingImage hashes of the grader's three images. */
export const StoredImagesSchema = z.object({
  mode: z.enum(["dvr", "ir"]),
  width: z.number().int(),
  height: z.number().int(),
  similarity: z.number().nullable(),
  student: z.string(),
  reference: z.string(),
  difference: z.string(),
});
export type StoredImages = z.output<typeof StoredImagesSchema>;

export const GRADED_IMAGE_NAMES = ["student", "reference", "difference"] as const;
export type GradedImageName = (typeof GRADED_IMAGE_NAMES)[number];

export function parseStoredImages(json: unknown): StoredImages | null {
  const parsed = StoredImagesSchema.safeParse(json);
  return parsed.success ? parsed.data : null;
}

/** The grader's images as URLs; `v` names the content, so a URL's image never changes and can be cached. */
export function imagesView(attemptId: string, questionId: string, json: unknown): GradedImages | null {
  const s = parseStoredImages(json);
  if (!s) return null;
  const url = (name: GradedImageName) =>
    `/api/attempts/${attemptId}/questions/${questionId}/images/${name}.png?v=${s[name].slice(0, 16)}`;
  return {
    mode: s.mode,
    width: s.width,
    height: s.height,
    similarity: s.similarity,
    student: url("student"),
    reference: url("reference"),
    difference: url("difference"),
  };
}

export interface JobRow {
  id: string;
  status: "queued" | "running" | "done" | "failed";
  reason: string | null;
  detail: string | null;
  tries: number;
  maxTries: number;
  createdAt: Date;
  finishedAt: Date | null;
}

export function jobView(j: JobRow): GradingJobView {
  const reason = GradingFailureReasonSchema.safeParse(j.reason);
  return {
    id: j.id,
    state: j.status,
    reason: reason.success ? reason.data : null,
    detail: j.detail,
    tries: j.tries,
    maxTries: j.maxTries,
    createdAt: j.createdAt.toISOString(),
    finishedAt: j.finishedAt?.toISOString() ?? null,
  };
}

export const jobColumns = {
  id: true,
  status: true,
  reason: true,
  detail: true,
  tries: true,
  maxTries: true,
  createdAt: true,
  finishedAt: true,
} as const;

/**
 * Who gave each question's score, by question id: the stored author, else, for a person's score stored without
 * one (written before quiz/grading.ts writeScore required it), the person of its latest change in the history.
 */
async function staffAuthors(
  db: Db | Tx,
  attemptId: string,
  rows: readonly { questionId: string; source: string | null; gradedById: string | null }[],
): Promise<Map<string, string>> {
  const authors = new Map(rows.flatMap((r) => (r.gradedById ? [[r.questionId, r.gradedById] as const] : [])));
  const unnamed = rows.filter((r) => r.source === "staff" && !r.gradedById).map((r) => r.questionId);
  if (unnamed.length === 0) return authors;
  const changes = await db.scoreChange.findMany({
    where: { attemptId, questionId: { in: unnamed }, source: "staff", byUserId: { not: null } },
    orderBy: [{ at: "asc" }, { id: "asc" }],
    select: { questionId: true, byUserId: true },
  });
  for (const c of changes) if (c.byUserId) authors.set(c.questionId, c.byUserId);
  return authors;
}

/** Every question score of an attempt, with the graders' names, images and the grader's latest job per question. */
export async function scoresOf(db: Db | Tx, attemptId: string): Promise<QuestionScore[]> {
  const rows = await db.questionScore.findMany({ where: { attemptId }, orderBy: { questionId: "asc" } });
  const authors = await staffAuthors(db, attemptId, rows);
  const graderIds = [...new Set(authors.values())];
  const graders = new Map(
    (await db.user.findMany({ where: { id: { in: graderIds } }, select: { id: true, displayName: true } })).map((u) => [
      u.id,
      u,
    ]),
  );
  const jobs = await db.gradingJob.findMany({
    where: { attemptId, regradeId: null },
    orderBy: { createdAt: "asc" },
    select: { ...jobColumns, questionId: true },
  });
  const latestJob = new Map(jobs.map((j) => [j.questionId, j]));
  return rows.map((s) => {
    const job = latestJob.get(s.questionId);
    return {
      questionId: s.questionId,
      status: s.status,
      points: s.points,
      maxPoints: s.maxPoints,
      source: s.source,
      answerVersion: s.answerVersion,
      criteria: parseCriteria(s.criteria),
      feedback: s.feedback,
      gradedBy: graders.get(authors.get(s.questionId) ?? "") ?? null,
      gradedAt: s.gradedAt ? s.gradedAt.toISOString() : null,
      images: imagesView(attemptId, s.questionId, s.images),
      job: job ? jobView(job) : null,
    };
  });
}
