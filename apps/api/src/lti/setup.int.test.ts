// Installing and running the tool: dynamic registration with the test LMS (open, by invite, a mismatched issuer),
// the Canvas JSON and the Moodle page, the published keys and their rotation with a deep-linking pick in flight,
// the admin page and its sign-in, and the roster from NRPS (paged).
import { decodeProtectedHeader } from "jose";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ROLE } from "@volumevisual/test-lms";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { createAdminToken } from "./admin-auth.ts";
import { rotateToolKey, verifyToolJwt } from "./keys.ts";
import { Browser, formOf, launchThroughLms, startTestLms, toolBaseOf, type TestLms } from "./testing/harness.ts";

let server: TestServer;
let base: string;
const lmses: TestLms[] = [];
const extraServers: TestServer[] = [];

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  base = toolBaseOf(server);
});
afterAll(async () => {
  for (const l of lmses) await l.close();
  for (const s of extraServers) await s.close();
  await server?.close();
});

async function newLms(): Promise<TestLms> {
  const l = await startTestLms();
  lmses.push(l);
  return l;
}

/** The LMS opens the registration URL; the administrator confirms on the tool's page. */
async function register(toolBase: string, lms: TestLms, extra = "", configUrl = lms.urls.openidConfiguration) {
  const browser = new Browser();
  const q = new URLSearchParams({ openid_configuration: configUrl, registration_token: lms.registrationToken });
  const page = await browser.fetch(`${toolBase}/lti/register?${q.toString()}${extra}`);
  const html = await page.text();
  if (page.status !== 200) return { status: page.status, html };
  const { fields } = formOf(html);
  const done = await browser.postForm(`${toolBase}/lti/register`, fields, {
    origin: toolBase,
    "sec-fetch-site": "same-origin",
  });
  return { status: done.status, html: await done.text() };
}

describe("dynamic registration", () => {
  it("registers with an LMS, which can then launch the tool", async () => {
    const lms = await newLms();
    const out = await register(base, lms);
    expect(out.status, out.html.slice(0, 500)).toBe(200);
    expect(out.html).toContain("org.imsglobal.lti.close");
    expect(lms.model.tool).toMatchObject({
      via: "dynamic",
      loginUrl: `${base}/lti/login`,
      redirectUris: [`${base}/lti/launch`],
      jwksUrl: `${base}/lti/jwks`,
    });
    expect(lms.model.tool!.scopes).toContain("https://purl.imsglobal.org/spec/lti-ags/scope/score");
    const platform = await server.ctx.db().ltiPlatform.findFirstOrThrow({
      where: { issuer: lms.issuer, clientId: lms.model.tool!.clientId },
      include: { deployments: true },
    });
    expect(platform).toMatchObject({
      source: "dynamic",
      productFamily: "test-lms",
      authUrl: lms.urls.auth,
      jwksUrl: lms.urls.jwks,
    });
    expect(platform.deployments.map((d) => d.deploymentId)).toEqual([lms.model.tool!.deploymentId]);

    const course = lms.model.addCourse("Registered course");
    const teacher = lms.model.addUser("Reg Teacher");
    lms.model.enroll(course, teacher, [ROLE.instructor]);
    const launch = await launchThroughLms(
      new Browser(),
      lms.launchUrl({ userId: teacher.id, courseId: course.id, deepLink: true, mode: "window" }),
    );
    expect(launch.location).toMatch(/^\/lti\/deep-link\?t=/);
  });

  it("refuses an LMS whose issuer is not the host its configuration came from", async () => {
    const lms = await newLms();
    const out = await register(base, lms, "", lms.urls.openidConfiguration.replace("localhost", "127.0.0.1"));
    expect(out.status).toBe(502);
    expect(out.html).toMatch(/refusing to register/);
    expect(lms.model.tool).toBeNull();
  });

  it("by invite: refuses without one, registers with one, and an invite is good once", async () => {
    const invited = await startTestServer({ DATABASE_URL: inject("databaseUrl"), LTI_REGISTRATION: "invite" });
    extraServers.push(invited);
    const toolBase = toolBaseOf(invited);
    const lms = await newLms();
    expect((await register(toolBase, lms)).status).toBe(403);
    const { token } = await createAdminToken(invited.ctx.db(), "registration");
    const ok = await register(toolBase, lms, `&invite=${token}`);
    expect(ok.status, ok.html.slice(0, 400)).toBe(200);
    expect(lms.model.tool?.via).toBe("dynamic");
    expect((await register(toolBase, await newLms(), `&invite=${token}`)).status).toBe(403);
  });
});

