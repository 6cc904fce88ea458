// Reference images and figures against a real server, a real attempt and Debian's Chromium. The server renders
// every image of the shipped paper quiz ahead, at start (QUIZ_IMAGES_AHEAD, here the smallest size to keep the test
// short), so the first request for each is answered from the disk cache: each is a PNG that shows something besides
// the background, answered 304 for its ETag. A published course quiz is rendered ahead too, an image once by its
// content (an unchanged one is not rendered again, a changed one is). Only the attempt's student and the course's
// staff get an image.
import { existsSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { AttemptView, CourseQuizDraft, CreatedQuiz, ParameterTask } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { imageHash, quizImages } from "../quiz/images/image-spec.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { anonymous, type Client } from "../testing/clients.ts";
import { PAPER_QUIZ, testCourse, type TestCourse } from "../testing/course.ts";
import { decodePng, fractionNot } from "../testing/png.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { waitFor } from "../testing/wait.ts";

let server: TestServer;
let dataDir: string;
let course: TestCourse;
let student: Client;
let other: Client;
let ta: Client;
let otherCourseInstructor: Client;
let attempt: AttemptView;
let paperVersion: string;
let paperPrepared: Record<string, unknown>;

beforeAll(async () => {
  dataDir = mkdtempSync(join(tmpdir(), "vv-quiz-images-"));
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir, QUIZ_IMAGES_AHEAD: "128" });
  // The images render ahead as the server starts; on a small machine the test's own sign-ins wait until they are done.
  paperVersion = await currentQuizVersionId(server.ctx.db(), PAPER_QUIZ);
  paperPrepared = await prepared(paperVersion);
  course = await testCourse(server, "quiz-images");
  student = await course.member("Ima Student", "student");
  other = await course.member("Otto Other", "student");
  ta = await course.member("Tess TA", "ta");
  otherCourseInstructor = (await testCourse(server, "quiz-images-elsewhere")).instructor;
  attempt = (await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
  // Twelve renders on a busy 2-core machine take minutes.
}, 300_000);
afterAll(async () => {
  await server?.close();
  rmSync(dataDir, { recursive: true, force: true });
});

const get = (who: Client, path: string, headers: Record<string, string> = {}) =>
  server.fetch(path, { headers: { ...(who.cookie ? { cookie: who.cookie } : {}), ...headers } });

const renderedLogs = (quizVersionId: string) =>
  server.logs.filter((l) => l["msg"] === "quiz image rendered" && l["quizVersion"] === quizVersionId);
const prepared = (quizVersionId: string) =>
  waitFor(
    `the images of quiz version ${quizVersionId} rendered ahead`,
    () => server.logs.find((l) => l["msg"] === "quiz images prepared" && l["quizVersion"] === quizVersionId),
    280_000,
  );

