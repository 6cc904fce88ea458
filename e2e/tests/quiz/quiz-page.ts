// Driving the quiz player and the settings page as students and instructors of the demo course would, and
// reading what the server holds through the API (the same JSON the player reads), so that every check is about
// what is in Postgres, not what the page believes.
import { randomUUID } from "node:crypto";
import type { APIRequestContext, Browser, BrowserContext, Locator, Page } from "@playwright/test";
import { expect } from "../../fixtures.ts";

export const PAPER_QUIZ = "volumevisual-paper";

export interface AnswerRecord {
  questionId: string;
  version: number;
  value: { kind: string; text?: string; optionId?: string | null; optionIds?: string[]; params?: unknown };
}

export interface AttemptJson {
  attempt: {
    id: string;
    status: "in_progress" | "submitted";
    deadlineAt: string | null;
    submitReason: string | null;
    score: number | null;
    releasedAt: string | null;
  };
  quiz: { questions: { id: string; kind: string; title?: string; scene?: unknown }[] };
  answers: AnswerRecord[];
  results: unknown;
}

/** A person of the demo course, signed in through the development sign-in in a browser context of their own. */
export interface Person {
  name: string;
  context: BrowserContext;
  page: Page;
  request: APIRequestContext;
}

/** Names are unique per run, so that tests never share a student (the database outlives one test). */
export const uniqueName = (first: string) => `${first} ${randomUUID().slice(0, 8)}`;

export async function signIn(
  browser: Browser,
  name: string,
  role: "student" | "ta" | "instructor",
  options: Parameters<Browser["newContext"]>[0] = {},
): Promise<Person> {
  const context = await browser.newContext(options);
  const page = await context.newPage();
  const res = await page.request.post("/api/dev/sign-in", { data: { name, role } });
  expect(res.status()).toBe(201);
  return { name, context, page, request: page.request };
}

/** Signs in in a page the test already has (the fixture's, whose console errors fail the test). */
export async function signInPage(page: Page, name: string, role: "student" | "ta" | "instructor"): Promise<Person> {
  const res = await page.request.post("/api/dev/sign-in", { data: { name, role } });
  expect(res.status()).toBe(201);
  return { name, context: page.context(), page, request: page.request };
}

/** Another browser context for the same person: a second device. */
export async function secondDevice(
  browser: Browser,
  person: Person,
  options: Parameters<Browser["newContext"]>[0] = {},
) {
  return signIn(browser, person.name, "student", options);
}

export async function paperPlacement(request: APIRequestContext): Promise<string> {
  const list = (await (await request.get("/api/placements")).json()) as {
    placements: { id: string; quiz: { id: string } }[];
  };
  const p = list.placements.find((x) => x.quiz.id === PAPER_QUIZ);
  if (!p) throw new Error("the demo course has no placement of the paper quiz");
  return p.id;
}

export async function myAttempt(request: APIRequestContext, placementId: string): Promise<AttemptJson> {
  const mine = (await (await request.get(`/api/placements/${placementId}/my-attempts`)).json()) as {
    attempts: { id: string }[];
  };
  const last = mine.attempts.at(-1);
  if (!last) throw new Error("no attempt yet");
  return (await (await request.get(`/api/attempts/${last.id}`)).json()) as AttemptJson;
}

export const answerOf = (view: AttemptJson, questionId: string) =>
  view.answers.find((a) => a.questionId === questionId);

/** Opens the player; starts an attempt if none is running (the start page), else resumes. */
export async function openQuiz(page: Page, placementId: string, query = ""): Promise<void> {
  await page.goto(`/quiz/${placementId}${query}`);
  const start = page.getByRole("button", { name: "Start the quiz" });
  const nav = questionNav(page);
  await expect(start.or(nav).first()).toBeVisible();
  if (await start.isVisible()) await start.click();
  await expect(nav).toBeVisible();
}

export const questionNav = (page: Page) => page.getByRole("navigation", { name: "Questions" });

export async function goToQuestion(page: Page, label: string): Promise<Locator> {
  await questionNav(page)
    .getByRole("button", { name: new RegExp(`^${label},`) })
    .click();
  const qa = page.getByRole("region", { name: new RegExp(`^${label} ?, question`) });
  await expect(qa).toBeVisible();
  return qa;
}

