// Course images against a real server and Postgres: what an upload accepts and refuses (judged by the bytes), the
// per-file limit and the course's quota in the messages, one row for the same bytes twice, the served reply's
// headers, and that only members of the image's own course get it.
import { existsSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { CourseImage, CourseImageList } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { COURSE_IMAGE_QUOTA_BYTES } from "../authoring/images/course-images.ts";
import { anonymous, type Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

/** A 1x1 PNG; bytes after its end make a different file of the same picture. */
const PNG = Buffer.from(
  "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==",
  "base64",
);
const pngNumber = (n: number) => Buffer.concat([PNG, Buffer.from(`#${n}`)]);
/** A GIF's header says its size: 3x2. */
const GIF = Buffer.concat([Buffer.from("GIF89a"), Buffer.from([3, 0, 2, 0, 0, 0, 0]), Buffer.from([0x3b])]);
const SVG = Buffer.from('<svg xmlns="http://www.w3.org/2000/svg"><script>alert(1)</script></svg>');

let server: TestServer;
let dataDir: string;
let course: TestCourse;
let student: Client;
let ta: Client;
let elsewhere: Client;

beforeAll(async () => {
  dataDir = mkdtempSync(join(tmpdir(), "vv-course-images-"));
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir });
  course = await testCourse(server, "course-images");
  student = await course.member("Stu Dent", "student");
  ta = await course.member("Tia TA", "ta");
  elsewhere = (await testCourse(server, "course-images-elsewhere")).instructor;
});
afterAll(async () => {
  await server?.close();
  rmSync(dataDir, { recursive: true, force: true });
});

async function upload(who: Client, bytes: Buffer, name = "figure.png", type = "application/octet-stream") {
  const res = await server.fetch(`/api/authoring/images?name=${encodeURIComponent(name)}`, {
    method: "POST",
    headers: { cookie: who.cookie ?? "", "content-type": type },
    body: bytes,
  });
  return { status: res.status, body: (await res.json()) as CourseImage & { error: { code: string; message: string } } };
}
const get = (who: Client, path: string, headers: Record<string, string> = {}) =>
  server.fetch(path, { headers: { cookie: who.cookie ?? "", ...headers } });

describe("course images", () => {
  it("stores an upload once, lists it, and serves it to members of the course with safe headers", async () => {
    const first = await upload(course.instructor, pngNumber(1), "transfer function.png");
    expect(first.status).toBe(201);
    expect(first.body).toMatchObject({
      originalName: "transfer function.png",
      contentType: "image/png",
      bytes: PNG.length + 2,
      width: 1,
      height: 1,
    });
    expect(first.body.url).toMatch(new RegExp(`^/api/course-images/${course.courseId}/[0-9a-f]{64}\\.png$`));
    const again = await upload(course.instructor, pngNumber(1), "another name.png");
    expect([again.status, again.body.id, again.body.originalName]).toEqual([
      200,
      first.body.id,
      "transfer function.png",
    ]);

    const list = await course.instructor.call<CourseImageList>("GET", "/api/authoring/images");
    expect(list.body.images.map((i) => i.id)).toEqual([first.body.id]);
    expect([list.body.usedBytes, list.body.quotaBytes]).toEqual([PNG.length + 2, 100 * 1024 * 1024]);

    const served = await get(student, first.body.url);
    expect(served.status).toBe(200);
    expect(Buffer.from(await served.arrayBuffer()).equals(pngNumber(1))).toBe(true);
    expect({
      type: served.headers.get("content-type"),
      nosniff: served.headers.get("x-content-type-options"),
      csp: served.headers.get("content-security-policy"),
      cache: served.headers.get("cache-control"),
    }).toEqual({
      type: "image/png",
      nosniff: "nosniff",
      csp: "default-src 'none'; frame-ancestors 'none'; sandbox",
      cache: "private, max-age=86400",
    });
    const etag = served.headers.get("etag") ?? "";
    expect(etag).toBe(`"${first.body.url.split("/").pop()!.slice(0, 32)}"`);
    expect((await get(ta, first.body.url, { "if-none-match": etag })).status).toBe(304);
    expect((await get(elsewhere, first.body.url)).status).toBe(404);
    expect((await get(anonymous(server), first.body.url)).status).toBe(401);
  });

  it("judges the type by the bytes: a GIF named .png is a GIF, an SVG or a text is refused", async () => {
    const gif = await upload(course.instructor, GIF, "looks like.png", "image/png");
    expect([gif.status, gif.body.contentType, gif.body.width, gif.body.height]).toEqual([201, "image/gif", 3, 2]);
    expect(gif.body.url).toMatch(/\.gif$/);
    const svg = await upload(course.instructor, SVG, "logo.png", "image/png");
    expect([svg.status, svg.body.error.code]).toEqual([415, "unsupported_image"]);
    expect(svg.body.error.message).toBe(
      "SVG images are not accepted (they can carry script); export it as PNG instead.",
    );
    const text = await upload(course.instructor, Buffer.from("just some text, not a picture"), "notes.png");
    expect([text.status, text.body.error.message]).toEqual([
      415,
      "This file is not an image of a kind we accept: use PNG, JPEG, WebP or GIF.",
    ]);
  });

  it("refuses a file over 5 MB, naming the limit and the file's size", async () => {
    const big = Buffer.concat([PNG, Buffer.alloc(6 * 1024 * 1024 - PNG.length)]);
    const res = await upload(course.instructor, big, "huge.png");
    expect([res.status, res.body.error.code]).toEqual([413, "image_too_large"]);
    expect(res.body.error.message).toBe(
      "An image may be at most 5.0 MB; this file is 6.0 MB. Make it smaller (fewer pixels, or JPEG/WebP) and upload it again.",
    );
  });

  it("refuses an upload that would take the course over its quota, saying what is used", async () => {
    const full = await testCourse(server, "course-images-full");
    await server.ctx.db().courseImage.create({
      data: {
        courseId: full.courseId,
        sha256: "f".repeat(64),
        originalName: "filler.png",
        contentType: "image/png",
        bytes: COURSE_IMAGE_QUOTA_BYTES - 10,
        width: 1,
        height: 1,
      },
    });
    const res = await upload(full.instructor, pngNumber(2));
    expect([res.status, res.body.error.code]).toEqual([413, "image_quota_exceeded"]);
    expect(res.body.error.message).toBe(
      `This course's images use 100.0 MB of 100.0 MB; this file (${PNG.length + 2} bytes) does not fit. Delete images the quizzes no longer use, then upload it again.`,
    );
    expect(await server.ctx.db().courseImage.count({ where: { courseId: full.courseId } })).toBe(1);
  });

  it("deletes an image: its row, its file and its URL", async () => {
    const made = await upload(course.instructor, pngNumber(3));
    const file = join(dataDir, "course-images", course.courseId, made.body.url.split("/").pop()!);
    expect(existsSync(file)).toBe(true);
    expect((await elsewhere.call("DELETE", `/api/authoring/images/${made.body.id}`)).status).toBe(404);
    expect((await course.instructor.call("DELETE", `/api/authoring/images/${made.body.id}`)).status).toBe(204);
    expect(existsSync(file)).toBe(false);
    expect((await get(student, made.body.url)).status).toBe(404);
    expect((await course.instructor.call("DELETE", `/api/authoring/images/${made.body.id}`)).status).toBe(404);
  });

  it("lets only instructors upload", async () => {
    expect((await upload(ta, pngNumber(4))).status).toBe(403);
    expect((await upload(student, pngNumber(4))).status).toBe(403);
  });
});
