// The way in and out: the header's Sign in comes back to the page it was clicked on, the header then shows who
// is signed in, in which role, and Sign out, without a reload; a `next` that would leave the site lands on the
// course's home page instead.
import { expect, test } from "../../fixtures.ts";
import { uniqueName } from "../quiz/quiz-page.ts";

test("sign in returns to the page it started from; the header shows the session and signs out", async ({ page }) => {
  await page.goto("/about");
  const banner = page.getByRole("banner");
  await banner.getByRole("link", { name: "Sign in" }).click();
  await expect(page).toHaveURL(/\/sign-in\?next=%2Fabout$/);

  const name = uniqueName("Tia");
  await page.getByLabel("Your name").fill(name);
  await page.getByRole("radio", { name: /^Teaching assistant/ }).check();
  await page.getByRole("button", { name: "Sign in" }).click();
  await expect(page).toHaveURL(/\/about$/);
  const who = banner.getByRole("group", { name: "Signed in" });
  await expect(who).toContainText(name);
  await expect(who).toContainText("Teaching assistant");
  await expect(banner.getByRole("link", { name: "Sign in" })).toHaveCount(0);

  await who.getByRole("button", { name: "Sign out" }).click();
  await expect(page).toHaveURL(/\/$/);
  await expect(banner.getByRole("link", { name: "Sign in" })).toBeVisible();
  await expect(page.getByRole("heading", { name: "Came for a quiz?" })).toBeVisible();
  expect((await page.request.get("/api/session")).status()).toBe(401);
});

test("a next parameter that leaves the site is ignored: sign-in lands on the home page", async ({ page, baseURL }) => {
  for (const next of ["//evil.example", "https://evil.example", "/\\evil.example"]) {
    await page.goto(`/sign-in?next=${encodeURIComponent(next)}`);
    await page.getByLabel("Your name").fill(uniqueName("Sam"));
    await page.getByRole("button", { name: "Sign in" }).click();
    await expect(page.getByRole("heading", { name: /^Your quizzes in / })).toBeVisible();
    expect(page.url(), next).toBe(`${baseURL}/`);
    await page.getByRole("banner").getByRole("button", { name: "Sign out" }).click();
    await expect(page.getByRole("banner").getByRole("link", { name: "Sign in" })).toBeVisible();
  }
});
