// A parameter task written in the browser by doing it, taken by a student and graded: an instructor of a course in
// the test LMS creates a course quiz at /authoring, adds a parameter task on the engine block, changes the view, the
// cutting planes and the transfer function in the study workspace, takes that as the reference (the server's image
// of it shows as students will see it), writes a rubric criterion from the reference with the rubric editor, runs
// "Test this question" and sees the table, publishes, and deep links the quiz into the course. A student launches
// the link, sets the cutting plane the way the reference has it, submits, and the embedded grader scores the answer
// against the instructor's reference: the criterion taken from it gives its full points.
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { classroom, launchLink, pageApi, type Classroom } from "../lti/lms.ts";
import { openGroup, uniqueName } from "../quiz/quiz-page.ts";

test.use({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 0.5 });

let c: Classroom;
test.afterEach(async () => {
  await c?.lms.close();
});

/** The authoring workspace, once its data set's parameters are in (the controls work from then). */
const workspace = (page: Page) => page.locator(".vv-pt-workspace");

interface Review {
  scores: { questionId: string; source: string; points: number; criteria: { id?: string; points: number }[] }[];
}

test("an instructor writes a parameter task by doing it; a student takes it through the LMS and is graded", async ({
  page,
  browser,
  baseURL,
  consoleErrors,
}) => {
  test.setTimeout(240_000);
  // The data set service answers 503 while it builds a data set's derived files, which the workspace waits out
  // (study/data/http.ts); the browser logs each one. Those, and only those, are not errors of this test.
  let building = 0;
  page.on("response", (r) => {
    if (r.status() === 503 && new URL(r.url()).pathname.startsWith("/api/datasets/")) building++;
  });
  c = await classroom(baseURL!);
  const title = uniqueName("Engine task");

  // Signed in by a launch from the LMS course (deep linking opens the picker); the authoring pages are that course's.
  await page.goto(c.lms.launchUrl({ userId: c.teacher.id, courseId: c.course.id, deepLink: true, mode: "window" }));
  await expect(page.getByRole("heading", { name: "Add VolumeVisual to your course" })).toBeVisible();
  await page.goto("/authoring");
  await page.getByLabel("Title of a new quiz").fill(title);
  await page.getByRole("button", { name: "New quiz" }).click();
  await expect(page).toHaveURL(/\/authoring\/quizzes\/c-[a-z0-9]+/);
  const quizId = new URL(page.url()).pathname.split("/").at(-1)!;

  await page.getByRole("group", { name: "Add a question" }).getByRole("button", { name: "Parameter task" }).click();
  const editor = page.getByTestId("parameter-task-editor");
  await expect(editor).toBeVisible();
  await expect(workspace(page)).toHaveAttribute("data-status", "ready", { timeout: 60_000 });
  await expect(editor.getByLabel("Data set")).toHaveValue("engine");

  // Set the task up by hand: a cutting plane, a rotation and the transfer function's opacity.
  const reference = editor.getByTestId("pt-reference");
  await expect(reference).toContainText("The workspace shows it.");
  await openGroup(page, "Cutting Plane");
  await editor.getByRole("slider", { name: "X max", exact: true }).fill("0.6");
  const view = editor.getByRole("group", { name: "Direct volume rendering view" });
  const box = (await view.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2 - 20, { steps: 5 });
  await page.mouse.up();
  const point = editor.getByRole("slider", { name: /^Opacity point 2 of \d+$/ });
  await point.focus();
  for (let i = 0; i < 5; i++) await point.press("ArrowUp");
  await expect(reference).toContainText("The workspace differs from it.");

  await reference.getByRole("button", { name: "Use as reference" }).click();
  await expect(reference).toContainText("The workspace shows it.");
  await expect(reference.getByRole("img")).toBeVisible();
  await expect(editor.getByTestId("pt-initial")).toContainText("The workspace differs from it.");

  // The reference image as students will see it, rendered by the server: the new reference's, not the last one.
  const refFigure = editor.getByRole("region", { name: "The reference image as students see it" }).locator("figure");
  await expect(refFigure).toHaveAttribute("data-state", "ready", { timeout: 30_000 });
  const refImage = refFigure.getByRole("img", { name: /rendered by the server as students will see it/ });
  expect(await refImage.evaluate((e: HTMLImageElement) => [e.complete, e.naturalWidth])).toEqual([true, 512]);

  // The rubric: the cutting plane taken from the reference, and the points made to match.
  const rubric = editor.getByRole("region", { name: "Rubric" });
  await rubric.getByLabel("Kind of criterion").selectOption({ label: "Parameter range" });
  await rubric.getByRole("button", { name: "Add criterion" }).click();
  const criterion = rubric.getByRole("listitem").last();
  await criterion.getByLabel("Parameter").selectOption("cutting.x.max");
  await criterion.getByRole("button", { name: /^Take from the reference \(0\.6 ± 0\.1\)$/ }).click();
  await criterion.getByLabel("Label (students read it before submitting)").fill("The cutting plane along X");
  const match = rubric.getByRole("button", { name: /^Make the question worth / });
  if (await match.isVisible()) await match.click();

  // "Test this question" through the real grader: the table of the validity set.
  const tests = editor.getByRole("region", { name: "Test this question" });
  await tests.getByRole("button", { name: "Test this question", exact: true }).click();
  const table = tests.getByRole("table", { name: "What each answer earns with this rubric" });
  await expect(table).toBeVisible({ timeout: 90_000 });
  // The reference earns every point: the image is its own, and the cutting plane is where the criterion was taken.
  await expect(table.getByRole("row", { name: /^the reference / })).toContainText("20 / 20");

  // Publish (a rubric the test found unfair needs the confirmation).
  await page.getByRole("button", { name: "Publish…" }).click();
  const dialog = page.getByRole("dialog");
  await dialog.getByRole("button", { name: "Publish", exact: true }).click();
  const published = dialog.getByRole("heading", { name: "Published version 1" });
  const anyway = dialog.getByRole("button", { name: "Publish anyway…" });
  await expect(published.or(anyway)).toBeVisible({ timeout: 30_000 });
  if (await anyway.isVisible()) {
    // The refusal is the 409 `rubric_unfair` the browser logs; it is expected here and nowhere else.
    const refused = consoleErrors.filter((e) => /status of 409/.test(e));
    expect(refused).toHaveLength(1);
    consoleErrors.splice(0, consoleErrors.length, ...consoleErrors.filter((e) => !/status of 409/.test(e)));
    await anyway.click();
    await dialog.getByRole("button", { name: "Yes, publish anyway" }).click();
  }
  await expect(published).toBeVisible();

  // Deep link the published quiz into the course.
  await page.goto(c.lms.launchUrl({ userId: c.teacher.id, courseId: c.course.id, deepLink: true, mode: "window" }));
  await page.getByRole("checkbox", { name: new RegExp(title) }).check();
  await page.getByRole("button", { name: "Add to course" }).click();
  await expect(page.getByRole("heading", { name: "Added 1 item(s)" })).toBeVisible();
  const link = [...c.lms.model.links.values()].find((l) => l.custom?.["volumevisual_quiz"] === quizId);
  expect(link, "the deep-linked quiz").toBeTruthy();

  // A student launches it, sets the cutting plane as the reference has it, and submits.
  const studentContext = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 0.5 });
  const student = await studentContext.newPage();
  await launchLink(student, c, link!, c.student.id);
  await student.getByRole("button", { name: "Start the quiz" }).click();
  const nav = student.getByRole("navigation", { name: "Questions" });
  await nav.getByRole("button").nth(1).click();
  await expect(student.locator(".vv-quiz-scene")).toHaveAttribute("data-params", "ready", { timeout: 60_000 });
  await openGroup(student, "Cutting Plane");
  await student.getByRole("slider", { name: "X max", exact: true }).fill("0.6");
  await expect(student.getByText("Your latest settings are saved.")).toBeVisible();
  await student.getByRole("button", { name: "Submit…" }).click();
  await student.getByRole("dialog").getByRole("button", { name: "Submit now" }).click();
  await expect(student.getByText("Submitted, waiting for grading")).toBeVisible();

  // The grader scores it against the instructor's reference.
  const placementId = new URL(student.url()).pathname.split("/")[2]!;
  const mine = await pageApi<{ attempts: { id: string }[] }>(
    student,
    "GET",
    `/api/placements/${placementId}/my-attempts`,
  );
  const attemptId = mine.body.attempts.at(-1)!.id;
  await launchLink(page, c, link!, c.teacher.id);
  await expect
    .poll(
      async () => {
        const review = await pageApi<Review>(page, "GET", `/api/attempts/${attemptId}/review`);
        return review.body.scores?.find((s) => s.questionId === "q2")?.source ?? null;
      },
      { timeout: 60_000, intervals: [1000] },
    )
    .toBe("grader");
  const review = await pageApi<Review>(page, "GET", `/api/attempts/${attemptId}/review`);
  const q2 = review.body.scores.find((s) => s.questionId === "q2")!;
  const draft = await pageApi<{ draft: { questions: { id: string; rubric?: { criteria: { points: number }[] } }[] } }>(
    page,
    "GET",
    `/api/authoring/quizzes/${quizId}`,
  );
  const criteria = draft.body.draft.questions.find((q) => q.id === "q2")!.rubric!.criteria;
  expect(q2.criteria).toHaveLength(criteria.length);
  // The cutting plane criterion (the last one) is met exactly as the reference has it.
  expect(q2.criteria.at(-1)!.points).toBe(criteria.at(-1)!.points);
  await studentContext.close();
  const unavailable = consoleErrors.filter((e) => /status of 503/.test(e));
  expect(unavailable).toHaveLength(building);
  consoleErrors.splice(0, consoleErrors.length, ...consoleErrors.filter((e) => !/status of 503/.test(e)));
});
