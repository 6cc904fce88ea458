// The reuse routes end to end: the bank across an instructor's courses, copying questions with renamed ids and the
// images their texts link, importing a quiz file (fresh id; problems with their lines) and the three exports.
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { CourseImage, CourseQuizDraft, QuestionBank } from "@volumevisual/quiz-schema";
import { strFromU8, unzipSync } from "fflate";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { quizToYaml } from "../authoring/exchange/quiz-yaml.ts";
import { everyKindQuiz, paperQuiz } from "../authoring/exchange/testing/every-kind-quiz.ts";
import { sessionFor, type Client } from "../testing/clients.ts";
import { TEST_REGISTRATION } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

const PNG = Buffer.from(
  "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==",
  "base64",
);

let server: TestServer;
let dataDir: string;
/** Ivy teaches courses A and B and is a student in C, where Oscar teaches. */
let ivyA: Client;
let ivyB: Client;
let ivyC: Client;
let oscarC: Client;
let quizA: string;
let quizB: string;
let quizC: string;
const courseTitles = { A: "Exchange A", B: "Exchange B", C: "Exchange C" };

beforeAll(async () => {
  dataDir = mkdtempSync(join(tmpdir(), "vv-exchange-"));
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir });
  const stamp = Date.now();
  const session = (name: string, course: keyof typeof courseTitles, role: "instructor" | "student") =>
    sessionFor(server, {
      registration: TEST_REGISTRATION,
      user: { subject: `exchange-${stamp}-${name}`, displayName: name },
      course: { deploymentId: "test", contextId: `exchange-${stamp}-${course}`, title: courseTitles[course] },
      role,
    });
  ivyA = await session("ivy", "A", "instructor");
  ivyB = await session("ivy", "B", "instructor");
  ivyC = await session("ivy", "C", "student");
  oscarC = await session("oscar", "C", "instructor");
  const create = async (who: Client, title: string, copyOf?: string) => {
    const res = await who.call<{ id: string }>("POST", "/api/authoring/quizzes", { title, ...(copyOf && { copyOf }) });
    expect(res.status).toBe(201);
    return res.body.id;
  };
  quizA = await create(ivyA, "Paper copy in A", "volumevisual-paper");
  quizB = await create(ivyB, "Starter in B");
  quizC = await create(oscarC, "Oscar's quiz");
});
afterAll(async () => {
  await server?.close();
  rmSync(dataDir, { recursive: true, force: true });
});

const draftOf = async (who: Client, quizId: string) =>
  (await who.call<CourseQuizDraft>("GET", `/api/authoring/quizzes/${quizId}`)).body;
const download = (who: Client, path: string) => server.fetch(path, { headers: { cookie: who.cookie ?? "" } });

describe("the question bank", () => {
  it("lists the session's course first, then the other courses where the user teaches, then the shipped quizzes", async () => {
    const res = await ivyB.call<QuestionBank>("GET", "/api/authoring/bank");
    expect(res.status).toBe(200);
    const sources = res.body.sources.map((s) => [s.course?.title ?? null, s.quizzes.map((q) => q.id)]);
    expect(sources.slice(0, 2)).toEqual([
      [courseTitles.B, [quizB]],
      [courseTitles.A, [quizA]],
    ]);
    // The shipped ones come last. Other test files of the run sync quiz files of their own into the shared database,
    // so the shipped list holds the paper quiz and possibly theirs, never a course quiz.
    expect(sources).toHaveLength(3);
    const shipped = res.body.sources[2]!;
    expect(shipped.course).toBeNull();
    expect(shipped.quizzes.map((q) => q.id)).toContain("volumevisual-paper");
    expect(shipped.quizzes.filter((q) => q.id.startsWith("c-"))).toEqual([]);
    const paper = shipped.quizzes.find((q) => q.id === "volumevisual-paper")!;
    expect(paper.questions).toHaveLength(21);
    const { prompt, ...q2 } = paper.questions[1]!;
    expect(prompt.startsWith("Assume the resolution")).toBe(true);
    expect(q2).toEqual({
      id: "q2",
      title: "Q2",
      kind: "single-choice",
      excerpt:
        "Assume the resolution of a volume is 128 in each dimension. The sampling distance is one voxel wide during the",
      points: 100,
    });
    expect(res.body.sources[0]!.quizzes[0]!.questions).toEqual([
      {
        id: "q1",
        title: null,
        kind: "single-choice",
        excerpt: "Write your question here.",
        prompt: "Write your question here.",
        points: 1,
      },
    ]);
  });

  it("does not list a course where the user is only a student", async () => {
    const res = await oscarC.call<QuestionBank>("GET", "/api/authoring/bank");
    expect(res.body.sources.map((s) => s.course?.title ?? null)).toEqual([courseTitles.C, null]);
  });
});

