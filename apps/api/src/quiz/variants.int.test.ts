// Per-student variants against a real server, Postgres and the real grader: a quiz of one parameter task with two
// variants, two attempts whose seeds pick different ones. Each attempt sees its variant's prompt, graded aspects
// and reference image (a different image: a different ETag); the grader scores the same parameters against each
// attempt's own variant (full points against one, not the other); staff see which variant each student got, with
// its prompt and rubric.
import {
  variantIndex,
  type AttemptView,
  type GradingAnswer,
  type ParameterTask,
  type Quiz,
  type StaffAttemptView,
  type StudentParameterTask,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { PAPER_QUIZ, testCourse, type TestCourse } from "../testing/course.ts";
import { queueSettled, startTestWorker, type TestWorker } from "../testing/grading.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { currentQuizVersionId, quizVersion } from "./quiz-store.ts";

const QUIZ_ID = `variants-${Date.now()}`;
let server: TestServer;
let course: TestCourse;
let worker: TestWorker;
let ta: Client;
let dark: { client: Client; attemptId: string; view: AttemptView };
let bright: { client: Client; attemptId: string; view: AttemptView };
let task: ParameterTask;

const db = () => server.ctx.db();

/** The paper's Q10 with two variants: its own ("dark"), and one with much ambient and little diffuse light. */
function twoVariantTask(q10: ParameterTask): ParameterTask {
  // Without the image criterion, so the points are exact: lighting on 40, sampling 20, four lighting ranges 10 each.
  const rubric = {
    criteria: q10.rubric.criteria
      .filter((c) => c.id !== "image")
      .map((c) => (c.id === "lighting" ? { ...c, points: 40 } : c)),
  };
  const brightRubric = {
    criteria: rubric.criteria.map((c) =>
      c.id === "ambient"
        ? { ...c, label: "Much ambient light, like the reference", min: 0.7, max: 0.9 }
        : c.id === "diffuse"
          ? { ...c, label: "Little diffuse light, like the reference", min: 0.1, max: 0.3 }
          : c,
    ),
  };
  return {
    ...q10,
    rubric: rubric,
    variants: [
      {
        id: "dark",
        label: "dark",
        prompt: "Match the dark image.",
        reference: q10.reference,
        rubric: rubric,
      },
      {
        id: "bright",
        label: "bright",
        prompt: "Match the bright image.",
        reference: { ...q10.reference, lighting: { ...q10.reference.lighting, ambient: 0.8, diffuse: 0.2 } },
        rubric: brightRubric,
      },
    ],
  };
}

/** A seed whose attempt gets variant `index` of question `questionId`. */
function seedFor(questionId: string, index: number): number {
  for (let seed = 1; ; seed++) if (variantIndex(seed, questionId, 2) === index) return seed;
}

async function start(name: string, variant: number) {
  const client = await course.member(name, "student");
  const first = (await client.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
  await db().attempt.update({ where: { id: first.attempt.id }, data: { seed: seedFor("q10", variant) } });
  const view = (await client.call<AttemptView>("GET", `/api/attempts/${first.attempt.id}`)).body;
  return { client, attemptId: first.attempt.id, view };
}

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  const paper = await quizVersion(db(), await currentQuizVersionId(db(), PAPER_QUIZ));
  task = twoVariantTask(structuredClone(paper.questions.get("q10")) as ParameterTask);
  const quiz: Quiz = { ...structuredClone(paper.quiz), id: QUIZ_ID, questions: [task] };
  await db().quiz.create({ data: { id: QUIZ_ID, title: "Variants", currentHash: QUIZ_ID } });
  await db().quizVersion.create({ data: { quizId: QUIZ_ID, contentHash: QUIZ_ID, schemaVersion: 1, content: quiz } });
  course = await testCourse(server, "variants");
  await db().resourceLink.update({ where: { id: course.placementId }, data: { quizId: QUIZ_ID } });
  ta = await course.member("Tara TA", "ta");
  dark = await start("Dana Dark", 0);
  bright = await start("Brit Bright", 1);
});
afterAll(async () => {
  await worker?.close();
  await server?.close();
});

