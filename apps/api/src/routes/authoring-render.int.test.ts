// The drafted reference image (routes/authoring-render.ts) against a real server and Debian's Chromium: an
// instructor gets a PNG of the asked size that is byte for byte the reference image a student of the same question
// is served, once rendered and then from the cache (and 304 by ETag); TAs and students are refused, and so are
// malformed bodies and unknown data sets.
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { AttemptView, ParameterTask } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { quizVersion } from "../quiz/quiz-store.ts";
import type { Client } from "../testing/clients.ts";
import { testCourse } from "../testing/course.ts";
import { decodePng } from "../testing/png.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let dataDir: string;
let instructor: Client;
let ta: Client;
let student: Client;
let attempt: AttemptView;
let q12: ParameterTask;

beforeAll(async () => {
  dataDir = mkdtempSync(join(tmpdir(), "vv-authoring-render-"));
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir });
  const course = await testCourse(server, "authoring-render");
  instructor = course.instructor;
  ta = await course.member("Tia TA", "ta");
  student = await course.member("Stu Student", "student");
  attempt = (await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
  const row = await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: attempt.attempt.id } });
  const q = (await quizVersion(server.ctx.db(), row.quizVersionId)).questions.get("q12");
  if (q?.kind !== "parameter-task" || q.referenceImage === "none") throw new Error("q12 is a task with an image");
  q12 = q;
});
afterAll(async () => {
  await server?.close();
  rmSync(dataDir, { recursive: true, force: true });
});

const post = (who: Client, body: unknown, headers: Record<string, string> = {}) =>
  server.fetch("/api/authoring/render", {
    method: "POST",
    headers: { "content-type": "application/json", cookie: who.cookie ?? "", ...headers },
    body: JSON.stringify(body),
  });
const rendered = () => server.logs.filter((l) => l["msg"] === "draft image rendered").length;

describe("POST /api/authoring/render", () => {
  it("renders the reference image a student of the question gets, once, then from the cache and by ETag", async () => {
    const mode = q12.referenceImage === "ir" ? "ir" : "dvr";
    const res = await post(instructor, { params: q12.reference, mode, size: 256 });
    expect(res.status, await res.clone().text()).toBe(200);
    expect(res.headers.get("content-type")).toBe("image/png");
    const bytes = new Uint8Array(await res.arrayBuffer());
    expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    const png = decodePng(bytes);
    expect([png.width, png.height]).toEqual([256, 256]);
    expect(rendered()).toBe(1);

    // The student's reference image of the same question: the same content hash, the same bytes.
    const theirs = await server.fetch(`/api/attempts/${attempt.attempt.id}/questions/q12/reference.png?size=256`, {
      headers: { cookie: student.cookie ?? "" },
    });
    expect(theirs.status).toBe(200);
    expect(res.headers.get("etag")).toBe(theirs.headers.get("etag"));
    expect(Buffer.from(await theirs.arrayBuffer()).equals(Buffer.from(bytes))).toBe(true);

    const again = await post(instructor, { params: q12.reference, mode, size: 256 });
    expect(again.status).toBe(200);
    expect(Buffer.from(await again.arrayBuffer()).equals(Buffer.from(bytes))).toBe(true);
    const etag = res.headers.get("etag")!;
    expect(etag).toMatch(/^"[0-9a-f]{64}"$/);
    const notModified = await post(instructor, { params: q12.reference, mode, size: 256 }, { "if-none-match": etag });
    expect(notModified.status).toBe(304);
    expect(rendered()).toBe(1);
  });

  it("refuses TAs and students", async () => {
    const body = { params: q12.reference, mode: "dvr", size: 256 };
    expect((await post(ta, body)).status).toBe(403);
    expect((await post(student, body)).status).toBe(403);
  });

  it("says which field of a malformed body is wrong, and refuses unknown data sets", async () => {
    const before = rendered();
    const size = await post(instructor, { params: q12.reference, mode: "dvr", size: 300 });
    expect(size.status).toBe(400);
    expect(((await size.json()) as { error: { message: string } }).error.message).toMatch(/^body\.size/);
    const mode = await post(instructor, { params: q12.reference, mode: "both" });
    expect(mode.status).toBe(400);
    expect(((await mode.json()) as { error: { message: string } }).error.message).toMatch(/^body\.mode/);
    expect((await post(instructor, { mode: "dvr" })).status).toBe(400);
    const unknown = await post(instructor, {
      params: { ...q12.reference, dataset: { id: "no-such-volume" } },
      mode: "dvr",
      size: 256,
    });
    expect(unknown.status).toBe(404);
    expect(rendered()).toBe(before);
  });
});
