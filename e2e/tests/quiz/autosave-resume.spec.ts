// Every change is saved without a Save button, at the latest 2 s after it even while the student
// keeps typing; a reload resumes at the same question with the answer in place; another device of the same
// student sees the same answers; a stale write from the other device is refused as a conflict, told, and the
// newer answer reloaded (never overwritten); a closed tab still sends its last change.
import { expect, test } from "../../fixtures.ts";
import {
  answerOf,
  expectSaved,
  goToQuestion,
  myAttempt,
  navItem,
  nextSave,
  openQuiz,
  paperPlacement,
  secondDevice,
  signInPage,
  uniqueName,
} from "./quiz-page.ts";

const SMALL = { viewport: { width: 1000, height: 720 }, deviceScaleFactor: 0.5 };
test.use(SMALL);

test("saved within 2 s without a Save button; a reload and a second device resume; a stale write is a conflict", async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const student = await signInPage(page, uniqueName("Grace"), "student");
  const placementId = await paperPlacement(student.request);
  await openQuiz(page, placementId);
  await expect(page.getByRole("button", { name: /^Save/ })).toHaveCount(0);

  // Typing without a pause for 3 s: the first save leaves within 2 s of the first keystroke (the debounce's cap),
  // and the whole text is in Postgres once the typing stops.
  let qa = await goToQuestion(page, "Q1");
  const box = qa.getByLabel("Your answer");
  const text = "Isosurfaces are crisp and fast, DVR shows all.";
  const firstSave = nextSave(page, "q1").then(() => Date.now());
  const typingFrom = Date.now();
  await box.pressSequentially(text, { delay: 65 });
  expect(Date.now() - typingFrom).toBeGreaterThan(2500);
  expect((await firstSave) - typingFrom).toBeLessThanOrEqual(2300);
  await expectSaved(page);
  expect(answerOf(await myAttempt(student.request, placementId), "q1")?.value).toEqual({ kind: "text", text });

  // A choice is saved within 2 s of the click.
  qa = await goToQuestion(page, "Q2");
  const clickedAt = Date.now();
  const saved = nextSave(page, "q2");
  await qa.getByRole("radio", { name: "About 222 (128 × √3)" }).check();
  expect((await saved).status()).toBe(200);
  expect(Date.now() - clickedAt).toBeLessThan(2000);

  // A reload comes back to the same question with the answer in place, and the marks as they were.
  await page.reload();
  qa = page.getByRole("region", { name: /^Q2 ?, question/ });
  await expect(qa.getByRole("radio", { name: "About 222 (128 × √3)" })).toBeChecked();
  await expect(navItem(page, "Q1")).toHaveAccessibleName("Q1, answered");
  await expect(navItem(page, "Q3")).toHaveAccessibleName("Q3, not answered");

  // A second device of the same student: the same attempt and answers.
  const other = await secondDevice(browser, student, SMALL);
  await openQuiz(other.page, placementId, "?q=q1");
  await expect(other.page.getByRole("region", { name: /^Q1 ?, question/ }).getByLabel("Your answer")).toHaveValue(text);
  const otherQ2 = await goToQuestion(other.page, "Q2");
  await expect(otherQ2.getByRole("radio", { name: "About 222 (128 × √3)" })).toBeChecked();

  // The first device changes Q2; the second, which has not heard of it, changes Q2 too: its write is stale.
  const first = nextSave(page, "q2");
  await qa.getByRole("radio", { name: "About 181 (128 × √2)" }).check();
  expect((await first).status()).toBe(200);
  const stale = nextSave(other.page, "q2");
  await otherQ2.getByRole("radio", { name: "128", exact: true }).check();
  expect((await stale).status()).toBe(409);
  await expect(other.page.getByRole("alert")).toContainText("Q2 was saved from another tab or device");
  // The newer answer is reloaded there, and Postgres still has it.
  await expect(otherQ2.getByRole("radio", { name: "About 181 (128 × √2)" })).toBeChecked();
  await expect(otherQ2.getByRole("radio", { name: "128", exact: true })).not.toBeChecked();
  expect(answerOf(await myAttempt(student.request, placementId), "q2")?.value).toEqual({
    kind: "single-choice",
    optionId: "b",
  });

  // The second device can still answer once it has the newer version, and the first device picks that up.
  await otherQ2.getByRole("radio", { name: "16,384 (128 × 128)" }).check();
  await expectSaved(other.page);
  await page.evaluate(() => window.dispatchEvent(new Event("focus")));
  await expect(qa.getByRole("radio", { name: "16,384 (128 × 128)" })).toBeChecked();

  // A closed tab sends its last change on the way out (pagehide, keepalive), well inside the debounce.
  const otherQ1 = await goToQuestion(other.page, "Q1");
  await otherQ1.getByLabel("Your answer").fill(`${text} Closing now.`);
  const filledAt = Date.now();
  await other.page.close({ runBeforeUnload: true });
  expect(Date.now() - filledAt, "the tab closed before the debounce would have sent the change").toBeLessThan(650);
  await expect
    .poll(async () => answerOf(await myAttempt(student.request, placementId), "q1")?.value, { timeout: 5000 })
    .toEqual({ kind: "text", text: `${text} Closing now.` });
  await other.context.close();
});
