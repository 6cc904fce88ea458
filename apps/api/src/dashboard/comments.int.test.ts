// The comment library of one question, through the real routes on a real Postgres: saved comments are listed most
// used first (inserting counts a use), deleted ones are gone, and a comment of one placement cannot be used or
// deleted through another.
import type { GradingComment, GradingCommentList } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;
let other: TestCourse;
let ta: Client;

const list = async (questionId = "q1") =>
  (await ta.call<GradingCommentList>("GET", `/api/placements/${course.placementId}/questions/${questionId}/comments`))
    .body.comments;
const save = (text: string) =>
  ta.call<GradingComment>("POST", `/api/placements/${course.placementId}/questions/q1/comments`, { text });
const use = (placementId: string, id: string) =>
  ta.call<GradingComment>("POST", `/api/placements/${placementId}/comments/${id}/use`);

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "comments");
  other = await testCourse(server, "comments-other");
  ta = await course.member("Tess Assistant", "ta");
});
afterAll(async () => {
  await server?.close();
});

describe("comment library", () => {
  it("lists a question's comments most used first, counting each insert", async () => {
    const a = (await save("Say what the transfer function maps.")).body;
    const b = (await save("Good use of an example.")).body;
    const c = (await save("Explain why occlusion matters.")).body;
    expect(a.uses).toBe(0);
    await use(course.placementId, b.id);
    await use(course.placementId, b.id);
    const once = await use(course.placementId, c.id);
    expect([once.status, once.body.uses]).toEqual([200, 1]);
    expect((await list()).map((x) => [x.text, x.uses])).toEqual([
      ["Good use of an example.", 2],
      ["Explain why occlusion matters.", 1],
      ["Say what the transfer function maps.", 0],
    ]);
    // Another question has its own library.
    expect(await list("q4")).toEqual([]);
  });

  it("refuses an empty comment and keeps comments to their placement", async () => {
    expect((await save("   ")).status).toBe(400);
    const [first] = await list();
    const otherTa = await other.member("Tom Other", "ta");
    const foreign = await otherTa.call("POST", `/api/placements/${other.placementId}/comments/${first!.id}/use`);
    expect(foreign.status).toBe(404);
    expect((await use(other.placementId, first!.id)).status).toBe(404);
    expect((await list())[0]?.uses).toBe(2);
  });

  it("deletes a comment", async () => {
    const [first] = await list();
    const del = await ta.call("DELETE", `/api/placements/${course.placementId}/comments/${first!.id}`);
    expect(del.status).toBe(204);
    expect((await list()).map((x) => x.text)).toEqual([
      "Explain why occlusion matters.",
      "Say what the transfer function maps.",
    ]);
    const again = await ta.call("DELETE", `/api/placements/${course.placementId}/comments/${first!.id}`);
    expect(again.status).toBe(404);
  });
});
