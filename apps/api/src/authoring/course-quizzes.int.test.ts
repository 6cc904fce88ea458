// Course quizzes through the real routes on a real Postgres: create (empty, or a copy of a shipped quiz, of one of
// the course and of another course where the same person teaches), rename, the draft with its issues, saving with
// the 409 of a stale base, publishing (422 invalid, 409 for an untested, stale or unfair parameter task unless
// confirmed, versions 1 and 2, 409 for nothing changed, an undone change making its version current again), a
// running attempt keeping its version, delete and archive, where course quizzes are offered, a quiz file that
// cannot take over a course quiz's id, and who may do any of it.
import { randomUUID } from "node:crypto";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type {
  AttemptView,
  CourseQuizDraft,
  CourseQuizList,
  CreatedQuiz,
  ParameterTask,
  PublishBlockers,
  PublishedVersion,
  QuizVersionContent,
  QuizVersionList,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { quizChoices } from "../lti/content.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { syncQuizzes } from "../quiz/sync.ts";
import { sessionFor, type Client } from "../testing/clients.ts";
import { PAPER_QUIZ, TEST_REGISTRATION, testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let x: TestCourse;
let y: TestCourse;
let instructor: Client;
let paperTask: ParameterTask;
let paperQuestionCount: number;

type ErrorBody = { error: { code: string; message: string; details?: unknown } };

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  x = await testCourse(server, "authoring-x");
  y = await testCourse(server, "authoring-y");
  instructor = x.instructor;
  const { quiz } = await quizVersion(server.ctx.db(), await currentQuizVersionId(server.ctx.db(), PAPER_QUIZ));
  paperTask = quiz.questions.find((q): q is ParameterTask => q.id === "q18" && q.kind === "parameter-task")!;
  paperQuestionCount = quiz.questions.length;
});
afterAll(async () => {
  await server?.close();
});

const create = async (who: Client, body: { title: string; copyOf?: string }) =>
  who.call<CreatedQuiz & ErrorBody>("POST", "/api/authoring/quizzes", body);
const draftOf = async (who: Client, id: string) =>
  who.call<CourseQuizDraft & ErrorBody>("GET", `/api/authoring/quizzes/${id}`);
const save = async (who: Client, id: string, draft: Record<string, unknown>, baseUpdatedAt: string) =>
  who.call<CourseQuizDraft & ErrorBody>("PUT", `/api/authoring/quizzes/${id}/draft`, { draft, baseUpdatedAt });
const publish = async (who: Client, id: string, body: Record<string, unknown> = {}) =>
  who.call<PublishedVersion & ErrorBody>("POST", `/api/authoring/quizzes/${id}/publish`, body);

/** A new quiz whose draft is `edit` of the starter quiz, saved. */
async function quizWith(edit: (d: Record<string, unknown>) => Record<string, unknown>): Promise<string> {
  const { body } = await create(instructor, { title: "Scratch" });
  const d = (await draftOf(instructor, body.id)).body;
  const saved = await save(instructor, body.id, edit(structuredClone(d.draft)), d.draftUpdatedAt);
  expect(saved.status).toBe(200);
  return body.id;
}

