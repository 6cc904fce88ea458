// The instructor's settings page (attempts, time limit, due date, extra time for one
// student) takes effect for students, on a running attempt too; the timer shows the server's deadline and the
// attempt is submitted at it, with the reason recorded; after release the student sees scores and feedback per
// question, and before release the student's browser receives no key, rubric or reference parameter.
// Both tests change the demo placement's settings and put them back.
import { expect, test } from "../../fixtures.ts";
import {
  expectNoSecrets,
  goToQuestion,
  myAttempt,
  openQuiz,
  paperPlacement,
  recordApiJson,
  seconds,
  signIn,
  signInPage,
  timerValue,
  uniqueName,
  withSettings,
  type Person,
} from "./quiz-page.ts";

const SMALL = { viewport: { width: 1000, height: 720 }, deviceScaleFactor: 0.5 };
test.use(SMALL);

const settingsPage = async (instructor: Person, placementId: string) => {
  await instructor.page.goto(`/placements/${placementId}/settings`);
  await expect(instructor.page.getByRole("heading", { level: 1, name: /^Quiz settings/ })).toBeVisible();
};

async function saveSettings(instructor: Person) {
  const form = instructor.page.getByRole("region", { name: "Attempts, time limit and due date" });
  await form.getByRole("button", { name: "Save settings" }).click();
  await expect(form.getByRole("status")).toHaveText("Saved. Attempts already running now end at their new deadlines.");
  return form;
}

test("a time limit set on the settings page shows a timer; extra time moves the deadline; time up submits", async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const student = await signInPage(page, uniqueName("Hedy"), "student");
  const instructor = await signIn(browser, uniqueName("Ida"), "instructor", SMALL);
  const placementId = await paperPlacement(student.request);
  const restore = () => withSettings(instructor, placementId, {});
  try {
    await settingsPage(instructor, placementId);
    const form = instructor.page.getByRole("region", { name: "Attempts, time limit and due date" });
    await form.getByRole("spinbutton", { name: "Time limit per attempt: Minutes" }).fill("1");
    await saveSettings(instructor);
    await expect(form).toContainText("a time limit of 1 min");

    // The student sees the limit before starting, and a timer from the server's deadline once started.
    await page.goto(`/quiz/${placementId}`);
    await expect(page.getByText(/counted from when you start/)).toBeVisible();
    await openQuiz(page, placementId);
    const { attempt } = await myAttempt(student.request, placementId);
    const started = Date.parse(attempt.deadlineAt ?? "") - 60_000;
    await expect(page.getByRole("timer")).toHaveAccessibleName(/^Time left: /);
    const left = seconds((await timerValue(page).textContent()) ?? "");
    expect(left).toBeGreaterThan(45);
    expect(left).toBeLessThanOrEqual(60);

    // Two extra minutes for this student, from the settings page, move the running attempt's deadline.
    await settingsPage(instructor, placementId);
    const accommodations = instructor.page.getByRole("region", { name: /^Extra time and attempts/ });
    await accommodations.getByLabel("Student").selectOption({ label: `${student.name} (attempt running)` });
    await accommodations.getByLabel("Extra time (minutes)").fill("2");
    await accommodations.getByRole("button", { name: "Save accommodation" }).click();
    await expect(accommodations.getByRole("row", { name: new RegExp(`^${student.name}`) })).toContainText("2 min");
    expect((await myAttempt(student.request, placementId)).attempt.deadlineAt).toBe(
      new Date(started + 3 * 60_000).toISOString(),
    );
    // The player learns of it when it next asks the server (every 10 s, or when the window gets the focus).
    await page.evaluate(() => window.dispatchEvent(new Event("focus")));
    await expect(page.getByRole("status").filter({ hasText: "You were given more time." })).toBeVisible();
    expect(seconds((await timerValue(page).textContent()) ?? "")).toBeGreaterThan(120);

    // A due date a few seconds away caps the deadline; at zero the player submits, and the server records why.
    const dueAt = new Date(Date.now() + 8000).toISOString();
    await withSettings(instructor, placementId, { timeLimitMinutes: 1, dueAt });
    await page.evaluate(() => window.dispatchEvent(new Event("focus")));
    await expect(
      page.getByRole("status").filter({ hasText: "The time limit of this attempt has changed." }),
    ).toBeVisible();
    // (The timer rounds up, as a countdown should: 8.4 s left reads 0:09.)
    expect(seconds((await timerValue(page).textContent()) ?? "")).toBeLessThanOrEqual(9);
    await expect(page.getByText(/^Time is up/).first()).toBeVisible({ timeout: 20_000 });
    await expect(page.getByText(/Submitted when its time ran out/)).toBeVisible();
    const closed = await myAttempt(student.request, placementId);
    expect(closed.attempt).toMatchObject({ status: "submitted", submitReason: "deadline" });
  } finally {
    await restore();
    await instructor.context.close();
  }
});

