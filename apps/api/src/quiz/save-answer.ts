// Saving an answer: the hottest route (the player saves every change, debounced). One SQL statement does the work,
// atomically: it share-locks the attempt row only while the attempt is open and within its deadline (+ grace),
// and upserts the answer only if the incoming version is higher than the stored one. So a stale save never
// overwrites a newer one, a save racing a submit either lands before it or is refused, and an acknowledged save
// is committed (synchronous_commit) before the reply leaves. A retry of the same save is answered as a success.
// The share lock waits at most the save's lock timeout (DB_SAVE_LOCK_TIMEOUT_MS) behind a transaction that holds the
// attempt: set_config(..., true) sets lock_timeout for this statement's own transaction, and the filter that calls it
// runs before the row is locked. Past it, Postgres cancels the statement and the client gets 503 with Retry-After
// (db/unavailable.ts) instead of a request that hangs. The same statement appends the saved version to
// "AnswerRevision", so staff can step through every version that was acknowledged, and no other.
import { answerProblem, type SaveAnswerRequest, type SavedAnswer } from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import { saveLockTimeoutMs, sql, type Db } from "../db/client.ts";
import { badRequest, conflict, notFound } from "../http/errors.ts";
import { quizVersion } from "./quiz-store.ts";
import { DEADLINE_GRACE_SECONDS } from "./settings.ts";
import { submitOverdue } from "./submit.ts";

interface AttemptKey {
  userId: string;
  courseId: string;
  quizVersionId: string;
}

// Who owns an attempt and which quiz version it answers never change, so they are cached.
const attemptKeys = new WeakMap<Db, Map<string, AttemptKey>>();
const MAX_KEYS = 100_000;

async function attemptKey(db: Db, attemptId: string): Promise<AttemptKey | null> {
  let cache = attemptKeys.get(db);
  if (!cache) attemptKeys.set(db, (cache = new Map<string, AttemptKey>()));
  const hit = cache.get(attemptId);
  if (hit) return hit;
  const { rows } = await sql(db).query<AttemptKey>(
    `SELECT a."userId", r."courseId", a."quizVersionId"
     FROM "Attempt" a JOIN "ResourceLink" r ON r.id = a."resourceLinkId" WHERE a.id = $1::uuid`,
    [attemptId],
  );
  const key = rows[0] ?? null;
  if (key) {
    if (cache.size >= MAX_KEYS) cache.delete(cache.keys().next().value as string);
    cache.set(attemptId, key);
  }
  return key;
}

export async function saveAnswer(
  db: Db,
  auth: Auth,
  attemptId: string,
  questionId: string,
  save: SaveAnswerRequest,
): Promise<SavedAnswer> {
  const key = await attemptKey(db, attemptId);
  if (!key || key.userId !== auth.userId || key.courseId !== auth.courseId) throw notFound("No such attempt.");
  const { questions } = await quizVersion(db, key.quizVersionId);
  const question = questions.get(questionId);
  if (!question) throw notFound(`This quiz has no question "${questionId}".`);
  const problem = answerProblem(question, save.value);
  if (problem) throw badRequest(problem, "answer_mismatch");

  const json = JSON.stringify(save.value);
  const { rows } = await sql(db).query<{ open: number; version: number | null; savedAt: Date | null }>(
    `WITH open AS (
       SELECT id FROM "Attempt"
       WHERE id = $1::uuid AND status = 'in_progress'
         AND ("deadlineAt" IS NULL OR "deadlineAt" + make_interval(secs => $5) > now())
         AND set_config('lock_timeout', $6, true) IS NOT NULL
       FOR SHARE
     ), saved AS (
       INSERT INTO "Answer" ("attemptId", "questionId", version, value, "savedAt")
       SELECT id, $2, $3, $4::jsonb, now() FROM open
       ON CONFLICT ("attemptId", "questionId") DO UPDATE
         SET version = EXCLUDED.version, value = EXCLUDED.value, "savedAt" = EXCLUDED."savedAt",
             "schemaVersion" = EXCLUDED."schemaVersion"
         WHERE "Answer".version < EXCLUDED.version
       RETURNING "attemptId", "questionId", version, "schemaVersion", value, "savedAt"
     ), revision AS (
       INSERT INTO "AnswerRevision" ("attemptId", "questionId", version, "schemaVersion", value, "savedAt")
       SELECT "attemptId", "questionId", version, "schemaVersion", value, "savedAt" FROM saved
       ON CONFLICT DO NOTHING
     )
     SELECT (SELECT count(*) FROM open)::int AS open, saved.version, saved."savedAt"
     FROM (SELECT 1) AS one LEFT JOIN saved ON true`,
    [attemptId, questionId, save.version, json, DEADLINE_GRACE_SECONDS, `${saveLockTimeoutMs(db)}ms`],
  );
  const row = rows[0];
  if (row && row.version !== null && row.savedAt)
    return { questionId, version: row.version, savedAt: row.savedAt.toISOString() };

  if (!row || row.open === 0) {
    await submitOverdue(db, { attemptId });
    throw conflict(
      "This attempt is closed (submitted, or its time is up); nothing more can be saved.",
      "attempt_closed",
    );
  }
  const { rows: current } = await sql(db).query<{ version: number; savedAt: Date; same: boolean }>(
    `SELECT version, "savedAt", value = $3::jsonb AS same FROM "Answer" WHERE "attemptId" = $1::uuid AND "questionId" = $2`,
    [attemptId, questionId, json],
  );
  const c = current[0];
  if (c && c.version === save.version && c.same)
    return { questionId, version: c.version, savedAt: c.savedAt.toISOString() };
  if (c && c.version > save.version)
    throw conflict(
      `Version ${save.version} is older than the saved version ${c.version} (saved from another tab or device?); reload the attempt.`,
      "stale_version",
    );
  throw conflict(
    `Version ${save.version} was already saved with a different answer; save it as version ${(c?.version ?? save.version) + 1}.`,
    "version_conflict",
  );
}
