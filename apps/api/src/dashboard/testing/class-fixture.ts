// A small class for the dashboard's integration tests: students who submit chosen answers through the API (as the
// quiz player does), and direct writes for what the grader or a roster sync would have written.
import type { AttemptView, StudentParameterTask } from "@volumevisual/quiz-schema";
import type { Client } from "../../testing/clients.ts";
import type { TestCourse } from "../../testing/course.ts";
import type { TestServer } from "../../testing/test-server.ts";

export type Answers = Record<string, "correct" | "wrong" | "text" | "initial">;

/** Starts an attempt, saves the answers and submits it (unless `submit` is false); returns the attempt's id. */
export async function attemptWith(
  course: TestCourse,
  student: Client,
  answers: Answers,
  submit = true,
): Promise<string> {
  const started = await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
  if (started.status !== 201) throw new Error(`start: ${started.status} ${JSON.stringify(started.body)}`);
  const { attempt, quiz } = started.body;
  for (const [questionId, how] of Object.entries(answers)) {
    const q = quiz.questions.find((x) => x.id === questionId);
    if (!q) throw new Error(`no question ${questionId}`);
    const value =
      how === "text"
        ? { kind: "text", text: `An answer to ${questionId}.` }
        : how === "initial"
          ? { kind: "parameter-task", params: (q as StudentParameterTask).scene.initial }
          : questionId === "q2"
            ? { kind: "single-choice", optionId: how === "correct" ? "c" : "a" }
            : null;
    if (!value) throw new Error(`no ${how} answer for ${questionId} in this fixture`);
    const saved = await student.call("PUT", `/api/attempts/${attempt.id}/answers/${questionId}`, { version: 1, value });
    if (saved.status !== 200) throw new Error(`save ${questionId}: ${saved.status} ${JSON.stringify(saved.body)}`);
  }
  if (submit) {
    const done = await student.call("POST", `/api/attempts/${attempt.id}/submit`);
    if (done.status !== 200) throw new Error(`submit: ${done.status}`);
  }
  return attempt.id;
}

/** What the automatic grader writes when it has scored an answer (and, with `reviewedBy`, a person accepted it). */
export async function graderScored(
  server: TestServer,
  attemptId: string,
  questionId: string,
  points: number,
  extra: { reviewedBy?: string; criteria?: unknown[]; feedback?: string } = {},
): Promise<void> {
  const db = server.ctx.db();
  await db.gradingJob.updateMany({
    where: { attemptId, questionId },
    data: { status: "done", finishedAt: new Date() },
  });
  await db.questionScore.update({
    where: { attemptId_questionId: { attemptId, questionId } },
    data: {
      status: "graded",
      points,
      source: "grader",
      gradedAt: new Date(),
      criteria: (extra.criteria ?? []) as object[],
      feedback: extra.feedback ?? "",
      ...(extra.reviewedBy && { reviewedById: extra.reviewedBy, reviewedAt: new Date() }),
    },
  });
  await refreshAttemptScore(server, attemptId);
}

/** The grader gave up on an answer (its latest job failed). */
export async function graderFailed(server: TestServer, attemptId: string, questionId: string): Promise<void> {
  await server.ctx.db().gradingJob.updateMany({
    where: { attemptId, questionId },
    data: { status: "failed", reason: "timeout", finishedAt: new Date() },
  });
}

/** The attempt's total as quiz/grading.ts refreshTotal keeps it (without releasing). */
async function refreshAttemptScore(server: TestServer, attemptId: string): Promise<void> {
  const db = server.ctx.db();
  const scores = await db.questionScore.findMany({ where: { attemptId } });
  const total = scores.every((s) => s.status === "graded") ? scores.reduce((n, s) => n + (s.points ?? 0), 0) : null;
  await db.attempt.update({ where: { id: attemptId }, data: { score: total } });
}

/** A roster member as an NRPS sync stores it. */
export async function rosterMember(
  server: TestServer,
  course: TestCourse,
  m: { subject: string; displayName: string; email?: string; role?: "student" | "ta"; status?: "active" | "inactive" },
): Promise<void> {
  await server.ctx.db().rosterMember.create({
    data: {
      courseId: course.courseId,
      subject: m.subject,
      displayName: m.displayName,
      email: m.email ?? null,
      ltiRoles: [],
      role: m.role ?? "student",
      status: m.status ?? "active",
      syncedAt: new Date(),
    },
  });
}

export async function subjectOf(server: TestServer, userId: string): Promise<string> {
  return (await server.ctx.db().user.findUniqueOrThrow({ where: { id: userId }, select: { subject: true } })).subject;
}
