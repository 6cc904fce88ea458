// Grading one question across students: ten students answer Q18 (the buckyball) through the real API and submit;
// the server's own grading worker grades them; a TA opens /placements/<id>/grading/q18 and goes through them in the
// page's order with the keyboard: `a` alone accepts the grader's score and moves on for eight of them (one key
// press each, counted and timed), one gets a criterion overridden with a comment, one a free adjustment. The
// resulting points, sources and reviewers are checked through the API.
import type { APIRequestContext } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { paperPlacement, signIn, signInPage, uniqueName } from "../quiz/quiz-page.ts";

test.use({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 0.5 });

interface QueueJson {
  progress: { reviewed: number; total: number };
  items: {
    attemptId: string;
    status: string | null;
    points: number | null;
    source: string | null;
    reviewed: boolean;
  }[];
  groups: { attemptIds: string[] }[];
}

async function submitQ18(request: APIRequestContext, placementId: string, params: unknown): Promise<string> {
  const start = await request.post(`/api/placements/${placementId}/attempts`);
  expect([200, 201]).toContain(start.status());
  const attemptId = ((await start.json()) as { attempt: { id: string } }).attempt.id;
  const save = await request.put(`/api/attempts/${attemptId}/answers/q18`, {
    data: { version: 1, value: { kind: "parameter-task", params } },
  });
  expect(save.status()).toBe(200);
  expect((await request.post(`/api/attempts/${attemptId}/submit`)).status()).toBe(200);
  return attemptId;
}

test("a TA grades Q18 for ten students, accepting the grader with one key press per student", async ({
  page,
  browser,
}) => {
  test.setTimeout(420_000);
  const ta = await signInPage(page, uniqueName("Tamsin"), "ta");
  const placementId = await paperPlacement(ta.request);
  const quiz = (await (await ta.request.get(`/api/placements/${placementId}/quiz`)).json()) as {
    questions: { id: string; reference?: Record<string, unknown> & { lighting: Record<string, unknown> } }[];
  };
  const reference = quiz.questions.find((q) => q.id === "q18")!.reference!;

  // Eight submit the reference settings (the grader gives them all its points); one has the lighting off; one
  // leaves the lighting off as well and is adjusted by hand.
  const unlit = { ...reference, lighting: { ...reference.lighting, enabled: false } };
  const attempts: string[] = [];
  for (let i = 0; i < 10; i++) {
    const student = await signIn(browser, uniqueName(`Student${i}`), "student");
    attempts.push(await submitQ18(student.request, placementId, i < 8 ? reference : unlit));
    await student.context.close();
  }
  const accepted = new Set(attempts.slice(0, 8));
  const [overridden, adjusted] = [attempts[8]!, attempts[9]!];

  // The real grading worker grades all ten.
  const queueUrl = `/api/placements/${placementId}/questions/q18/queue`;
  const mine = async () =>
    ((await (await ta.request.get(queueUrl)).json()) as QueueJson).items.filter((i) => attempts.includes(i.attemptId));
  await expect
    .poll(async () => (await mine()).filter((i) => i.status === "graded").length, { timeout: 240_000 })
    .toBe(10);
  const before = await mine();
  const graderPoints = new Map(before.map((i) => [i.attemptId, i.points]));
  expect(before.filter((i) => accepted.has(i.attemptId)).map((i) => i.points)).toEqual(Array(8).fill(100));
  expect(graderPoints.get(overridden)).toBe(80);
  // The eight identical answers form one group.
  const groups = ((await (await ta.request.get(queueUrl)).json()) as QueueJson).groups;
  expect(groups.some((g) => accepted.size === g.attemptIds.filter((id) => accepted.has(id)).length)).toBe(true);

  await page.goto(`/placements/${placementId}/grading/q18`);
  await expect(page.getByRole("heading", { name: /Grading Q18/ })).toBeVisible();
  await expect(page.getByRole("checkbox", { name: "Needs review only" })).toBeChecked();
  await expect(page.getByRole("definition").filter({ hasText: "accept the grader's score" })).toBeVisible();
  const answer = page.getByRole("region", { name: "Answer" });
  const loaded = answer.locator("[data-loaded]");

  let acceptKeys = 0;
  const acceptTimes: number[] = [];
  const done = new Set<string>();
  for (let guard = 0; guard < 40 && done.size < 10; guard++) {
    await expect(loaded).toHaveCount(1);
    const id = (await loaded.getAttribute("data-loaded"))!;
    expect(new URL(page.url()).searchParams.get("attempt")).toBe(id);
    if (!attempts.includes(id) || done.has(id)) {
      // Another test's student (the demo course is shared): skip it.
      await page.keyboard.press("n");
      await expect(loaded).not.toHaveAttribute("data-loaded", id);
      continue;
    }
    if (accepted.has(id)) {
      const started = Date.now();
      await page.keyboard.press("a");
      acceptKeys++;
      done.add(id);
      if (done.size < 10) await expect(loaded).not.toHaveAttribute("data-loaded", id);
      acceptTimes.push(Date.now() - started);
      continue;
    }
    // The live rendering of the student's settings, with the DVR/IR switch Q18's panel has, starting in DVR.
    await expect(answer.locator(".vv-grade-live")).toHaveAttribute("data-mode", "dvr");
    await expect(answer.getByRole("radio", { name: "IR" })).toBeVisible();
    const lighting = answer.locator('tr[data-criterion="lighting"]');
    await expect(lighting).toContainText("lighting on: submitted off");
    if (id === overridden) {
      // Criterion 3 is the lighting: its key gives it full points, with a comment why.
      await page.keyboard.press("3");
      await expect(lighting).toHaveAttribute("data-points", "20");
      await answer
        .getByRole("textbox", { name: /: comment$/ })
        .nth(2)
        .fill("The isosurface shows its shape unlit.");
      await answer.getByRole("button", { name: "Save score" }).click();
      await expect(answer.getByRole("status").filter({ hasText: "Saved: 100 of 100 points." })).toBeVisible();
    } else {
      await answer.getByRole("spinbutton", { name: /^Adjustment/ }).fill("-85");
      await expect(answer.locator("[data-total]")).toHaveAttribute("data-total", "0");
      await answer.getByRole("textbox", { name: "Feedback for the student" }).fill("Lighting and more were missing.");
      await answer.getByRole("button", { name: "Save score" }).click();
      await expect(answer.getByRole("status").filter({ hasText: "Saved: 0 of 100 points." })).toBeVisible();
    }
    done.add(id);
    if (done.size < 10) {
      await page.keyboard.press("n");
      await expect(loaded).not.toHaveAttribute("data-loaded", id);
    }
  }
  expect(done.size).toBe(10);
  expect(acceptKeys / accepted.size).toBe(1);
  const mean = acceptTimes.reduce((a, b) => a + b, 0) / acceptTimes.length;
  console.log(
    `[question grading e2e] accepting: ${acceptKeys / accepted.size} key press per student, ${mean.toFixed(0)} ms per answer on average (max ${Math.max(...acceptTimes)} ms)`,
  );

  // What the server holds: the eight accepted keep the grader's points and source and are reviewed by the TA; the
  // override and the adjustment are the TA's scores.
  // The loop waits for nothing after its last key press: when that was an accept, its request may still be on its
  // way, so wait until the server has marked all eight reviewed.
  await expect
    .poll(async () => (await mine()).filter((i) => accepted.has(i.attemptId) && i.reviewed).length)
    .toBe(accepted.size);
  const after = await mine();
  const by = new Map(after.map((i) => [i.attemptId, i]));
  for (const id of accepted)
    expect([by.get(id)!.points, by.get(id)!.source, by.get(id)!.reviewed]).toEqual([100, "grader", true]);
  expect([by.get(overridden)!.points, by.get(overridden)!.source]).toEqual([100, "staff"]);
  expect([by.get(adjusted)!.points, by.get(adjusted)!.source]).toEqual([0, "staff"]);
  const review = (await (await ta.request.get(`/api/attempts/${overridden}/review`)).json()) as {
    scores: { questionId: string; criteria: { id: string; points: number; comment: string }[] }[];
  };
  const lit = review.scores.find((s) => s.questionId === "q18")!.criteria.find((c) => c.id === "lighting")!;
  expect(lit).toMatchObject({ points: 20, comment: "The isosurface shows its shape unlit." });

  // Reload keeps the answer of the address.
  await page.goto(`/placements/${placementId}/grading/q18?attempt=${overridden}&filter=all`);
  await expect(loaded).toHaveAttribute("data-loaded", overridden);
});

