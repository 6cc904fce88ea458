// A TA's pass over one question of a class of 200: 200 students answer Q18 (the buckyball) through the real API,
// the server's grading worker grades them, and a TA goes through all 200 on /placements/<id>/grading/q18 accepting
// the grader's score with `a`. Prints the key presses per student and the time of the whole pass, with the
// median and 95th percentile per answer. A bench, not a test: nothing here gates CI on time.
//   npm run bench -- ta-pass            (the embedded database in .data/bench, made afresh)
//   STUDENTS=50 npm run bench -- ta-pass
import type { APIRequestContext } from "@playwright/test";
import { expect, test } from "../fixtures.ts";
import { paperPlacement, signIn, signInPage, uniqueName } from "../tests/quiz/quiz-page.ts";

test.use({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 0.5 });

const STUDENTS = Number(process.env["STUDENTS"] ?? 200);

interface QueueJson {
  items: { attemptId: string; status: string | null; points: number | null; reviewed: boolean }[];
}

async function submitQ18(request: APIRequestContext, placementId: string, params: unknown): Promise<string> {
  const start = await request.post(`/api/placements/${placementId}/attempts`);
  const attemptId = ((await start.json()) as { attempt: { id: string } }).attempt.id;
  const save = await request.put(`/api/attempts/${attemptId}/answers/q18`, {
    data: { version: 1, value: { kind: "parameter-task", params } },
  });
  expect(save.status()).toBe(200);
  expect((await request.post(`/api/attempts/${attemptId}/submit`)).status()).toBe(200);
  return attemptId;
}

const percentile = (sorted: number[], p: number) => sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))]!;

test(`a TA accepts the grader's score for ${STUDENTS} answers of Q18`, async ({ page, browser }) => {
  const ta = await signInPage(page, uniqueName("Bench TA"), "ta");
  const placementId = await paperPlacement(ta.request);
  const quiz = (await (await ta.request.get(`/api/placements/${placementId}/quiz`)).json()) as {
    questions: { id: string; reference?: Record<string, unknown> & { lighting: Record<string, unknown> } }[];
  };
  const reference = quiz.questions.find((q) => q.id === "q18")!.reference!;
  // Every fourth student leaves the lighting off, so the pass meets two different grader results.
  const unlit = { ...reference, lighting: { ...reference.lighting, enabled: false } };
  const seedStarted = Date.now();
  const attempts = new Set<string>();
  for (let i = 0; i < STUDENTS; i++) {
    const student = await signIn(browser, uniqueName(`Student${i}`), "student");
    attempts.add(await submitQ18(student.request, placementId, i % 4 === 3 ? unlit : reference));
    await student.context.close();
  }
  const queueUrl = `/api/placements/${placementId}/questions/q18/queue`;
  const mine = async () =>
    ((await (await ta.request.get(queueUrl)).json()) as QueueJson).items.filter((i) => attempts.has(i.attemptId));
  await expect
    .poll(async () => (await mine()).filter((i) => i.status === "graded").length, {
      timeout: 1_500_000,
      intervals: [2000],
    })
    .toBe(STUDENTS);
  console.log(
    `[ta pass] ${STUDENTS} answers submitted and graded in ${((Date.now() - seedStarted) / 1000).toFixed(1)} s`,
  );

  await page.goto(`/placements/${placementId}/grading/q18`);
  const loaded = page.getByRole("region", { name: "Answer" }).locator("[data-loaded]");
  const times: number[] = [];
  let keys = 0;
  const passStarted = Date.now();
  const done = new Set<string>();
  while (done.size < STUDENTS) {
    await expect(loaded).toHaveCount(1);
    const id = (await loaded.getAttribute("data-loaded"))!;
    expect(attempts.has(id) && !done.has(id), `the page offers ${id}, not one of the bench's unreviewed answers`).toBe(
      true,
    );
    const started = Date.now();
    await page.keyboard.press("a");
    keys++;
    done.add(id);
    if (done.size < STUDENTS) await expect(loaded).not.toHaveAttribute("data-loaded", id);
    times.push(Date.now() - started);
  }
  const pass = (Date.now() - passStarted) / 1000;
  const sorted = [...times].sort((a, b) => a - b);
  console.log(
    `[ta pass] ${STUDENTS} answers accepted with ${keys / STUDENTS} key press per student in ${pass.toFixed(1)} s ` +
      `(${(pass / STUDENTS).toFixed(2)} s per answer; per answer p50 ${percentile(sorted, 0.5)} ms, ` +
      `p95 ${percentile(sorted, 0.95)} ms, max ${sorted.at(-1)} ms)`,
  );
  await expect.poll(async () => (await mine()).filter((i) => i.reviewed).length).toBe(STUDENTS);
});