describe("creating course quizzes", () => {
  it("makes an empty quiz that is valid as it is, with an installation-wide unique id", async () => {
    const made = await create(instructor, { title: "  Week 1 check  " });
    expect(made.status).toBe(201);
    expect(made.body.id).toMatch(/^c-[0-9a-z]{10}$/);
    const d = await draftOf(instructor, made.body.id);
    expect(d.status).toBe(200);
    expect(d.body).toMatchObject({
      id: made.body.id,
      title: "Week 1 check",
      issues: [],
      published: null,
      unpublishedChanges: true,
    });
    expect(d.body.draft["id"]).toBe(made.body.id);
    expect(d.body.draft["title"]).toBe("Week 1 check");
    expect((d.body.draft["questions"] as unknown[]).length).toBe(1);

    const list = await instructor.call<CourseQuizList>("GET", "/api/authoring/quizzes");
    expect(list.status).toBe(200);
    expect(list.body.quizzes.find((q) => q.id === made.body.id)).toEqual({
      id: made.body.id,
      title: "Week 1 check",
      questionCount: 1,
      published: null,
      unpublishedChanges: true,
      issueCount: 0,
      placements: 0,
      draftUpdatedAt: d.body.draftUpdatedAt,
    });
    // Other test files of the shared database install quizzes of their own beside the paper's, so this names the
    // paper's and the one course quiz that must never be among the shipped ones.
    const shipped = list.body.shipped.map((s) => s.id);
    expect(shipped).toContain(PAPER_QUIZ);
    expect(shipped).not.toContain(made.body.id);
    expect(list.body.shipped.find((s) => s.id === PAPER_QUIZ)!.questionCount).toBe(paperQuestionCount);
    // Another course's instructor does not see it.
    const other = await y.instructor.call<CourseQuizList>("GET", "/api/authoring/quizzes");
    expect(other.body.quizzes.map((q) => q.id)).not.toContain(made.body.id);
  });

  it("duplicates a shipped quiz, one of the course, and one of another course where the same person teaches", async () => {
    const shipped = await create(instructor, { title: "Paper, our copy", copyOf: PAPER_QUIZ });
    expect(shipped.status).toBe(201);
    const copy = (await draftOf(instructor, shipped.body.id)).body;
    expect((copy.draft["questions"] as { id: string }[]).length).toBe(paperQuestionCount);
    expect([copy.draft["id"], copy.draft["title"], copy.issues]).toEqual([shipped.body.id, "Paper, our copy", []]);

    const again = await create(instructor, { title: "Copy of the copy", copyOf: shipped.body.id });
    expect(again.status).toBe(201);
    const second = (await draftOf(instructor, again.body.id)).body;
    expect(second.draft["questions"]).toEqual(copy.draft["questions"]);

    // The same person (one LMS user) teaching a second course copies from the first; a student there may not.
    const subject = `teacher-${randomUUID()}`;
    const inCourse = (contextId: string, role: "instructor" | "student") =>
      sessionFor(server, {
        registration: TEST_REGISTRATION,
        user: { subject, displayName: "Tia Twocourses" },
        course: { deploymentId: "test", contextId, title: contextId },
        role,
      });
    const first = await inCourse(`first-${randomUUID()}`, "instructor");
    const own = await create(first, { title: "Mine" });
    const secondCourse = await inCourse(`second-${randomUUID()}`, "instructor");
    const across = await create(secondCourse, { title: "Brought over", copyOf: own.body.id });
    expect(across.status).toBe(201);
    expect(((await draftOf(secondCourse, across.body.id)).body.draft["questions"] as unknown[]).length).toBe(1);
    // Someone who does not teach the first course cannot copy from it, nor tell it exists.
    const stranger = await create(y.instructor, { title: "Taken", copyOf: own.body.id });
    expect([stranger.status, stranger.body.error.code]).toEqual([404, "not_found"]);
    const missing = await create(instructor, { title: "Nothing", copyOf: "no-such-quiz" });
    expect(missing.status).toBe(404);
  });

  it("renames the quiz row and the draft", async () => {
    const { body } = await create(instructor, { title: "Old name" });
    const renamed = await instructor.call<CourseQuizDraft>("PATCH", `/api/authoring/quizzes/${body.id}`, {
      title: "New name",
    });
    expect(renamed.status).toBe(200);
    expect([renamed.body.title, renamed.body.draft["title"]]).toEqual(["New name", "New name"]);
    const blank = await instructor.call<ErrorBody>("PATCH", `/api/authoring/quizzes/${body.id}`, { title: " " });
    expect(blank.status).toBe(400);
  });
});

