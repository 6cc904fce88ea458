// The statistics page end to end, with the test LMS (packages/test-lms) so the class is this test's own course:
// an instructor attaches the paper's survey (named, after the quiz); ten students launched from the LMS take the
// quiz (through the API, as the player makes those calls) and answer the survey, one of them on the survey page
// with the mouse, the others through the API; five say they took a visualization course. The scores replay the
// paper's Table 3 Q2 row for the class: 7 of 10 right, 70.00 ± 45.83 (population SD). The instructor sees Tables
// 2-5 with those numbers, the item statistics, the plots with their table views, the split by the survey's
// background answer (100.00 and 40.00 on Q2; Table 2 per group), and a CSV whose cell is the page's; a student
// gets 403 from the statistics route.
import type { Browser, Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { type Classroom, classroom, launchLink, pageApi, quizLink, ROLE } from "../lti/lms.ts";

let c: Classroom;
test.afterEach(async () => {
  await c?.lms.close();
});

const LIKERT = ["Strongly disagree", "Disagree", "Neutral", "Agree", "Strongly agree"];
/** Each student's one rating for every statement; the first five took a visualization course. */
const RATINGS = [5, 5, 4, 4, 4, 5, 4, 4, 3, 3];
/** Q2 (single choice, the answer is "c"): all five who took the course right, two of the other five. */
const Q2 = ["c", "c", "c", "c", "c", "c", "c", "a", "b", "d"];

interface SurveyItem {
  id: string;
  kind: "likert" | "choice" | "text";
}

test("students answer the survey and take the quiz; the instructor sees Tables 2-5, item statistics, plots and the CSV", async ({
  page,
  browser,
  baseURL,
}) => {
  test.setTimeout(300_000);
  c = await classroom(baseURL!);
  const link = quizLink(c, baseURL!);
  const launch = (p: Page, userId: string) => launchLink(p, c, link, userId);

  // The instructor's launch makes the placement; they attach the paper's survey after the quiz, with names.
  await launch(page, c.teacher.id);
  await expect(page).toHaveURL(/\/placements\/[0-9a-f-]{36}\/settings$/);
  const placementId = new URL(page.url()).pathname.split("/")[2]!;
  const attached = await pageApi(page, "PUT", `/api/placements/${placementId}/survey/settings`, {
    surveyId: "volumevisual-paper",
    position: "after",
    required: false,
    anonymous: false,
    closesAt: null,
  });
  expect(attached.status).toBe(200);

  const students = [c.student];
  for (let i = 1; i < 10; i++) {
    const u = c.lms.model.addUser(`Student ${String(i + 1).padStart(2, "0")}`);
    c.lms.model.enroll(c.course, u, [ROLE.learner]);
    students.push(u);
  }

  let studentPage: Page | null = null;
  for (const [i, student] of students.entries()) {
    const p = await newPage(browser);
    await launch(p, student.id);
    await expect(p).toHaveURL(new RegExp(`/quiz/${placementId}$`));
    const started = await pageApi<{ attempt: { id: string } }>(p, "POST", `/api/placements/${placementId}/attempts`);
    const id = started.body.attempt.id;
    for (const [q, value] of [
      ["q2", { kind: "single-choice", optionId: Q2[i] }],
      ["q13", { kind: "single-choice", optionId: "marching-cubes" }],
    ] as const)
      expect((await pageApi(p, "PUT", `/api/attempts/${id}/answers/${q}`, { version: 1, value })).status).toBe(200);
    expect((await pageApi(p, "POST", `/api/attempts/${id}/submit`)).status).toBe(200);

    const rating = RATINGS[i]!;
    const background = i < 5 ? "Yes" : "No";
    if (i === 0) {
      await answerOnThePage(p, placementId, rating, background);
      studentPage = p;
      continue;
    }
    const view = await pageApi<{ survey: { items: SurveyItem[] } }>(p, "GET", `/api/placements/${placementId}/survey`);
    const answers: Record<string, number | string> = {};
    for (const item of view.body.survey.items) {
      if (item.kind === "likert") answers[item.id] = rating;
      else if (item.kind === "choice") answers[item.id] = background.toLowerCase();
      else if (i % 3 === 0) answers[item.id] = `Open answer of student ${i + 1}.`;
    }
    expect((await pageApi(p, "PUT", `/api/placements/${placementId}/survey/response`, { answers })).status).toBe(200);
    await p.context().close();
  }

  // A student may not read the statistics.
  const refused = await pageApi<{ error: { code: string } }>(
    studentPage!,
    "GET",
    `/api/placements/${placementId}/statistics`,
  );
  expect(refused.status).toBe(403);
  await studentPage!.context().close();

  // The instructor's page, the whole class.
  await page.goto(`/placements/${placementId}/statistics`);
  await expect(page.getByRole("heading", { level: 1, name: /^Statistics: / })).toBeVisible();
  const table3 = page.locator('[data-table="questions-1"]');
  await expect(table3.locator("caption")).toContainText("population SD, as the paper");
  const all3 = table3.locator('tbody[data-group="all"]');
  await expect(all3.locator("th").first()).toContainText("(n = 10)");
  // Columns Q1, Q2, ...: Q2 is the second cell of each row, Q13 the third of Table 4 (Q12, Q13, ...).
  await expect(row(all3, "Avg Score").nth(1)).toHaveText("70.00");
  await expect(row(all3, "Std Dev").nth(1)).toHaveText("45.83");
  await expect(row(all3, "Avg Score").nth(0)).toHaveText("0.00");
  const all4 = page.locator('[data-table="questions-2"] tbody[data-group="all"]');
  await expect(row(all4, "Avg Score").nth(1)).toHaveText("100.00");
  // Q1-Q21: each student's mean over 21 questions, 200/21 % or 100/21 %.
  await expect(row(all4, "Avg Score").last()).toHaveText("8.10");
  await expect(row(all4, "Std Dev").last()).toHaveText("2.18");
  // Table 5, choice questions (8 of them): 25% or 12.5% per student, 7 and 3 of them.
  const all5 = page.locator('[data-table="types"] tbody[data-group="all"]');
  await expect(page.locator('[data-table="types"] thead th').nth(3)).toHaveText("Choice");
  await expect(row(all5, "Avg Score").nth(3)).toHaveText("21.25");
  await expect(row(all5, "Std Dev").nth(3)).toHaveText("5.73");

  // Table 2: every statement rated alike by each respondent, 4.10 ± 0.70 in every category.
  const table2 = page.locator('[data-table="survey"]');
  await expect(table2.locator('tbody[data-group="all"] th').first()).toContainText("(n = 10)");
  const ratings = row(table2.locator('tbody[data-group="all"]'), "Avg Rating");
  await expect(ratings).toHaveText(["4.10", "4.10", "4.10", "4.10"]);
  await expect(row(table2.locator('tbody[data-group="all"]'), "Std Dev")).toHaveText(["0.70", "0.70", "0.70", "0.70"]);
  await expect(page.locator('[data-table="survey"] thead th')).toHaveText([
    "User interface",
    "Data sets",
    "General",
    "All categories",
  ]);

  // The item statistics (Moodle's): Q2's facility 70.00% and its sample SD, 48.30.
  const q2Items = page.locator('[data-table="items"] tr[data-question="q2"] td');
  await expect(q2Items.nth(1)).toHaveText("10");
  await expect(q2Items.nth(3)).toHaveText("70.00%");
  await expect(q2Items.nth(4)).toHaveText("48.30");

  // Plots: each an image with words, its table one click away.
  for (const title of [
    "Score distribution",
    "Mean score per question, ± one SD",
    "Difficulty against discrimination, All students",
    "Q2, All students: options chosen",
    "Survey answers per statement, All respondents",
  ]) {
    const figure = page.locator(`figure[data-plot="${title}"]`);
    await figure.scrollIntoViewIfNeeded();
    await expect(figure.locator('[role="img"] svg').first()).toBeVisible();
    await expect(figure.locator('[role="img"]')).toHaveAttribute("aria-label", new RegExp(`^${escape(title)}\\. .+`));
    await figure.getByRole("button", { name: "Show table" }).click();
    await expect(figure.locator("table")).toBeVisible();
  }
  const q2Options = page.locator('figure[data-plot="Q2, All students: options chosen"] table');
  await expect(q2Options.getByRole("row", { name: /About 222/ })).toContainText("7");

  // The CSV of Table 3 gives the page's cell.
  const href = await table3.getByRole("link", { name: /Download CSV/ }).getAttribute("href");
  const csv = await page.evaluate(async (url) => (await fetch(url)).text(), href!);
  const [header, ...lines] = csv.trim().split(/\r?\n/).map(splitCsv);
  const col = (name: string) => header!.indexOf(name);
  const q2 = lines.find((l) => l[col("group")] === "All students" && l[col("question")] === "q2")!;
  expect(Number(q2[col("meanPercent")]).toFixed(2)).toBe(await row(all3, "Avg Score").nth(1).textContent());
  expect(((Number(q2[col("sdPopulation")]) / Number(q2[col("maxPoints")])) * 100).toFixed(2)).toBe("45.83");

  // Split by the survey's background item: 100.00 and 40.00 on Q2, Table 2 per group of five.
  await page.goto(`/placements/${placementId}/statistics?group=${encodeURIComponent("survey:visualization-course")}`);
  await expect(
    page.getByRole("status").filter({ hasText: /split by Have you taken a course on visualization/ }),
  ).toBeVisible();
  const yes = block(page, "questions-1", "Yes");
  const no = block(page, "questions-1", "No");
  await expect(yes.locator("th").first()).toContainText("(n = 5)");
  await expect(row(yes, "Avg Score").nth(1)).toHaveText("100.00");
  await expect(row(no, "Avg Score").nth(1)).toHaveText("40.00");
  await expect(row(no, "Std Dev").nth(1)).toHaveText("48.99");
  const yes2 = block(page, "survey", "Yes");
  await expect(row(yes2, "Avg Rating")).toHaveText(["4.40", "4.40", "4.40", "4.40"]);
  await expect(row(yes2, "Std Dev")).toHaveText(["0.49", "0.49", "0.49", "0.49"]);
  const no2 = block(page, "survey", "No");
  await expect(row(no2, "Avg Rating")).toHaveText(["3.80", "3.80", "3.80", "3.80"]);
});

/** The one student who answers on the survey page, with the mouse: a rating for every statement, the background. */
async function answerOnThePage(p: Page, placementId: string, rating: number, background: string): Promise<void> {
  await p.goto(`/placements/${placementId}/survey`);
  await expect(p.getByRole("heading", { level: 1 })).toBeVisible();
  const scales = p.locator("fieldset[data-item]").filter({ has: p.getByRole("radio", { name: /Strongly agree/ }) });
  const count = await scales.count();
  expect(count).toBe(20);
  for (let k = 0; k < count; k++)
    await scales
      .nth(k)
      .getByRole("radio", { name: `${rating} ${LIKERT[rating - 1]}`, exact: true })
      .check();
  await p.locator('fieldset[data-item="visualization-course"]').getByRole("radio", { name: background }).check();
  await p.getByRole("button", { name: "Send my answers" }).click();
  await expect(p.getByText("Your answers are saved.")).toBeVisible();
  await p.reload();
  await expect(p.getByText("You have answered this survey; these are your saved answers.")).toBeVisible();
  await expect(
    p.locator('fieldset[data-item="s1"]').getByRole("radio", { name: `${rating} ${LIKERT[rating - 1]}`, exact: true }),
  ).toBeChecked();
}

async function newPage(browser: Browser): Promise<Page> {
  return (await browser.newContext()).newPage();
}

/** A group's block of one of the paper's tables, by the group's label ("Yes (n = 5)"). */
function block(page: Page, table: string, label: string) {
  return page
    .locator(`[data-table="${table}"] tbody`)
    .filter({ has: page.locator("th.vv-stats__group", { hasText: new RegExp(`^${escape(label)} \\(n = `) }) });
}

/** The cells of a block's row named `name` ("Avg Score", "Std Dev", ...). */
function row(block: ReturnType<Page["locator"]>, name: string) {
  return block.locator("tr", { has: block.page().locator(`th[scope="row"]`, { hasText: name }) }).locator("td");
}

const escape = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");

/** One line of RFC 4180 CSV (quoted fields may hold commas and doubled quotes; no line breaks in these). */
function splitCsv(line: string): string[] {
  const out: string[] = [];
  let field = "";
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const ch = line[i]!;
    if (quoted && ch === '"' && line[i + 1] === '"') {
      field += '"';
      i++;
    } else if (ch === '"') quoted = !quoted;
    else if (ch === "," && !quoted) {
      out.push(field);
      field = "";
    } else field += ch;
  }
  out.push(field);
  return out;
}