describe("quiz images", () => {
  it("renders every image of the installed quiz ahead, so the first request for each is a cache hit", async () => {
    const versionId = paperVersion;
    expect((await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: attempt.attempt.id } })).quizVersionId).toBe(
      versionId,
    );
    const version = await quizVersion(server.ctx.db(), versionId);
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
    const done = paperPrepared;
    // The integration tests share one database, so another installed quiz file (a test's) may come before the
    // paper's in the start-up pass and render an image of the same content first: that image is then present.
    expect([done["why"], done["images"], Number(done["rendered"]) + Number(done["present"]), done["failed"]]).toEqual([
      "installed",
      12,
      12,
      0,
    ]);
    for (const { questionId, spec } of images) {
      const file = spec.name === "reference" ? "reference.png" : `figures/${spec.name.slice(7)}.png`;
      const path = `/api/attempts/${attempt.attempt.id}/questions/${questionId}/${file}?size=128`;
      const res = await get(student, path);
      expect(res.status, `${path}: ${res.status === 200 ? "" : await res.clone().text()}`).toBe(200);
      expect(res.headers.get("content-type")).toBe("image/png");
      expect(res.headers.get("x-quiz-image-cache"), path).toBe("hit");
      const png = decodePng(new Uint8Array(await res.arrayBuffer()));
      expect([png.width, png.height]).toEqual([128, 128]);
      // Something of the volume is drawn (Q12's isosurface covers under 2% of its image, so the bar is low).
      expect(fractionNot(png, spec.params.background), path).toBeGreaterThan(0.005);
      const etag = res.headers.get("etag")!;
      expect(etag).toMatch(/^"[0-9a-f]{64}"$/);
      expect((await get(student, path, { "if-none-match": etag })).status).toBe(304);
    }
    // Every render was one made ahead; no request rendered anything.
    const rendered = renderedLogs(versionId);
    expect(rendered.map((l) => l["ahead"])).toEqual(rendered.map(() => true));
    expect(rendered.length).toBe(done["rendered"]);
    expect(server.logs.filter((l) => l["msg"] === "quiz image rendered" && l["ahead"] === false)).toEqual([]);
    const q10 = imageHash(images[1]!.spec, 128);
    expect(existsSync(join(dataDir, "quiz-images", q10.slice(0, 2), `${q10}.png`))).toBe(true);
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

  it("renders a published quiz's images ahead, once by their content: a changed reference is a new image", async () => {
    const teacher = course.instructor;
    const { quiz } = await quizVersion(server.ctx.db(), await currentQuizVersionId(server.ctx.db(), PAPER_QUIZ));
    const q18 = quiz.questions.find((q): q is ParameterTask => q.id === "q18" && q.kind === "parameter-task")!;
    const id = (await teacher.call<CreatedQuiz>("POST", "/api/authoring/quizzes", { title: "Images ahead" })).body.id;
    const publishWith = async (task: ParameterTask) => {
      const d = (await teacher.call<CourseQuizDraft>("GET", `/api/authoring/quizzes/${id}`)).body;
      const draft = { ...d.draft, questions: [task] };
      const body = { draft, baseUpdatedAt: d.draftUpdatedAt };
      expect((await teacher.call("PUT", `/api/authoring/quizzes/${id}/draft`, body)).status).toBe(200);
      const published = await teacher.call<{ id: string }>("POST", `/api/authoring/quizzes/${id}/publish`, {
        acceptUntestedOrUnfair: true,
      });
      expect(published.status).toBe(201);
      return published.body.id;
    };
    const placement = await server.ctx.db().resourceLink.create({
      data: { courseId: course.courseId, resourceLinkId: `link-${id}`, kind: "quiz", title: "", quizId: id },
    });
    const referenceOf = async (who: Client) => {
      const started = await who.call<AttemptView>("POST", `/api/placements/${placement.id}/attempts`);
      const res = await get(who, `/api/attempts/${started.body.attempt.id}/questions/q18/reference.png?size=128`);
      expect(res.status).toBe(200);
      return { cache: res.headers.get("x-quiz-image-cache"), etag: res.headers.get("etag") };
    };

    // Version 1 asks for Q18's reference as the paper quiz shows it: that image is on disk already.
    const v1 = await publishWith(q18);
    expect((await prepared(v1))["present"]).toBe(1);
    expect(renderedLogs(v1)).toHaveLength(0);
    const first = await referenceOf(await course.member("Ann First", "student"));

    // Version 2 changes the reference: a new image, rendered ahead before its first student asks.
    const v2 = await publishWith({ ...q18, reference: { ...q18.reference, background: "#202830" } });
    const done = await prepared(v2);
    expect([done["why"], done["rendered"], done["present"]]).toEqual(["published", 1, 0]);
    const second = await referenceOf(await course.member("Bo Second", "student"));
    expect([first.cache, second.cache]).toEqual(["hit", "hit"]);
    expect(second.etag).not.toBe(first.etag);
    expect(renderedLogs(v2).map((l) => [l["question"], l["ahead"]])).toEqual([["q18", true]]);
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
