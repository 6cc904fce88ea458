// Two registrations with one issuer (cloud Canvas has many) are two sources of identity: a platform key vouches
// only for launches through its own registration. A second registration of the real LMS's issuer, with a key of its
// own, launches with the real instructor's `sub`, deployment and context ids: it must get a user and a course of its
// own, never theirs. And dynamic registration never takes over an issuer + client id pair that exists.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ROLE } from "@volumevisual/test-lms";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { CLAIM } from "./claims.ts";
import { PlatformError, savePlatform } from "./platforms.ts";
import {
  Browser,
  postLaunch,
  registeredLms,
  startTestLms,
  toolBaseOf,
  toolLogin,
  type Registered,
  type TestLms,
} from "./testing/harness.ts";

let server: TestServer;
let base: string;
let real: Registered;
let impostor: TestLms;
const IMPOSTOR_CLIENT = "impostor-client";

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  base = toolBaseOf(server);
  real = await registeredLms(server);
  impostor = await startTestLms();
  // Added as an administrator (or an open registration) could: the real LMS's issuer, the impostor's own keys.
  await savePlatform(server.ctx.db(), {
    issuer: real.lms.issuer,
    clientId: IMPOSTOR_CLIENT,
    authUrl: impostor.urls.auth,
    tokenUrl: impostor.urls.token,
    jwksUrl: impostor.urls.jwks,
    deploymentIds: [real.deploymentId],
    source: "admin",
  });
});
afterAll(async () => {
  await impostor?.close();
  await real?.lms.close();
  await server?.close();
});

/** A launch as `sub` through the registration `clientId`, signed by `lms`; returns the session's cookie. */
async function launchAs(lms: TestLms, clientId: string, sub: string, roles: string[]): Promise<string> {
  const browser = new Browser();
  const target = `${base}/lti/launch?quiz=volumevisual-paper`;
  const { state, nonce } = await toolLogin(browser, base, {
    iss: real.lms.issuer,
    login_hint: sub,
    target_link_uri: target,
    client_id: clientId,
  });
  const now = Math.floor(Date.now() / 1000);
  const out = await postLaunch(browser, base, {
    state,
    id_token: lms.sign({
      iss: real.lms.issuer,
      aud: clientId,
      sub,
      iat: now,
      exp: now + 300,
      nonce,
      name: "Ingrid Instructor",
      [CLAIM.version]: "1.3.0",
      [CLAIM.messageType]: "LtiResourceLinkRequest",
      [CLAIM.deploymentId]: real.deploymentId,
      [CLAIM.targetLinkUri]: target,
      [CLAIM.roles]: roles,
      [CLAIM.context]: { id: "shared-context", title: "Volume Visualization" },
      [CLAIM.resourceLink]: { id: "shared-link", title: "Quiz" },
      [CLAIM.custom]: { volumevisual_quiz: "volumevisual-paper" },
    }),
  });
  expect(out.res.status, out.html.slice(0, 400)).toBe(303);
  const cookie = browser.cookies.get("vv_session");
  if (!cookie) throw new Error("no session cookie after the launch");
  return `vv_session=${cookie}`;
}

async function whoIs(cookie: string) {
  const res = await server.fetch("/api/session", { headers: { cookie } });
  return (await res.json()) as { user: { id: string }; course: { id: string }; role: string };
}

describe("identities keyed by registration", () => {
  it("a second registration of the same issuer gets neither the real instructor's user nor their course", async () => {
    const teacher = await whoIs(await launchAs(real.lms, real.clientId, "teacher-1", [ROLE.instructor]));
    expect(teacher.role).toBe("instructor");
    const impersonator = await whoIs(await launchAs(impostor, IMPOSTOR_CLIENT, "teacher-1", [ROLE.instructor]));
    expect(impersonator.user.id).not.toBe(teacher.user.id);
    expect(impersonator.course.id).not.toBe(teacher.course.id);
    const placements = await server.fetch("/api/placements", {
      headers: { cookie: await launchAs(impostor, IMPOSTOR_CLIENT, "teacher-1", [ROLE.instructor]) },
    });
    const realPlacements = await server.ctx.db().resourceLink.findMany({ where: { courseId: teacher.course.id } });
    const seen = ((await placements.json()) as { placements: { id: string }[] }).placements.map((p) => p.id);
    for (const p of realPlacements) expect(seen).not.toContain(p.id);
    // The real registration's next launch is still the same person in the same course.
    const again = await whoIs(await launchAs(real.lms, real.clientId, "teacher-1", [ROLE.instructor]));
    expect(again).toMatchObject({ user: { id: teacher.user.id }, course: { id: teacher.course.id } });
  });

  it("dynamic registration refuses an issuer + client id pair that exists, and keeps the registered keys", async () => {
    const input = {
      issuer: "https://lms.pair.example",
      clientId: "pair-1",
      authUrl: "https://lms.pair.example/auth",
      tokenUrl: "https://lms.pair.example/token",
      jwksUrl: "https://lms.pair.example/jwks",
      source: "dynamic" as const,
    };
    await savePlatform(server.ctx.db(), input);
    await expect(savePlatform(server.ctx.db(), { ...input, jwksUrl: "https://attacker.example/jwks" })).rejects.toThrow(
      PlatformError,
    );
    const stored = await server.ctx.db().ltiPlatform.findUniqueOrThrow({
      where: { issuer_clientId: { issuer: input.issuer, clientId: input.clientId } },
    });
    expect(stored.jwksUrl).toBe("https://lms.pair.example/jwks");
  });
});
