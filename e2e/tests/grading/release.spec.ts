// Release from the grading overview, end to end with the test LMS (packages/test-lms): three students launched
// from the LMS submit; the instructor scores their text answers (two of three), opens the overview from the
// settings page, releases one question (students see that question's score, the LMS gets nothing yet), then the
// whole placement: the LMS gradebook receives exactly the released totals, and the attempt not released sends no
// score. A TA, whose course does not let TAs release, finds the release buttons disabled with the reason, and the
// server refuses the TA's release (403).
//
// Answers go through the API from each student's launched page, as the quiz player makes those calls (the player's
// own UI is covered by e2e/tests/quiz/); scoring a text answer is the question grading page's, so it is an API call
// here too.
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { type Classroom, classroom, launchLink, pageApi, quizLink, ROLE, until } from "../lti/lms.ts";

let c: Classroom;
test.afterEach(async () => {
  await c?.lms.close();
});

test("release one question, then the placement: the LMS gets exactly the released totals; a TA may not release", async ({
  page,
  browser,
  baseURL,
}) => {
  c = await classroom(baseURL!);
  const link = quizLink(c, baseURL!);
  const sue = c.lms.model.addUser("Sue Second");
  const una = c.lms.model.addUser("Una Unreleased");
  const tom = c.lms.model.addUser("Tom Assistant");
  c.lms.model.enroll(c.course, sue, [ROLE.learner]);
  c.lms.model.enroll(c.course, una, [ROLE.learner]);
  c.lms.model.enroll(c.course, tom, [ROLE.ta]);
  const launch = (p: Page, userId: string) => launchLink(p, c, link, userId);

  // Each student: q2 (single choice, 100 points) right or wrong, q1 a text answer for a person; the other 19
  // questions unanswered (0 points each, scored at submit).
  const attempts: Record<string, string> = {};
  let placementId = "";
  for (const [student, choice] of [
    [c.student, "c"],
    [sue, "a"],
    [una, "c"],
  ] as const) {
    const p = student === c.student ? page : await (await browser.newContext()).newPage();
    await launch(p, student.id);
    await expect(p).toHaveURL(/\/quiz\/[0-9a-f-]{36}$/);
    placementId = new URL(p.url()).pathname.split("/")[2]!;
    const started = await pageApi<{ attempt: { id: string } }>(p, "POST", `/api/placements/${placementId}/attempts`);
    const id = started.body.attempt.id;
    expect(
      (
        await pageApi(p, "PUT", `/api/attempts/${id}/answers/q2`, {
          version: 1,
          value: { kind: "single-choice", optionId: choice },
        })
      ).status,
    ).toBe(200);
    expect(
      (
        await pageApi(p, "PUT", `/api/attempts/${id}/answers/q1`, {
          version: 1,
          value: { kind: "text", text: "Opacity." },
        })
      ).status,
    ).toBe(200);
    expect((await pageApi(p, "POST", `/api/attempts/${id}/submit`)).status).toBe(200);
    attempts[student.name] = id;
    if (p !== page) await p.context().close();
  }
  const lineItem = link.lineItemId!;
  const grade = (userId: string) => c.lms.model.grade(lineItem, userId);
  await until("the three submissions in the LMS", () => grade(c.student.id) && grade(sue.id) && grade(una.id));

  // The instructor scores Stan's and Sue's text answers; Una's stays waiting for a person.
  const teacher = await (await browser.newContext()).newPage();
  await launch(teacher, c.teacher.id);
  await expect(teacher).toHaveURL(new RegExp(`/placements/${placementId}/settings$`));
  expect(
    (await pageApi(teacher, "PUT", `/api/attempts/${attempts["Stan Student"]}/scores/q1`, { points: 40 })).status,
  ).toBe(200);
  expect(
    (await pageApi(teacher, "PUT", `/api/attempts/${attempts["Sue Second"]}/scores/q1`, { points: 10 })).status,
  ).toBe(200);

  await teacher.getByRole("link", { name: "Grading overview" }).click();
  await expect(teacher).toHaveURL(new RegExp(`/placements/${placementId}/grading$`));
  await expect(teacher.getByRole("heading", { name: /^Grading:/ })).toBeVisible();
  const row = (name: string) => teacher.locator(`tr[data-student="${name}"]`);
  await expect(
    row("Una Unreleased").getByRole("link", { name: /question 1: no points yet, needs review/ }),
  ).toBeVisible();
  await expect(
    row("Stan Student").getByRole("link", { name: /question 1: 40 of 100 points, scored by staff/ }),
  ).toHaveAttribute("href", `/placements/${placementId}/grading/q1?attempt=${attempts["Stan Student"]}`);
  await expect(teacher.locator('li[data-question="q1"]')).toHaveText("Q1: 2 of 3 reviewed, 1 needs review");

  // Release Q2 alone: its scores show to the students, the attempts stay unreleased, the LMS gets no score.
  const release = teacher.getByRole("region", { name: "Release", exact: true });
  await release.getByLabel("Question").selectOption("q2");
  await release.getByRole("button", { name: "Release this question" }).click();
  await expect(release.getByRole("status")).toContainText("Q2: 3 score(s) released (by Ingrid Instructor");
  await expect(
    row("Stan Student").getByRole("link", { name: /question 2: 100 of 100 points, .*released$/ }),
  ).toBeVisible();
  const stan = await pageApi<{
    attempt: { releasedAt: string | null };
    results: { questions: { questionId: string; points: number }[] };
  }>(page, "GET", `/api/attempts/${attempts["Stan Student"]}`);
  expect(stan.body.attempt.releasedAt).toBeNull();
  expect(stan.body.results.questions).toEqual([expect.objectContaining({ questionId: "q2", points: 100 })]);

  // Then the whole placement: Stan's and Sue's attempts are complete; Una's q1 still waits.
  await release.getByRole("button", { name: "Release every fully graded attempt" }).click();
  await expect(release.getByRole("status")).toContainText("2 attempt(s) released; 1 not yet (not fully graded)");

  const fullyGraded = (userId: string) => () => {
    const g = grade(userId);
    return g?.gradingProgress === "FullyGraded" ? g : null;
  };
  // 100 (q2) + 40 (q1) and 0 + 10, of the quiz's 21 questions of 100 points (quizzes/volumevisual-paper.yaml).
  expect(await until("Stan's total", fullyGraded(c.student.id))).toMatchObject({ scoreGiven: 140, scoreMaximum: 2100 });
  expect(await until("Sue's total", fullyGraded(sue.id))).toMatchObject({ scoreGiven: 10, scoreMaximum: 2100 });
  const unreleased = grade(una.id);
  expect(unreleased).toMatchObject({ activityProgress: "Submitted", gradingProgress: "PendingManual" });
  expect(unreleased?.scoreGiven).toBeUndefined();
  expect(c.lms.model.errors).toEqual([]);

  // The grade-delivery panel: the two totals delivered, Una's submission without a score.
  const deliveries = teacher.getByRole("region", { name: "Grades in the LMS" });
  const delivered = (name: string) => deliveries.getByRole("row", { name: new RegExp(`^${name} Delivered`) });
  await expect(delivered("Stan Student")).toContainText("140 / 2100", { timeout: 30_000 });
  await expect(delivered("Sue Second")).toContainText("10 / 2100");
  await expect(delivered("Una Unreleased")).toContainText("no score (PendingManual)");

  // A TA of this course may not release: the buttons say why, and the server refuses.
  const ta = await (await browser.newContext()).newPage();
  await launch(ta, tom.id);
  await expect(ta).toHaveURL(new RegExp(`/placements/${placementId}/settings$`));
  await ta.goto(`/placements/${placementId}/grading`);
  const taRelease = ta.getByRole("region", { name: "Release", exact: true });
  await expect(taRelease.getByText(/Only the course's instructors may release scores here/)).toBeVisible();
  await expect(taRelease.getByRole("button", { name: "Release this question" })).toBeDisabled();
  await expect(taRelease.getByRole("button", { name: "Release every fully graded attempt" })).toBeDisabled();
  const refused = await pageApi<{ error: { code: string } }>(
    ta,
    "POST",
    `/api/placements/${placementId}/questions/q1/release`,
  );
  expect([refused.status, refused.body.error.code]).toEqual([403, "release_not_allowed"]);
  const refusedWhole = await pageApi(ta, "POST", `/api/placements/${placementId}/release`, {});
  expect(refusedWhole.status).toBe(403);
  expect(grade(una.id)?.scoreGiven).toBeUndefined();

  await ta.context().close();
  await teacher.context().close();
});
