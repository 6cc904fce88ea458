// Placing a quiz from the web app against a real server and Postgres: which quizzes an instructor may place (shipped
// ones, the course's published ones, never another course's), what a new placement holds, what it refuses, and that
// the course's students then see it and can start it while another course never does.
import type { AttemptView, Placement, PlaceableQuizList, PlacementList } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { newCourseQuizId, starterQuiz } from "../authoring/course-quizzes.ts";
import { publishCourseQuiz } from "../authoring/publish.ts";
import type { Client } from "../testing/clients.ts";
import { PAPER_QUIZ, testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;
let student: Client;
let other: TestCourse;
let otherStudent: Client;
let published: string;
let unpublished: string;
let othersQuiz: string;

async function courseQuiz(c: TestCourse, title: string, publish: boolean): Promise<string> {
  const db = server.ctx.db();
  const id = newCourseQuizId();
  await db.quiz.create({
    data: { id, title, courseId: c.courseId, draft: starterQuiz(id, title), draftUpdatedAt: new Date() },
  });
  if (publish)
    await publishCourseQuiz(db, { userId: c.instructor.userId, courseId: c.courseId }, id, {
      note: "",
      acceptUntestedOrUnfair: false,
    });
  return id;
}

const inAnHour = () => new Date(Date.now() + 3_600_000).toISOString();

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "place-quiz");
  student = await course.member("Sam Student", "student");
  other = await testCourse(server, "place-quiz-other");
  otherStudent = await other.member("Olga Other", "student");
  published = await courseQuiz(course, "Our own quiz", true);
  unpublished = await courseQuiz(course, "Our draft", false);
  othersQuiz = await courseQuiz(other, "Their quiz", true);
});
afterAll(async () => {
  await server?.close();
});

describe("GET /api/placeable-quizzes", () => {
  it("lists the shipped quizzes and the course's published ones, with how often each is placed", async () => {
    const res = await course.instructor.call<PlaceableQuizList>("GET", "/api/placeable-quizzes");
    expect(res.status).toBe(200);
    const byId = new Map(res.body.quizzes.map((q) => [q.id, q]));
    expect(byId.get(PAPER_QUIZ)).toMatchObject({ origin: "shipped", placements: 1 });
    expect(byId.get(published)).toEqual({
      id: published,
      title: "Our own quiz",
      description: expect.any(String) as string,
      questionCount: 1,
      maxScore: expect.any(Number) as number,
      origin: "course",
      placements: 0,
    });
    expect(byId.has(unpublished)).toBe(false);
    expect(byId.has(othersQuiz)).toBe(false);
    // Course quizzes of this course are all in the list or refused; no other course's quiz is.
    expect(res.body.quizzes.filter((q) => q.origin === "course").map((q) => q.id)).toEqual([published]);
  });
});

describe("POST /api/placements", () => {
  it("places a quiz with its title and due date; the course's students see it and can start it", async () => {
    const dueAt = inAnHour();
    const res = await course.instructor.call<Placement>("POST", "/api/placements", {
      quizId: PAPER_QUIZ,
      title: "  Week 3: transfer functions  ",
      dueAt,
    });
    expect(res.status).toBe(201);
    expect(res.body.title).toBe("Week 3: transfer functions");
    expect(res.body.quiz.id).toBe(PAPER_QUIZ);
    expect(res.body.settings.dueAt).toBe(new Date(dueAt).toISOString());
    expect(res.body.overrides).toEqual({ dueAt });

    const row = await server.ctx.db().resourceLink.findUniqueOrThrow({ where: { id: res.body.id } });
    expect(row.courseId).toBe(course.courseId);
    expect(row.resourceLinkId).toMatch(/^app-[0-9a-f-]{36}$/);

    const list = await student.call<PlacementList>("GET", "/api/placements");
    const seen = list.body.placements.find((p) => p.id === res.body.id);
    expect(seen?.title).toBe("Week 3: transfer functions");
    expect(seen?.me?.attempts).toEqual([]);
    const start = await student.call<AttemptView>("POST", `/api/placements/${res.body.id}/attempts`);
    expect(start.status).toBe(201);
    expect(start.body.attempt.deadlineAt).toBe(new Date(dueAt).toISOString());

    const again = await course.instructor.call<PlaceableQuizList>("GET", "/api/placeable-quizzes");
    expect(again.body.quizzes.find((q) => q.id === PAPER_QUIZ)?.placements).toBe(2);

    // Another course never sees it, by the list or by its id.
    const elsewhere = await otherStudent.call<PlacementList>("GET", "/api/placements");
    expect(elsewhere.body.placements.map((p) => p.id)).not.toContain(res.body.id);
    expect((await otherStudent.call("GET", `/api/placements/${res.body.id}`)).status).toBe(404);
  });

  it("places the course's own published quiz; an empty title shows the quiz's, and no due date keeps the quiz's", async () => {
    const res = await course.instructor.call<Placement>("POST", "/api/placements", { quizId: published, title: "" });
    expect(res.status).toBe(201);
    expect(res.body.title).toBe("Our own quiz");
    expect(res.body.settings.dueAt).toBeNull();
    expect(res.body.overrides).toEqual({});
  });

  it("puts the placement in the session's course, whatever the body names", async () => {
    const res = await other.instructor.call<Placement>("POST", "/api/placements", {
      quizId: PAPER_QUIZ,
      title: "Theirs",
      courseId: course.courseId,
    });
    expect(res.status).toBe(201);
    const row = await server.ctx.db().resourceLink.findUniqueOrThrow({ where: { id: res.body.id } });
    expect(row.courseId).toBe(other.courseId);
    const mine = await student.call<PlacementList>("GET", "/api/placements");
    expect(mine.body.placements.map((p) => p.id)).not.toContain(res.body.id);
  });

  it("refuses another course's quiz, an unpublished one, a past due date and a bad body, and places nothing", async () => {
    const before = await server.ctx.db().resourceLink.count({ where: { courseId: course.courseId } });
    const post = (body: unknown) =>
      course.instructor.call<{ error: { code: string; message: string } }>("POST", "/api/placements", body);

    const theirs = await post({ quizId: othersQuiz });
    expect(theirs.status).toBe(404);
    expect(theirs.body.error.code).toBe("not_found");
    const missing = await post({ quizId: "no-such-quiz" });
    expect(missing.status).toBe(404);

    const draft = await post({ quizId: unpublished });
    expect(draft.status).toBe(409);
    expect(draft.body.error.code).toBe("quiz_unpublished");

    const past = await post({ quizId: PAPER_QUIZ, dueAt: new Date(Date.now() - 60_000).toISOString() });
    expect(past.status).toBe(422);
    expect(past.body.error).toEqual({
      code: "due_date_past",
      message: "The due date has passed: choose a later one, or none.",
    });

    expect((await post({ quizId: "" })).status).toBe(400);
    expect((await post({ quizId: PAPER_QUIZ, title: "x".repeat(201) })).status).toBe(400);
    expect((await post({ quizId: PAPER_QUIZ, dueAt: "tomorrow" })).status).toBe(400);
    expect((await post({ quizId: PAPER_QUIZ, title: "bad\u0000title" })).status).toBe(400);

    expect(await server.ctx.db().resourceLink.count({ where: { courseId: course.courseId } })).toBe(before);
  });
});
