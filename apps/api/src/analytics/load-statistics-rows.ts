// The rows a placement's statistics are computed from (analytics/placement-statistics.ts), read from Postgres in
// three statements whatever the class size: the submitted attempts, the counted attempts' question scores (every
// source: choice scoring at submit, the grader, a person), and their saved choice and parameter answers. Which
// attempt of a student counts is `chooseAttempts`; docs/statistics.md "Which attempt counts" says the same.
import {
  ANSWER_SCHEMA_VERSION,
  type AttemptChoice,
  type Question,
  type Quiz,
  type ScoreSource,
  type ScoreStatus,
} from "@volumevisual/quiz-schema";
import { sql, type Db } from "../db/client.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { storedAnswerValue } from "../quiz/answers-read.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import type { CriterionPoints, StatisticsCell, StatisticsRow } from "./placement-statistics.ts";

export interface SubmittedAttempt {
  id: string;
  userId: string;
  number: number;
  /** The attempt's total once every question is graded (refreshTotal in quiz/grading.ts), else null. */
  score: number | null;
  quizVersionId: string;
}

/**
 * The attempts that count, in the order of their student and number: `first` and `last` by attempt number, `best`
 * the highest total (an attempt still waiting for a score has none and ranks below any total; a tie goes to the
 * later attempt), `all` every one.
 */
export function chooseAttempts(attempts: readonly SubmittedAttempt[], choice: AttemptChoice): SubmittedAttempt[] {
  const sorted = [...attempts].sort((a, b) =>
    a.userId < b.userId ? -1 : a.userId > b.userId ? 1 : a.number - b.number,
  );
  if (choice === "all") return sorted;
  const chosen = new Map<string, SubmittedAttempt>();
  for (const a of sorted) {
    const held = chosen.get(a.userId);
    const better =
      !held || choice === "last" || (choice === "best" && (a.score ?? -Infinity) >= (held.score ?? -Infinity));
    if (better) chosen.set(a.userId, a);
  }
  return [...chosen.values()];
}

interface ScoreRow {
  attemptId: string;
  questionId: string;
  status: ScoreStatus;
  points: number | null;
  maxPoints: number;
  source: ScoreSource | null;
  criteria: unknown;
}

interface AnswerRow {
  attemptId: string;
  questionId: string;
  version: number;
  schemaVersion: number;
  value: unknown;
  savedAt: Date;
}

/**
 * The options a saved choice answer chose. One saved in the current answer schema is as the schema parsed it (the
 * save path stores the parsed value), so its ids are read as they are; an older one goes through the migration path.
 * Nothing is chosen where it cannot be read.
 */
function chosenOptions(stored: AnswerRow): string[] {
  const v = stored.value as { kind?: unknown; optionId?: unknown; optionIds?: unknown } | null;
  if (stored.schemaVersion === ANSWER_SCHEMA_VERSION && v !== null && typeof v === "object") {
    if (v.kind === "single-choice" && (typeof v.optionId === "string" || v.optionId === null))
      return v.optionId === null ? [] : [v.optionId];
    if (v.kind === "multiple-choice" && Array.isArray(v.optionIds) && v.optionIds.every((id) => typeof id === "string"))
      return v.optionIds;
  }
  try {
    const a = storedAnswerValue(stored);
    return a.kind === "single-choice"
      ? a.optionId === null
        ? []
        : [a.optionId]
      : a.kind === "multiple-choice"
        ? a.optionIds
        : [];
  } catch {
    return [];
  }
}

/**
 * A parameter answer for parameterDistributions: the value alone when it was saved in the current answer schema
 * (the save path stored it as the schema parsed it, so it is taken without a second parse of ~0.3 ms), else the
 * row, which it reads through the migration path.
 */
const parameterAnswer = (stored: AnswerRow): unknown =>
  stored.schemaVersion === ANSWER_SCHEMA_VERSION
    ? stored.value
    : { value: stored.value, schemaVersion: stored.schemaVersion };

