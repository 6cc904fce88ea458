// The paper quiz on a laptop screen (1366 x 768): every control a parameter task enables is in view without
// scrolling the page or the control panel (the transfer function editor, the color picker and each enabled group's
// inputs), and the header's view hints show only where a 3D view is on the page.
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import {
  goToQuestion,
  myAttempt,
  openGroup,
  paperPlacement,
  questionNav,
  sceneReady,
  signInPage,
  uniqueName,
} from "./quiz-page.ts";

test.use({ viewport: { width: 1366, height: 768 }, deviceScaleFactor: 0.5 });

/** Each control group: the scene's `controls` key, its title and its section's data-tour (ControlPanel.tsx). */
const GROUPS: [key: string, title: string, tour: string][] = [
  ["cutting", "Cutting Plane", "cutting"],
  ["lighting", "Lighting Parameters", "lighting"],
  ["viewing", "Viewing Parameters", "viewing"],
  ["samplingRate", "Volume Rendering", "volume-rendering"],
  ["isovalue", "Isosurface Rendering", "isosurface"],
];

/**
 * Why each matched element is not fully in view ([] when all are): its box must lie inside the window, and the
 * topmost element at its center must be itself or inside it (so a scroll container that clips it counts as out).
 */
async function outOfView(page: Page, selector: string): Promise<string[]> {
  return page.evaluate((sel) => {
    const out: string[] = [];
    for (const el of Array.from(document.querySelectorAll<HTMLElement>(sel))) {
      const r = el.getBoundingClientRect();
      const name =
        el.getAttribute("aria-label") ??
        (el as HTMLInputElement).labels?.[0]?.textContent ??
        el.dataset["tour"] ??
        el.textContent?.trim();
      if (r.width === 0 || r.height === 0) continue;
      if (r.top < 0 || r.left < 0 || r.bottom > innerHeight + 0.5 || r.right > innerWidth + 0.5)
        out.push(`${name}: ${Math.round(r.top)}..${Math.round(r.bottom)} of ${innerHeight}`);
      else {
        const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
        if (!hit || !(hit === el || el.contains(hit))) out.push(`${name}: covered or clipped`);
      }
    }
    return out;
  }, selector);
}

// At this width the header lists the hints itself (its toggle is for narrow screens).
const hints = (page: Page) => page.getByRole("list", { name: "How to change the view" });

test("at 1366x768 each parameter task's enabled controls are in view; view hints only beside a 3D view", async ({
  page,
}) => {
  test.setTimeout(180_000);
  // The layout is all this test reads: the volumes, meshes, histograms and similarity maps are held back (never
  // answered), so nine data sets do not load and render one after another. The question and the data set's
  // description, ranges and starting parameters, all the controls need, still arrive.
  await page.route(/\/api\/datasets\/[^/]+\/variables\/[^/]+\/(volume|stats|similarity|mesh)/, () => {});
  const student = await signInPage(page, uniqueName("Lin"), "student");
  const placementId = await paperPlacement(student.request);
  await page.goto(`/quiz/${placementId}`);
  const start = page.getByRole("button", { name: "Start the quiz" });
  await expect(start.or(questionNav(page)).first()).toBeVisible();
  // The quiz's start page has no 3D view, so no hints about moving one.
  await expect(hints(page)).toHaveCount(0);
  if (await start.isVisible()) await start.click();
  await expect(questionNav(page)).toBeVisible();

  const tasks = (await myAttempt(student.request, placementId)).quiz.questions.filter(
    (q) => q.kind === "parameter-task",
  ) as { id: string; title?: string; scene: { controls: Record<string, boolean> } }[];
  expect(tasks.map((t) => t.id)).toContain("q12");

  const problems: string[] = [];
  for (const task of tasks) {
    await goToQuestion(page, task.title ?? task.id.toUpperCase());
    await sceneReady(page, task.id);
    await expect(hints(page)).toBeVisible();
    const controls = task.scene.controls;
    if (controls["transferFunction"]) {
      await expect(page.locator('[data-tour="transfer-function"]')).toBeVisible();
      for (const p of await outOfView(page, '[data-tour="transfer-function"], [data-tour="color-picker"]'))
        problems.push(`${task.id} ${p}`);
    }
    // Each enabled group's header is in view as the question opens; opened (one at a time, as a student works
    // through them), its enabled inputs are in view too.
    const enabled = GROUPS.filter(([key]) => controls[key]);
    const headers = enabled.map(([, , tour]) => `[data-tour="${tour}"] .vv-fold__toggle`).join(", ");
    if (headers) for (const p of await outOfView(page, headers)) problems.push(`${task.id} ${p}`);
    // Q12 (transfer function editor and every group) opens each group in turn; the other tasks' groups are the
    // same components in the same panel, so their headers in view are enough there (and keep the test short).
    for (const [, title, tour] of task.id === "q12" ? enabled : []) {
      await openGroup(page, title);
      const body = `[data-tour="${tour}"] .vv-fold__body`;
      for (const p of await outOfView(page, `${body} input:not([disabled]), ${body} button:not([disabled])`))
        problems.push(`${task.id} ${title}: ${p}`);
      await page.getByRole("button", { name: title, exact: true }).click();
      await expect(page.getByRole("button", { name: title, exact: true })).toHaveAttribute("aria-expanded", "false");
    }
    expect(await page.evaluate(() => scrollY), `${task.id}: the page scrolled`).toBe(0);
  }
  expect(problems).toEqual([]);

  // A question without a data set has no 3D view: the hints go.
  await goToQuestion(page, "Q1");
  await expect(hints(page)).toHaveCount(0);
});
