// What an LTI link can open: an installed quiz or a data set of the shipped catalogue. The deep-linking picker and
// the link set-up page list them; a launch checks that the one its link names still exists.
import { resolve } from "node:path";
import { cataloguePaths, loadCatalogue, type Catalogue } from "@volumevisual/datasets";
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

export async function quizChoices(db: Db): Promise<QuizChoice[]> {
  const rows = await db.quiz.findMany({ where: { archivedAt: null }, orderBy: { title: "asc" }, select: { id: true } });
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

export async function datasetChoices(config: Pick<Config, "DATASETS_ROOT" | "DATA_DIR">): Promise<DatasetChoice[]> {
  const c = await catalogueFor(config);
  return c.manifest.datasets.map((d) => ({
    id: d.id,
    title: d.title,
    set: d.set,
    domain: d.domain,
    description: d.description,
  }));
}

/** What a quiz or data set id names, or null when it is not installed (any more). */
export async function findContent(
  db: Db,
  config: Pick<Config, "DATASETS_ROOT" | "DATA_DIR">,
  want: { quizId?: string | undefined; datasetId?: string | undefined },
): Promise<LinkContent | null> {
  if (want.quizId) {
    const q = await db.quiz.findUnique({
      where: { id: want.quizId },
      select: { id: true, title: true, archivedAt: true },
    });
    return q && !q.archivedAt ? { kind: "quiz", quizId: q.id, title: q.title } : null;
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