describe("copying questions", () => {
  it("appends copies from another course where the user teaches, renaming clashing ids", async () => {
    const before = await draftOf(ivyB, quizB);
    const first = await ivyB.call<CourseQuizDraft>("POST", `/api/authoring/quizzes/${quizB}/copy-questions`, {
      fromQuizId: quizA,
      questionIds: ["q1", "q2"],
    });
    expect(first.status).toBe(200);
    const ids = (d: CourseQuizDraft) => (d.draft["questions"] as { id: string }[]).map((q) => q.id);
    expect(ids(first.body)).toEqual(["q1", "q1-copy", "q2"]);
    expect(first.body.issues).toEqual([]);
    expect(Date.parse(first.body.draftUpdatedAt)).toBeGreaterThan(Date.parse(before.draftUpdatedAt));
    const again = await ivyB.call<CourseQuizDraft>("POST", `/api/authoring/quizzes/${quizB}/copy-questions`, {
      fromQuizId: quizA,
      questionIds: ["q1", "q2"],
    });
    expect(ids(again.body)).toEqual(["q1", "q1-copy", "q2", "q1-copy-2", "q2-copy"]);
    // The copy is the source question under its new id: the paper's q1 is a text question.
    const copied = (again.body.draft["questions"] as { id: string; kind: string; prompt: string }[])[3]!;
    expect([copied.kind, copied.prompt]).toEqual([
      "text",
      "Comparing direct volume rendering and isosurface rendering, point out their respective pros and cons.",
    ]);
    // An editor still holding the draft from before the copy cannot save over it.
    const stale = await ivyB.call("PUT", `/api/authoring/quizzes/${quizB}/draft`, {
      draft: before.draft,
      baseUpdatedAt: before.draftUpdatedAt,
    });
    expect(stale.status).toBe(409);
  });

  it("copies from a shipped quiz too", async () => {
    const res = await ivyB.call<CourseQuizDraft>("POST", `/api/authoring/quizzes/${quizB}/copy-questions`, {
      fromQuizId: "volumevisual-paper",
      questionIds: ["q6"],
    });
    expect([res.status, (res.body.draft["questions"] as { id: string }[]).at(-1)?.id]).toEqual([200, "q6"]);
  });

  it("is 404 from a course where the user does not teach, for a missing question, and into another course's quiz", async () => {
    const fromStudentCourse = await ivyB.call<{ error: { code: string } }>(
      "POST",
      `/api/authoring/quizzes/${quizB}/copy-questions`,
      { fromQuizId: quizC, questionIds: ["q1"] },
    );
    expect([fromStudentCourse.status, fromStudentCourse.body.error.code]).toEqual([404, "not_found"]);
    const missing = await ivyB.call("POST", `/api/authoring/quizzes/${quizB}/copy-questions`, {
      fromQuizId: quizA,
      questionIds: ["q1", "nope"],
    });
    expect(missing.status).toBe(404);
    const intoOther = await ivyB.call("POST", `/api/authoring/quizzes/${quizA}/copy-questions`, {
      fromQuizId: quizB,
      questionIds: ["q1"],
    });
    expect(intoOther.status).toBe(404);
    expect(ivyC.role).toBe("student");
    expect((await draftOf(ivyB, quizB)).draft["questions"]).toHaveLength(6);
  });

  it("copies the images another course's question links into this course and links the copies", async () => {
    const uploaded = await server.fetch("/api/authoring/images?name=basin.png", {
      method: "POST",
      headers: { cookie: ivyA.cookie ?? "", "content-type": "application/octet-stream" },
      body: PNG,
    });
    const image = (await uploaded.json()) as CourseImage;
    expect(image.url.startsWith(`/api/course-images/${ivyA.courseId}/`)).toBe(true);
    const draft = await draftOf(ivyA, quizA);
    const questions = structuredClone(draft.draft["questions"]) as { id: string; prompt: string }[];
    questions[1]!.prompt = `Look: ![basin](${image.url})`;
    const saved = await ivyA.call("PUT", `/api/authoring/quizzes/${quizA}/draft`, {
      draft: { ...draft.draft, questions },
      baseUpdatedAt: draft.draftUpdatedAt,
    });
    expect(saved.status).toBe(200);
    // Course B's members may not see course A's image.
    expect((await download(ivyB, image.url)).status).toBe(404);
    const res = await ivyB.call<CourseQuizDraft>("POST", `/api/authoring/quizzes/${quizB}/copy-questions`, {
      fromQuizId: quizA,
      questionIds: ["q2"],
    });
    const copy = (res.body.draft["questions"] as { id: string; prompt: string }[]).at(-1)!;
    const expectedUrl = image.url.replace(ivyA.courseId, ivyB.courseId);
    expect([copy.id, copy.prompt]).toEqual(["q2-copy-2", `Look: ![basin](${expectedUrl})`]);
    const served = await download(ivyB, expectedUrl);
    expect(served.status).toBe(200);
    expect(Buffer.from(await served.arrayBuffer()).equals(PNG)).toBe(true);
  });
});