describe("the draft", () => {
  it("saves any draft, reports its issues by path, forces its id, and refuses a save over a newer one", async () => {
    const { body } = await create(instructor, { title: "Drafty" });
    const loaded = (await draftOf(instructor, body.id)).body;
    const broken = structuredClone(loaded.draft);
    broken["id"] = "someone-else";
    (broken["questions"] as Record<string, unknown>[])[0]!["points"] = -3;
    const saved = await save(instructor, body.id, broken, loaded.draftUpdatedAt);
    expect(saved.status).toBe(200);
    expect(saved.body.draft["id"]).toBe(body.id);
    expect(saved.body.issues.map((i) => i.path)).toEqual([["questions", 0, "points"]]);
    expect(new Date(saved.body.draftUpdatedAt).getTime()).toBeGreaterThan(new Date(loaded.draftUpdatedAt).getTime());

    // A second tab still holding the first version.
    const stale = await save(instructor, body.id, loaded.draft, loaded.draftUpdatedAt);
    expect([stale.status, stale.body.error.code]).toEqual([409, "draft_conflict"]);
    expect(stale.body.error.message).toMatch(/changed elsewhere/);
    const kept = (await draftOf(instructor, body.id)).body;
    expect([kept.issues.length, kept.draftUpdatedAt]).toEqual([1, saved.body.draftUpdatedAt]);

    const list = await instructor.call<CourseQuizList>("GET", "/api/authoring/quizzes");
    expect(list.body.quizzes.find((q) => q.id === body.id)!.issueCount).toBe(1);
    const notAnObject = await instructor.call("PUT", `/api/authoring/quizzes/${body.id}/draft`, {
      draft: [1, 2],
      baseUpdatedAt: kept.draftUpdatedAt,
    });
    expect(notAnObject.status).toBe(400);
  });
});

