// Authorization of every API route for every kind of caller. The table below must name every route the API
// declares (the first test fails otherwise), so a new route cannot ship without its rules. Callers: nobody signed
// in; students A and B, a TA and an instructor of course X; a student and an instructor of course Y. Resources
// belong to course X: a placement, A's running attempt, B's submitted attempt. Every reply to a student or to
// nobody is also searched for answer keys, rubrics, reference parameters and notes.
import { createHash } from "node:crypto";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { defaultRenderParams, type AttemptView } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { newCourseQuizId, starterQuiz } from "../authoring/course-quizzes.ts";
import { courseImageUrl, imageFileName } from "../authoring/images/course-images.ts";
import { diskImageStorage } from "../authoring/images/image-storage.ts";
import { publishCourseQuiz } from "../authoring/publish.ts";
import { declaredRoutes } from "../http/api-route.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { anonymous, type Client } from "../testing/clients.ts";
import { testCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { courseImageDir } from "./course-images.ts";
import { createUpload, uploadOffset } from "../course-volumes/testing/tus-client.ts";

type Actor = "anon" | "studentA" | "studentB" | "ta" | "instructor" | "studentY" | "instructorY";
const ACTORS: Actor[] = ["anon", "studentA", "studentB", "ta", "instructor", "studentY", "instructorY"];

interface Ids {
  placementX: string;
  attemptA: string;
  attemptB: string;
  studentB: string;
  /** A failed grading job of B's attempt, and two ready regrades of the placement (one to apply, one to cancel). */
  jobB: string;
  regradeToApply: string;
  regradeToCancel: string;
  /** Rubric items of q1 (one to edit, one to remove) and comments of q1 (one to use, one to delete). */
  rubricItem: string;
  rubricItemToDelete: string;
  commentToUse: string;
  commentToDelete: string;
  /** Regrade requests on B's attempt: one open (to escalate), one escalated (for an instructor to resolve). */
  requestOpen: string;
  requestEscalated: string;
  /** Course X's images: one to fetch (its URL), one to delete. */
  courseImageUrl: string;
  courseImageToDelete: string;
  /** An unfinished upload of course X's, to delete (course-volumes/). */
  courseVolumeToDelete: string;
  /** Course quizzes of course X: one published (version 1), one to save a draft of, one to publish, one to delete. */
  courseQuiz: string;
  courseQuizDraft: { id: string; updatedAt: string };
  courseQuizToPublish: string;
  courseQuizToDelete: string;
  /** A course quiz of X whose draft holds the paper's q6, a finished question test of it, and q6 to test. */
  testQuiz: string;
  questionTest: string;
  testQuestion: unknown;
}

interface Rule {
  path: (ids: Ids) => string;
  /** The request body, or a function of the fixture's ids for a body that names them. */
  body?: unknown;
  /** Expected status per actor, in ACTORS order. */
  expect: [number, number, number, number, number, number, number];
}

const saveBody = { version: 1, value: { kind: "single-choice", optionId: "c" } };
const renderParams = defaultRenderParams({ dataset: { id: "synthetic:sphere?size=16" }, valueRange: [0, 255] });
/** A 1x1 PNG, standing in for an image the grader stored. */
const TINY_PNG = Buffer.from(
  "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==",
  "base64",
);

// 401 unauthenticated, 403 wrong role, 404 not in your course / not yours.
const RULES: Record<string, Rule> = {
  "get /session": { path: () => "/api/session", expect: [401, 200, 200, 200, 200, 200, 200] },
  "get /dev/sign-in": { path: () => "/api/dev/sign-in", expect: [200, 200, 200, 200, 200, 200, 200] },
  "post /dev/sign-in": {
    path: () => "/api/dev/sign-in",
    body: { name: "Someone new", role: "student" },
    expect: [201, 201, 201, 201, 201, 201, 201],
  },
  "get /quizzes": { path: () => "/api/quizzes", expect: [401, 403, 403, 200, 200, 403, 200] },
  "get /placements": { path: () => "/api/placements", expect: [401, 200, 200, 200, 200, 200, 200] },
  // Course-scoped by the session: course Y's instructor places the shipped quiz in Y, never in X.
  "post /placements": {
    path: () => "/api/placements",
    body: { quizId: "volumevisual-paper", title: "Placed by the authorization test" },
    expect: [401, 403, 403, 403, 201, 403, 201],
  },
  "get /placeable-quizzes": { path: () => "/api/placeable-quizzes", expect: [401, 403, 403, 403, 200, 403, 200] },
  "get /placements/:placementId": {
    path: (i) => `/api/placements/${i.placementX}`,
    expect: [401, 200, 200, 200, 200, 404, 404],
  },
  "put /placements/:placementId/settings": {
    path: (i) => `/api/placements/${i.placementX}/settings`,
    body: {},
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /placements/:placementId/quiz": {
    path: (i) => `/api/placements/${i.placementX}/quiz`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/accommodations": {
    path: (i) => `/api/placements/${i.placementX}/accommodations`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "put /placements/:placementId/accommodations/:userId": {
    path: (i) => `/api/placements/${i.placementX}/accommodations/${i.studentB}`,
    body: { extraTimeMinutes: 10 },
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "delete /placements/:placementId/accommodations/:userId": {
    path: (i) => `/api/placements/${i.placementX}/accommodations/${i.studentB}`,
    expect: [401, 403, 403, 403, 204, 403, 404],
  },
  "get /placements/:placementId/student-tags": {
    path: (i) => `/api/placements/${i.placementX}/student-tags`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "put /placements/:placementId/student-tags/:userId": {
    path: (i) => `/api/placements/${i.placementX}/student-tags/${i.studentB}`,
    body: { tags: ["repeating"] },
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/attempts": {
    path: (i) => `/api/placements/${i.placementX}/attempts`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/my-attempts": {
    path: (i) => `/api/placements/${i.placementX}/my-attempts`,
    expect: [401, 200, 200, 403, 403, 404, 403],
  },
  "post /placements/:placementId/attempts": {
    path: (i) => `/api/placements/${i.placementX}/attempts`,
    // A resumes her running attempt (200); B, whose attempt is submitted, starts a second one (201).
    expect: [401, 200, 201, 403, 403, 404, 403],
  },
  // The grader's image of B's answer: staff always, B only once the scores are released, which the release rules
  // below do (so this one comes first).
  "get /attempts/:attemptId/questions/:questionId/images/:name.png": {
    path: (i) => `/api/attempts/${i.attemptB}/questions/q6/images/student.png`,
    expect: [401, 404, 403, 200, 200, 404, 404],
  },
  // TAs release only where the course's instructor lets them (Course.taCanRelease, off in this course).
  "post /placements/:placementId/release": {
    path: (i) => `/api/placements/${i.placementX}/release`,
    body: {},
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /attempts/:attemptId": {
    path: (i) => `/api/attempts/${i.attemptA}`,
    expect: [401, 200, 404, 200, 200, 404, 404],
  },
  "put /attempts/:attemptId/answers/:questionId": {
    path: (i) => `/api/attempts/${i.attemptA}/answers/q2`,
    body: saveBody,
    expect: [401, 200, 404, 403, 403, 404, 403],
  },
  "post /attempts/:attemptId/submit": {
    path: (i) => `/api/attempts/${i.attemptB}/submit`,
    expect: [401, 404, 200, 200, 200, 404, 404],
  },
  "get /attempts/:attemptId/review": {
    path: (i) => `/api/attempts/${i.attemptB}/review`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "put /attempts/:attemptId/scores/:questionId": {
    path: (i) => `/api/attempts/${i.attemptB}/scores/q1`,
    body: { points: 50 },
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /attempts/:attemptId/release": {
    path: (i) => `/api/attempts/${i.attemptB}/release`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /placements/:placementId/grading": {
    path: (i) => `/api/placements/${i.placementX}/grading`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /placements/:placementId/grading/retry": {
    path: (i) => `/api/placements/${i.placementX}/grading/retry`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /grading-jobs/:jobId/retry": {
    path: (i) => `/api/grading-jobs/${i.jobB}/retry`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /attempts/:attemptId/questions/:questionId/history": {
    path: (i) => `/api/attempts/${i.attemptB}/questions/q1/history`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/questions/:questionId/queue": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/queue`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/questions/:questionId/answers/:attemptId": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/answers/${i.attemptB}`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  // q2 is a choice question, scored in full at submit: there is a score to accept.
  "post /placements/:placementId/questions/:questionId/answers/:attemptId/accept": {
    path: (i) => `/api/placements/${i.placementX}/questions/q2/answers/${i.attemptB}/accept`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /placements/:placementId/questions/:questionId/group-score": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/group-score`,
    body: (i: Ids) => ({ attemptIds: [i.attemptB], score: { points: 40 } }),
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/questions/:questionId/rubric-items": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/rubric-items?attemptIds=${i.attemptB}`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  // Before any item is added, so the order names every item of q1.
  "put /placements/:placementId/questions/:questionId/rubric-items/order": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/rubric-items/order`,
    body: (i: Ids) => ({ itemIds: [i.rubricItemToDelete, i.rubricItem] }),
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  // TAs add items while grading; only instructors change existing ones (and so re-score).
  "post /placements/:placementId/questions/:questionId/rubric-items": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/rubric-items`,
    body: { points: 2, description: "Mentions opacity", graderNote: "secret note" },
    expect: [401, 403, 403, 201, 201, 403, 404],
  },
  "post /placements/:placementId/questions/:questionId/rubric-scores": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/rubric-scores`,
    body: (i: Ids) => ({ attemptIds: [i.attemptB], itemIds: [i.rubricItem] }),
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/rubric-items/:itemId/rescore-preview": {
    path: (i) => `/api/placements/${i.placementX}/rubric-items/${i.rubricItem}/rescore-preview?points=3`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "post /placements/:placementId/rubric-items/:itemId/versions": {
    path: (i) => `/api/placements/${i.placementX}/rubric-items/${i.rubricItem}/versions`,
    body: { expectedVersion: 1, points: 3, reason: "worth more" },
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "delete /placements/:placementId/rubric-items/:itemId": {
    path: (i) => `/api/placements/${i.placementX}/rubric-items/${i.rubricItemToDelete}`,
    expect: [401, 403, 403, 403, 204, 403, 404],
  },
  "get /placements/:placementId/questions/:questionId/comments": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/comments`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /placements/:placementId/questions/:questionId/comments": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/comments`,
    body: { text: "Name the technique." },
    expect: [401, 403, 403, 201, 201, 403, 404],
  },
  "post /placements/:placementId/comments/:commentId/use": {
    path: (i) => `/api/placements/${i.placementX}/comments/${i.commentToUse}/use`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  // The TA deletes it; for the instructor after the TA it is gone.
  "delete /placements/:placementId/comments/:commentId": {
    path: (i) => `/api/placements/${i.placementX}/comments/${i.commentToDelete}`,
    expect: [401, 403, 403, 204, 404, 403, 404],
  },
  "get /placements/:placementId/regrades": {
    path: (i) => `/api/placements/${i.placementX}/regrades`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /placements/:placementId/regrades": {
    path: (i) => `/api/placements/${i.placementX}/regrades`,
    body: { questionId: "q2" },
    expect: [401, 403, 403, 201, 201, 403, 404],
  },
  "get /placements/:placementId/regrades/:regradeId": {
    path: (i) => `/api/placements/${i.placementX}/regrades/${i.regradeToApply}`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /placements/:placementId/regrades/:regradeId/cancel": {
    path: (i) => `/api/placements/${i.placementX}/regrades/${i.regradeToCancel}/cancel`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  // The instructor applies it; applying again is a conflict, which instructorY never reaches.
  "post /placements/:placementId/regrades/:regradeId/apply": {
    path: (i) => `/api/placements/${i.placementX}/regrades/${i.regradeToApply}/apply`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /placements/:placementId/grade-deliveries": {
    path: (i) => `/api/placements/${i.placementX}/grade-deliveries`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /placements/:placementId/grade-deliveries/retry": {
    path: (i) => `/api/placements/${i.placementX}/grade-deliveries/retry`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /placements/:placementId/grading-overview": {
    path: (i) => `/api/placements/${i.placementX}/grading-overview`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "post /placements/:placementId/questions/:questionId/release": {
    path: (i) => `/api/placements/${i.placementX}/questions/q1/release`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /course/ta-release": { path: () => "/api/course/ta-release", expect: [401, 403, 403, 403, 200, 403, 200] },
  "put /course/ta-release": {
    path: () => "/api/course/ta-release",
    body: { taCanRelease: false },
    expect: [401, 403, 403, 403, 200, 403, 200],
  },
  "get /placements/:placementId/exports/scores.csv": {
    path: (i) => `/api/placements/${i.placementX}/exports/scores.csv`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/statistics": {
    path: (i) => `/api/placements/${i.placementX}/statistics`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /placements/:placementId/exports/gradebook.csv": {
    path: (i) => `/api/placements/${i.placementX}/exports/gradebook.csv`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  // B's attempt is released by now (the release rules above): B may ask about it, nobody else.
  "post /attempts/:attemptId/regrade-requests": {
    path: (i) => `/api/attempts/${i.attemptB}/regrade-requests`,
    body: { questionId: "q2", message: "Please look again." },
    expect: [401, 404, 201, 403, 403, 404, 403],
  },
  "get /attempts/:attemptId/regrade-requests": {
    path: (i) => `/api/attempts/${i.attemptB}/regrade-requests`,
    expect: [401, 404, 200, 200, 200, 404, 404],
  },
  "get /placements/:placementId/regrade-requests": {
    path: (i) => `/api/placements/${i.placementX}/regrade-requests`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  // The TA escalates it; for the instructor after the TA it is no longer open.
  "post /regrade-requests/:requestId/escalate": {
    path: (i) => `/api/regrade-requests/${i.requestOpen}/escalate`,
    body: { note: "Yours to judge." },
    expect: [401, 403, 403, 200, 409, 403, 404],
  },
  // Escalated: instructors only.
  "post /regrade-requests/:requestId/resolve": {
    path: (i) => `/api/regrade-requests/${i.requestEscalated}/resolve`,
    body: { reply: "Looked again; the score stands." },
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  // A's saves of q2 (the save rule above) are its revisions.
  "get /attempts/:attemptId/questions/:questionId/revisions": {
    path: (i) => `/api/attempts/${i.attemptA}/questions/q2/revisions`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "get /roster": { path: () => "/api/roster", expect: [401, 403, 403, 200, 200, 403, 200] },
  // These test courses were not launched from an LMS, so there is no roster service to ask.
  "post /roster/sync": { path: () => "/api/roster/sync", expect: [401, 403, 403, 409, 409, 403, 409] },
  "get /openapi.json": { path: () => "/api/openapi.json", expect: [200, 200, 200, 200, 200, 200, 200] },
  // Images of a question of A's running attempt: its student and the course's staff.
  "get /attempts/:attemptId/questions/:questionId/reference.png": {
    path: (i) => `/api/attempts/${i.attemptA}/questions/q18/reference.png?size=128`,
    expect: [401, 200, 404, 200, 200, 404, 404],
  },
  "get /attempts/:attemptId/questions/:questionId/figures/:figureId.png": {
    path: (i) => `/api/attempts/${i.attemptA}/questions/q21/figures/first.png?size=128`,
    expect: [401, 200, 404, 200, 200, 404, 404],
  },
  // Shipped data sets render for anyone; a volume made in code needs a session.
  "post /render": {
    path: () => "/api/render",
    body: { params: renderParams, width: 32, height: 32 },
    expect: [401, 200, 200, 200, 200, 200, 200],
  },
  "get /render": {
    path: () =>
      `/api/render?params=${Buffer.from(JSON.stringify(renderParams)).toString("base64url")}&width=32&height=32`,
    expect: [401, 200, 200, 200, 200, 200, 200],
  },
  // The data set catalogue is public; the smallest shipped data set is built on its first request.
  "get /datasets": { path: () => "/api/datasets", expect: [200, 200, 200, 200, 200, 200, 200] },
  "get /datasets/status": { path: () => "/api/datasets/status", expect: [200, 200, 200, 200, 200, 200, 200] },
  "get /datasets/:id": { path: () => "/api/datasets/nucleon", expect: [200, 200, 200, 200, 200, 200, 200] },
  "get /datasets/:id/variables/:variable/volume": {
    path: () => "/api/datasets/nucleon/variables/value/volume",
    expect: [200, 200, 200, 200, 200, 200, 200],
  },
  "get /datasets/:id/variables/:variable/render-params": {
    path: () => "/api/datasets/nucleon/variables/value/render-params",
    expect: [200, 200, 200, 200, 200, 200, 200],
  },
  "get /datasets/:id/variables/:variable/stats.json": {
    path: () => "/api/datasets/nucleon/variables/value/stats.json",
    expect: [200, 200, 200, 200, 200, 200, 200],
  },
  "get /datasets/:id/variables/:variable/similarity.json": {
    path: () => "/api/datasets/nucleon/variables/value/similarity.json",
    expect: [200, 200, 200, 200, 200, 200, 200],
  },
  "get /datasets/:id/variables/:variable/similarity.png": {
    path: () => "/api/datasets/nucleon/variables/value/similarity.png",
    expect: [200, 200, 200, 200, 200, 200, 200],
  },
  "get /datasets/:id/variables/:variable/meshes/:index": {
    path: () => "/api/datasets/nucleon/variables/value/meshes/0",
    expect: [200, 200, 200, 200, 200, 200, 200],
  },
  // nucleon's meshes are under the coarse budget: the route is public and answers everyone alike (no coarse level).
  "get /datasets/:id/variables/:variable/meshes/:index/coarse": {
    path: () => "/api/datasets/nucleon/variables/value/meshes/0/coarse",
    expect: [404, 404, 404, 404, 404, 404, 404],
  },
  "get /surveys": { path: () => "/api/surveys", expect: [401, 403, 403, 200, 200, 403, 200] },
  // The instructor attaches the paper's survey (named, before the quiz, not required: attempts still start).
  "put /placements/:placementId/survey/settings": {
    path: (i) => `/api/placements/${i.placementX}/survey/settings`,
    body: { surveyId: "volumevisual-paper", position: "before" },
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /placements/:placementId/survey/settings": {
    path: (i) => `/api/placements/${i.placementX}/survey/settings`,
    expect: [401, 403, 403, 200, 200, 403, 404],
  },
  "put /placements/:placementId/survey/response": {
    path: (i) => `/api/placements/${i.placementX}/survey/response`,
    body: { answers: { s1: 4 } },
    expect: [401, 200, 200, 403, 403, 404, 403],
  },
  "get /placements/:placementId/survey": {
    path: (i) => `/api/placements/${i.placementX}/survey`,
    expect: [401, 200, 200, 200, 200, 404, 404],
  },
  // A and B responded (above), so removing it needs the confirmation.
  "delete /placements/:placementId/survey/settings": {
    path: (i) => `/api/placements/${i.placementX}/survey/settings?confirm=1`,
    expect: [401, 403, 403, 403, 204, 403, 404],
  },
  // Scores a drafted question sent in the body (here one that does not parse: 200 with its issues); no course data.
  "post /authoring/criterion-scores": {
    path: () => "/api/authoring/criterion-scores",
    body: { question: { kind: "parameter-task" }, settings: { reference: renderParams } },
    expect: [401, 403, 403, 403, 200, 403, 200],
  },
  // A drafted reference image: any instructor (it renders the body's parameters, no course data).
  "post /authoring/render": {
    path: () => "/api/authoring/render",
    body: { params: renderParams, mode: "dvr", size: 256 },
    expect: [401, 403, 403, 403, 200, 403, 200],
  },
  // Course images: the upload needs its bytes as the body, so one without any is a 400 for instructors of any course.
  "post /authoring/images": {
    path: () => "/api/authoring/images?name=empty.png",
    expect: [401, 403, 403, 403, 400, 403, 400],
  },
  "get /authoring/images": { path: () => "/api/authoring/images", expect: [401, 403, 403, 403, 200, 403, 200] },
  // instructorY comes first: another course's image is not found for it, then X's instructor deletes it.
  "delete /authoring/images/:id": {
    path: (i) => `/api/authoring/images/${i.courseImageToDelete}`,
    expect: [401, 403, 403, 403, 204, 403, 404],
  },
  // The bytes of X's image: every member of X, nobody else.
  "get /course-images/:courseId/:file": {
    path: (i) => i.courseImageUrl,
    expect: [401, 200, 200, 200, 200, 404, 404],
  },
  "get /course-volumes": { path: () => "/api/course-volumes", expect: [401, 403, 403, 403, 200, 403, 200] },
  "delete /course-volumes/:id": {
    path: (i) => `/api/course-volumes/${i.courseVolumeToDelete}`,
    expect: [401, 403, 403, 403, 204, 403, 404],
  },
  "get /authoring/quizzes": { path: () => "/api/authoring/quizzes", expect: [401, 403, 403, 403, 200, 403, 200] },
  "post /authoring/quizzes": {
    path: () => "/api/authoring/quizzes",
    body: { title: "Authz quiz" },
    expect: [401, 403, 403, 403, 201, 403, 201],
  },
  // A course quiz's draft (answer keys and all): X's instructor only; for instructorY it does not exist.
  "get /authoring/quizzes/:quizId": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuiz}`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "put /authoring/quizzes/:quizId/draft": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuizDraft.id}/draft`,
    body: (i: Ids) => ({ draft: { title: "Half written" }, baseUpdatedAt: i.courseQuizDraft.updatedAt }),
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "patch /authoring/quizzes/:quizId": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuizDraft.id}`,
    body: { title: "Renamed" },
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "delete /authoring/quizzes/:quizId": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuizToDelete}`,
    expect: [401, 403, 403, 403, 204, 403, 404],
  },
  "post /authoring/quizzes/:quizId/publish": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuizToPublish}/publish`,
    body: { note: "first" },
    expect: [401, 403, 403, 403, 201, 403, 404],
  },
  "get /authoring/quizzes/:quizId/versions": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuiz}/versions`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /authoring/quizzes/:quizId/versions/:number": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuiz}/versions/1`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  // Reuse: the bank lists what each instructor may read; copying and exports reach X's quiz only for X's instructor.
  "get /authoring/bank": { path: () => "/api/authoring/bank", expect: [401, 403, 403, 403, 200, 403, 200] },
  "post /authoring/quizzes/:quizId/copy-questions": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuiz}/copy-questions`,
    body: { fromQuizId: "volumevisual-paper", questionIds: ["q2"] },
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "post /authoring/quizzes/import": {
    path: () => "/api/authoring/quizzes/import",
    body: {
      yaml: "schemaVersion: 1\nid: authz-import\ntitle: Imported\nquestions:\n  - { id: q1, kind: text, points: 1, prompt: Why? }\n",
    },
    expect: [401, 403, 403, 403, 201, 403, 201],
  },
  "get /authoring/quizzes/:quizId/export.yaml": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuiz}/export.yaml`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /authoring/quizzes/:quizId/export.qti.zip": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuiz}/export.qti.zip?version=1`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /authoring/quizzes/:quizId/export.moodle.xml": {
    path: (i) => `/api/authoring/quizzes/${i.courseQuiz}/export.moodle.xml?version=1`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  // "Test this question": past answers of a quiz without placements (nothing to render, should a worker run it).
  "post /authoring/quizzes/:quizId/tests": {
    path: (i) => `/api/authoring/quizzes/${i.testQuiz}/tests`,
    body: (i: Ids) => ({ kind: "past_answers", questionId: "q6", question: i.testQuestion }),
    expect: [401, 403, 403, 403, 202, 403, 404],
  },
  "get /authoring/quizzes/:quizId/tests": {
    path: (i) => `/api/authoring/quizzes/${i.testQuiz}/tests?questionId=q6`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  "get /authoring/quizzes/:quizId/tests/:testId": {
    path: (i) => `/api/authoring/quizzes/${i.testQuiz}/tests/${i.questionTest}`,
    expect: [401, 403, 403, 403, 200, 403, 404],
  },
  // Last: it ends the caller's session.
  "delete /session": { path: () => "/api/session", expect: [401, 204, 204, 204, 204, 204, 204] },
};

const SECRET_KEYS = new Set(["correct", "rubric", "reference", "graderNotes", "graderNote", "authorNote", "guidance"]);

function secretKeys(value: unknown, path = "", out: string[] = []): string[] {
  if (Array.isArray(value)) value.forEach((v, i) => secretKeys(v, `${path}[${i}]`, out));
  else if (value && typeof value === "object")
    for (const [k, v] of Object.entries(value)) {
      if (SECRET_KEYS.has(k)) out.push(`${path}.${k}`);
      secretKeys(v, `${path}.${k}`, out);
    }
  return out;
}

let server: TestServer;
let actors: Record<Actor, Client>;
let ids: Ids;
// Quiz images and data set builds go to a folder of this file's own.
const dataDir = mkdtempSync(join(tmpdir(), "vv-authz-"));

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir });
  const x = await testCourse(server, "authz-x");
  const y = await testCourse(server, "authz-y");
  actors = {
    anon: anonymous(server),
    studentA: await x.member("Alice", "student"),
    studentB: await x.member("Bob", "student"),
    ta: await x.member("Terry", "ta"),
    instructor: x.instructor,
    studentY: await y.member("Yara", "student"),
    instructorY: y.instructor,
  };
  const a = await actors.studentA.call<AttemptView>("POST", `/api/placements/${x.placementId}/attempts`);
  const b = await actors.studentB.call<AttemptView>("POST", `/api/placements/${x.placementId}/attempts`);
  await actors.studentB.call("POST", `/api/attempts/${b.body.attempt.id}/submit`);
  const db = server.ctx.db();
  const attemptB = await db.attempt.findUniqueOrThrow({ where: { id: b.body.attempt.id } });
  const job = await db.gradingJob.create({
    data: {
      attemptId: attemptB.id,
      questionId: "q6",
      answerVersion: 1,
      quizVersionId: attemptB.quizVersionId,
      status: "failed",
      reason: "timeout",
      // Never run again by a worker in this file: it only needs to exist.
      runAfter: new Date(Date.now() + 3600_000),
    },
  });
  const hash = "a".repeat(64);
  await db.gradingImage.upsert({
    where: { hash },
    create: { hash, png: TINY_PNG, width: 1, height: 1 },
    update: {},
  });
  await db.questionScore.update({
    where: { attemptId_questionId: { attemptId: attemptB.id, questionId: "q6" } },
    data: {
      images: { mode: "dvr", width: 1, height: 1, similarity: null, student: hash, reference: hash, difference: hash },
    },
  });
  const regrade = () =>
    db.regrade.create({
      data: { resourceLinkId: x.placementId, quizVersionId: attemptB.quizVersionId, status: "ready" },
    });
  ids = {
    placementX: x.placementId,
    attemptA: a.body.attempt.id,
    attemptB: b.body.attempt.id,
    studentB: actors.studentB.userId,
    jobB: job.id,
    regradeToApply: (await regrade()).id,
    regradeToCancel: (await regrade()).id,
    ...(await rubricFixtures(x.placementId)),
    ...(await regradeRequestFixtures(x.placementId, attemptB.id)),
    ...(await courseImageFixtures(x.courseId)),
    courseVolumeToDelete: (
      await db.courseVolume.create({
        data: { id: "course-authzdelete1", courseId: x.courseId, title: "To delete", fileName: "a.nrrd", bytes: 10n },
      })
    ).id,
    ...(await courseQuizFixtures(x.courseId, x.instructor.userId)),
    ...(await questionTestFixtures(x.courseId)),
  };
});

/** Two rubric items and two comments of q1 in the placement, made directly (their own routes are under test). */
async function rubricFixtures(placementId: string) {
  const db = server.ctx.db();
  const item = async (position: number) => {
    const row = await db.rubricItem.create({
      data: { resourceLinkId: placementId, questionId: "q1", position, points: 1, description: `Item ${position}` },
    });
    await db.rubricItemVersion.create({
      data: { itemId: row.id, version: 1, points: 1, description: row.description, graderNote: "" },
    });
    return row.id;
  };
  const comment = async (text: string) =>
    (await db.gradingComment.create({ data: { resourceLinkId: placementId, questionId: "q1", text } })).id;
  return {
    rubricItem: await item(0),
    rubricItemToDelete: await item(1),
    commentToUse: await comment("Use me."),
    commentToDelete: await comment("Delete me."),
  };
}
/** Two regrade requests on B's attempt, made directly (their own routes are under test). */
async function regradeRequestFixtures(placementId: string, attemptId: string) {
  const db = server.ctx.db();
  const request = async (questionId: string, status: "open" | "escalated") =>
    (
      await db.regradeRequest.create({
        data: { resourceLinkId: placementId, attemptId, questionId, message: "Please look again.", status },
      })
    ).id;
  return { requestOpen: await request("q3", "open"), requestEscalated: await request("q1", "escalated") };
}
/** Two images of course X, stored as an upload stores them (the upload's own route is under test). */
async function courseImageFixtures(courseId: string) {
  const storage = diskImageStorage(courseImageDir(server.ctx));
  const image = async (n: number) => {
    const bytes = Buffer.concat([TINY_PNG, Buffer.from(`#${n}`)]);
    const sha256 = createHash("sha256").update(bytes).digest("hex");
    const row = await server.ctx.db().courseImage.create({
      data: {
        courseId,
        sha256,
        originalName: `${n}.png`,
        contentType: "image/png",
        bytes: bytes.length,
        width: 1,
        height: 1,
      },
    });
    await storage.put(courseId, imageFileName(row), bytes);
    return row;
  };
  const kept = await image(1);
  return { courseImageUrl: courseImageUrl(kept), courseImageToDelete: (await image(2)).id };
}
/** Course quizzes of course X, made and published directly (their own routes are under test). */
async function courseQuizFixtures(courseId: string, userId: string) {
  const db = server.ctx.db();
  const quiz = async () => {
    const id = newCourseQuizId();
    const row = await db.quiz.create({
      data: { id, title: "Fixture", courseId, draft: starterQuiz(id, "Fixture"), draftUpdatedAt: new Date() },
    });
    return { id, updatedAt: row.draftUpdatedAt!.toISOString() };
  };
  const published = await quiz();
  await publishCourseQuiz(db, { userId, courseId }, published.id, { note: "", acceptUntestedOrUnfair: false });
  return {
    courseQuiz: published.id,
    courseQuizDraft: await quiz(),
    courseQuizToPublish: (await quiz()).id,
    courseQuizToDelete: (await quiz()).id,
  };
}
/** A course quiz whose draft is the paper's q6, with a finished question test (made directly; no worker runs here). */
async function questionTestFixtures(courseId: string) {
  const db = server.ctx.db();
  const paper = await quizVersion(db, await currentQuizVersionId(db, "volumevisual-paper"));
  const q6 = paper.questions.get("q6")!;
  const id = newCourseQuizId();
  await db.quiz.create({
    data: { id, title: "Tested", courseId, draft: { ...paper.quiz, id, questions: [q6] }, draftUpdatedAt: new Date() },
  });
  const test = await db.questionTest.create({
    data: {
      courseId,
      quizId: id,
      questionId: "q6",
      kind: "validity",
      question: q6,
      status: "done",
      result: { rows: [], warnings: [], fair: true },
      finishedAt: new Date(),
    },
  });
  return { testQuiz: id, questionTest: test.id, testQuestion: q6 };
}
afterAll(async () => {
  await server?.close();
  rmSync(dataDir, { recursive: true, force: true });
});

describe("authorization", () => {
  it("has a rule for every declared route", () => {
    const declared = declaredRoutes(server.ctx).map((r) => `${r.method} ${r.path}`);
    expect(Object.keys(RULES).sort()).toEqual([...declared].sort());
  });

  it.each(Object.entries(RULES))("%s", async (_route, rule) => {
    const [method] = _route.split(" ") as [string];
    const got: number[] = [];
    for (const actor of ACTORS) {
      const body = typeof rule.body === "function" ? (rule.body as (i: Ids) => unknown)(ids) : rule.body;
      const res = await actors[actor].call(method.toUpperCase(), rule.path(ids), body);
      got.push(res.status);
      if (res.status >= 400) {
        const { error } = res.body as { error: { code: unknown; message: unknown } };
        expect([typeof error.code, typeof error.message]).toEqual(["string", "string"]);
      }
      const seesSecrets = actor === "ta" || actor === "instructor" || actor === "instructorY";
      if (!seesSecrets && _route !== "get /openapi.json")
        expect(secretKeys(res.body), `${actor} ${_route}`).toEqual([]);
    }
    expect(Object.fromEntries(ACTORS.map((a, i) => [a, got[i]]))).toEqual(
      Object.fromEntries(ACTORS.map((a, i) => [a, rule.expect[i]])),
    );
  });

  it("never takes the role or the user from the request", async () => {
    const fresh = await testCourse(server, "authz-forge");
    const student = await fresh.member("Mallory", "student");
    const forged = await student.call("PUT", `/api/placements/${fresh.placementId}/settings?role=instructor`, {
      role: "instructor",
      userId: fresh.instructor.userId,
    });
    expect(forged.status).toBe(403);
    const headers = { cookie: student.cookie ?? "", "x-role": "instructor", "content-type": "application/json" };
    const viaHeader = await server.fetch(`/api/placements/${fresh.placementId}/quiz`, { headers });
    expect(viaHeader.status).toBe(403);
  });

  it("refuses cross-site writes that carry the session cookie", async () => {
    const res = await server.fetch(`/api/attempts/${ids.attemptA}/answers/q2`, {
      method: "PUT",
      headers: {
        cookie: actors.studentA.cookie ?? "",
        "content-type": "application/json",
        origin: "https://evil.example",
      },
      body: JSON.stringify({ version: 99, value: { kind: "single-choice", optionId: "a" } }),
    });
    expect(res.status).toBe(403);
  });

  // The resumable upload is mounted outside defineRoute (course-volumes/uploads.ts says why), so it is not in the
  // table above; the same callers, the same rules: instructors only, and an upload only for its own course.
  it("guards the resumable volume upload like a route", async () => {
    // Fresh sessions: the table above signs its callers out.
    const x = await testCourse(server, "authz-tus-x");
    const y = await testCourse(server, "authz-tus-y");
    const callers = [
      anonymous(server),
      await x.member("Alice", "student"),
      await x.member("Bob", "student"),
      await x.member("Terry", "ta"),
      x.instructor,
      await y.member("Yara", "student"),
      y.instructor,
    ];
    const created: number[] = [];
    for (const who of callers) created.push((await createUpload(server, who, 100)).status);
    expect(created).toEqual([401, 403, 403, 403, 201, 403, 201]);
    const upload = await createUpload(server, x.instructor, 100);
    const heads: number[] = [];
    for (const who of callers) heads.push((await uploadOffset(server, who, upload.url!)).status);
    expect(heads).toEqual([401, 403, 403, 403, 200, 403, 404]);
  });

  it("lists only the caller's own course", async () => {
    const other = await (await testCourse(server, "authz-z")).member("Zed", "student");
    const list = await other.call<{ placements: { id: string }[] }>("GET", "/api/placements");
    expect(list.body.placements).toHaveLength(1);
    expect(list.body.placements.map((p) => p.id)).not.toContain(ids.placementX);
  });
});
