// Reference images and figures against a real server, a real attempt and Debian's Chromium: every shipped
// question's reference image renders. Each image of the shipped paper quiz is rendered
// once at the smallest size, checked to be a PNG that shows something besides the background, served again from
// the disk cache and answered 304 for its ETag; and only the attempt's student and the course's staff get it.
import { existsSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { AttemptView } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { quizImages } from "../quiz/images/image-spec.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { anonymous, type Client } from "../testing/clients.ts";
import { testCourse } from "../testing/course.ts";
import { decodePng, fractionNot } from "../testing/png.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let dataDir: string;
let student: Client;
let other: Client;
let ta: Client;
let otherCourseInstructor: Client;
let attempt: AttemptView;

beforeAll(async () => {
  dataDir = mkdtempSync(join(tmpdir(), "vv-quiz-images-"));
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir });
  const course = await testCourse(server, "quiz-images");
  student = await course.member("Ima Student", "student");
  other = await course.member("Otto Other", "student");
  ta = await course.member("Tess TA", "ta");
  otherCourseInstructor = (await testCourse(server, "quiz-images-elsewhere")).instructor;
  attempt = (await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
});
afterAll(async () => {
  await server?.close();
  rmSync(dataDir, { recursive: true, force: true });
});

const get = (who: Client, path: string, headers: Record<string, string> = {}) =>
  server.fetch(path, { headers: { ...(who.cookie ? { cookie: who.cookie } : {}), ...headers } });

describe("quiz images", () => {
  it("renders every image of every shipped question, once, and answers 304 for its ETag", async () => {
    const version = await quizVersion(
      server.ctx.db(),
      (
        await server.ctx.db().attempt.findUniqueOrThrow({
          where: { id: attempt.attempt.id },
        })
      ).quizVersionId,
    );
    const images = quizImages(version.quiz);
    // The paper's quiz shows a reference image in six parameter tasks and two figures in Q11, Q15 and Q21.
    expect(images.map((i) => `${i.questionId}/${i.spec.name}`)).toEqual([
      "q6/reference",
      "q10/reference",
      "q11/figure:left",
      "q11/figure:right",
      "q12/reference",
      "q14/reference",
      "q15/figure:a",
      "q15/figure:b",
      "q18/reference",
      "q20/reference",
      "q21/figure:first",
      "q21/figure:second",
    ]);
    for (const { questionId, spec } of images) {
      const file = spec.name === "reference" ? "reference.png" : `figures/${spec.name.slice(7)}.png`;
      const path = `/api/attempts/${attempt.attempt.id}/questions/${questionId}/${file}?size=128`;
      const res = await get(student, path);
      expect(res.status, `${path}: ${res.status === 200 ? "" : await res.clone().text()}`).toBe(200);
      expect(res.headers.get("content-type")).toBe("image/png");
      const png = decodePng(new Uint8Array(await res.arrayBuffer()));
      expect([png.width, png.height]).toEqual([128, 128]);
      // Something of the volume is drawn (Q12's isosurface covers under 2% of its image, so the bar is low).
      expect(fractionNot(png, spec.params.background), path).toBeGreaterThan(0.005);
      const etag = res.headers.get("etag")!;
      expect(etag).toMatch(/^"[0-9a-f]{64}"$/);
      expect((await get(student, path, { "if-none-match": etag })).status).toBe(304);
    }
    const rendered = server.logs.filter((l) => l["msg"] === "quiz image rendered");
    expect(rendered).toHaveLength(images.length);
    expect(existsSync(join(dataDir, "quiz-images", version.id, "q10"))).toBe(true);
  });

  it("serves a cached image again without rendering, to the student and to staff", async () => {
    const path = `/api/attempts/${attempt.attempt.id}/questions/q12/reference.png?size=128`;
    const before = server.logs.filter((l) => l["msg"] === "quiz image rendered").length;
    const mine = await get(student, path);
    const staff = await get(ta, path);
    expect([mine.status, staff.status]).toEqual([200, 200]);
    expect(Buffer.from(await staff.arrayBuffer())).toEqual(Buffer.from(await mine.arrayBuffer()));
    expect(server.logs.filter((l) => l["msg"] === "quiz image rendered").length).toBe(before);
  });

  it("refuses strangers, other students, other courses, unknown images and sizes", async () => {
    const base = `/api/attempts/${attempt.attempt.id}/questions`;
    expect((await get(anonymous(server), `${base}/q12/reference.png?size=128`)).status).toBe(401);
    expect((await get(other, `${base}/q12/reference.png?size=128`)).status).toBe(404);
    expect((await get(otherCourseInstructor, `${base}/q12/reference.png?size=128`)).status).toBe(404);
    // Q8 asks for no reference image; Q2 has none at all; Q11 has no figure "middle".
    const q8 = await get(student, `${base}/q8/reference.png`);
    expect(q8.status).toBe(404);
    expect(((await q8.json()) as { error: { message: string } }).error.message).toMatch(/no reference image/);
    expect((await get(student, `${base}/q2/reference.png`)).status).toBe(404);
    expect((await get(student, `${base}/q11/figures/middle.png`)).status).toBe(404);
    expect((await get(student, `${base}/nope/reference.png`)).status).toBe(404);
    const size = await get(student, `${base}/q12/reference.png?size=100`);
    expect(size.status).toBe(400);
    expect(((await size.json()) as { error: { message: string } }).error.message).toMatch(/128, 256, 512, 768/);
  });
});