/**
 * The criteria results writeScore stored (CriterionResult[]), as far as the statistics read them: a result without
 * a criterion id and numeric points is skipped. Read by hand: a zod parse of 3,500 answers' criteria costs a
 * few hundred milliseconds, and this JSON is the server's own.
 */
export function readCriteria(json: unknown): CriterionPoints[] {
  if (!Array.isArray(json)) return [];
  return json.flatMap((c: unknown) => {
    if (typeof c !== "object" || c === null) return [];
    const { id, points, maxPoints, pending } = c as Record<string, unknown>;
    return typeof id === "string" && typeof points === "number" && typeof maxPoints === "number"
      ? [{ id, points, maxPoints, pending: pending === true }]
      : [];
  });
}

export interface StatisticsRows {
  quiz: Quiz;
  rows: StatisticsRow[];
}

/**
 * The counted rows of a placement. Their questions are those of the attempts' quiz version; when the counted
 * attempts span versions (the file was edited mid-term), the quiz's current version's, matched by question id.
 */
export async function loadStatisticsRows(
  db: Db,
  placement: PlacementRow,
  choice: AttemptChoice,
): Promise<StatisticsRows> {
  const submitted = await db.attempt.findMany({
    where: { resourceLinkId: placement.id, status: "submitted" },
    select: { id: true, userId: true, number: true, score: true, quizVersionId: true },
  });
  const counted = chooseAttempts(submitted, choice);
  const versions = [...new Set(counted.map((a) => a.quizVersionId))];
  const versionId = versions.length === 1 ? versions[0]! : await currentQuizVersionId(db, placement.quizId);
  const { quiz, questions } = await quizVersion(db, versionId);
  const ids = counted.map((a) => a.id);
  const withAnswers = quiz.questions.filter((q) => q.kind !== "text").map((q) => q.id);
  const tasks = quiz.questions.filter((q) => q.kind === "parameter-task").map((q) => q.id);
  // On the plain pool (db/client.ts `sql`): a class of 500 is 10,500 scores and 7,500 answers (5 MB of JSON),
  // which Prisma's row mapping makes several times slower. Only parameter tasks' criteria are read.
  const [{ rows: scores }, { rows: answers }] = await Promise.all([
    sql(db).query<ScoreRow>(
      `SELECT "attemptId"::text AS "attemptId", "questionId", status::text AS status, points, "maxPoints",
         source::text AS source, CASE WHEN "questionId" = ANY($2::text[]) THEN criteria END AS criteria
       FROM "QuestionScore" WHERE "attemptId" = ANY($1::uuid[])`,
      [ids, tasks],
    ),
    sql(db).query<AnswerRow>(
      `SELECT "attemptId"::text AS "attemptId", "questionId", version, "schemaVersion", value, "savedAt"
       FROM "Answer" WHERE "attemptId" = ANY($1::uuid[]) AND "questionId" = ANY($2::text[])`,
      [ids, withAnswers],
    ),
  ]);
  const answerOf = new Map(answers.map((a) => [`${a.attemptId}/${a.questionId}`, a]));
  const cells = new Map<string, Map<string, StatisticsCell>>(ids.map((id) => [id, new Map()]));
  for (const s of scores) {
    const q: Question | undefined = questions.get(s.questionId);
    if (!q) continue;
    const stored = answerOf.get(`${s.attemptId}/${s.questionId}`);
    cells.get(s.attemptId)!.set(s.questionId, {
      status: s.status,
      points: s.points,
      maxPoints: s.maxPoints,
      source: s.source,
      criteria: q.kind === "parameter-task" ? readCriteria(s.criteria) : [],
      chosen: stored && (q.kind === "single-choice" || q.kind === "multiple-choice") ? chosenOptions(stored) : [],
      parameterAnswer: stored && q.kind === "parameter-task" ? parameterAnswer(stored) : null,
    });
  }
  return { quiz, rows: counted.map((a) => ({ attemptId: a.id, userId: a.userId, cells: cells.get(a.id)! })) };
}
