// The demo class: SYNTHETIC students ("Sample student 01" to "19") in the development sign-in's demo course
// (auth/demo-course.ts), each with a submitted attempt of the paper quiz and a response to the paper's survey, so an
// instructor signing in there sees the statistics page filled (docs/statistics.md "The demo class"). Everything goes
// through the app's own functions, as a student's and a TA's requests would: startAttempt, saveAnswer, submitAttempt
// (choice questions scored at submit, parameter answers queued for the real grader), scoreQuestion for the text
// answers and a parameter task's `manual` criterion (writeScore + refreshTotal), the survey's putSurveySettings and
// respond, and setStudentTags. What each student answers is planned in demo-class-plan.ts. Each step is skipped
// when it is done already, so running it again adds nothing; `resetDemoClass` removes the synthetic students.
import {
  SurveySchema,
  type CriterionResult,
  type ParameterTask,
  type Quiz,
  type Survey,
} from "@volumevisual/quiz-schema";
import { DEMO_COURSE, DEV_REGISTRATION, devSubject, ensureDemoPlacements } from "../auth/demo-course.ts";
import { createSession, type Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { startAttempt } from "../quiz/attempts.ts";
import { scoreQuestion } from "../quiz/grading.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { saveAnswer } from "../quiz/save-answer.ts";
import { submitAttempt } from "../quiz/submit.ts";
import { defaultQuizDir, syncQuizzes } from "../quiz/sync.ts";
import { putSurveySettings, respond } from "../survey/placement-survey.ts";
import { setStudentTags, tagsByStudent } from "./tags.ts";
import {
  DEMO_TAG,
  FAMILIAR,
  NOT_FAMILIAR,
  demoStudentName,
  planDemoClass,
  type PlannedStudent,
} from "./demo-class-plan.ts";

export const DEMO_QUIZ = "volumevisual-paper";
export const DEMO_SURVEY = "volumevisual-paper";
/** The placement of the paper quiz in the demo course (ensureDemoPlacements names it "quiz-<quiz id>"). */
export const DEMO_RESOURCE_LINK = `quiz-${DEMO_QUIZ}`;
export const DEMO_STAFF_NAME = "Sample TA";
const STAFF_FEEDBACK = "Scored by the demo class seed (synthetic).";

export interface DemoClassSummary {
  courseId: string;
  placementId: string;
  students: number;
  /** Students whose attempt this run submitted (0 when the class existed already). */
  submitted: number;
  /** Text answers and `manual` criteria a person scored in this run. */
  scoredByStaff: number;
  surveyResponses: number;
  tagged: number;
  /** Parameter answers still waiting for the grader (queued or running) and those it could not grade. */
  waitingForGrader: number;
  failedGrading: number;
  /** Attempts submitted by demo students, for the caller that grades them. */
  attemptIds: string[];
}

type Session = Awaited<ReturnType<typeof createSession>>;

/** Signs a demo person in as the development sign-in does, and drops the session: nobody ever holds its token. */
async function member(db: Db, name: string, role: "student" | "ta"): Promise<Auth> {
  const s: Session = await createSession(db, {
    registration: DEV_REGISTRATION,
    user: { subject: devSubject(name, role), displayName: name },
    course: { ...DEMO_COURSE },
    role,
  });
  await db.session.delete({ where: { id: s.sessionId } });
  return {
    sessionId: s.sessionId,
    userId: s.userId,
    courseId: s.courseId,
    role: s.role,
    displayName: name,
    courseTitle: DEMO_COURSE.title,
    expiresAt: s.expiresAt,
  };
}

async function demoPlacement(db: Db, courseId: string): Promise<string> {
  await ensureDemoPlacements(db, courseId);
  const link = await db.resourceLink.findUnique({
    where: { courseId_resourceLinkId: { courseId, resourceLinkId: DEMO_RESOURCE_LINK } },
    select: { id: true },
  });
  if (!link) throw new Error(`the demo course has no placement of the quiz "${DEMO_QUIZ}" (is quizzes/ complete?)`);
  return link.id;
}

/** Attaches the paper survey (named, after the quiz) unless the placement has it; another survey is an error. */
async function attachedSurvey(db: Db, placementId: string): Promise<Survey> {
  let row = await db.placementSurvey.findUnique({ where: { resourceLinkId: placementId } });
  if (!row) {
    await putSurveySettings(db, placementId, {
      surveyId: DEMO_SURVEY,
      position: "after",
      required: false,
      anonymous: false,
      closesAt: null,
    });
    row = await db.placementSurvey.findUniqueOrThrow({ where: { resourceLinkId: placementId } });
  }
  if (row.surveyId !== DEMO_SURVEY || row.anonymous)
    throw new Error(
      `the demo placement has the ${row.anonymous ? "anonymous " : ""}survey "${row.surveyId}" attached; the demo ` +
        `class needs the named "${DEMO_SURVEY}". Remove it on the placement's settings page, then run this again.`,
    );
  return SurveySchema.parse(row.content);
}

async function takeQuiz(db: Db, auth: Auth, placementId: string, plan: PlannedStudent): Promise<string | null> {
  const done = await db.attempt.findFirst({
    where: { resourceLinkId: placementId, userId: auth.userId, status: "submitted" },
    select: { id: true },
  });
  if (done) return null;
  const placement = await db.resourceLink.findUniqueOrThrow({
    where: { id: placementId },
    select: { id: true, courseId: true, title: true, quizId: true, settings: true },
  });
  const { attempt } = await startAttempt(db, auth, { ...placement, quizId: placement.quizId ?? DEMO_QUIZ });
  for (const [questionId, value] of plan.answers)
    await saveAnswer(db, auth, attempt.id, questionId, { version: 1, value });
  await submitAttempt(db, attempt.id, "student");
  return attempt.id;
}

/** Text answers still waiting for a person get the plan's marks. */
async function scoreTexts(db: Db, staff: Auth, quiz: Quiz, attemptId: string, plan: PlannedStudent): Promise<number> {
  const waiting = await db.questionScore.findMany({
    where: { attemptId, status: { not: "graded" } },
    select: { questionId: true },
  });
  let n = 0;
  for (const { questionId } of waiting) {
    const q = quiz.questions.find((x) => x.id === questionId);
    const points = plan.textPoints.get(questionId);
    if (q?.kind !== "text" || points === undefined) continue;
    await scoreQuestion(db, staff, attemptId, questionId, { points, feedback: STAFF_FEEDBACK });
    n++;
  }
  return n;
}

/**
 * A parameter task the grader scored but left for review (its `manual` criterion): a person keeps the grader's
 * points for every other criterion and gives the plan's points for the manual one, as a TA's review does.
 */
async function finishReviews(
  db: Db,
  staff: Auth,
  quiz: Quiz,
  attemptId: string,
  plan: PlannedStudent,
): Promise<number> {
  const waiting = await db.questionScore.findMany({
    where: { attemptId, status: "needs_review", source: "grader" },
    select: { questionId: true, criteria: true },
  });
  let n = 0;
  for (const w of waiting) {
    const q = quiz.questions.find((x): x is ParameterTask => x.id === w.questionId && x.kind === "parameter-task");
    const manual = plan.manualPoints.get(w.questionId);
    if (!q || !manual) continue;
    const graded = new Map(((w.criteria ?? []) as CriterionResult[]).map((c) => [c.id, c]));
    const criteria = q.rubric.criteria.map((c) => ({
      id: c.id,
      points: c.kind === "manual" ? (manual.get(c.id) ?? 0) : Math.min(c.points, graded.get(c.id)?.points ?? 0),
      comment: c.kind === "manual" ? STAFF_FEEDBACK : (graded.get(c.id)?.comment ?? ""),
    }));
    await scoreQuestion(db, staff, attemptId, w.questionId, { criteria, feedback: STAFF_FEEDBACK });
    n++;
  }
  return n;
}

/** The synthetic students that exist, by name. */
async function demoStudents(db: Db): Promise<Map<string, string>> {
  const names = Array.from({ length: FAMILIAR + NOT_FAMILIAR }, (_, i) => demoStudentName(i));
  const users = await db.user.findMany({
    where: {
      issuer: DEV_REGISTRATION.issuer,
      clientId: DEV_REGISTRATION.clientId,
      subject: { in: names.map((n) => devSubject(n, "student")) },
    },
    select: { id: true, displayName: true },
  });
  return new Map(users.map((u) => [u.displayName, u.id]));
}

export async function seedDemoClass(db: Db): Promise<DemoClassSummary> {
  await syncQuizzes(db, defaultQuizDir);
  const staff = await member(db, DEMO_STAFF_NAME, "ta");
  const placementId = await demoPlacement(db, staff.courseId);
  const survey = await attachedSurvey(db, placementId);
  const { quiz } = await quizVersion(db, await currentQuizVersionId(db, DEMO_QUIZ));
  const plan = planDemoClass(quiz, survey);

  const summary: DemoClassSummary = {
    courseId: staff.courseId,
    placementId,
    students: plan.length,
    submitted: 0,
    scoredByStaff: 0,
    surveyResponses: 0,
    tagged: 0,
    waitingForGrader: 0,
    failedGrading: 0,
    attemptIds: [],
  };
  for (const student of plan) {
    const auth = await member(db, student.name, "student");
    if (await takeQuiz(db, auth, placementId, student)) summary.submitted++;
    const attempt = await db.attempt.findFirstOrThrow({
      where: { resourceLinkId: placementId, userId: auth.userId, status: "submitted" },
      orderBy: { number: "desc" },
      select: { id: true },
    });
    summary.attemptIds.push(attempt.id);
    summary.scoredByStaff += await scoreTexts(db, staff, quiz, attempt.id, student);
    summary.scoredByStaff += await finishReviews(db, staff, quiz, attempt.id, student);

    const responded = await db.surveyCompletion.findUnique({
      where: { resourceLinkId_userId: { resourceLinkId: placementId, userId: auth.userId } },
    });
    if (!responded) {
      await respond(db, auth, placementId, student.survey);
      summary.surveyResponses++;
    }
    if (student.familiar) {
      const tags = (await tagsByStudent(db, staff.courseId, [auth.userId])).get(auth.userId) ?? [];
      if (!tags.includes(DEMO_TAG)) {
        await setStudentTags(db, staff.courseId, auth.userId, { tags: [...tags, DEMO_TAG] });
        summary.tagged++;
      }
    }
  }
  const jobs = await db.gradingJob.groupBy({
    by: ["status"],
    where: { attemptId: { in: summary.attemptIds }, regradeId: null },
    _count: true,
  });
  const count = (s: string) => jobs.find((j) => j.status === s)?._count ?? 0;
  summary.waitingForGrader = count("queued") + count("running");
  summary.failedGrading = count("failed");
  return summary;
}

/** Scores the `manual` criteria of answers the grader has finished since the seed ran (after grading). */
export async function finishDemoReviews(db: Db): Promise<number> {
  const staff = await member(db, DEMO_STAFF_NAME, "ta");
  const placementId = await demoPlacement(db, staff.courseId);
  const survey = await attachedSurvey(db, placementId);
  const { quiz } = await quizVersion(db, await currentQuizVersionId(db, DEMO_QUIZ));
  const plan = planDemoClass(quiz, survey);
  const ids = await demoStudents(db);
  let n = 0;
  for (const student of plan) {
    const userId = ids.get(student.name);
    const attempt = userId
      ? await db.attempt.findFirst({
          where: { resourceLinkId: placementId, userId, status: "submitted" },
          orderBy: { number: "desc" },
          select: { id: true },
        })
      : null;
    if (attempt) n += await finishReviews(db, staff, quiz, attempt.id, student);
  }
  return n;
}

/**
 * Removes the synthetic students with everything of theirs (attempts, scores, grading jobs and tags go with the
 * user; survey answers and completions are removed here, as they hold no foreign key to the user). Real people who
 * signed in to the demo course stay. Returns how many students were removed.
 */
export async function resetDemoClass(db: Db): Promise<number> {
  const ids = [...(await demoStudents(db)).values()];
  if (ids.length === 0) return 0;
  await db.$transaction(async (tx) => {
    await tx.surveyResponse.deleteMany({ where: { userId: { in: ids } } });
    await tx.surveyCompletion.deleteMany({ where: { userId: { in: ids } } });
    await tx.user.deleteMany({ where: { id: { in: ids } } });
  });
  return ids.length;
}
