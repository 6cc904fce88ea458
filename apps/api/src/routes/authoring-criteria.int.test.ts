// POST /api/authoring/criterion-scores: the rubric editor's live points, on the shipped quiz's parameter tasks. The
// reference earns every criterion the route scores, the starting state earns exactly what the grader's criterion
// code gives it, breaking one criterion (or one setting) changes that criterion's points alone, a draft that does not
// parse comes back as issues, and only instructors may ask.
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import type { CriterionScores, ParameterTask, RenderParams } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { checkCriterion } from "../grading/criteria.ts";
import { parseQuizYaml } from "../quiz/load-yaml.ts";
import type { Client } from "../testing/clients.ts";
import { testCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { JUDGED_BY_PERSON, NEEDS_RENDERING } from "./authoring-criteria.ts";

const file = fileURLToPath(new URL("../../../../quizzes/volumevisual-paper.yaml", import.meta.url));
const quiz = parseQuizYaml(readFileSync(file, "utf8"), "quizzes/volumevisual-paper.yaml");
const tasks = quiz.questions.filter((q): q is ParameterTask => q.kind === "parameter-task");
const task = (id: string) => structuredClone(tasks.find((q) => q.id === id)!);

let server: TestServer;
let instructor: Client;
let ta: Client;
let student: Client;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  const course = await testCourse(server, "criterion-scores");
  instructor = course.instructor;
  ta = await course.member("Tia Assistant", "ta");
  student = await course.member("Sam Student", "student");
});
afterAll(async () => {
  await server?.close();
});

const score = (question: unknown, settings: Record<string, RenderParams>, who: Client = instructor) =>
  who.call<CriterionScores>("POST", "/api/authoring/criterion-scores", { question, settings });

/** criterion id -> points, for one named setting. */
const pointsOf = (reply: CriterionScores, name: string) =>
  Object.fromEntries(reply.scores[name]!.map((s) => [s.criterionId, s.points]));

// What the starting state of each shipped task earns, per criterion (null: image or person), as the grader gives it.
const START_POINTS: Record<string, Record<string, number | null>> = {
  q6: { leaves: 0, branches: 0, basin: 5, image: null },
  q8: { upright: 0, size: 0, skin: 0, brain: 9.02, natural: null },
  q10: { lighting: 0, sampling: 0, ambient: 0, diffuse: 0, specular: 0, shininess: 0, image: null },
  q12: { peak: 0, above: 0, color: 1.114, image: null },
  q14: { slab: 0, lighting: 0, diffuse: 0, specular: 0, ambient: 0, image: null },
  q18: { cutting: 0, color: 0, lighting: 0, distance: 0 },
  q20: { image: null, "flame-low": 0, "flame-high": 0, lighting: 20 },
};

