// Quiz files -> database, at start: each file's parsed content is stored as an immutable QuizVersion keyed by its
// content hash, and the quiz points at the newest. An edited file becomes a new version that new attempts use;
// running and past attempts keep the version they started with. Invalid files are logged with file:line and
// skipped, keeping the version already stored. Several API processes may start at once: an advisory lock
// serializes the sync.
import { dirname } from "node:path";
import { fileURLToPath } from "node:url";
import type { Db } from "../db/client.ts";
import type { Logger } from "../logger.ts";
import { formatIssue, loadQuizDirectory, quizFileName, type QuizFileError } from "./load-yaml.ts";
import { QUIZ_SCHEMA_VERSION } from "@volumevisual/quiz-schema";

/** Where the shipped quizzes live: `quizzes/` at the repository root. */
export const defaultQuizDir = fileURLToPath(new URL("../../../../quizzes/", import.meta.url));

const SYNC_LOCK = 0x7651_7a31; // "vQz1"

export interface SyncResult {
  synced: { id: string; file: string; changed: boolean }[];
  errors: QuizFileError[];
  archived: string[];
}

export async function syncQuizzes(db: Db, dir: string, log?: Logger): Promise<SyncResult> {
  const { quizzes, errors } = loadQuizDirectory(dir);
  for (const err of errors) for (const issue of err.issues) log?.error({ quizFile: issue.file }, formatIssue(issue));
  const failedFiles = new Set(errors.flatMap((e) => e.issues.map((i) => i.file)));
  const result = await db.$transaction(
    async (tx) => {
      await tx.$executeRaw`SELECT pg_advisory_xact_lock(${SYNC_LOCK})`;
      const synced: SyncResult["synced"] = [];
      for (const { quiz, file, hash } of quizzes) {
        const existing = await tx.quiz.findUnique({
          where: { id: quiz.id },
          select: { currentHash: true, courseId: true },
        });
        // A file must never take over a course's own quiz of the same id (those ids are "c-" and random).
        if (existing?.courseId) {
          log?.error({ quizFile: file }, `${file}: the id "${quiz.id}" is a course's quiz; rename the file's id`);
          continue;
        }
        await tx.quizVersion.upsert({
          where: { quizId_contentHash: { quizId: quiz.id, contentHash: hash } },
          create: {
            quiz: {
              connectOrCreate: {
                where: { id: quiz.id },
                create: { id: quiz.id, title: quiz.title, sourcePath: file, currentHash: hash },
              },
            },
            contentHash: hash,
            schemaVersion: QUIZ_SCHEMA_VERSION,
            content: quiz,
          },
          update: {},
        });
        await tx.quiz.update({
          where: { id: quiz.id },
          data: { title: quiz.title, sourcePath: file, currentHash: hash, archivedAt: null },
        });
        synced.push({ id: quiz.id, file, changed: existing?.currentHash !== hash });
      }
      // A quiz of this directory whose file is gone (not merely broken) is archived: no new placements, old ones
      // stay readable. Quizzes synced from other directories are not this sync's business.
      const present = new Set(quizzes.map((q) => q.quiz.id));
      const here = quizFileName(dir.replace(/\/+$/, ""));
      // Course quizzes (apps/api/src/authoring/) have no file: only shipped ones can have lost theirs.
      const stale = await tx.quiz.findMany({
        where: { archivedAt: null, courseId: null },
        select: { id: true, sourcePath: true },
      });
      const archived = stale
        .filter((q) => dirname(q.sourcePath) === here && !present.has(q.id) && !failedFiles.has(q.sourcePath))
        .map((q) => q.id);
      if (archived.length > 0)
        await tx.quiz.updateMany({ where: { id: { in: archived } }, data: { archivedAt: new Date() } });
      return { synced, archived };
    },
    { timeout: 60_000 },
  );
  for (const s of result.synced) log?.info({ quiz: s.id, file: s.file, changed: s.changed }, "quiz synced");
  return { ...result, errors };
}
