// The survey from both sides: an instructor attaches the paper's survey on the settings page (required before the
// quiz), a student is sent to it from the quiz's start page, answers it with the keyboard and the mouse, reloads
// and sees their answers, and edits one; a send the server refuses keeps what was typed; and an anonymous survey
// says, once sent, that the response was recorded and shows no answers. The survey is removed at the end, so that
// the demo placement is as other specs expect it.
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { paperPlacement, signIn, signInPage, uniqueName } from "../quiz/quiz-page.ts";

const item = (page: Page, label: string) => page.getByRole("group", { name: new RegExp(`^${label} `) });

// Whatever a test left (a required survey would hold back every other spec's student), removed with its responses.
test.afterAll(async ({ browser }) => {
  const instructor = await signIn(browser, uniqueName("Ines"), "instructor");
  const placementId = await paperPlacement(instructor.request);
  await instructor.request.delete(`/api/placements/${placementId}/survey/settings?confirm=1`);
  await instructor.context.close();
});

test("an instructor attaches the survey and a student answers, reloads and edits it", async ({ page, browser }) => {
  test.setTimeout(120_000);
  const instructor = await signIn(browser, uniqueName("Ines"), "instructor");
  const placementId = await paperPlacement(instructor.request);
  const settingsUrl = `/api/placements/${placementId}/survey/settings`;
  // A survey left by an earlier run goes first, with its responses.
  await instructor.request.delete(`${settingsUrl}?confirm=1`);

  await instructor.page.goto(`/placements/${placementId}/settings`);
  const section = instructor.page.getByRole("region", { name: "Survey", exact: true });
  await expect(section.getByText("No survey is attached.")).toBeVisible();
  await section.getByRole("combobox", { name: "Survey" }).selectOption("volumevisual-paper");
  await section.getByRole("radio", { name: "Before the quiz" }).check();
  await section.getByRole("checkbox", { name: "Required" }).check();
  await section.getByRole("button", { name: "Attach the survey" }).click();
  await expect(section.getByRole("status").filter({ hasText: "Attached" })).toHaveText(
    "Attached “VolumeVisual survey”.",
  );
  await expect(section.getByText(/is attached, before the quiz, with names: 0 students have responded/)).toBeVisible();

  // The student's start page sends them to the survey first.
  await signInPage(page, uniqueName("Sam"), "student");
  await page.goto(`/quiz/${placementId}`);
  await expect(
    page.getByText("Please answer the survey “VolumeVisual survey” before you start (required)."),
  ).toBeVisible();
  await expect(page.getByRole("button", { name: "Start the quiz" })).toHaveCount(0);
  await page.getByRole("link", { name: "Answer the survey" }).click();
  await expect(page).toHaveURL(new RegExp(`/placements/${placementId}/survey$`));
  await expect(page.getByRole("heading", { level: 1, name: "VolumeVisual survey" })).toBeVisible();
  await expect(page.getByText("Your answers are saved with your name")).toBeVisible();

  // Mouse: S1 "Neutral", the background question "Yes".
  await item(page, "S1").getByRole("radio", { name: "3 Neutral" }).click();
  await page
    .getByRole("group", { name: /Have you taken a course on visualization/ })
    .getByLabel("Yes")
    .click();
  // Keyboard: Space picks the focused point of S2, the arrow keys move it (1 -> 4).
  await item(page, "S2").getByRole("radio", { name: "1 Strongly disagree" }).focus();
  await page.keyboard.press("Space");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await expect(item(page, "S2").getByRole("radio", { name: "4 Agree" })).toBeChecked();
  // S3 not applicable, from the keyboard: ArrowLeft from 1 wraps round to the last choice.
  await item(page, "S3").getByRole("radio", { name: "1 Strongly disagree" }).focus();
  await page.keyboard.press("Space");
  await page.keyboard.press("ArrowLeft");
  await expect(item(page, "S3").getByRole("radio", { name: "Not applicable" })).toBeChecked();
  const s21 = page.getByRole("textbox", { name: /^S21 / });
  await s21.fill("Let me upload my own data.");
  await expect(page.getByText("1974 characters left")).toBeVisible();
  await page.getByRole("button", { name: "Send my answers" }).click();
  await expect(page.getByRole("status").filter({ hasText: "Your answers are saved." })).toBeVisible();

  await page.reload();
  await expect(page.getByText("You have answered this survey; these are your saved answers.")).toBeVisible();
  await expect(item(page, "S1").getByRole("radio", { name: "3 Neutral" })).toBeChecked();
  await expect(item(page, "S2").getByRole("radio", { name: "4 Agree" })).toBeChecked();
  await expect(item(page, "S3").getByRole("radio", { name: "Not applicable" })).toBeChecked();
  await expect(page.getByRole("group", { name: /Have you taken/ }).getByLabel("Yes")).toBeChecked();
  await expect(s21).toHaveValue("Let me upload my own data.");

  // Edit S1 to "Strongly agree" with the keyboard, save, and see it after a reload.
  await item(page, "S1").getByRole("radio", { name: "3 Neutral" }).focus();
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByText("You have changes that are not saved yet.")).toBeVisible();
  await page.getByRole("button", { name: "Save my changes" }).click();
  await expect(page.getByRole("status").filter({ hasText: "Your answers are saved." })).toBeVisible();
  await page.reload();
  await expect(item(page, "S1").getByRole("radio", { name: "5 Strongly agree" })).toBeChecked();
  const mine = (await (await page.request.get(`/api/placements/${placementId}/survey`)).json()) as {
    myAnswers: Record<string, unknown>;
  };
  expect(mine.myAnswers).toEqual({
    s1: 5,
    s2: 4,
    s3: "na",
    "visualization-course": "yes",
    s21: "Let me upload my own data.",
  });

  // Answered: the quiz can start.
  await page.getByRole("link", { name: "Back to the quiz" }).click();
  await expect(page.getByRole("button", { name: "Start the quiz" })).toBeVisible();
  await expect(page.getByText(/You have answered the survey “VolumeVisual survey”/)).toBeVisible();

  await instructor.page.reload();
  await expect(section.getByText(/1 student has responded/)).toBeVisible();
  await instructor.context.close();
});