test("a TA scores three identical text answers at once with a rubric item", async ({ page, browser }) => {
  test.setTimeout(180_000);
  const ta = await signInPage(page, uniqueName("Tobias"), "ta");
  const placementId = await paperPlacement(ta.request);
  const marker = uniqueName("voxels");
  // The same answer but for case, punctuation and spacing.
  const texts = [
    `Ray casting samples the ${marker}.`,
    `ray casting  samples the ${marker}`,
    `RAY CASTING samples the ${marker}!!`,
  ];
  const attempts: string[] = [];
  for (const [i, text] of texts.entries()) {
    const student = await signIn(browser, uniqueName(`Writer${i}`), "student");
    const start = await student.request.post(`/api/placements/${placementId}/attempts`);
    const attemptId = ((await start.json()) as { attempt: { id: string } }).attempt.id;
    const save = await student.request.put(`/api/attempts/${attemptId}/answers/q1`, {
      data: { version: 1, value: { kind: "text", text } },
    });
    expect(save.status()).toBe(200);
    expect((await student.request.post(`/api/attempts/${attemptId}/submit`)).status()).toBe(200);
    attempts.push(attemptId);
    await student.context.close();
  }
  const item = await ta.request.post(`/api/placements/${placementId}/questions/q1/rubric-items`, {
    data: { points: 40, description: `Names ray casting (${marker})` },
  });
  expect(item.ok()).toBe(true);

  await page.goto(`/placements/${placementId}/grading/q1`);
  const groups = page.getByRole("complementary", { name: "Groups and shortcuts" });
  const entry = groups.getByRole("listitem").filter({ hasText: marker });
  await expect(entry.getByRole("button", { name: "3 identical answers" })).toBeVisible();
  await entry.getByRole("button", { name: "3 identical answers" }).click();
  const group = groups.getByRole("region", { name: "Group of 3 answers" });
  await expect(group.getByRole("checkbox")).toHaveCount(3);
  await group.getByRole("button", { name: new RegExp(`Names ray casting \\(${marker}\\)`) }).click();

  const queue = async () =>
    ((await (await ta.request.get(`/api/placements/${placementId}/questions/q1/queue`)).json()) as QueueJson).items;
  await expect
    .poll(async () =>
      (await queue()).filter((i) => attempts.includes(i.attemptId)).map((i) => [i.points, i.source, i.reviewed]),
    )
    .toEqual(Array(3).fill([40, "staff", true]));
});
