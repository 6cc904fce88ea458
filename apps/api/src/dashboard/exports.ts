// The placement's scores as CSV, for staff: per student and question with each criterion's points (the latest
// submitted attempt per student, as the grading overview shows it), and a gradebook for an LMS without Assignment
// and Grade Services (one row per student with the total the LMS would have been sent: their latest released
// attempt's). RFC 4180: comma-separated, CRLF line ends, a cell with a comma, quote or line break quoted with its
// quotes doubled; UTF-8 with a byte order mark, which spreadsheets need to read names right. A text cell that
// starts with = + - @ (or a tab or carriage return) gets a leading apostrophe, so a spreadsheet never runs a
// student's text as a formula (OWASP "CSV Injection"); numbers the server writes are left as numbers.
import type { Db } from "../db/client.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { placementSettings } from "../quiz/attempts.ts";
import { round } from "../quiz/grading.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { parseCriteria } from "../quiz/score-views.ts";
import { aliasSubject, placementPeople, sortPeople } from "./overview.ts";
import { studentAlias } from "./aliases.ts";

const FORMULA_START = /^[=+\-@\t\r]/;

/** One CSV cell: text guarded against formulas and quoted where needed; numbers as they are; null empty. */
export function csvCell(value: string | number | null): string {
  if (value === null) return "";
  if (typeof value === "number") return Number.isFinite(value) ? String(value) : "";
  const text = FORMULA_START.test(value) ? `'${value}` : value;
  return /[",\r\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

export const csvLine = (cells: (string | number | null)[]) => `${cells.map(csvCell).join(",")}\r\n`;
export const CSV_BOM = "\uFEFF";

export interface ExportOptions {
  /** Aliases instead of names (anonymous grading, as the overview shows it to this caller). */
  hideNames: boolean;
}

async function context(db: Db, p: PlacementRow) {
  const { quizVersionId } = await placementSettings(db, p);
  const version = await quizVersion(db, quizVersionId);
  const { gradingSalt } = await db.resourceLink.findUniqueOrThrow({
    where: { id: p.id },
    select: { gradingSalt: true },
  });
  return { version, salt: gradingSalt };
}

/** One row per student and question of their latest submitted attempt. */
export async function scoresCsv(db: Db, p: PlacementRow, options: ExportOptions): Promise<string> {
  const { version, salt } = await context(db, p);
  const people = sortPeople(
    (await placementPeople(db, p.id, p.courseId)).filter((x) => x.attemptId !== null),
    salt,
    options.hideNames,
  );
  const rows = await db.$queryRaw<
    {
      attemptId: string;
      questionId: string;
      points: number | null;
      maxPoints: number;
      source: string | null;
      status: string;
      criteria: unknown;
      feedback: string;
    }[]
  >`
    WITH latest AS (
      SELECT DISTINCT ON ("userId") id FROM "Attempt"
      WHERE "resourceLinkId" = ${p.id}::uuid AND status = 'submitted' ORDER BY "userId", number DESC
    )
    SELECT s."attemptId"::text AS "attemptId", s."questionId", s.points, s."maxPoints", s.source::text AS source,
      s.status::text AS status, s.criteria, s.feedback
    FROM latest l JOIN "QuestionScore" s ON s."attemptId" = l.id`;
  const byAttempt = new Map<string, Map<string, (typeof rows)[number]>>();
  for (const r of rows) {
    let m = byAttempt.get(r.attemptId);
    if (!m) byAttempt.set(r.attemptId, (m = new Map<string, (typeof rows)[number]>()));
    m.set(r.questionId, r);
  }
  let out =
    CSV_BOM + csvLine(["student", "attempt", "question", "points", "max", "source", "status", "criteria", "feedback"]);
  for (const person of people) {
    const name = options.hideNames
      ? studentAlias(salt, aliasSubject(person))
      : person.displayName || person.email || person.subject || "";
    const scores = byAttempt.get(person.attemptId!);
    for (const q of version.quiz.questions) {
      const s = scores?.get(q.id);
      if (!s) continue;
      const criteria = parseCriteria(s.criteria)
        .map((c) => `${c.id}:${c.pending ? "pending" : c.points}`)
        .join("; ");
      out += csvLine([name, person.number, q.id, s.points, s.maxPoints, s.source, s.status, criteria, s.feedback]);
    }
  }
  return out;
}

/** One row per student: name, email, LMS subject, and the total of their latest released attempt. */
export async function gradebookCsv(db: Db, p: PlacementRow): Promise<string> {
  const { version, salt } = await context(db, p);
  const people = sortPeople(await placementPeople(db, p.id, p.courseId), salt, false);
  const released = await db.$queryRaw<{ userId: string; score: number | null; maxScore: number }[]>`
    SELECT DISTINCT ON ("userId") "userId"::text AS "userId", score, "maxScore" FROM "Attempt"
    WHERE "resourceLinkId" = ${p.id}::uuid AND status = 'submitted' AND "releasedAt" IS NOT NULL
    ORDER BY "userId", "releasedAt" DESC, number DESC`;
  const byUser = new Map(released.map((r) => [r.userId, r]));
  let out = CSV_BOM + csvLine(["name", "email", "lms_subject", "total", "max", "percent"]);
  for (const person of people) {
    const r = person.userId ? byUser.get(person.userId) : undefined;
    const max = r?.maxScore ?? version.maxScore;
    const total = r?.score ?? null;
    const percent = total === null || max <= 0 ? null : Math.round((total / max) * 1000) / 10;
    out += csvLine([
      person.displayName || person.email || person.subject || "",
      person.email,
      person.subject,
      total === null ? null : round(total),
      max,
      percent,
    ]);
  }
  return out;
}
