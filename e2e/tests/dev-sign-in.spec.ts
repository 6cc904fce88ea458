import { expect, test } from "../fixtures.ts";

test("the development sign-in creates a session in the demo course, and signs out", async ({ page }) => {
  await page.goto("/sign-in");
  await expect(page.getByRole("heading", { name: "Development sign-in" })).toBeVisible();
  await page.getByLabel("Your name").fill("Grace Hopper");
  await page.getByRole("radio", { name: /^Instructor/ }).check();
  await page.getByRole("button", { name: "Sign in" }).click();
  // Nowhere to go back to: the course's home page, and the header says who is signed in.
  await expect(page).toHaveURL(/\/$/);
  const who = page.getByRole("banner").getByRole("group", { name: "Signed in" });
  await expect(who).toContainText("Grace Hopper");
  await expect(who).toContainText("Instructor");

  // The cookie is the session: the API knows who this is, and a reload still does.
  const session = (await (await page.request.get("/api/session")).json()) as {
    role: string;
    course: { title: string };
  };
  expect(session).toMatchObject({ role: "instructor", course: { title: "Demo course: Volume Visualization" } });
  const quizzes = (await (await page.request.get("/api/placements")).json()) as {
    placements: { quiz: { id: string } }[];
  };
  expect(quizzes.placements.map((p) => p.quiz.id)).toContain("volumevisual-paper");
  await page.goto("/sign-in");
  await expect(page.getByRole("status")).toContainText("Signed in as Grace Hopper (instructor)");

  await page.getByRole("main").getByRole("button", { name: "Sign out" }).click();
  await expect(page.getByRole("status")).toHaveCount(0);
  await expect(who).toHaveCount(0);
  expect((await page.request.get("/api/session")).status()).toBe(401);
});
