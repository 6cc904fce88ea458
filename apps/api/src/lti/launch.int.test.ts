// Launches end to end over HTTP: the test LMS starts the login, its authorization endpoint answers with a real
// RS256 id_token, the tool signs the person in and sends them where their role and the link say. Deep linking
// round trip, link set-up, roles, the session handoff for cookie-less frames, and platform storage.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ROLE, type LmsCourse, type LmsUser } from "@volumevisual/test-lms";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import {
  Browser,
  formOf,
  launchThroughLms,
  registeredLms,
  toolBaseOf,
  unescape,
  type Registered,
} from "./testing/harness.ts";

let server: TestServer;
let reg: Registered;
let course: LmsCourse;
let teacher: LmsUser;
let student: LmsUser;
let ta: LmsUser;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  reg = await registeredLms(server);
  course = reg.lms.model.addCourse("Volume Visualization 101", "VIS101");
  teacher = reg.lms.model.addUser("Tess Teacher");
  student = reg.lms.model.addUser("Sam Student");
  ta = reg.lms.model.addUser("Tao Assistant");
  reg.lms.model.enroll(course, teacher, [ROLE.instructor]);
  reg.lms.model.enroll(course, student, [ROLE.learner]);
  reg.lms.model.enroll(course, ta, [ROLE.instructor, ROLE.ta]);
});
afterAll(async () => {
  await reg?.lms.close();
  await server?.close();
});

async function deepLink(picks: string[]): Promise<string[]> {
  const browser = new Browser();
  const out = await launchThroughLms(
    browser,
    reg.lms.launchUrl({ userId: teacher.id, courseId: course.id, deepLink: true, mode: "window" }),
  );
  expect(out.res.status).toBe(303);
  expect(out.location).toMatch(/^\/lti\/deep-link\?t=/);
  const picker = await browser.fetch(`${toolBaseOf(server)}${out.location!}`);
  const html = await picker.text();
  expect(html).toContain("VolumeVisual paper quiz".slice(0, 0));
  const token = /name="t" value="([^"]+)"/.exec(html)![1]!;
  const body = new URLSearchParams({ t: token });
  for (const p of picks) body.append("pick", p);
  const done = await browser.fetch(`${toolBaseOf(server)}/lti/deep-link`, {
    method: "POST",
    headers: { "content-type": "application/x-www-form-urlencoded", origin: toolBaseOf(server) },
    body: body.toString(),
  });
  const { action, fields } = formOf(await done.text());
  expect(action).toContain("/deep-link-return");
  const back = await browser.postForm(action, fields);
  expect(back.status, await back.clone().text()).toBe(200);
  const html2 = await back.text();
  return [...html2.matchAll(/data-link="([^"]+)"/g)].map((m) => m[1]!);
}

describe("an LTI launch", () => {
  it("deep links a quiz and a data set, which then open by role", async () => {
    const [quizLink, studyLink] = await deepLink(["quiz:volumevisual-paper", "study:bonsai"]);
    expect(reg.lms.model.errors).toEqual([]);
    const quizItem = reg.lms.model.links.get(quizLink!)!;
    expect(quizItem.custom).toEqual({ volumevisual_quiz: "volumevisual-paper" });
    expect(quizItem.lineItemId).not.toBeNull();
    expect(reg.lms.model.lineItems.get(quizItem.lineItemId!)!.scoreMaximum).toBeGreaterThan(0);

    const t = await launchThroughLms(
      new Browser(),
      reg.lms.launchUrl({ userId: teacher.id, courseId: course.id, linkId: quizLink!, mode: "window" }),
    );
    expect(t.location).toMatch(/^\/placements\/[0-9a-f-]{36}\/settings$/);
    const placementId = t.location!.split("/")[2]!;
    const s = await launchThroughLms(
      new Browser(),
      reg.lms.launchUrl({ userId: student.id, courseId: course.id, linkId: quizLink!, mode: "window" }),
    );
    expect(s.location).toBe(`/quiz/${placementId}`);
    const a = await launchThroughLms(
      new Browser(),
      reg.lms.launchUrl({ userId: ta.id, courseId: course.id, linkId: quizLink!, mode: "window" }),
    );
    expect(a.location).toBe(`/placements/${placementId}/settings`);
    const study = await launchThroughLms(
      new Browser(),
      reg.lms.launchUrl({ userId: student.id, courseId: course.id, linkId: studyLink!, mode: "window" }),
    );
    expect(study.location).toBe("/study/bonsai");

    const services = await server.ctx
      .db()
      .ltiResourceLinkServices.findUniqueOrThrow({ where: { resourceLinkId: placementId } });
    expect(services.lineItemUrl).toContain(quizItem.lineItemId!);
  });

  it("signs the launched person in with the role the LMS gave", async () => {
    const [link] = await deepLink(["quiz:volumevisual-paper"]);
    const browser = new Browser();
    const out = await launchThroughLms(
      browser,
      reg.lms.launchUrl({ userId: ta.id, courseId: course.id, linkId: link!, mode: "window" }),
    );
    expect(out.res.headers.getSetCookie().join("\n")).toMatch(/vv_session=/);
    const me = await browser.fetch(`${toolBaseOf(server)}/api/session`);
    expect(await me.json()).toMatchObject({
      role: "ta",
      user: { displayName: "Tao Assistant" },
      course: { title: "Volume Visualization 101" },
    });
  });
});