describe("POST /api/authoring/criterion-scores", () => {
  it("scores the reference and the starting state of every shipped parameter task as the grader does", async () => {
    expect(tasks.map((q) => q.id)).toEqual(Object.keys(START_POINTS));
    for (const q of tasks) {
      const res = await score(q, { reference: q.reference, start: q.scene.initial });
      expect(res.status, q.id).toBe(200);
      expect(res.body.issues, q.id).toEqual([]);
      expect(Object.keys(res.body.scores)).toEqual(["reference", "start"]);

      // The reference earns full points on everything scored here; image and manual criteria are left open.
      expect(res.body.scores["reference"], q.id).toEqual(
        q.rubric.criteria.map((c) => ({
          criterionId: c.id,
          maxPoints: c.points,
          points: c.kind === "image-ssim" || c.kind === "manual" ? null : c.points,
          detail:
            c.kind === "image-ssim"
              ? NEEDS_RENDERING
              : c.kind === "manual"
                ? JUDGED_BY_PERSON
                : checkCriterion(c, q.reference).comment,
        })),
      );

      // The starting state: the exact points and the grader's own sentence, criterion by criterion.
      expect(pointsOf(res.body, "start"), q.id).toEqual(START_POINTS[q.id]);
      for (const [i, c] of q.rubric.criteria.entries()) {
        if (c.kind === "image-ssim" || c.kind === "manual") continue;
        const direct = checkCriterion(c, q.scene.initial);
        expect(res.body.scores["start"]![i], `${q.id} ${c.id}`).toEqual({
          criterionId: c.id,
          maxPoints: c.points,
          points: direct.points,
          detail: direct.comment,
        });
      }
    }
  });

  it("changes exactly the points of the criterion that is broken", async () => {
    const q = task("q18");
    const full = { cutting: 30, color: 30, lighting: 20, distance: 20 };
    expect(pointsOf((await score(q, { reference: q.reference })).body, "reference")).toEqual(full);

    // A cutting box the reference's planes cut into: only "cutting" loses its points.
    const cutting = q.rubric.criteria[0]!;
    if (cutting.kind !== "cutting-box") throw new Error("q18's first criterion is its cutting box");
    cutting.box = { x: [0.42, 0.58], y: [0.42, 0.58], z: [0.3, 0.7] };
    expect(pointsOf((await score(q, { reference: q.reference })).body, "reference")).toEqual({ ...full, cutting: 0 });

    // A setting with the light off: only "lighting" loses its points.
    const dark = { ...q.reference, lighting: { ...q.reference.lighting, enabled: false } };
    expect(pointsOf((await score(task("q18"), { dark })).body, "dark")).toEqual({ ...full, lighting: 0 });

    // A color partway between full and zero credit gives the grader's partial points.
    const tinted = structuredClone(q.reference);
    tinted.transferFunction.colorNodes = [{ value: 0, color: "#cc8c1a" }];
    expect(checkCriterion(task("q18").rubric.criteria[1]!, tinted).points).toBe(26.731);
    expect(pointsOf((await score(task("q18"), { tinted })).body, "tinted")).toEqual({ ...full, color: 26.731 });
  });

  it("answers a draft that is not a parameter task yet with its issues and no scores", async () => {
    const { rubric: _, ...noRubric } = task("q18");
    const res = await score(noRubric, { reference: task("q18").reference });
    expect(res.status).toBe(200);
    expect(res.body).toEqual({
      scores: {},
      issues: [{ path: ["rubric"], message: expect.any(String) as string }],
    });

    const q = task("q18");
    (q.rubric.criteria[3] as { points: number }).points = -5;
    const negative = await score(q, { reference: q.reference });
    expect(negative.body.scores).toEqual({});
    expect(negative.body.issues.map((i) => i.path)).toEqual([["rubric", "criteria", 3, "points"]]);
  });

  it("scores a draft that breaks a rule across fields, and names the rule", async () => {
    const q = task("q6");
    q.points = 90;
    q.rubric.criteria[0]!.label = "Opacity of at least 0.15 on the leaves";
    const res = await score(q, { reference: q.reference });
    expect(res.status).toBe(200);
    expect(pointsOf(res.body, "reference")).toEqual({ leaves: 25, branches: 25, basin: 5, image: null });
    expect(res.body.issues).toEqual([
      { path: ["rubric", "criteria"], message: "criteria add up to 100 points but the question is worth 90" },
      {
        path: ["rubric", "criteria", 0, "label"],
        message:
          "the label gives away the threshold 0.15; students see labels before they submit, so say what is checked, not the numbers",
      },
    ]);
  });

  it("refuses settings that are not render parameters, and more than 8 of them", async () => {
    const q = task("q18");
    expect((await score(q, { reference: { ...q.reference, samplingRate: 99 } })).status).toBe(400);
    const nine = Object.fromEntries([...Array(9).keys()].map((i) => [`s${i}`, q.reference]));
    expect((await score(q, nine)).status).toBe(400);
  });

  it("is for instructors only", async () => {
    const q = task("q18");
    for (const who of [ta, student]) {
      const res = await score(q, { reference: q.reference }, who);
      expect(res.status).toBe(403);
      expect(JSON.stringify(res.body)).not.toContain("cutting-box");
    }
  });
});
