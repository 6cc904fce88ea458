// The grading overview of one placement (GET /api/placements/:id/grading-overview): every student by every
// question, each cell's grading state and points, progress per question, and who may release. A class of 200 by
// 21 questions is a handful of statements whatever its size (students, cells, releasable counts, the roster), never
// one per student: docs/grading.md "The grading overview" gives the measured time. The row of a student with several
// attempts is their latest submitted one. Under anonymous grading TAs (and instructors who ask) get aliases
// (dashboard/aliases.ts), no names or user ids, in the stable random order.
import {
  REVIEWED_STATES,
  type GradingOverview,
  type OverviewCell,
  type OverviewCellState,
  type OverviewQuestion,
  type OverviewStudent,
  type Question,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { placementSettings } from "../quiz/attempts.ts";
import { round } from "../quiz/grading.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { parseOverrides } from "../quiz/settings.ts";
import { gradingOrderKey, studentAlias } from "./aliases.ts";
import { releasePermission } from "./release.ts";

export interface PersonRow {
  userId: string | null;
  /** The roster's `user_id` (LTI `sub`), or the user's subject. */
  subject: string | null;
  displayName: string;
  email: string | null;
  attempts: number;
  running: boolean;
  attemptId: string | null;
  number: number | null;
  submittedAt: Date | null;
  releasedAt: Date | null;
  score: number | null;
  maxScore: number | null;
}

/** Everyone to list: students with attempts at the placement, and the course roster's active students. */
export async function placementPeople(db: Db, placementId: string, courseId: string): Promise<PersonRow[]> {
  const withAttempts = await db.$queryRaw<PersonRow[]>`
    WITH people AS (
      SELECT "userId", count(*)::int AS attempts, bool_or(status = 'in_progress') AS running
      FROM "Attempt" WHERE "resourceLinkId" = ${placementId}::uuid GROUP BY "userId"
    ), latest AS (
      SELECT DISTINCT ON ("userId") id, "userId", number, "submittedAt", "releasedAt", score, "maxScore"
      FROM "Attempt" WHERE "resourceLinkId" = ${placementId}::uuid AND status = 'submitted'
      ORDER BY "userId", number DESC
    )
    SELECT u.id::text AS "userId", u.subject, u."displayName", u.email, p.attempts, p.running,
      l.id::text AS "attemptId", l.number, l."submittedAt", l."releasedAt", l.score, l."maxScore"
    FROM people p JOIN "User" u ON u.id = p."userId" LEFT JOIN latest l ON l."userId" = p."userId"`;
  // A roster member is the user with their `sub` from the course's own registration (User's unique key).
  const roster = await db.$queryRaw<
    { subject: string; displayName: string; email: string | null; userId: string | null }[]
  >`
    SELECT r.subject, r."displayName", r.email, u.id::text AS "userId"
    FROM "RosterMember" r JOIN "Course" c ON c.id = r."courseId"
    LEFT JOIN "User" u ON u.issuer = c.issuer AND u."clientId" = c."clientId" AND u.subject = r.subject
    WHERE r."courseId" = ${courseId}::uuid AND r.role = 'student' AND r.status = 'active'`;
  const seen = new Set(withAttempts.map((p) => p.userId));
  const people = [...withAttempts];
  for (const r of roster) {
    if (r.userId && seen.has(r.userId)) continue;
    people.push({
      userId: r.userId,
      subject: r.subject,
      displayName: r.displayName,
      email: r.email,
      attempts: 0,
      running: false,
      attemptId: null,
      number: null,
      submittedAt: null,
      releasedAt: null,
      score: null,
      maxScore: null,
    });
  }
  return people;
}

/** The salted identity of a person for aliases and order: the user id, or for one who never launched, the roster's. */
export const aliasSubject = (p: Pick<PersonRow, "userId" | "subject">) => p.userId ?? `roster:${p.subject ?? ""}`;

/** People sorted as a page lists them: by name, or (names hidden) in the placement's stable random order. */
export function sortPeople<T extends Pick<PersonRow, "userId" | "subject" | "displayName">>(
  people: T[],
  salt: string,
  hidden: boolean,
): T[] {
  const key = (p: T) => (hidden ? gradingOrderKey(salt, aliasSubject(p)) : p.displayName.toLocaleLowerCase());
  return [...people].sort((a, b) => {
    const ka = key(a);
    const kb = key(b);
    return ka < kb ? -1 : ka > kb ? 1 : aliasSubject(a) < aliasSubject(b) ? -1 : 1;
  });
}

export interface CellRow {
  attemptId: string;
  questionId: string;
  status: "pending" | "needs_review" | "graded";
  points: number | null;
  maxPoints: number;
  source: "auto" | "grader" | "staff" | null;
  reviewed: boolean;
  released: boolean;
  answered: boolean;
  job: "queued" | "running" | "done" | "failed" | null;
}

/** Every question score of the placement's latest submitted attempt per student, in one statement. */
async function latestCells(db: Db, placementId: string): Promise<CellRow[]> {
  return db.$queryRaw<CellRow[]>`
    WITH latest AS (
      SELECT DISTINCT ON ("userId") id, "releasedAt" FROM "Attempt"
      WHERE "resourceLinkId" = ${placementId}::uuid AND status = 'submitted' ORDER BY "userId", number DESC
    )
    SELECT s."attemptId"::text AS "attemptId", s."questionId", s.status::text AS status, s.points, s."maxPoints",
      s.source::text AS source, s."reviewedAt" IS NOT NULL AS reviewed,
      (s."releasedAt" IS NOT NULL OR l."releasedAt" IS NOT NULL) AS released,
      EXISTS (SELECT 1 FROM "Answer" an WHERE an."attemptId" = s."attemptId" AND an."questionId" = s."questionId")
        AS answered,
      (SELECT j.status::text FROM "GradingJob" j
        WHERE j."attemptId" = s."attemptId" AND j."questionId" = s."questionId" AND j."regradeId" IS NULL
        ORDER BY j."createdAt" DESC, j.id DESC LIMIT 1) AS job
    FROM latest l JOIN "QuestionScore" s ON s."attemptId" = l.id`;
}

const isChoice = (q: Pick<Question, "kind">) => q.kind === "single-choice" || q.kind === "multiple-choice";

/** A cell's state (the meanings are in OverviewCellStateSchema and docs/grading.md). */
export function cellState(q: Pick<Question, "kind">, c: Omit<CellRow, "attemptId" | "questionId">): OverviewCellState {
  // Submit scores an empty answer 0 at once ("No answer was saved."): nothing to review either way.
  if (!c.answered || (c.source === "auto" && !isChoice(q))) return "not_answered";
  if (c.status === "graded") {
    if (c.source === "staff") return "staff";
    if (c.source === "auto") return "auto";
    return c.reviewed ? "reviewed" : "grader";
  }
  if (c.status === "needs_review") return "needs_review";
  if (c.job === "failed") return "failed";
  if (c.job === "queued" || c.job === "running") return "queued";
  // Pending with no grader job: a text answer (or a parameter answer the grader never took) waits for a person.
  return "needs_review";
}

export async function gradingOverview(
  db: Db,
  auth: Auth,
  p: PlacementRow,
  options: { names?: "show" | "hide" | undefined },
): Promise<GradingOverview> {
  const { quizVersionId } = await placementSettings(db, p);
  const version = await quizVersion(db, quizVersionId);
  const link = await db.resourceLink.findUniqueOrThrow({
    where: { id: p.id },
    select: {
      gradingSalt: true,
      ltiServices: { select: { lineItemUrl: true, lineItemsUrl: true } },
      course: { select: { ltiContext: { select: { courseId: true } } } },
    },
  });
  const anonymousGrading = parseOverrides(p.settings).anonymousGrading === true;
  const canToggle = auth.role === "instructor";
  const hidden = anonymousGrading && (!canToggle || options.names === "hide");
  const [people, cells, releasable, release] = await Promise.all([
    placementPeople(db, p.id, p.courseId),
    latestCells(db, p.id),
    db.$queryRaw<{ questionId: string; n: number }[]>`
      SELECT s."questionId", count(*)::int AS n FROM "QuestionScore" s JOIN "Attempt" a ON a.id = s."attemptId"
      WHERE a."resourceLinkId" = ${p.id}::uuid AND a.status = 'submitted' AND a."releasedAt" IS NULL
        AND s.status = 'graded' AND s."releasedAt" IS NULL
      GROUP BY s."questionId"`,
    releasePermission(db, auth),
  ]);

  const questions = version.quiz.questions;
  const byAttempt = new Map<string, Map<string, CellRow>>();
  for (const c of cells) {
    let m = byAttempt.get(c.attemptId);
    if (!m) byAttempt.set(c.attemptId, (m = new Map<string, CellRow>()));
    m.set(c.questionId, c);
  }
  const cellCounts = Object.fromEntries(
    (["grader", "needs_review", "staff", "reviewed", "auto", "queued", "failed", "not_answered"] as const).map((s) => [
      s,
      0,
    ]),
  ) as Record<OverviewCellState, number>;
  const progress = new Map(
    questions.map((q) => [q.id, { reviewed: 0, total: 0, needsReview: 0, failed: 0, released: 0 }]),
  );

  const students: OverviewStudent[] = sortPeople(people, link.gradingSalt, hidden).map((person) => {
    const alias = studentAlias(link.gradingSalt, aliasSubject(person));
    const stored = person.attemptId ? (byAttempt.get(person.attemptId) ?? new Map<string, CellRow>()) : null;
    const rowCells: OverviewCell[] = [];
    let points = 0;
    if (stored)
      for (const q of questions) {
        const c = stored.get(q.id);
        if (!c) continue;
        const state = cellState(q, c);
        rowCells.push({ questionId: q.id, state, points: c.points, maxPoints: c.maxPoints, released: c.released });
        points += c.points ?? 0;
        cellCounts[state]++;
        const pr = progress.get(q.id)!;
        pr.total++;
        if (REVIEWED_STATES.includes(state)) pr.reviewed++;
        if (state === "needs_review") pr.needsReview++;
        if (state === "failed") pr.failed++;
        if (c.released) pr.released++;
      }
    const name = person.displayName || person.email || person.subject || alias;
    return {
      key: hidden || !person.userId ? alias : person.userId,
      userId: hidden ? null : person.userId,
      name: hidden ? alias : name,
      alias,
      progress: person.attemptId ? "submitted" : person.attempts > 0 ? "in_progress" : "not_started",
      attempt: person.attemptId
        ? {
            id: person.attemptId,
            number: person.number!,
            submittedAt: person.submittedAt?.toISOString() ?? null,
            releasedAt: person.releasedAt?.toISOString() ?? null,
            score: person.score,
            maxScore: person.maxScore!,
          }
        : null,
      attempts: person.attempts,
      running: person.running,
      points: round(points),
      cells: rowCells,
    };
  });

  const releasableBy = new Map(releasable.map((r) => [r.questionId, r.n]));
  const overviewQuestions: OverviewQuestion[] = questions.map((q, i) => ({
    id: q.id,
    number: i + 1,
    kind: q.kind,
    maxPoints: q.points,
    ...progress.get(q.id)!,
    releasable: releasableBy.get(q.id) ?? 0,
  }));
  const count = (s: OverviewStudent["progress"]) => students.filter((st) => st.progress === s).length;
  return {
    placement: { id: p.id, title: p.title, quizTitle: version.quiz.title, maxScore: version.maxScore },
    questions: overviewQuestions,
    students,
    names: { anonymousGrading, hidden, canToggle },
    release,
    gradePassback: !link.course.ltiContext
      ? "no_lms"
      : link.ltiServices?.lineItemUrl || link.ltiServices?.lineItemsUrl
        ? "ags"
        : "no_ags",
    counts: {
      students: students.length,
      notStarted: count("not_started"),
      inProgress: count("in_progress"),
      submitted: count("submitted"),
      cells: cellCounts,
    },
  };
}
