// Question tests as the authoring API shows them: starting one on a drafted parameter task of a course quiz, the
// list of a question's tests (newest first) and one test, each marked `stale` when the tested question is no longer
// the one in the stored draft. The tested question is kept exactly as ParameterTaskSchema parsed it, so that the
// publish checks (authoring/publish-checks.ts) match a draft to its test by canonical JSON.
import {
  ParameterTaskSchema,
  QuestionTestResultSchema,
  type DraftIssue,
  type NewQuestionTest,
  type ParameterTask,
  type QuestionTest,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../../auth/session.ts";
import type { Db } from "../../db/client.ts";
import { gradingGroup } from "../../grading/jobs.ts";
import { conflict, notFound, unprocessable } from "../../http/errors.ts";
import { canonicalJson } from "../../quiz/load-yaml.ts";
import { MAX_PENDING_PER_COURSE } from "./queue.ts";
import { validitySet } from "./validity-set.ts";

type Row = Awaited<ReturnType<Db["questionTest"]["findFirstOrThrow"]>>;

/** The session course's own quiz, with its draft; 404 for a shipped quiz or another course's. */
async function courseQuiz(db: Db, auth: Auth, quizId: string) {
  const quiz = await db.quiz.findFirst({
    where: { id: quizId, courseId: auth.courseId },
    select: { id: true, draft: true },
  });
  if (!quiz) throw notFound("This course has no quiz with that id.");
  return quiz;
}

/**
 * The drafted question, parsed; 422 `invalid_question` when it is not valid, with every problem as a DraftIssue
 * (its path in the question) in `details.issues`, as the editor shows a draft's issues.
 */
export function parseTestedQuestion(body: NewQuestionTest): ParameterTask {
  const parsed = ParameterTaskSchema.safeParse(body.question);
  if (!parsed.success) {
    const issues: DraftIssue[] = parsed.error.issues.map((i) => ({
      path: i.path.map((p) => (typeof p === "number" ? p : String(p))),
      message: i.message,
    }));
    const first = issues
      .slice(0, 3)
      .map((i) => `${i.path.join(".") || "question"}: ${i.message}`)
      .join("; ");
    throw unprocessable(`The question cannot be tested until it is valid (${first}).`, "invalid_question", { issues });
  }
  if (parsed.data.id !== body.questionId)
    throw unprocessable(`The question's id is "${parsed.data.id}", not "${body.questionId}".`, "invalid_question", {
      issues: [{ path: ["id"], message: `must be "${body.questionId}"` }],
    });
  return parsed.data;
}

/** The draft's question of that id as ParameterTaskSchema parses it, as canonical JSON; null when it has none. */
function draftQuestionJson(draft: unknown, questionId: string): string | null {
  const questions = (draft as { questions?: unknown } | null)?.questions;
  if (!Array.isArray(questions)) return null;
  const q: unknown = (questions as unknown[]).find((x) => (x as { id?: unknown } | null)?.id === questionId);
  const parsed = ParameterTaskSchema.safeParse(q);
  return parsed.success ? canonicalJson(parsed.data) : null;
}

function view(row: Row, draftJson: string | null): QuestionTest {
  const result = row.result === null ? null : QuestionTestResultSchema.safeParse(row.result);
  return {
    id: row.id,
    kind: row.kind,
    questionId: row.questionId,
    status: row.status,
    done: row.done,
    total: row.total,
    result: result?.success ? result.data : null,
    detail: row.detail,
    createdAt: row.createdAt.toISOString(),
    finishedAt: row.finishedAt?.toISOString() ?? null,
    stale: draftJson === null || canonicalJson(row.question) !== draftJson,
  };
}

export async function startQuestionTest(
  db: Db,
  auth: Auth,
  quizId: string,
  body: NewQuestionTest,
): Promise<QuestionTest> {
  const quiz = await courseQuiz(db, auth, quizId);
  const question = parseTestedQuestion(body);
  const pending = await db.questionTest.findMany({
    where: { courseId: auth.courseId, status: { in: ["queued", "running"] } },
  });
  // Pressing the button again while the same test waits shows that test instead of queueing it twice.
  const json = canonicalJson(question);
  const same = pending.find(
    (t) =>
      t.quizId === quizId &&
      t.kind === body.kind &&
      t.questionId === body.questionId &&
      canonicalJson(t.question) === json,
  );
  const draftJson = draftQuestionJson(quiz.draft, body.questionId);
  if (same) return view(same, draftJson);
  if (pending.length >= MAX_PENDING_PER_COURSE)
    throw conflict(
      `This course already has ${pending.length} question tests waiting; try again when one of them has finished.`,
      "too_many_tests",
    );
  const row = await db.questionTest.create({
    data: {
      courseId: auth.courseId,
      quizId,
      questionId: body.questionId,
      kind: body.kind,
      question,
      groupKey: gradingGroup(question),
      // A validity test's size is known now; past answers are counted when the worker collects them.
      total: body.kind === "validity" ? validitySet(question).length : 0,
      createdById: auth.userId,
    },
  });
  return view(row, draftJson);
}

export async function listQuestionTests(
  db: Db,
  auth: Auth,
  quizId: string,
  questionId: string | undefined,
): Promise<QuestionTest[]> {
  const quiz = await courseQuiz(db, auth, quizId);
  const rows = await db.questionTest.findMany({
    where: { quizId, courseId: auth.courseId, ...(questionId !== undefined && { questionId }) },
    orderBy: [{ createdAt: "desc" }, { id: "desc" }],
    take: 50,
  });
  const drafts = new Map<string, string | null>();
  return rows.map((r) => {
    if (!drafts.has(r.questionId)) drafts.set(r.questionId, draftQuestionJson(quiz.draft, r.questionId));
    return view(r, drafts.get(r.questionId)!);
  });
}

export async function getQuestionTest(db: Db, auth: Auth, quizId: string, testId: string): Promise<QuestionTest> {
  const quiz = await courseQuiz(db, auth, quizId);
  const row = await db.questionTest.findFirst({ where: { id: testId, quizId, courseId: auth.courseId } });
  if (!row) throw notFound("This quiz has no question test with that id.");
  return view(row, draftQuestionJson(quiz.draft, row.questionId));
}