test("settings from the page take effect; after release the student sees scores and feedback, never keys before", async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const student = await signInPage(page, uniqueName("Karen"), "student");
  const received = recordApiJson(page);
  const instructor = await signIn(browser, uniqueName("Lise"), "instructor", SMALL);
  const placementId = await paperPlacement(student.request);
  try {
    // One attempt, due tomorrow at 17:30 in the instructor's time zone, set on the page.
    await settingsPage(instructor, placementId);
    const form = instructor.page.getByRole("region", { name: "Attempts, time limit and due date" });
    await form.getByRole("spinbutton", { name: "Attempts allowed per student: This many" }).fill("1");
    const tomorrow = new Date(Date.now() + 86_400_000);
    const local = `${tomorrow.getFullYear()}-${String(tomorrow.getMonth() + 1).padStart(2, "0")}-${String(tomorrow.getDate()).padStart(2, "0")}T17:30`;
    await form.getByLabel(/^Due date: Due at/).fill(local);
    // The key by default waits for the due date; here it shows once the student's only attempt is used.
    await form.getByRole("radio", { name: /^After the student's last attempt/ }).check();
    await saveSettings(instructor);
    const dueIso = await instructor.page.evaluate((l) => new Date(l).toISOString(), local);

    // The student's page and API follow them.
    await page.goto(`/quiz/${placementId}`);
    await expect(page.locator(".vv-facts")).toContainText("1 (1 left)");
    await expect(page.locator(".vv-facts")).toContainText(
      "Shown with your released scores once you have no attempt left",
    );
    const placement = (await (await student.request.get(`/api/placements/${placementId}`)).json()) as {
      settings: { attemptsAllowed: number | null; dueAt: string | null; timeLimitMinutes: number | null };
    };
    expect(placement.settings).toMatchObject({
      attemptsAllowed: 1,
      dueAt: dueIso,
      timeLimitMinutes: null,
      revealAnswers: "after_last_attempt",
    });

    // A short attempt: one right and one wrong choice, a text answer; submitted.
    await openQuiz(page, placementId);
    let qa = await goToQuestion(page, "Q2");
    await qa.getByRole("radio", { name: "About 222 (128 × √3)" }).check();
    qa = await goToQuestion(page, "Q13");
    await qa.getByRole("radio", { name: "Ray casting" }).check();
    qa = await goToQuestion(page, "Q1");
    await qa.getByLabel("Your answer").fill("DVR: whole field, costly. IR: one surface, fast.");
    await page.getByRole("button", { name: "Submit…" }).click();
    await page.getByRole("dialog").getByRole("button", { name: "Submit now" }).click();
    await expect(page.getByText("Submitted, waiting for grading")).toBeVisible();
    // The only attempt is used: no way to start another, and the server refuses one.
    await expect(page.getByRole("button", { name: /another attempt/ })).toHaveCount(0);
    expect((await student.request.post(`/api/placements/${placementId}/attempts`)).status()).toBe(409);
    const { attempt } = await myAttempt(student.request, placementId);

    // The instructor scores the text answer on the page and releases this attempt.
    await settingsPage(instructor, placementId);
    const attempts = instructor.page.getByRole("region", { name: "Attempts", exact: true });
    await attempts.getByRole("button", { name: `Grade ${student.name}'s attempt 1` }).click();
    const q1 = instructor.page.getByRole("form", { name: "Score for Q1", exact: true });
    await q1.getByRole("spinbutton", { name: "Q1: points of 100" }).fill("60");
    await q1.getByLabel("Q1: feedback for the student").fill("Good on DVR; name two drawbacks of isosurfaces.");
    await q1.getByRole("button", { name: "Save score" }).click();
    await expect(q1.getByRole("status")).toHaveText("Saved: 60 of 100 points.");
    // The score card names who scored it, never "staff".
    await expect(instructor.page.locator('[data-question="q1"] [data-score-status]')).toHaveText(
      `60 / 100 (by ${instructor.name})`,
    );
    const row = attempts.getByRole("row", { name: new RegExp(`^${student.name}`) });
    await expect(row).toContainText("Graded, not released");

    // Until release the student sees no score; the browser has received nothing secret.
    await page.getByRole("button", { name: "Check for scores" }).click();
    await expect(page.getByText(/It has been graded; you will see your scores/)).toBeVisible();
    expect((await myAttempt(student.request, placementId)).attempt).toMatchObject({ score: null, releasedAt: null });
    expect(await expectNoSecrets(received)).toBeGreaterThan(3);

    await row.getByRole("button", { name: `Release ${student.name}'s attempt 1` }).click();
    await expect(attempts.getByRole("status").first()).toHaveText("1 attempt(s) released.");
    await expect(row).toContainText("Released");

    // Released: the score (100 + 0 + 60 of 2100) and, per question, points, feedback and the explanation.
    await page.getByRole("button", { name: "Check for scores" }).click();
    await expect(page.getByText("Score: 160 of 2100 points (8%)")).toBeVisible();
    await expect(page.locator('[data-question-points="q2"]')).toHaveText("100 / 100 points");
    await expect(page.locator('[data-question-points="q13"]')).toHaveText("0 / 100 points");
    await expect(page.locator('[data-question-points="q1"]')).toHaveText("60 / 100 points");
    const q1Review = page.getByRole("article", { name: "Q1", exact: true });
    await expect(q1Review.getByText("Good on DVR; name two drawbacks of isosurfaces.")).toBeVisible();
    const q13Review = page.getByRole("article", { name: "Q13", exact: true });
    await expect(q13Review.locator('[data-correct="true"]')).toContainText("Marching cubes");
    await expect(q13Review.getByText(/Lorensen and Cline/)).toBeVisible();
    const released = await myAttempt(student.request, placementId);
    expect(released.attempt).toMatchObject({ id: attempt.id, score: 160 });
  } finally {
    await withSettings(instructor, placementId, {});
    await instructor.context.close();
  }
});