describe("import", () => {
  it("creates a new unpublished course quiz with a fresh id from a quiz file", async () => {
    const yaml = quizToYaml(everyKindQuiz());
    const res = await ivyB.call<{ id: string }>("POST", "/api/authoring/quizzes/import", {
      yaml,
      fileName: "every.yaml",
    });
    expect(res.status).toBe(201);
    expect(res.body.id).toMatch(/^c-[0-9a-z]{10}$/);
    const draft = await draftOf(ivyB, res.body.id);
    expect([draft.title, draft.issues, draft.published, draft.draft["id"]]).toEqual([
      'Every kind & field: <all> of "them"',
      [],
      null,
      res.body.id,
    ]);
    // jsonb gives floats back to 16 significant digits, so the draft is compared at 15.
    const rounded = (v: unknown): unknown =>
      typeof v === "number"
        ? Number(v.toPrecision(15))
        : Array.isArray(v)
          ? v.map(rounded)
          : v && typeof v === "object"
            ? Object.fromEntries(Object.entries(v).map(([k, x]) => [k, rounded(x)]))
            : v;
    expect(rounded(draft.draft)).toEqual(rounded({ ...everyKindQuiz(), id: res.body.id }));
  });

  it("refuses a file with problems, each with its line, and creates nothing", async () => {
    const before = await ivyB.call<{ quizzes: unknown[] }>("GET", "/api/authoring/quizzes");
    const yaml =
      "schemaVersion: 1\nid: broken\ntitle: Broken\nquestions:\n  - id: q1\n    kind: text\n    points: 0\n    prompt: Why?\n    colour: red\n";
    const res = await ivyB.call<{ error: { code: string; message: string; details: unknown } }>(
      "POST",
      "/api/authoring/quizzes/import",
      { yaml, fileName: "broken.yaml" },
    );
    expect(res.status).toBe(422);
    expect(res.body.error.code).toBe("import_invalid");
    expect(res.body.error.message).toBe(
      "broken.yaml is not a quiz VolumeVisual can read: 1 problem, each with its line.",
    );
    expect(res.body.error.details).toEqual({
      issues: [{ line: 7, path: "questions[0].points", message: "Too small: expected number to be >0" }],
    });
    const after = await ivyB.call<{ quizzes: unknown[] }>("GET", "/api/authoring/quizzes");
    expect(after.body.quizzes).toHaveLength(before.body.quizzes.length);
  });
});

