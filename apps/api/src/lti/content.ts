// What an LTI link can open: a shipped quiz, a published quiz of the link's own course, or a data set of the
// shipped catalogue. The deep-linking picker and the link set-up page list them; a launch checks that the one its
// link names still exists and may be placed in its course (a course quiz never opens in another course).
import { resolve } from "node:path";
import { cataloguePaths, loadCatalogue, type Catalogue } from "@volumevisual/datasets";
import { isCourseVolumeId } from "@volumevisual/quiz-schema";
import type { Config } from "../config.ts";
import { catalogueRoot } from "../datasets/catalogue-root.ts";
import type { Db } from "../db/client.ts";
import { repoRoot } from "../db/migrations.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";

/** Custom parameters a deep-linked content item carries (LTI core 1.3 section 5.4.6), naming what it opens. */
export const CUSTOM_QUIZ = "volumevisual_quiz";
export const CUSTOM_DATASET = "volumevisual_dataset";

export interface QuizChoice {
  id: string;
  title: string;
  description: string;
  questionCount: number;
  maxScore: number;
}

export interface DatasetChoice {
  id: string;
  title: string;
  set: "study" | "quiz";
  domain: string;
  description: string;
}

export type LinkContent =
  { kind: "quiz"; quizId: string; title: string } | { kind: "study"; datasetId: string; title: string };

/** The quizzes a course may place: every shipped one and the course's own published ones, none archived. */
const placeableIn = (courseId: string | null) => ({
  archivedAt: null,
  currentHash: { not: "" },
  OR: [{ courseId: null }, ...(courseId !== null ? [{ courseId }] : [])],
});

export async function quizChoices(db: Db, courseId: string | null): Promise<QuizChoice[]> {
  const rows = await db.quiz.findMany({
    where: placeableIn(courseId),
    orderBy: [{ title: "asc" }, { id: "asc" }],
    select: { id: true },
  });
  const out: QuizChoice[] = [];
  for (const r of rows) {
    const v = await quizVersion(db, await currentQuizVersionId(db, r.id));
    out.push({
      id: r.id,
      title: v.quiz.title,
      description: v.quiz.description ?? "",
      questionCount: v.quiz.questions.length,
      maxScore: v.maxScore,
    });
  }
  return out;
}

const catalogues = new Map<string, Promise<Catalogue>>();

export function catalogueFor(config: Pick<Config, "DATASETS_ROOT" | "DATA_DIR">): Promise<Catalogue> {
  const root = catalogueRoot(config.DATASETS_ROOT);
  let c = catalogues.get(root);
  if (!c) {
    c = loadCatalogue(cataloguePaths({ root, cache: resolve(repoRoot, config.DATA_DIR, "datasets") }));
    c.catch(() => catalogues.delete(root));
    catalogues.set(root, c);
  }
  return c;
}

/** The catalogue's data sets, then (given the course) the volumes shared to that course, newest first. */
export async function datasetChoices(
  config: Pick<Config, "DATASETS_ROOT" | "DATA_DIR">,
  course?: { db: Db; courseId: string },
): Promise<DatasetChoice[]> {
  const c = await catalogueFor(config);
  const shipped = c.manifest.datasets.map((d) => ({
    id: d.id,
    title: d.title,
    set: d.set,
    domain: d.domain,
    description: d.description,
  }));
  if (!course) return shipped;
  const shared = await course.db.courseVolume.findMany({
    where: { courseId: course.courseId, state: "ready" },
    orderBy: { createdAt: "desc" },
    select: { id: true, title: true, description: true },
  });
  return [
    ...shipped,
    ...shared.map((v) => ({
      id: v.id,
      title: v.title,
      set: "study" as const,
      domain: "scientific" as const,
      description: v.description || "Shared to this course by its instructor.",
    })),
  ];
}

/** Why a quiz cannot be placed in a course, for the person who tried: gone, another course's, or unpublished. */
export type QuizRefusal = "missing" | "other_course" | "unpublished";

/**
 * What a quiz or data set id names, or null when it is not installed (any more); a quiz also only when the
 * course (null: one not known yet) may place it. `refusal` says why a quiz was refused.
 */
export async function findContent(
  db: Db,
  config: Pick<Config, "DATASETS_ROOT" | "DATA_DIR">,
  want: { quizId?: string | undefined; datasetId?: string | undefined },
  courseId: string | null,
  refusal?: { reason?: QuizRefusal },
): Promise<LinkContent | null> {
  if (want.quizId) {
    const q = await db.quiz.findUnique({
      where: { id: want.quizId },
      select: { id: true, title: true, archivedAt: true, courseId: true, currentHash: true },
    });
    const reason: QuizRefusal | null =
      !q || q.archivedAt
        ? "missing"
        : q.courseId !== null && q.courseId !== courseId
          ? "other_course"
          : q.currentHash === ""
            ? "unpublished"
            : null;
    if (reason === null && q) return { kind: "quiz", quizId: q.id, title: q.title };
    if (refusal) refusal.reason = reason ?? "missing";
    return null;
  }
  if (want.datasetId && isCourseVolumeId(want.datasetId)) {
    // A course's shared volume is linked only from that course.
    const v = courseId
      ? await db.courseVolume.findFirst({
          where: { id: want.datasetId, courseId, state: "ready" },
          select: { id: true, title: true },
        })
      : null;
    return v ? { kind: "study", datasetId: v.id, title: v.title } : null;
  }
  if (want.datasetId) {
    const d = (await catalogueFor(config)).get(want.datasetId);
    return d ? { kind: "study", datasetId: d.id, title: d.title } : null;
  }
  return null;
}

/** The quiz or data set a launch's link names: custom parameters first, then the target link's query. */
export function requestedContent(
  custom: Record<string, string>,
  targetLinkUri: string | null,
): { quizId?: string; datasetId?: string } | null {
  if (custom[CUSTOM_QUIZ]) return { quizId: custom[CUSTOM_QUIZ] };
  if (custom[CUSTOM_DATASET]) return { datasetId: custom[CUSTOM_DATASET] };
  if (targetLinkUri && URL.canParse(targetLinkUri)) {
    const q = new URL(targetLinkUri).searchParams;
    const quiz = q.get("quiz");
    const dataset = q.get("dataset");
    if (quiz) return { quizId: quiz };
    if (dataset) return { datasetId: dataset };
  }
  return null;
}