test("a refused send keeps the answers; an anonymous response is recorded and never shown", async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const instructor = await signIn(browser, uniqueName("Ines"), "instructor");
  const placementId = await paperPlacement(instructor.request);
  const settingsUrl = `/api/placements/${placementId}/survey/settings`;
  await instructor.request.delete(`${settingsUrl}?confirm=1`);
  const attached = await instructor.request.put(settingsUrl, {
    data: { surveyId: "volumevisual-paper", position: "before", anonymous: true },
  });
  expect(attached.status()).toBe(200);

  // A student whose send the server refuses (here a closed survey, answered by the test): the page says why and
  // keeps every answer. Its own page, as the browser logs the refused request.
  const other = await signIn(browser, uniqueName("Rita"), "student");
  const uncaught: string[] = [];
  other.page.on("pageerror", (err) => uncaught.push(err.message));
  await other.page.route(`**/api/placements/${placementId}/survey/response`, (route) =>
    route.fulfill({
      status: 409,
      contentType: "application/json",
      body: JSON.stringify({ error: { code: "survey_closed", message: "This survey has closed." } }),
    }),
  );
  await other.page.goto(`/placements/${placementId}/survey`);
  await item(other.page, "S4").getByRole("radio", { name: "2 Disagree" }).click();
  await other.page.getByRole("textbox", { name: /^S21 / }).fill("Kept after an error");
  await other.page.getByRole("button", { name: "Send my anonymous response" }).click();
  await expect(other.page.getByRole("alert")).toHaveText("Not sent: This survey has closed.");
  await expect(item(other.page, "S4").getByRole("radio", { name: "2 Disagree" })).toBeChecked();
  await expect(other.page.getByRole("textbox", { name: /^S21 / })).toHaveValue("Kept after an error");
  expect(uncaught).toEqual([]);
  await other.context.close();

  await signInPage(page, uniqueName("Ana"), "student");
  await page.goto(`/placements/${placementId}/survey`);
  await expect(page.getByText("This survey is anonymous.").first()).toBeVisible();
  await expect(page.getByText("Once sent, an anonymous response cannot be changed.")).toBeVisible();
  await item(page, "S1").getByRole("radio", { name: "4 Agree" }).click();
  await page.getByRole("button", { name: "Send my anonymous response" }).click();
  const recorded = page.getByText("Your anonymous response was recorded.");
  await expect(recorded.first()).toBeVisible();
  await expect(page.getByRole("radio")).toHaveCount(0);
  await page.reload();
  await expect(recorded).toBeVisible();
  await expect(page.getByRole("radio")).toHaveCount(0);
  const view = (await (await page.request.get(`/api/placements/${placementId}/survey`)).json()) as {
    responded: boolean;
    myAnswers: unknown;
  };
  expect(view).toMatchObject({ responded: true, myAnswers: null });

  expect((await instructor.request.delete(`${settingsUrl}?confirm=1`)).status()).toBe(204);
  await instructor.context.close();
});