describe("export", () => {
  it("writes the draft as the shipped YAML format, and a published version by its number", async () => {
    const res = await download(ivyA, `/api/authoring/quizzes/${quizA}/export.yaml`);
    expect(res.status).toBe(200);
    expect(res.headers.get("content-type")).toBe("text/yaml; charset=utf-8");
    expect(res.headers.get("content-disposition")).toBe(`attachment; filename="${quizA}-draft.yaml"`);
    const draft = await draftOf(ivyA, quizA);
    const text = await res.text();
    const imported = await ivyA.call<{ id: string }>("POST", "/api/authoring/quizzes/import", { yaml: text });
    const again = await download(ivyA, `/api/authoring/quizzes/${imported.body.id}/export.yaml`);
    expect((await again.text()).replace(imported.body.id, quizA)).toBe(text);
    expect(text).toContain(`id: ${quizA}\ntitle: Paper copy in A\n`);
    expect(draft.issues).toEqual([]);

    expect((await download(ivyA, `/api/authoring/quizzes/${quizA}/export.yaml?version=1`)).status).toBe(404);
    const published = await ivyA.call("POST", `/api/authoring/quizzes/${quizA}/publish`, {
      note: "first",
      acceptUntestedOrUnfair: true,
    });
    expect(published.status).toBe(201);
    const v1 = await download(ivyA, `/api/authoring/quizzes/${quizA}/export.yaml?version=1`);
    expect([v1.status, v1.headers.get("content-disposition")]).toEqual([
      200,
      `attachment; filename="${quizA}-v1.yaml"`,
    ]);
    expect(await v1.text()).toBe(text);
  });

  it("writes a QTI 2.1 package of the choice and text questions, naming the parameter tasks left out", async () => {
    const res = await download(ivyA, `/api/authoring/quizzes/${quizA}/export.qti.zip`);
    expect([res.status, res.headers.get("content-type")]).toEqual([200, "application/zip"]);
    expect(res.headers.get("x-left-out")).toBe("q6,q8,q10,q12,q14,q18,q20");
    const files = unzipSync(new Uint8Array(await res.arrayBuffer()));
    expect(Object.keys(files)).toHaveLength(15);
    expect(strFromU8(files["imsmanifest.xml"]!)).toContain("Left out, because QTI 2.1 has no interaction for them");
  });

  it("writes Moodle XML of the choice and text questions", async () => {
    const res = await download(ivyA, `/api/authoring/quizzes/${quizA}/export.moodle.xml?version=1`);
    expect([res.status, res.headers.get("content-type")]).toEqual([200, "application/xml; charset=utf-8"]);
    const xml = await res.text();
    expect([...xml.matchAll(/<question type="(\w+)">/g)].map((m) => m[1])).toEqual([
      "category",
      ...paperQuiz()
        .questions.filter((q) => q.kind !== "parameter-task")
        .map((q) => (q.kind === "text" ? "essay" : "multichoice")),
    ]);
  });

  it("exports a shipped quiz, and another course's quiz only where the user teaches", async () => {
    expect((await download(ivyB, "/api/authoring/quizzes/volumevisual-paper/export.yaml")).status).toBe(200);
    expect((await download(ivyB, `/api/authoring/quizzes/${quizA}/export.moodle.xml`)).status).toBe(200);
    expect((await download(ivyB, `/api/authoring/quizzes/${quizC}/export.yaml`)).status).toBe(404);
  });

  it("writes a draft that is not valid yet as YAML, and refuses it as QTI and Moodle XML", async () => {
    const draft = await draftOf(oscarC, quizC);
    const broken = { ...draft.draft, questions: [{ id: "q1", kind: "single-choice" }] };
    await oscarC.call("PUT", `/api/authoring/quizzes/${quizC}/draft`, {
      draft: broken,
      baseUpdatedAt: draft.draftUpdatedAt,
    });
    const yaml = await download(oscarC, `/api/authoring/quizzes/${quizC}/export.yaml`);
    expect([yaml.status, await yaml.text()]).toEqual([200, quizToYaml({ ...broken, id: quizC })]);
    for (const kind of ["qti.zip", "moodle.xml"]) {
      const res = await download(oscarC, `/api/authoring/quizzes/${quizC}/export.${kind}`);
      const body = (await res.json()) as { error: { code: string } };
      expect([res.status, body.error.code]).toEqual([409, "draft_invalid"]);
    }
  });
});