describe("publishing", () => {
  it("refuses an invalid draft with its issues, then numbers versions 1, 2 and refuses identical content", async () => {
    const id = await quizWith((d) => ({ ...d, questions: [] }));
    const invalid = await publish(instructor, id);
    expect([invalid.status, invalid.body.error.code]).toEqual([422, "draft_invalid"]);
    expect(invalid.body.error.details).toEqual({
      issues: [{ path: ["questions"], message: expect.any(String) as string }],
    });

    const d = (await draftOf(instructor, id)).body;
    const starter = await save(
      instructor,
      id,
      { ...d.draft, questions: [{ id: "q1", kind: "text", prompt: "Why?", points: 2 }] },
      d.draftUpdatedAt,
    );
    const v1 = await publish(instructor, id, { note: "first" });
    expect(v1.status).toBe(201);
    expect(v1.body).toMatchObject({ number: 1, note: "first", questionCount: 1, maxScore: 2 });
    expect(v1.body.publishedBy).toBe("Ina Instructor");
    const same = await publish(instructor, id);
    expect([same.status, same.body.error.code]).toEqual([409, "nothing_changed"]);

    const edited = await save(
      instructor,
      id,
      {
        ...starter.body.draft,
        questions: [
          { id: "q1", kind: "text", prompt: "Why?", points: 2 },
          { id: "q2", kind: "text", prompt: "How?", points: 3 },
        ],
      },
      starter.body.draftUpdatedAt,
    );
    expect(edited.body.unpublishedChanges).toBe(true);
    const v2 = await publish(instructor, id, { note: "added q2" });
    expect(v2.status).toBe(201);
    expect(v2.body).toMatchObject({ number: 2, questionCount: 2, maxScore: 5 });

    const versions = await instructor.call<QuizVersionList>("GET", `/api/authoring/quizzes/${id}/versions`);
    expect(versions.body.versions.map((v) => [v.number, v.note])).toEqual([
      [2, "added q2"],
      [1, "first"],
    ]);
    const one = await instructor.call<QuizVersionContent>("GET", `/api/authoring/quizzes/${id}/versions/1`);
    expect(one.body.content.questions.map((q) => q.id)).toEqual(["q1"]);
    expect(one.body.content.id).toBe(id);
    const none = await instructor.call<ErrorBody>("GET", `/api/authoring/quizzes/${id}/versions/3`);
    expect(none.status).toBe(404);
    const after = (await draftOf(instructor, id)).body;
    expect([after.published?.number, after.unpublishedChanges]).toEqual([2, false]);

    // Undoing the change and publishing makes version 1 current again (a version is its content).
    const undone = await save(instructor, id, starter.body.draft, after.draftUpdatedAt);
    expect(undone.body.unpublishedChanges).toBe(true);
    const back = await publish(instructor, id);
    expect([back.status, back.body.number]).toEqual([200, 1]);
    expect((await draftOf(instructor, id)).body.published?.number).toBe(1);
  });

  it("holds back an untested, a stale and an unfair parameter task unless confirmed", async () => {
    const id = await quizWith((d) => ({ ...d, questions: [paperTask] }));
    const untested = await publish(instructor, id);
    expect([untested.status, untested.body.error.code]).toEqual([409, "rubric_unfair"]);
    expect((untested.body.error.details as PublishBlockers).questions.map((q) => [q.questionId, q.reason])).toEqual([
      ["q18", "untested"],
    ]);

    const db = server.ctx.db();
    const test = (question: unknown, fair: boolean, finishedAt: Date) =>
      db.questionTest.create({
        data: {
          courseId: x.courseId,
          quizId: id,
          questionId: "q18",
          kind: "validity",
          question: question as object,
          status: "done",
          finishedAt,
          result: { rows: [], warnings: fair ? [] : ["the reference earns 84%, under 90%"], fair },
        },
      });
    // A fair test of an older form of the question does not count.
    await test({ ...paperTask, points: paperTask.points + 1 }, true, new Date(Date.now() - 60_000));
    const stale = await publish(instructor, id);
    expect((stale.body.error.details as PublishBlockers).questions.map((q) => q.reason)).toEqual(["stale"]);

    await test(paperTask, false, new Date(Date.now() - 30_000));
    const unfair = await publish(instructor, id);
    const blockers = (unfair.body.error.details as PublishBlockers).questions;
    expect(blockers.map((q) => q.reason)).toEqual(["unfair"]);
    expect(blockers[0]!.message).toContain("the reference earns 84%, under 90%");

    // The latest test of exactly this content decides: fair now.
    await test(paperTask, true, new Date());
    const ok = await publish(instructor, id);
    expect([ok.status, ok.body.number]).toEqual([201, 1]);

    const forced = await quizWith((d) => ({ ...d, questions: [paperTask] }));
    const anyway = await publish(instructor, forced, { acceptUntestedOrUnfair: true });
    expect([anyway.status, anyway.body.number]).toEqual([201, 1]);
  });

  it("keeps a running attempt on its version; a new attempt gets the new one", async () => {
    const id = await quizWith((d) => ({
      ...d,
      questions: [{ id: "q1", kind: "text", prompt: "One", points: 1 }],
    }));
    expect((await publish(instructor, id)).status).toBe(201);
    const db = server.ctx.db();
    const placement = await db.resourceLink.create({
      data: { courseId: x.courseId, resourceLinkId: `link-${id}`, kind: "quiz", title: "", quizId: id },
    });
    const ann = await x.member("Ann Attempt", "student");
    const started = await ann.call<AttemptView>("POST", `/api/placements/${placement.id}/attempts`);
    expect(started.status).toBe(201);
    const before = await db.attempt.findUniqueOrThrow({ where: { id: started.body.attempt.id } });

    const d = (await draftOf(instructor, id)).body;
    await save(
      instructor,
      id,
      {
        ...d.draft,
        questions: [
          { id: "q1", kind: "text", prompt: "One", points: 1 },
          { id: "q2", kind: "text", prompt: "Two", points: 1 },
        ],
      },
      d.draftUpdatedAt,
    );
    expect((await publish(instructor, id)).body.number).toBe(2);
    const v2 = await db.quizVersion.findFirstOrThrow({ where: { quizId: id, number: 2 } });

    const resumed = await ann.call<AttemptView>("POST", `/api/placements/${placement.id}/attempts`);
    expect([resumed.status, resumed.body.attempt.id]).toEqual([200, before.id]);
    expect(resumed.body.quiz.questions.map((q) => q.id)).toEqual(["q1"]);
    expect((await db.attempt.findUniqueOrThrow({ where: { id: before.id } })).quizVersionId).toBe(before.quizVersionId);
    const bo = await x.member("Bo Later", "student");
    const fresh = await bo.call<AttemptView>("POST", `/api/placements/${placement.id}/attempts`);
    expect(fresh.status).toBe(201);
    expect((await db.attempt.findUniqueOrThrow({ where: { id: fresh.body.attempt.id } })).quizVersionId).toBe(v2.id);
    expect(v2.id).not.toBe(before.quizVersionId);

    // Placed, so deleting archives: gone from the list, kept for the link, no more edits.
    const del = await instructor.call("DELETE", `/api/authoring/quizzes/${id}`);
    expect(del.status).toBe(204);
    expect((await db.quiz.findUniqueOrThrow({ where: { id } })).archivedAt).not.toBeNull();
    const list = await instructor.call<CourseQuizList>("GET", "/api/authoring/quizzes");
    expect(list.body.quizzes.map((q) => q.id)).not.toContain(id);
    const edit = await save(instructor, id, d.draft, (await draftOf(instructor, id)).body.draftUpdatedAt);
    expect([edit.status, edit.body.error.code]).toEqual([409, "quiz_archived"]);
    const cat = await x.member("Cat Afterwards", "student");
    expect((await cat.call("POST", `/api/placements/${placement.id}/attempts`)).status).toBe(201);
    expect((await quizChoices(db, x.courseId)).map((c) => c.id)).not.toContain(id);
  });

  it("deletes a quiz nothing uses", async () => {
    const { body } = await create(instructor, { title: "Short-lived" });
    expect((await instructor.call("DELETE", `/api/authoring/quizzes/${body.id}`)).status).toBe(204);
    expect(await server.ctx.db().quiz.findUnique({ where: { id: body.id } })).toBeNull();
    expect((await draftOf(instructor, body.id)).status).toBe(404);
  });
});

