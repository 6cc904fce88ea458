// The settings page refreshes the attempts after every score a TA saves. When that refresh fails (here the server
// answers it 500 once), the page says so with a way to try again, keeps the list it showed, and throws nothing.
import { expect, test } from "../../fixtures.ts";
import { myAttempt, openQuiz, paperPlacement, signIn, signInPage, uniqueName } from "./quiz-page.ts";

test("a failed refresh of the attempts is a notice with Try again, never an uncaught error", async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const student = await signInPage(page, uniqueName("Rae"), "student");
  const placementId = await paperPlacement(student.request);
  await openQuiz(page, placementId);
  const { attempt } = await myAttempt(student.request, placementId);
  expect((await student.request.post(`/api/attempts/${attempt.id}/submit`)).status()).toBe(200);

  // The TA's page is watched here, not by the fixture: a 500 the test asks for is logged by the browser itself.
  const ta = await signIn(browser, uniqueName("Tad"), "ta");
  const uncaught: string[] = [];
  ta.page.on("pageerror", (err) => uncaught.push(err.message));
  await ta.page.goto(`/placements/${placementId}/settings`);
  await ta.page.getByRole("button", { name: `Grade ${student.name}'s attempt 1` }).click();
  const q1 = ta.page.getByRole("form", { name: "Score for Q1", exact: true });

  let failNext = true;
  await ta.page.route(`**/api/placements/${placementId}/attempts`, async (route) => {
    if (route.request().method() !== "GET" || !failNext) return route.continue();
    failNext = false;
    await route.fulfill({
      status: 500,
      contentType: "application/json",
      body: JSON.stringify({ error: { code: "internal", message: "Something went wrong on our side." } }),
    });
  });
  await q1.getByRole("spinbutton", { name: "Q1: points of 100" }).fill("40");
  await q1.getByRole("button", { name: "Save score" }).click();
  await expect(q1.getByRole("status")).toHaveText("Saved: 40 of 100 points.");

  const notice = ta.page.getByRole("alert").filter({ hasText: "could not be refreshed" });
  await expect(notice).toHaveText(
    "The attempts could not be refreshed (Something went wrong on our side.); the list may be out of date. Try again",
  );
  // The list is still there, and Try again brings it up to date.
  await expect(ta.page.getByRole("row", { name: new RegExp(student.name) })).toBeVisible();
  await notice.getByRole("button", { name: "Try again" }).click();
  await expect(notice).toBeHidden();
  expect(uncaught).toEqual([]);
  await ta.context.close();
});
