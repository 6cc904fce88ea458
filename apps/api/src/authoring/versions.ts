// The published versions of a course quiz: numbered 1, 2, ... in publish order, immutable, each with who published
// it and their note. The version students get is the one the quiz's currentHash names (publish.ts).
import type { PublishedVersion, QuizVersionContent } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { notFound } from "../http/errors.ts";
import { quizVersion } from "../quiz/quiz-store.ts";

const versionColumns = {
  id: true,
  quizId: true,
  number: true,
  contentHash: true,
  createdAt: true,
  note: true,
  publishedById: true,
} as const;

interface VersionRow {
  id: string;
  quizId: string;
  number: number | null;
  contentHash: string;
  createdAt: Date;
  note: string;
  publishedById: string | null;
}

async function summaries(db: Db, rows: VersionRow[]): Promise<PublishedVersion[]> {
  const userIds = [...new Set(rows.flatMap((r) => (r.publishedById ? [r.publishedById] : [])))];
  const users = await db.user.findMany({ where: { id: { in: userIds } }, select: { id: true, displayName: true } });
  const names = new Map(users.map((u) => [u.id, u.displayName]));
  const out: PublishedVersion[] = [];
  for (const r of rows) {
    const v = await quizVersion(db, r.id);
    out.push({
      id: r.id,
      number: r.number ?? 0,
      publishedAt: r.createdAt.toISOString(),
      publishedBy: r.publishedById ? (names.get(r.publishedById) ?? null) : null,
      note: r.note,
      questionCount: v.quiz.questions.length,
      maxScore: v.maxScore,
    });
  }
  return out;
}

/** The version each quiz's students get now, by quiz id (quizzes never published are left out). */
export async function currentVersions(
  db: Db,
  quizzes: readonly { id: string; currentHash: string }[],
): Promise<Map<string, PublishedVersion>> {
  const published = quizzes.filter((q) => q.currentHash !== "");
  if (published.length === 0) return new Map();
  const rows = await db.quizVersion.findMany({
    where: { OR: published.map((q) => ({ quizId: q.id, contentHash: q.currentHash })), number: { not: null } },
    select: versionColumns,
  });
  const list = await summaries(db, rows);
  return new Map(rows.map((r, i) => [r.quizId, list[i]!]));
}

export async function currentVersion(
  db: Db,
  quiz: { id: string; currentHash: string },
): Promise<PublishedVersion | null> {
  return (await currentVersions(db, [quiz])).get(quiz.id) ?? null;
}

/** Every published version of the quiz, newest first. */
export async function listVersions(db: Db, quizId: string): Promise<PublishedVersion[]> {
  const rows = await db.quizVersion.findMany({
    where: { quizId, number: { not: null } },
    orderBy: { number: "desc" },
    select: versionColumns,
  });
  return summaries(db, rows);
}

/** One version with its content (answer keys included: only instructors reach it). */
export async function versionContent(db: Db, quizId: string, number: number): Promise<QuizVersionContent> {
  const row = await db.quizVersion.findFirst({ where: { quizId, number }, select: versionColumns });
  if (!row) throw notFound(`This quiz has no version ${number}.`);
  const [version] = await summaries(db, [row]);
  return { version: version!, content: (await quizVersion(db, row.id)).quiz };
}
