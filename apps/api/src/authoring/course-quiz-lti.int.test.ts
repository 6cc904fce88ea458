// Course quizzes over LTI, end to end through the test LMS: the deep-linking picker of course A offers A's
// published quiz and neither A's unpublished one nor course B's; a link in A that names B's quiz, or A's
// unpublished one, is refused with a page that says why, while A's published quiz opens.
import { ROLE, type LmsCourse, type LmsUser } from "@volumevisual/test-lms";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import {
  Browser,
  errorCodeOf,
  launchThroughLms,
  registeredLms,
  toolBaseOf,
  unescape,
  type Registered,
} from "../lti/testing/harness.ts";

let server: TestServer;
let reg: Registered;
let courseA: LmsCourse;
let courseB: LmsCourse;
let teacher: LmsUser;
let student: LmsUser;
const quiz = { publishedA: "", unpublishedA: "", publishedB: "" };

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  reg = await registeredLms(server);
  courseA = reg.lms.model.addCourse("Course A", "A");
  courseB = reg.lms.model.addCourse("Course B", "B");
  teacher = reg.lms.model.addUser("Tess Teacher");
  student = reg.lms.model.addUser("Sam Student");
  reg.lms.model.enroll(courseA, teacher, [ROLE.instructor]);
  reg.lms.model.enroll(courseB, teacher, [ROLE.instructor]);
  reg.lms.model.enroll(courseA, student, [ROLE.learner]);
  const a = await authorIn(courseA);
  const b = await authorIn(courseB);
  quiz.publishedA = await a.make("A's quiz", true);
  quiz.unpublishedA = await a.make("A's draft", false);
  quiz.publishedB = await b.make("B's quiz", true);
});
afterAll(async () => {
  await reg?.lms.close();
  await server?.close();
});

/** The picker's page after a deep-linking launch of the teacher into a course (and the browser, now signed in). */
async function picker(course: LmsCourse): Promise<{ html: string; browser: Browser }> {
  const browser = new Browser();
  const out = await launchThroughLms(
    browser,
    reg.lms.launchUrl({ userId: teacher.id, courseId: course.id, deepLink: true, mode: "window" }),
  );
  expect(out.location).toMatch(/^\/lti\/deep-link\?t=/);
  const page = await browser.fetch(`${toolBaseOf(server)}${out.location!}`);
  return { html: await page.text(), browser };
}

/** The teacher's session in a course (from its deep-linking launch), making quizzes through the authoring routes. */
async function authorIn(course: LmsCourse) {
  const { browser } = await picker(course);
  const call = async (method: string, path: string, body: unknown) => {
    const res = await browser.fetch(`${toolBaseOf(server)}${path}`, {
      method,
      headers: { "content-type": "application/json", origin: toolBaseOf(server) },
      body: JSON.stringify(body),
    });
    return { status: res.status, body: (await res.json()) as { id: string; number: number } };
  };
  return {
    async make(title: string, published: boolean): Promise<string> {
      const made = await call("POST", "/api/authoring/quizzes", { title });
      expect(made.status).toBe(201);
      if (published)
        expect((await call("POST", `/api/authoring/quizzes/${made.body.id}/publish`, {})).status).toBe(201);
      return made.body.id;
    },
  };
}

const picks = (html: string) => [...html.matchAll(/value="quiz:([^"]+)"/g)].map((m) => unescape(m[1]!));

describe("course quizzes over LTI", () => {
  it("offers a course its own published quizzes in the deep-linking picker, and no other course's", async () => {
    const { html } = await picker(courseA);
    const offered = picks(html);
    expect(offered).toContain(quiz.publishedA);
    expect(offered).toContain("volumevisual-paper");
    expect(offered).not.toContain(quiz.unpublishedA);
    expect(offered).not.toContain(quiz.publishedB);
    expect(picks((await picker(courseB)).html)).toContain(quiz.publishedB);
  });

  it("refuses a launch of another course's quiz or an unpublished one, and opens the course's own", async () => {
    const link = (quizId: string) =>
      reg.lms.model.addLink(courseA.id, {
        title: "A link",
        url: `${toolBaseOf(server)}/lti/launch`,
        custom: { volumevisual_quiz: quizId },
        lineItemId: null,
      }).id;
    const launch = (linkId: string) =>
      launchThroughLms(
        new Browser(),
        reg.lms.launchUrl({ userId: student.id, courseId: courseA.id, linkId, mode: "window" }),
      );

    const foreign = await launch(link(quiz.publishedB));
    expect([foreign.res.status, errorCodeOf(foreign.html)]).toEqual([403, "unknown_content"]);
    expect(unescape(foreign.html)).toContain("which belongs to another course");
    const unpublished = await launch(link(quiz.unpublishedA));
    expect([unpublished.res.status, errorCodeOf(unpublished.html)]).toEqual([409, "unknown_content"]);
    expect(unescape(unpublished.html)).toContain("has not been published yet");
    const refused = await server.ctx.db().resourceLink.count({
      where: { quizId: { in: [quiz.publishedB, quiz.unpublishedA] } },
    });
    expect(refused).toBe(0);

    const own = await launch(link(quiz.publishedA));
    expect(own.res.status).toBe(303);
    expect(own.location).toMatch(/^\/quiz\/[0-9a-f-]{36}$/);
  });
});