const studentTask = (view: AttemptView) => view.quiz.questions[0] as StudentParameterTask;

describe("variants of a parameter task", () => {
  it("shows each attempt its own variant's prompt and graded aspects, never the variant list", () => {
    expect([studentTask(dark.view).prompt, studentTask(bright.view).prompt]).toEqual([
      "Match the dark image.",
      "Match the bright image.",
    ]);
    expect(studentTask(bright.view).gradedAspects.map((a) => a.label)).toEqual([
      "Lighting is on",
      "A sampling rate like the reference's",
      "Much ambient light, like the reference",
      "Little diffuse light, like the reference",
      "Clear specular highlights, like the reference",
      "Highlights about as sharp as the reference's",
    ]);
    expect(studentTask(dark.view).gradedAspects[2]!.label).toBe("Little ambient light, like the reference");
    expect(JSON.stringify(dark.view)).not.toContain('"variants":');
    expect(JSON.stringify(bright.view)).not.toContain("Match the dark image.");
  });

  it("renders each attempt's reference image from its own variant", async () => {
    const image = async (who: typeof dark) => {
      const res = await server.fetch(`/api/attempts/${who.attemptId}/questions/q10/reference.png?size=128`, {
        headers: { cookie: who.client.cookie ?? "" },
      });
      expect(res.status).toBe(200);
      return { etag: res.headers.get("etag"), png: Buffer.from(await res.arrayBuffer()) };
    };
    const [d, b] = [await image(dark), await image(bright)];
    expect(d.etag).not.toBe(b.etag);
    expect(d.png.equals(b.png)).toBe(false);
    // The same attempt asks again: the same image.
    expect((await image(dark)).etag).toBe(d.etag);
  });

  it("grades the same parameters against each attempt's own variant", async () => {
    for (const who of [dark, bright]) {
      const saved = await who.client.call("PUT", `/api/attempts/${who.attemptId}/answers/q10`, {
        version: 1,
        value: { kind: "parameter-task", params: task.reference },
      });
      expect(saved.status).toBe(200);
      expect((await who.client.call("POST", `/api/attempts/${who.attemptId}/submit`)).status).toBe(200);
    }
    worker = startTestWorker(server);
    await queueSettled(server, [dark.attemptId, bright.attemptId]);
    const score = (attemptId: string) =>
      db().questionScore.findUniqueOrThrow({ where: { attemptId_questionId: { attemptId, questionId: "q10" } } });
    const [d, b] = [await score(dark.attemptId), await score(bright.attemptId)];
    expect([d.status, d.points]).toEqual(["graded", 100]);
    // Lighting on (40), sampling (20), specular (10) and shininess (10); ambient and diffuse are the dark ones.
    expect([b.status, b.points]).toEqual(["graded", 80]);
  });

  it("tells staff which variant each student got, with that variant's prompt and rubric", async () => {
    const answer = (attemptId: string) =>
      ta.call<GradingAnswer>("GET", `/api/placements/${course.placementId}/questions/q10/answers/${attemptId}`);
    const [d, b] = [(await answer(dark.attemptId)).body, (await answer(bright.attemptId)).body];
    expect([d.variantId, b.variantId]).toEqual(["dark", "bright"]);
    expect((b.question as ParameterTask).prompt).toBe("Match the bright image.");
    expect((b.question as ParameterTask).reference.lighting.ambient).toBe(0.8);
    const review = (await ta.call<StaffAttemptView>("GET", `/api/attempts/${bright.attemptId}/review`)).body;
    expect(review.variants).toEqual({ q10: "bright" });
    expect((review.quiz.questions[0] as ParameterTask).prompt).toBe("Match the bright image.");
  });
});