describe("install pages", () => {
  it("serves the Canvas developer key JSON", async () => {
    const json = (await (await fetch(`${base}/lti/canvas.json`)).json()) as Record<string, unknown>;
    expect(json).toMatchObject({
      title: "VolumeVisual",
      oidc_initiation_url: `${base}/lti/login`,
      target_link_uri: `${base}/lti/launch`,
      public_jwk_url: `${base}/lti/jwks`,
    });
    const ext = (
      json["extensions"] as { settings: { placements: { placement: string; message_type: string }[] } }[]
    )[0]!;
    expect(ext.settings.placements.map((p) => [p.placement, p.message_type])).toEqual([
      ["assignment_selection", "LtiDeepLinkingRequest"],
      ["link_selection", "LtiDeepLinkingRequest"],
    ]);
    expect(json["scopes"]).toContain("https://purl.imsglobal.org/spec/lti-nrps/scope/contextmembership.readonly");
  });

  it("lists every Moodle value on the Moodle page", async () => {
    const html = await (await fetch(`${base}/lti/moodle`)).text();
    for (const v of [
      `${base}/lti/launch`,
      `${base}/lti/login`,
      `${base}/lti/jwks`,
      `${base}/lti/register`,
      "Keyset URL",
      "LTI 1.3",
    ])
      expect(html).toContain(v);
  });
});

describe("tool keys", () => {
  it("publishes kid'd RS256 keys, and a rotation keeps what was signed before it verifiable", async () => {
    const before = (await (await fetch(`${base}/lti/jwks`)).json()) as {
      keys: { kid: string; alg: string; use: string; d?: string }[];
    };
    expect(before.keys.length).toBeGreaterThanOrEqual(1);
    for (const k of before.keys) expect(k).toMatchObject({ alg: "RS256", use: "sig", kty: "RSA" });
    expect(before.keys.some((k) => "d" in k)).toBe(false);

    // An instructor's picker is open while the key rotates: its token, signed with the old key, still verifies.
    const lms = await newLms();
    await register(base, lms);
    const course = lms.model.addCourse("Rotation");
    const t = lms.model.addUser("Rota Teacher");
    lms.model.enroll(course, t, [ROLE.instructor]);
    const browser = new Browser();
    const launch = await launchThroughLms(
      browser,
      lms.launchUrl({ userId: t.id, courseId: course.id, deepLink: true, mode: "window" }),
    );
    const pickToken = decodeURIComponent(launch.location!.split("t=")[1]!);
    const oldKid = decodeProtectedHeader(pickToken).kid;
    const rotated = await rotateToolKey(server.ctx.db());
    const after = (await (await fetch(`${base}/lti/jwks`)).json()) as { keys: { kid: string }[] };
    expect(after.keys.map((k) => k.kid)).toEqual(expect.arrayContaining([rotated.kid, oldKid]));
    await expect(verifyToolJwt(server.ctx.db(), pickToken, "volumevisual:lti-deep-link")).resolves.toBeTruthy();

    const done = await browser.postForm(
      `${base}/lti/deep-link`,
      { t: pickToken, pick: "quiz:volumevisual-paper" },
      { origin: base },
    );
    const { action, fields } = formOf(await done.text());
    expect(decodeProtectedHeader(fields["JWT"]!).kid).toBe(rotated.kid);
    const back = await browser.postForm(action, fields);
    expect(back.status).toBe(200);
    expect(lms.model.deepLinkResponses).toHaveLength(1);
    expect(lms.model.errors).toEqual([]);
  });
});

