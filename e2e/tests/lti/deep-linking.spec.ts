// An LMS administrator registers VolumeVisual by dynamic registration; an instructor adds the paper quiz by deep
// linking; the LMS verifies the signed response and makes the link and its gradebook column; launching the new
// link opens the quiz's settings for the instructor.
import { expect, test } from "../../fixtures.ts";
import { classroom, type Classroom } from "./lms.ts";

let c: Classroom;
test.afterEach(async () => {
  await c?.lms.close();
});

test("dynamic registration, then an instructor deep links a quiz and launches it", async ({ page, baseURL }) => {
  c = await classroom(baseURL!, { register: false });

  await page.goto(c.lms.registrationPageUrl(`${baseURL}/lti/register`));
  const registration = page.frameLocator("iframe[name=registration]");
  await expect(registration.getByRole("heading", { name: "Register VolumeVisual with your LMS" })).toBeVisible();
  await registration.getByRole("button", { name: "Register VolumeVisual" }).click();
  await expect(page.getByRole("status")).toHaveText("Tool registration closed");
  expect(c.lms.model.tool).toMatchObject({ via: "dynamic", redirectUris: [`${baseURL}/lti/launch`] });

  await page.goto(c.lms.launchUrl({ userId: c.teacher.id, courseId: c.course.id, deepLink: true, mode: "window" }));
  await expect(page.getByRole("heading", { name: "Add VolumeVisual to your course" })).toBeVisible();
  // By its value, not its title: other suites' quizzes in the same database may copy the paper quiz's title.
  await page.locator('input[type="checkbox"][value="quiz:volumevisual-paper"]').check();
  await page.getByRole("button", { name: "Add to course" }).click();
  await expect(page.getByRole("heading", { name: "Added 1 item(s)" })).toBeVisible();

  expect(c.lms.model.errors).toEqual([]);
  expect(c.lms.model.deepLinkResponses).toHaveLength(1);
  const [link] = [...c.lms.model.links.values()];
  expect(link!.custom).toEqual({ volumevisual_quiz: "volumevisual-paper" });
  const lineItem = c.lms.model.lineItems.get(link!.lineItemId!);
  expect(lineItem).toMatchObject({ resourceId: "quiz:volumevisual-paper", label: link!.title });
  expect(lineItem!.scoreMaximum).toBeGreaterThan(0);

  await page.goto(c.lms.coursePageUrl(c.course.id, c.teacher.id, "window"));
  await page.getByRole("link", { name: link!.title }).click();
  await expect(page).toHaveURL(/\/placements\/[0-9a-f-]{36}\/settings$/);
  const session = await page.evaluate(async () => (await (await fetch("/api/session")).json()) as unknown);
  expect(session).toMatchObject({ role: "instructor", user: { displayName: "Ingrid Instructor" } });
});
