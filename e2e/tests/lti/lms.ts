// Shared set-up of the LTI browser tests: the test LMS (packages/test-lms) on "localhost" while the tool is reached at
// "127.0.0.1", so the tool in the LMS's iframe is a cross-site frame; registered with the tool by LTI Dynamic
// Registration, done here as the LMS's admin page would (tests that show the registration UI do it in the browser).
import { ROLE, startTestLms, type LmsCourse, type LmsUser, type TestLms } from "@volumevisual/test-lms";
import type { Page } from "@playwright/test";

export { ROLE, type TestLms };

/** Dynamic registration without a browser: the tool's page is fetched and its confirm form posted. */
export async function registerTool(lms: TestLms, toolBase: string): Promise<void> {
  const q = new URLSearchParams({
    openid_configuration: lms.urls.openidConfiguration,
    registration_token: lms.registrationToken,
  });
  const page = await (await fetch(`${toolBase}/lti/register?${q.toString()}`)).text();
  const fields = Object.fromEntries(
    [...page.matchAll(/<input type="hidden" name="([^"]+)" value="([^"]*)"/g)].map((m) => [
      m[1]!,
      m[2]!.replace(/&amp;/g, "&"),
    ]),
  );
  const done = await fetch(`${toolBase}/lti/register`, {
    method: "POST",
    headers: { "content-type": "application/x-www-form-urlencoded", "sec-fetch-site": "same-origin" },
    body: new URLSearchParams(fields).toString(),
  });
  if (!done.ok || !lms.model.tool)
    throw new Error(`registration failed: ${done.status} ${(await done.text()).slice(0, 300)}`);
}

export interface Classroom {
  lms: TestLms;
  course: LmsCourse;
  teacher: LmsUser;
  student: LmsUser;
}

export async function classroom(toolBase: string, options: { register?: boolean } = {}): Promise<Classroom> {
  const lms = await startTestLms({ host: "localhost" });
  if (options.register !== false) await registerTool(lms, toolBase);
  const course = lms.model.addCourse("Volume Visualization, spring term", "VIS-S");
  const teacher = lms.model.addUser("Ingrid Instructor");
  const student = lms.model.addUser("Stan Student");
  lms.model.enroll(course, teacher, [ROLE.instructor]);
  lms.model.enroll(course, student, [ROLE.learner]);
  return { lms, course, teacher, student };
}

/** A quiz link as deep linking makes one (custom parameter, platform line item). */
export function quizLink(c: Classroom, toolBase: string, title = "Volume rendering quiz") {
  const link = c.lms.model.addLink(c.course.id, {
    title,
    url: `${toolBase}/lti/launch?quiz=volumevisual-paper`,
    custom: { volumevisual_quiz: "volumevisual-paper" },
    lineItemId: null,
  });
  const li = c.lms.model.addLineItem({
    courseId: c.course.id,
    scoreMaximum: 100,
    label: title,
    resourceLinkId: link.id,
  });
  link.lineItemId = li.id;
  return link;
}

/** Opens `link` as `userId` in a window of its own, as a click on the link in the LMS course does. */
export function launchLink(page: Page, c: Classroom, link: { id: string }, userId: string) {
  return page.goto(c.lms.launchUrl({ userId, courseId: c.course.id, linkId: link.id, mode: "window" }));
}

export async function until<T>(what: string, fn: () => T | null | undefined | false, ms = 30_000): Promise<T> {
  const end = Date.now() + ms;
  for (;;) {
    const v = fn();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

/** A same-origin API call from a launched page, with the session cookie its launch made, as the web app makes it. */
export function pageApi<T = unknown>(
  page: Page,
  method: string,
  path: string,
  body?: unknown,
): Promise<{ status: number; body: T }> {
  return page.evaluate(
    async ([m, p, b]) => {
      const res = await fetch(p, {
        method: m,
        ...(b !== undefined && { headers: { "content-type": "application/json" }, body: JSON.stringify(b) }),
      });
      const text = await res.text();
      return { status: res.status, body: (text ? JSON.parse(text) : null) as T };
    },
    [method, path, body] as const,
  );
}
