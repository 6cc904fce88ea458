// Quiz files -> database: a content hash picks up edits (and ignores reformatting), attempts keep the version
// they started with, a broken file keeps the last good version, and a removed file archives its quiz.
import { mkdtempSync, rmSync, unlinkSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { AttemptView } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { TEST_REGISTRATION } from "../testing/course.ts";
import { sessionFor } from "../testing/clients.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { syncQuizzes } from "./sync.ts";

let server: TestServer;
const dir = mkdtempSync(join(tmpdir(), "vv-sync-"));
const id = `sync-test-${Date.now()}`;
const quizText = (prompt: string) => `schemaVersion: 1
id: ${id}
title: Sync test
settings: { attemptsAllowed: 2 }
questions:
  - { id: q1, kind: text, prompt: "${prompt}", points: 1 }
`;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
});
afterAll(async () => {
  await server?.close();
  rmSync(dir, { recursive: true, force: true });
});

describe("syncing quiz files", () => {
  it("stores a version per content and points new attempts at the newest", async () => {
    const db = server.ctx.db();
    writeFileSync(join(dir, "sync.yaml"), quizText("First wording"));
    const first = await syncQuizzes(db, dir);
    expect(first.synced).toEqual([{ id, file: join(dir, "sync.yaml"), changed: true }]);
    expect((await syncQuizzes(db, dir)).synced[0]?.changed).toBe(false);

    // Reformatting and comments are not a new version.
    writeFileSync(
      join(dir, "sync.yaml"),
      `# a comment\n${quizText("First wording").replace("title: Sync test\n", "").replace("id:", "title: Sync test\nid:")}`,
    );
    expect((await syncQuizzes(db, dir)).synced[0]?.changed).toBe(false);
    expect(await db.quizVersion.count({ where: { quizId: id } })).toBe(1);

    const course = { deploymentId: "test", contextId: `sync-${Date.now()}`, title: "Sync" };
    const student = await sessionFor(server, {
      registration: TEST_REGISTRATION,
      user: { subject: `sync-student-${Date.now()}`, displayName: "Sam" },
      course,
      role: "student",
    });
    const placement = await db.resourceLink.create({
      data: { courseId: student.courseId, resourceLinkId: "sync", kind: "quiz", quizId: id },
    });
    const before = await student.call<AttemptView>("POST", `/api/placements/${placement.id}/attempts`);
    expect(before.body.quiz.questions[0]?.prompt).toBe("First wording");

    writeFileSync(join(dir, "sync.yaml"), quizText("Second wording"));
    expect((await syncQuizzes(db, dir)).synced[0]?.changed).toBe(true);
    expect(await db.quizVersion.count({ where: { quizId: id } })).toBe(2);
    const running = await student.call<AttemptView>("GET", `/api/attempts/${before.body.attempt.id}`);
    expect(running.body.quiz.questions[0]?.prompt).toBe("First wording");
    await student.call("POST", `/api/attempts/${before.body.attempt.id}/submit`);
    const next = await student.call<AttemptView>("POST", `/api/placements/${placement.id}/attempts`);
    expect(next.body.quiz.questions[0]?.prompt).toBe("Second wording");
  });

  it("keeps the last good version of a broken file, and archives a removed one", async () => {
    const db = server.ctx.db();
    writeFileSync(join(dir, "sync.yaml"), quizText("Broken").replace("points: 1", "points: -1"));
    const broken = await syncQuizzes(db, dir);
    expect(broken.synced).toEqual([]);
    expect(broken.errors[0]?.message).toMatch(/sync\.yaml:6:\d+: questions\[0\]\.points: /);
    expect(broken.archived).toEqual([]);
    expect((await db.quiz.findUniqueOrThrow({ where: { id } })).archivedAt).toBeNull();

    unlinkSync(join(dir, "sync.yaml"));
    expect((await syncQuizzes(db, dir)).archived).toEqual([id]);
    expect((await db.quiz.findUniqueOrThrow({ where: { id } })).archivedAt).not.toBeNull();
    // The shipped quizzes, synced from another directory, are untouched.
    expect((await db.quiz.findUniqueOrThrow({ where: { id: "volumevisual-paper" } })).archivedAt).toBeNull();
  });
});
