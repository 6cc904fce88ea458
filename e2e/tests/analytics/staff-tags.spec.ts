// Staff tags from the statistics page: an instructor tags a student by hand with the keyboard (a bad tag is
// refused with the reason and the typed text kept), then splits the statistics by "Staff tags"; the split is in
// the address, survives a reload, and gives each tag's group its own figures (Q2: 100.00 for the tagged student who
// answered right, 0.00 for the two untagged who did not).
import type { Locator, Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { type Classroom, classroom, launchLink, pageApi, quizLink, ROLE } from "../lti/lms.ts";

let c: Classroom;
test.afterEach(async () => {
  await c?.lms.close();
});

test("an instructor tags a student on the statistics page and splits the statistics by the tag", async ({
  page,
  browser,
  baseURL,
}) => {
  test.setTimeout(180_000);
  c = await classroom(baseURL!);
  const link = quizLink(c, baseURL!);
  const launch = (p: Page, userId: string) => launchLink(p, c, link, userId);
  await launch(page, c.teacher.id);
  await expect(page).toHaveURL(/\/placements\/[0-9a-f-]{36}\/settings$/);
  const placementId = new URL(page.url()).pathname.split("/")[2]!;

  const students = [c.student];
  for (const name of ["Tess Two", "Theo Three"]) {
    const u = c.lms.model.addUser(name);
    c.lms.model.enroll(c.course, u, [ROLE.learner]);
    students.push(u);
  }
  // Stan answers Q2 right ("c"), the other two do not.
  for (const [i, student] of students.entries()) {
    const p = await (await browser.newContext()).newPage();
    await launch(p, student.id);
    await expect(p).toHaveURL(new RegExp(`/quiz/${placementId}$`));
    const started = await pageApi<{ attempt: { id: string } }>(p, "POST", `/api/placements/${placementId}/attempts`);
    const id = started.body.attempt.id;
    const value = { kind: "single-choice", optionId: i === 0 ? "c" : "a" };
    expect((await pageApi(p, "PUT", `/api/attempts/${id}/answers/q2`, { version: 1, value })).status).toBe(200);
    expect((await pageApi(p, "POST", `/api/attempts/${id}/submit`)).status).toBe(200);
    await p.context().close();
  }

  await page.goto(`/placements/${placementId}/settings`);
  await page.getByRole("link", { name: "Statistics" }).click();
  await expect(page).toHaveURL(new RegExp(`/placements/${placementId}/statistics$`));
  await expect(page.getByRole("heading", { level: 1, name: /^Statistics: / })).toBeVisible();
  const all = page.locator('[data-table="questions-1"] tbody[data-group="all"]');
  await expect(all.locator("th").first()).toContainText("(n = 3)");
  await expect(row(all, "Avg Score").nth(1)).toHaveText("33.33");

  // By keyboard: the plots above draw as they come near the viewport, so nothing here aims at a moving target.
  const open = page.getByRole("button", { name: "Tag students" });
  await open.focus();
  await open.press("Enter");
  await expect(page.getByRole("button", { name: "Hide the students" })).toHaveAttribute("aria-expanded", "true");
  const field = page.getByLabel("New tags for Stan Student (separate with commas)");
  await field.fill("x".repeat(41));
  await field.press("Enter");
  await expect(page.getByRole("alert").filter({ hasText: "A tag is at most 40 characters." })).toBeVisible();
  await expect(field).toHaveValue("x".repeat(41));
  await field.fill("Section A");
  await field.press("Enter");
  await expect(page.getByText("Saved: Stan Student has Section A.")).toBeAttached();
  await expect(page.getByRole("button", { name: "Remove tag Section A from Stan Student" })).toBeVisible();
  await expect(field).toHaveValue("");

  const split = page.getByLabel("Split by");
  await expect(split.locator('option[value="tags"]')).toHaveText("Staff tags (Section A: 1, Untagged: 2)");
  await split.selectOption("tags");
  await expect(page).toHaveURL(new RegExp(`/statistics\\?group=tags$`));
  for (const reloaded of [false, true]) {
    if (reloaded) await page.reload();
    await expect(page.getByRole("status").filter({ hasText: "split by Staff tags" })).toBeVisible();
    await expect(split).toHaveValue("tags");
    const tagged = block(page, "Section A");
    await expect(tagged.locator("th").first()).toContainText("(n = 1)");
    await expect(row(tagged, "Avg Score").nth(1)).toHaveText("100.00");
    const untagged = block(page, "Untagged");
    await expect(untagged.locator("th").first()).toContainText("(n = 2)");
    await expect(row(untagged, "Avg Score").nth(1)).toHaveText("0.00");
  }
  // The CSV link carries the split on screen.
  const href = await page
    .locator('[data-table="types"]')
    .getByRole("link", { name: /Download CSV/ })
    .getAttribute("href");
  expect(href).toBe(`/api/placements/${placementId}/statistics?group=tags&format=csv&table=types`);
});

function block(page: Page, label: string) {
  return page
    .locator('[data-table="questions-1"] tbody')
    .filter({ has: page.locator("th.vv-stats__group", { hasText: `${label} (n = ` }) });
}

function row(block: Locator, name: string) {
  return block.locator("tr", { has: block.page().locator('th[scope="row"]', { hasText: name }) }).locator("td");
}