export const saveState = (page: Page) => page.locator("[data-save-state]");

export async function expectSaved(page: Page): Promise<void> {
  await expect(saveState(page)).toHaveAttribute("data-save-state", "saved");
}

/** The workspace of a data set question, once the question's parameters are in (the controls work from then). */
export async function sceneReady(page: Page, questionId: string): Promise<void> {
  await expect(page.locator(`.vv-quiz-scene[data-question="${questionId}"]`)).toHaveAttribute("data-params", "ready", {
    timeout: 60_000,
  });
}

export const timerValue = (page: Page) => page.getByRole("timer").locator(".vv-timer__value");

/** "12:34" or "1:02:03" as seconds. */
export function seconds(text: string): number {
  return text
    .trim()
    .split(":")
    .map(Number)
    .reduce((sum, n) => sum * 60 + n, 0);
}

/** Settings of the demo placement through the API, as an instructor; returns a function that puts them back. */
export async function withSettings(
  instructor: Person,
  placementId: string,
  overrides: Record<string, unknown>,
): Promise<() => Promise<void>> {
  const res = await instructor.request.put(`/api/placements/${placementId}/settings`, { data: overrides });
  expect(res.status()).toBe(200);
  return async () => {
    await instructor.request.put(`/api/placements/${placementId}/settings`, { data: {} });
  };
}

/** Opens a control group of the control panel if it is folded. */
export async function openGroup(page: Page, title: string): Promise<void> {
  const toggle = page.getByRole("button", { name: title, exact: true });
  if ((await toggle.getAttribute("aria-expanded")) !== "true") await toggle.click();
  await expect(toggle).toHaveAttribute("aria-expanded", "true");
}

/** The navigation button of a question (its accessible name ends in "answered" or "not answered"). */
export const navItem = (page: Page, label: string) =>
  questionNav(page).getByRole("button", { name: new RegExp(`^${label},`) });

/** Resolves with the first PUT of this question's answer that the page makes from now on. */
export const nextSave = (page: Page, questionId: string) =>
  page.waitForResponse((r) => r.request().method() === "PUT" && r.url().endsWith(`/answers/${questionId}`));

/** What a student must never receive before release: answer keys, rubrics, reference parameters, grader notes. */
const SECRET_KEYS = new Set([
  "correct",
  "correctOptionIds",
  "rubric",
  "criteria",
  "reference",
  "graderNotes",
  "explanation",
  "authorNote",
]);

/** The paths of the secret fields in a JSON value (staff replies have them: the check's own control). */
export function secretFields(value: unknown): string[] {
  const found: string[] = [];
  secretPaths(value, "", found);
  return found;
}

function secretPaths(value: unknown, path: string, found: string[]): void {
  if (Array.isArray(value)) value.forEach((v, i) => secretPaths(v, `${path}[${i}]`, found));
  else if (value !== null && typeof value === "object")
    for (const [k, v] of Object.entries(value)) {
      if (SECRET_KEYS.has(k)) found.push(`${path}.${k}`);
      secretPaths(v, `${path}.${k}`, found);
    }
}

/** Every JSON body the page itself receives from /api/ (what the student's browser gets), as it arrives. */
export interface ApiRecorder {
  bodies(): Promise<{ url: string; body: unknown }[]>;
}

export function recordApiJson(page: Page): ApiRecorder {
  const pending: Promise<{ url: string; body: unknown } | null>[] = [];
  page.on("response", (res) => {
    if (!new URL(res.url()).pathname.startsWith("/api/")) return;
    if (!(res.headers()["content-type"] ?? "").includes("application/json")) return;
    pending.push(
      res.json().then(
        (body: unknown) => ({ url: res.url(), body }),
        () => null,
      ),
    );
  });
  return {
    bodies: async () => (await Promise.all(pending)).filter((b) => b !== null),
  };
}

/** Fails on any secret field in what the page received; returns how many bodies were checked. */
export async function expectNoSecrets(recorder: ApiRecorder): Promise<number> {
  const bodies = await recorder.bodies();
  const found: string[] = [];
  for (const { url, body } of bodies) secretPaths(body, new URL(url).pathname, found);
  expect(found, "secret fields a student received").toEqual([]);
  return bodies.length;
}