describe("the admin page", () => {
  it("needs a one-time link, then manages platforms; cross-site changes are refused", async () => {
    const browser = new Browser();
    expect(await (await browser.fetch(`${base}/lti/admin`)).text()).toContain("npm run lti -- admin-link");
    const { token } = await createAdminToken(server.ctx.db(), "link");
    const signIn = await browser.fetch(`${base}/lti/admin/sign-in?token=${token}`);
    expect(signIn.status).toBe(303);
    expect((await browser.fetch(`${base}/lti/admin/sign-in?token=${token}`)).status).toBe(403);
    const fields = {
      issuer: "https://canvas.instructure.com",
      clientId: "10000000000042",
      name: "Canvas",
      authUrl: "https://sso.canvaslms.com/api/lti/authorize_redirect",
      tokenUrl: "https://sso.canvaslms.com/login/oauth2/token",
      jwksUrl: "https://sso.canvaslms.com/api/lti/security/jwks",
      deploymentId: "1:abc",
    };
    const crossSite = await browser.postForm(`${base}/lti/admin/platforms`, fields, { "sec-fetch-site": "cross-site" });
    expect(crossSite.status).toBe(403);
    const saved = await browser.postForm(`${base}/lti/admin/platforms`, fields, { "sec-fetch-site": "same-origin" });
    expect(saved.status).toBe(303);
    const page = await (await browser.fetch(`${base}/lti/admin`)).text();
    expect(page).toContain("10000000000042");
    expect(page).toContain("1:abc");
    const bad = await browser.postForm(
      `${base}/lti/admin/platforms`,
      { ...fields, jwksUrl: "not a url" },
      { "sec-fetch-site": "same-origin" },
    );
    expect(await bad.text()).toContain("Not saved: jwksUrl must be an http(s) URL");
  });
});

describe("the roster (NRPS)", () => {
  it("fetches every page of the membership and maps the roles", async () => {
    const lms = await newLms();
    await register(base, lms);
    const course = lms.model.addCourse("Roster course");
    const teacher = lms.model.addUser("Rosa Roster");
    lms.model.enroll(course, teacher, [ROLE.instructor]);
    lms.model.enroll(course, lms.model.addUser("Tim Ta"), [ROLE.instructor, ROLE.ta]);
    for (const n of ["Ada", "Ben", "Cat"]) lms.model.enroll(course, lms.model.addUser(`${n} Learner`), [ROLE.learner]);
    const browser = new Browser({ origin: base });
    const launch = await launchThroughLms(
      browser,
      lms.launchUrl({ userId: teacher.id, courseId: course.id, deepLink: true, mode: "window" }),
    );
    expect(launch.res.status).toBe(303);
    const res = await browser.fetch(`${base}/api/roster/sync`, { method: "POST" });
    const roster = (await res.json()) as {
      members: { displayName: string; role: string; status: string; userId: string | null }[];
    };
    expect(res.status).toBe(200);
    expect(roster.members.map((m) => [m.displayName, m.role]).sort()).toEqual(
      [
        ["Ada Learner", "student"],
        ["Ben Learner", "student"],
        ["Cat Learner", "student"],
        ["Rosa Roster", "instructor"],
        ["Tim Ta", "ta"],
      ].sort(),
    );
    expect(roster.members.find((m) => m.displayName === "Rosa Roster")?.userId).not.toBeNull();
    // A member who leaves the course is kept, marked deleted.
    course.members.delete([...course.members.keys()].at(-1)!);
    const again = (await (await browser.fetch(`${base}/api/roster/sync`, { method: "POST" })).json()) as typeof roster;
    expect(again.members.filter((m) => m.status === "deleted").map((m) => m.displayName)).toEqual(["Cat Learner"]);
  });
});
