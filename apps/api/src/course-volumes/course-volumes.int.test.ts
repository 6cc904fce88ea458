// Sharing a volume to a course against a real server, Postgres and the catalogue's importer and build: an upload
// that stops halfway resumes and the stored file is the same bytes; the course's members find it in the data set
// listing and read every file of it, while another course and anonymous callers get 404 everywhere and never see
// it listed; a malformed file is refused with the importer's message and nothing is kept; the quota refuses an
// upload before it starts; delete is refused while a published question uses the volume; unfinished uploads are
// swept after a day.
import { existsSync, mkdtempSync, readdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { CourseVolumeList, DatasetCatalogue } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { defaultRenderParams } from "@volumevisual/quiz-schema";
import { assertCourseDataset } from "../grading/course-datasets.ts";
import { datasetChoices, findContent } from "../lti/content.ts";
import { anonymous, type Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { courseVolumeService } from "./service.ts";
import { sweepUnfinishedUploads, UNFINISHED_UPLOAD_MS } from "./sweep.ts";
import { appendBytes, ballNrrd, createUpload, shareVolume, uploadOffset } from "./testing/tus-client.ts";

let server: TestServer;
let dataDir: string;
let course: TestCourse;
let student: Client;
let otherStudent: Client;
let otherInstructor: Client;
let nrrd: Uint8Array;
let sharedId: string;

const FILE_ROUTES = [
  "",
  "/variables/value/volume",
  "/variables/value/render-params",
  "/variables/value/stats.json",
  "/variables/value/similarity.json",
  "/variables/value/similarity.png",
  "/variables/value/meshes/0",
];

beforeAll(async () => {
  dataDir = mkdtempSync(join(tmpdir(), "vv-course-volumes-"));
  server = await startTestServer({
    DATABASE_URL: inject("databaseUrl"),
    DATA_DIR: dataDir,
    COURSE_VOLUME_QUOTA_MB: "1",
  });
  course = await testCourse(server, "course-volumes");
  student = await course.member("Stu Dent", "student");
  const other = await testCourse(server, "course-volumes-other");
  otherInstructor = other.instructor;
  otherStudent = await other.member("Otto Other", "student");
  nrrd = await ballNrrd();
}, 60_000);
afterAll(async () => {
  await server?.close();
  if (dataDir) rmSync(dataDir, { recursive: true, force: true });
});

describe("sharing a volume to a course", () => {
  it("resumes an upload that stopped halfway, and stores the same bytes", async () => {
    const half = Math.floor(nrrd.length / 2);
    const created = await createUpload(server, course.instructor, nrrd.length, {
      filename: "ball.nrrd",
      title: "A ball",
      description: "A 16^3 ball for the tests.",
    });
    expect(created.status).toBe(201);
    expect(created.id).toMatch(/^course-[a-z0-9]{12}$/);
    const first = await appendBytes(server, course.instructor, created.url!, 0, nrrd.subarray(0, half));
    expect(first.status).toBe(204);
    // The connection is gone; the client asks where to go on.
    expect(await uploadOffset(server, course.instructor, created.url!)).toEqual({ status: 200, offset: half });
    const rest = await appendBytes(server, course.instructor, created.url!, half, nrrd.subarray(half));
    expect(rest.status).toBe(200);
    const volume = (rest.json as { volume: { id: string; state: string; dims: number[]; bytes: number } }).volume;
    expect({ id: volume.id, state: volume.state, dims: volume.dims, bytes: volume.bytes }).toEqual({
      id: created.id,
      state: "ready",
      dims: [16, 16, 16],
      bytes: nrrd.length,
    });
    sharedId = volume.id;
    const file = await server.fetch(`/api/datasets/${sharedId}/variables/value/volume`, {
      headers: { cookie: student.cookie ?? "" },
    });
    expect(file.status).toBe(200);
    expect(file.headers.get("cache-control")).toBe("private, no-cache");
    expect(Buffer.from(await file.arrayBuffer()).equals(Buffer.from(nrrd))).toBe(true);
    // Nothing of the upload is left behind.
    expect(readdirSync(courseVolumeService(server.ctx).uploadsDir)).toEqual([]);
  }, 60_000);

  it("lists it for the course's members only, marked as a course volume", async () => {
    const mine = await student.call<DatasetCatalogue>("GET", "/api/datasets");
    const shared = mine.body.datasets.filter((d) => d.courseVolume);
    expect(shared.map((d) => [d.id, d.title, d.description])).toEqual([
      [sharedId, "A ball", "A 16^3 ball for the tests."],
    ]);
    for (const who of [otherStudent, otherInstructor, anonymous(server)]) {
      const listed = await who.call<DatasetCatalogue>("GET", "/api/datasets");
      expect(listed.status).toBe(200);
      expect(listed.body.datasets.filter((d) => d.id.startsWith("course-"))).toEqual([]);
    }
  });

  it("serves every file to the course's student and none to another course or to nobody", async () => {
    const got: Record<string, number[]> = {};
    for (const route of FILE_ROUTES) {
      got[route] = [];
      for (const who of [student, otherStudent, otherInstructor, anonymous(server)])
        got[route].push((await who.call("GET", `/api/datasets/${sharedId}${route}`)).status);
    }
    expect(got).toEqual(Object.fromEntries(FILE_ROUTES.map((r) => [r, [200, 404, 404, 404]])));
  }, 90_000);

  it("is linked, rendered and graded within its course only", async () => {
    // Deep links and study placements (lti/content.ts).
    const linked = await findContent(server.ctx.db(), server.ctx.config, { datasetId: sharedId }, course.courseId);
    expect(linked).toEqual({ kind: "study", datasetId: sharedId, title: "A ball" });
    expect(
      await findContent(server.ctx.db(), server.ctx.config, { datasetId: sharedId }, otherInstructor.courseId),
    ).toBeNull();
    const choices = await datasetChoices(server.ctx.config, { db: server.ctx.db(), courseId: course.courseId });
    expect(choices.filter((c) => c.id.startsWith("course-")).map((c) => c.id)).toEqual([sharedId]);
    const elsewhere = await datasetChoices(server.ctx.config, {
      db: server.ctx.db(),
      courseId: otherInstructor.courseId,
    });
    expect(elsewhere.filter((c) => c.id.startsWith("course-"))).toEqual([]);
    // The public renderer: refused before anything is rendered or taken from its cache.
    const params = defaultRenderParams({ dataset: { id: sharedId }, valueRange: [0, 255] });
    for (const who of [otherStudent, anonymous(server)])
      expect((await who.call("POST", "/api/render", { params })).status).toBe(404);
    // The grader: only for an attempt of the volume's own course.
    await expect(assertCourseDataset(server.ctx.db(), course.courseId, [sharedId, "nucleon"])).resolves.toBe(undefined);
    await expect(assertCourseDataset(server.ctx.db(), otherInstructor.courseId, [sharedId])).rejects.toMatchObject({
      reason: "dataset-missing",
    });
  });

  it("refuses a malformed file with the importer's message and keeps nothing", async () => {
    // A header that promises 4096 voxels of data the file does not hold.
    const broken = new TextEncoder().encode(
      "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 16 16 16\nencoding: raw\n\n" + "x".repeat(100),
    );
    const reply = await shareVolume(server, course.instructor, broken, { filename: "broken.nrrd", title: "Broken" });
    expect(reply.status).toBe(422);
    expect(reply.error?.code).toBe("volume_refused");
    expect(reply.error?.message).toMatch(/^broken\.nrrd was not shared: NRRD: .*4096.*100/);
    const list = await course.instructor.call<CourseVolumeList>("GET", "/api/course-volumes");
    expect(list.body.volumes.map((v) => v.id)).toEqual([sharedId]);
    const service = courseVolumeService(server.ctx);
    expect((await service.storage.list("")).map((o) => o.key).filter((k) => !k.includes(sharedId))).toEqual([]);
    expect(readdirSync(service.uploadsDir)).toEqual([]);
  }, 60_000);

  it("refuses an upload over what is left of the quota before it starts", async () => {
    const used = nrrd.length;
    const left = 1024 * 1024 - used;
    const over = await createUpload(server, course.instructor, left + 1);
    expect(over.status).toBe(413);
    expect(over.error?.code).toBe("quota_exceeded");
    expect(over.error?.message).toContain("left of its 1.0 MB for shared volumes");
    expect(over.headers.get("location")).toBeNull();
    const fits = await createUpload(server, course.instructor, left);
    expect(fits.status).toBe(201);
    // Abandoning it gives the quota back.
    const abandoned = await server.fetch(fits.url!, {
      method: "DELETE",
      headers: { "Tus-Resumable": "1.0.0", cookie: course.instructor.cookie ?? "" },
    });
    expect(abandoned.status).toBe(204);
    const list = await course.instructor.call<CourseVolumeList>("GET", "/api/course-volumes");
    expect(list.body.quota).toEqual({ bytes: 1024 * 1024, usedBytes: used });
  });

  it("keeps an upload to the course that began it", async () => {
    const created = await createUpload(server, course.instructor, nrrd.length);
    expect((await uploadOffset(server, otherInstructor, created.url!)).status).toBe(404);
    expect((await appendBytes(server, otherInstructor, created.url!, 0, nrrd)).status).toBe(404);
    expect((await uploadOffset(server, course.instructor, created.url!)).offset).toBe(0);
    await course.instructor.call("DELETE", `/api/course-volumes/${created.id}`);
  });

  it("refuses to delete a volume a published question uses, naming it, and deletes it once unused", async () => {
    const db = server.ctx.db();
    const quiz = await db.quiz.create({
      data: { id: "c-volumeuse01", title: "Ball quiz", courseId: course.courseId },
    });
    const version = await db.quizVersion.create({
      data: {
        quizId: quiz.id,
        contentHash: "ball-quiz-1",
        schemaVersion: 1,
        number: 1,
        content: { questions: [{ id: "q1" }, { id: "q2", scene: { dataset: { id: sharedId } } }] },
      },
    });
    const refused = await course.instructor.call<{ error: { code: string; message: string; details: unknown } }>(
      "DELETE",
      `/api/course-volumes/${sharedId}`,
    );
    expect(refused.status).toBe(409);
    expect(refused.body.error.code).toBe("volume_in_use");
    expect(refused.body.error.details).toEqual({
      uses: [{ quizId: quiz.id, quizTitle: "Ball quiz", questionId: "q2" }],
    });
    expect(refused.body.error.message).toContain("Ball quiz (q2)");
    // Another course's instructor cannot delete it either (it is not there for them).
    expect((await otherInstructor.call("DELETE", `/api/course-volumes/${sharedId}`)).status).toBe(404);

    await db.quizVersion.delete({ where: { id: version.id } });
    expect((await course.instructor.call("DELETE", `/api/course-volumes/${sharedId}`)).status).toBe(204);
    expect((await student.call("GET", `/api/datasets/${sharedId}/variables/value/volume`)).status).toBe(404);
    const service = courseVolumeService(server.ctx);
    expect(await service.storage.list(`volumes/${sharedId}/`)).toEqual([]);
    expect(existsSync(join(service.paths.cache, sharedId))).toBe(false);
  });

  it("sweeps an upload still unfinished a day after it began, and keeps a younger one", async () => {
    const service = courseVolumeService(server.ctx);
    const created = await createUpload(server, course.instructor, nrrd.length);
    await appendBytes(server, course.instructor, created.url!, 0, nrrd.subarray(0, 100));
    const db = server.ctx.db();
    const row = await db.courseVolume.findUniqueOrThrow({ where: { id: created.id! } });
    const almost = new Date(row.createdAt.getTime() + UNFINISHED_UPLOAD_MS - 60_000);
    // Other tests of this file leave uploads of their own behind them, older than this one: only this one is followed.
    expect(await sweepUnfinishedUploads(db, service, almost)).not.toContain(created.id);
    expect(existsSync(join(service.uploadsDir, created.id!))).toBe(true);
    const later = new Date(row.createdAt.getTime() + UNFINISHED_UPLOAD_MS + 60_000);
    expect(await sweepUnfinishedUploads(db, service, later)).toContain(created.id);
    expect(await db.courseVolume.findUnique({ where: { id: created.id! } })).toBeNull();
    expect(readdirSync(service.uploadsDir)).toEqual([]);
    expect((await uploadOffset(server, course.instructor, created.url!)).status).toBe(404);
  });
});