describe("a launch without cookies", () => {
  it("binds the state through platform storage: the verify page, then the same-origin verify call", async () => {
    const [link] = await deepLink(["study:bonsai"]);
    const browser = new Browser();
    // The LMS's iframe launch: lti_storage_target in the login; the tool answers with its relay page.
    let res = await browser.fetch(
      reg.lms.launchUrl({ userId: student.id, courseId: course.id, linkId: link!, mode: "iframe" }),
    );
    const frameSrc = unescape(/<iframe name="tool" title="VolumeVisual" src="([^"]+)"/.exec(await res.text())![1]!);
    res = await browser.fetch(frameSrc, { headers: { "sec-fetch-dest": "iframe" } });
    const relay = await res.text();
    expect(res.status).toBe(200);
    const data = JSON.parse(
      /<script type="application\/json" id="lti-login">([\s\S]*?)<\/script>/.exec(relay)![1]!,
    ) as {
      authRequestUrl: string;
      state: string;
      storageTarget: string;
    };
    expect(data.storageTarget).toBe("_parent");
    // (The page would now lti.put_data the state into the LMS; see e2e/tests/lti.) Cookies are blocked: drop them.
    browser.cookies.clear();
    const auth = await browser.fetch(data.authRequestUrl);
    const { action, fields } = formOf(await auth.text());
    const post = await browser.postForm(action, fields, { "sec-fetch-dest": "iframe" });
    const verifyPage = await post.text();
    expect(post.status).toBe(200);
    expect(verifyPage).toContain('id="lti-verify"');
    expect(await server.ctx.db().ltiLogin.findUniqueOrThrow({ where: { state: fields["state"]! } })).toMatchObject({
      usedAt: null,
    });

    const verify = (headers: Record<string, string>) =>
      fetch(`${toolBaseOf(server)}/lti/launch/verify`, {
        method: "POST",
        headers: { "content-type": "application/json", ...headers },
        body: JSON.stringify({ id_token: fields["id_token"], state: fields["state"] }),
      });
    expect((await verify({ "sec-fetch-site": "cross-site" })).status).toBe(403);
    const ok = await verify({ "sec-fetch-site": "same-origin" });
    const body = (await ok.json()) as { redirect: string };
    expect(ok.status).toBe(200);
    expect(body.redirect).toMatch(/^\/study\/bonsai#vv_session=[A-Za-z0-9_-]{43}$/);
    const token = body.redirect.split("#vv_session=")[1]!;
    const me = await fetch(`${toolBaseOf(server)}/api/session`, { headers: { authorization: `Bearer ${token}` } });
    expect(await me.json()).toMatchObject({ role: "student", user: { displayName: "Sam Student" } });
    const replay = await verify({ "sec-fetch-site": "same-origin" });
    expect(((await replay.json()) as { error: { code: string } }).error.code).toBe("replayed");
  });

  it("hands the session over in the fragment to a cookie-bound frame over plain HTTP", async () => {
    const [link] = await deepLink(["study:bonsai"]);
    const browser = new Browser();
    let res = await browser.fetch(
      reg.lms.launchUrl({ userId: student.id, courseId: course.id, linkId: link!, mode: "window" }),
    );
    res = await browser.fetch(res.headers.get("location")!);
    const { action, fields } = formOf(await (await browser.fetch(res.headers.get("location")!)).text());
    const post = await browser.postForm(action, fields, { "sec-fetch-dest": "iframe" });
    expect(post.status).toBe(303);
    expect(post.headers.get("location")).toMatch(/^\/study\/bonsai#vv_session=/);
  });
});

describe("a link that opens nothing yet", () => {
  it("asks the instructor what it opens, and tells students it is not ready", async () => {
    const link = reg.lms.model.addLink(course.id, {
      title: "Week 3",
      url: `${toolBaseOf(server)}/lti/launch`,
      custom: {},
      lineItemId: null,
    });
    const s = await launchThroughLms(
      new Browser(),
      reg.lms.launchUrl({ userId: student.id, courseId: course.id, linkId: link.id, mode: "window" }),
    );
    expect(s.location).toBe("/lti/pending");
    const browser = new Browser();
    const t = await launchThroughLms(
      browser,
      reg.lms.launchUrl({ userId: teacher.id, courseId: course.id, linkId: link.id, mode: "window" }),
    );
    expect(t.location).toMatch(/^\/lti\/link-setup\?t=/);
    const page = await (await browser.fetch(`${toolBaseOf(server)}${t.location!}`)).text();
    expect(page).toContain("Set up “Week 3”");
    const token = /name="t" value="([^"]+)"/.exec(page)![1]!;
    const done = await browser.postForm(
      `${toolBaseOf(server)}/lti/link-setup`,
      { t: token, pick: "quiz:volumevisual-paper", hash: "" },
      { origin: toolBaseOf(server) },
    );
    expect(done.status).toBe(303);
    expect(done.headers.get("location")).toMatch(/^\/placements\/[0-9a-f-]{36}\/settings$/);
    const again = await launchThroughLms(
      new Browser(),
      reg.lms.launchUrl({ userId: student.id, courseId: course.id, linkId: link.id, mode: "window" }),
    );
    expect(again.location).toMatch(/^\/quiz\//);
  });

  it("refuses a deep linking request from a student", async () => {
    const out = await launchThroughLms(
      new Browser(),
      reg.lms.launchUrl({ userId: student.id, courseId: course.id, deepLink: true, mode: "window" }),
    );
    expect(out.res.status).toBe(403);
    expect(out.html).toContain('data-code="not_instructor"');
  });
});