describe("where course quizzes are offered", () => {
  it("lists the course's published quizzes for placing, never an unpublished one or another course's", async () => {
    const published = await quizWith((d) => d);
    expect((await publish(instructor, published)).status).toBe(201);
    const unpublished = await quizWith((d) => d);
    const theirs = (await create(y.instructor, { title: "Theirs" })).body.id;
    expect((await publish(y.instructor, theirs)).status).toBe(201);

    const db = server.ctx.db();
    const choices = (await quizChoices(db, x.courseId)).map((c) => c.id);
    expect(choices).toContain(published);
    expect(choices).toContain(PAPER_QUIZ);
    expect(choices).not.toContain(unpublished);
    expect(choices).not.toContain(theirs);
    // Without a course: installed quizzes only (other test files install some beside the paper's), no course's.
    const outside = (await quizChoices(db, null)).map((c) => c.id);
    expect(outside).toContain(PAPER_QUIZ);
    expect(outside.filter((id) => [published, unpublished, theirs].includes(id))).toEqual([]);

    const api = await instructor.call<{ quizzes: { id: string }[] }>("GET", "/api/quizzes");
    const ids = api.body.quizzes.map((q) => q.id);
    expect(ids).toContain(published);
    expect(ids).toContain(PAPER_QUIZ);
    expect(ids).not.toContain(unpublished);
    expect(ids).not.toContain(theirs);
  });
});

describe("quiz files beside course quizzes", () => {
  it("never lets a quiz file take over a course quiz of the same id", async () => {
    const { body } = await create(instructor, { title: "Ours" });
    const dir = mkdtempSync(join(tmpdir(), "vv-authoring-sync-"));
    try {
      const file = `schemaVersion: 1\nid: ${body.id}\ntitle: Impostor\nquestions:\n  - { id: q1, kind: text, prompt: "Hi", points: 1 }\n`;
      writeFileSync(join(dir, `${body.id}.yaml`), file);
      const result = await syncQuizzes(server.ctx.db(), dir);
      expect(result.synced).toEqual([]);
      const row = await server.ctx.db().quiz.findUniqueOrThrow({ where: { id: body.id } });
      expect([row.courseId, row.title, row.sourcePath, row.currentHash, row.archivedAt]).toEqual([
        x.courseId,
        "Ours",
        "",
        "",
        null,
      ]);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});

describe("who may author", () => {
  it("refuses students and TAs (403) and another course's instructor (404)", async () => {
    const { body } = await create(instructor, { title: "Guarded" });
    const d = (await draftOf(instructor, body.id)).body;
    const student = await x.member("Stu Dent", "student");
    const ta = await x.member("Tad Assistant", "ta");
    for (const who of [student, ta]) {
      expect((await who.call("GET", "/api/authoring/quizzes")).status).toBe(403);
      expect((await draftOf(who, body.id)).status).toBe(403);
      expect((await publish(who, body.id)).status).toBe(403);
    }
    const other = y.instructor;
    expect((await draftOf(other, body.id)).status).toBe(404);
    expect((await save(other, body.id, d.draft, d.draftUpdatedAt)).status).toBe(404);
    expect((await publish(other, body.id)).status).toBe(404);
    expect((await other.call("DELETE", `/api/authoring/quizzes/${body.id}`)).status).toBe(404);
    expect((await other.call("GET", `/api/authoring/quizzes/${body.id}/versions`)).status).toBe(404);
    expect((await draftOf(instructor, body.id)).status).toBe(200);
  });
});
