// Tampered launches: a good id_token with one claim changed (and signed again, so only that claim is wrong), a
// token changed after signing, other keys and algorithms, replays, wrong and foreign states, expired tokens and
// logins, and a platform's key rotation (an unknown kid makes the tool fetch the key set once more). Each is
// refused for its own reason, and a refused launch stores nothing.
import { createSign, generateKeyPairSync } from "node:crypto";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ROLE } from "@volumevisual/test-lms";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { CLAIM } from "./claims.ts";
import { forgetPlatformKeys } from "./platform-jwks.ts";
import {
  Browser,
  errorCodeOf,
  postLaunch,
  registeredLms,
  toolBaseOf,
  toolLogin,
  type Registered,
} from "./testing/harness.ts";

let server: TestServer;
let reg: Registered;
let base: string;
const RL = "tamper-link";

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  base = toolBaseOf(server);
  reg = await registeredLms(server);
});
afterAll(async () => {
  await reg?.lms.close();
  await server?.close();
});

function goodClaims(nonce: string, target: string): Record<string, unknown> {
  const now = Math.floor(Date.now() / 1000);
  return {
    iss: reg.lms.issuer,
    aud: reg.clientId,
    sub: "tamper-student",
    iat: now,
    exp: now + 300,
    nonce,
    name: "Tam Per",
    [CLAIM.version]: "1.3.0",
    [CLAIM.messageType]: "LtiResourceLinkRequest",
    [CLAIM.deploymentId]: reg.deploymentId,
    [CLAIM.targetLinkUri]: target,
    [CLAIM.roles]: [ROLE.learner],
    [CLAIM.context]: { id: "tamper-course", title: "Tampering 101" },
    [CLAIM.resourceLink]: { id: RL, title: "A quiz" },
    [CLAIM.custom]: { volumevisual_quiz: "volumevisual-paper" },
  };
}

async function login(browser = new Browser()) {
  const target = `${base}/lti/launch?quiz=volumevisual-paper`;
  const l = await toolLogin(browser, base, {
    iss: reg.lms.issuer,
    login_hint: "x",
    target_link_uri: target,
    client_id: reg.clientId,
  });
  return { browser, target, ...l };
}

async function stored() {
  const db = server.ctx.db();
  return {
    users: await db.user.count({ where: { subject: "tamper-student" } }),
    courses: await db.course.count({ where: { contextId: "tamper-course" } }),
    links: await db.resourceLink.count({ where: { resourceLinkId: RL } }),
    sessions: await db.session.count(),
    used: await db.ltiLogin.count({ where: { usedAt: { not: null } } }),
  };
}

async function expectRefused(
  change: (claims: Record<string, unknown>) => void,
  code: string,
  sign?: (claims: Record<string, unknown>) => string,
) {
  const before = await stored();
  const l = await login();
  const claims = goodClaims(l.nonce, l.target);
  change(claims);
  const out = await postLaunch(l.browser, base, {
    id_token: sign ? sign(claims) : reg.lms.sign(claims),
    state: l.state,
  });
  expect(errorCodeOf(out.html), out.html.slice(0, 500)).toBe(code);
  expect(out.res.status).toBeGreaterThanOrEqual(400);
  expect(await stored()).toEqual(before);
}

type Change = (claims: Record<string, unknown>) => void;
const setFrom =
  (key: string, value: (claims: Record<string, unknown>) => unknown): Change =>
  (c) => {
    c[key] = value(c);
  };
const set = (key: string, value: unknown): Change => setFrom(key, () => value);
const del =
  (key: string): Change =>
  (c) => {
    delete c[key];
  };

const otherKey = () => generateKeyPairSync("rsa", { modulusLength: 2048 }).privateKey;
function signWith(claims: unknown, header: Record<string, unknown>, key = otherKey()): string {
  const b64 = (v: unknown) => Buffer.from(JSON.stringify(v)).toString("base64url");
  const input = `${b64(header)}.${b64(claims)}`;
  return `${input}.${createSign("RSA-SHA256").update(input).sign(key).toString("base64url")}`;
}

describe("launch validation", () => {
  it("accepts the untampered launch (the baseline the rest change one thing of)", async () => {
    const l = await login();
    const out = await postLaunch(l.browser, base, {
      id_token: reg.lms.sign(goodClaims(l.nonce, l.target)),
      state: l.state,
    });
    expect(out.res.status, out.html.slice(0, 500)).toBe(303);
    expect(out.location).toMatch(/^\/quiz\/[0-9a-f-]{36}$/);
    await server.ctx.db().resourceLink.deleteMany({ where: { resourceLinkId: RL } });
  });

  it.each<[string, Change, string]>([
    ["iss", set("iss", "https://evil.example"), "wrong_issuer"],
    ["aud", set("aud", "someone-else"), "wrong_audience"],
    ["aud with several values and no azp", setFrom("aud", (c) => [c["aud"], "other"]), "wrong_azp"],
    ["azp", set("azp", "other"), "wrong_azp"],
    ["exp in the past", set("exp", Math.floor(Date.now() / 1000) - 120), "expired"],
    ["iat long ago", set("iat", Math.floor(Date.now() / 1000) - 3600), "expired"],
    ["iat in the future", set("iat", Math.floor(Date.now() / 1000) + 600), "issued_in_future"],
    ["nonce", set("nonce", "not-the-login-nonce"), "wrong_nonce"],
    ["nonce missing", del("nonce"), "missing_nonce"],
    ["deployment_id unknown", set(CLAIM.deploymentId, "elsewhere"), "unknown_deployment"],
    ["version", set(CLAIM.version, "1.1"), "wrong_version"],
    ["message_type", set(CLAIM.messageType, "LtiSubmissionReviewRequest"), "unknown_message_type"],
    ["roles not a list", set(CLAIM.roles, ROLE.learner), "invalid_claims"],
    ["roles missing", del(CLAIM.roles), "missing_roles"],
    ["resource link id", set(CLAIM.resourceLink, { title: "no id" }), "missing_resource_link"],
    ["sub", del("sub"), "missing_sub"],
    [
      "target_link_uri",
      setFrom(CLAIM.targetLinkUri, (c) => `${String(c[CLAIM.targetLinkUri])}&other=1`),
      "target_link_uri_mismatch",
    ],
    ["context", del(CLAIM.context), "missing_context"],
    ["the quiz the link names", set(CLAIM.custom, { volumevisual_quiz: "no-such-quiz" }), "unknown_content"],
  ])("refuses a tampered %s", async (_what, change, code) => {
    await expectRefused(change, code);
  });

  it("refuses a token changed after it was signed", async () => {
    await expectRefused(
      () => undefined,
      "bad_signature",
      (claims) => {
        const [h, , s] = reg.lms.sign(claims).split(".");
        const forged = Buffer.from(JSON.stringify({ ...claims, [CLAIM.roles]: [ROLE.instructor] })).toString(
          "base64url",
        );
        return `${h}.${forged}.${s}`;
      },
    );
  });

  it("refuses a token signed by another key under the platform's kid, or with another algorithm", async () => {
    const kid = reg.lms.currentKey().kid;
    await expectRefused(
      () => undefined,
      "bad_signature",
      (c) => signWith(c, { alg: "RS256", kid }),
    );
    await expectRefused(
      () => undefined,
      "unsupported_alg",
      (c) => signWith(c, { alg: "HS256", kid }),
    );
    await expectRefused(
      () => undefined,
      "unsupported_alg",
      (c) => {
        const b64 = (v: unknown) => Buffer.from(JSON.stringify(v)).toString("base64url");
        return `${b64({ alg: "none", kid })}.${b64(c)}.`;
      },
    );
    await expectRefused(
      () => undefined,
      "missing_kid",
      (c) => reg.lms.sign(c, { alg: "RS256", typ: "JWT" }),
    );
    await expectRefused(
      () => undefined,
      "not_a_jwt",
      () => "not.a.jwt",
    );
  });

  it("refuses a replayed id_token, a wrong state, a state from another browser and an expired login", async () => {
    const l = await login();
    const token = reg.lms.sign(goodClaims(l.nonce, l.target));
    expect((await postLaunch(l.browser, base, { id_token: token, state: l.state })).res.status).toBe(303);
    const before = await stored();
    const replay = await postLaunch(l.browser, base, { id_token: token, state: l.state });
    expect(errorCodeOf(replay.html)).toBe("replayed");
    // The same token with a fresh login of the same browser: its nonce belongs to the old login.
    const again = await login(l.browser);
    expect(errorCodeOf((await postLaunch(l.browser, base, { id_token: token, state: again.state })).html)).toBe(
      "wrong_nonce",
    );
    expect(errorCodeOf((await postLaunch(l.browser, base, { id_token: token, state: "made-up" })).html)).toBe(
      "unknown_state",
    );
    expect(errorCodeOf((await postLaunch(l.browser, base, { id_token: token })).html)).toBe("missing_state");

    const other = await login(new Browser());
    const stolen = reg.lms.sign(goodClaims(other.nonce, other.target));
    const elsewhere = await postLaunch(new Browser(), base, { id_token: stolen, state: other.state });
    expect(errorCodeOf(elsewhere.html)).toBe("state_not_bound");
    expect(elsewhere.html).toContain("Open VolumeVisual in a new window");

    const late = await login();
    await server.ctx
      .db()
      .ltiLogin.update({ where: { state: late.state }, data: { expiresAt: new Date(Date.now() - 1000) } });
    const expired = await postLaunch(late.browser, base, {
      id_token: reg.lms.sign(goodClaims(late.nonce, late.target)),
      state: late.state,
    });
    expect(errorCodeOf(expired.html)).toBe("unknown_state");
    expect(await stored()).toEqual(before);
    await server.ctx.db().resourceLink.deleteMany({ where: { resourceLinkId: RL } });
  });

  it("fetches the platform's keys once more for an unknown kid: a rotated key works, an unpublished one does not", async () => {
    const first = await login();
    await postLaunch(first.browser, base, {
      id_token: reg.lms.sign(goodClaims(first.nonce, first.target)),
      state: first.state,
    });
    const fetched = reg.lms.model.jwksRequests;
    reg.lms.rotateKey();
    const l = await login();
    const out = await postLaunch(l.browser, base, {
      id_token: reg.lms.sign(goodClaims(l.nonce, l.target)),
      state: l.state,
    });
    expect(out.res.status, out.html.slice(0, 400)).toBe(303);
    expect(reg.lms.model.jwksRequests).toBe(fetched + 1);
    // A cold cache: the first unknown kid loads the set and fetches it once more; the next one, seconds later,
    // does not make the tool fetch again (refetches are spaced, so random kids cannot flood the LMS).
    forgetPlatformKeys(reg.lms.urls.jwks);
    const cold = reg.lms.model.jwksRequests;
    await expectRefused(
      () => undefined,
      "unknown_kid",
      (c) => signWith(c, { alg: "RS256", kid: "never-published" }),
    );
    expect(reg.lms.model.jwksRequests).toBe(cold + 2);
    await expectRefused(
      () => undefined,
      "unknown_kid",
      (c) => signWith(c, { alg: "RS256", kid: "also-unknown" }),
    );
    expect(reg.lms.model.jwksRequests).toBe(cold + 2);
    await server.ctx.db().resourceLink.deleteMany({ where: { resourceLinkId: RL } });
  });

  it("refuses logins from unknown platforms and deployments before going to the LMS", async () => {
    const browser = new Browser();
    const unknown = await browser.fetch(
      `${base}/lti/login?iss=https://stranger.example&login_hint=x&target_link_uri=${base}/lti/launch`,
    );
    expect(unknown.status).toBe(403);
    expect(errorCodeOf(await unknown.text())).toBe("unknown_platform");
    const dep = await browser.fetch(
      `${base}/lti/login?iss=${encodeURIComponent(reg.lms.issuer)}&login_hint=x&target_link_uri=${base}/lti/launch&lti_deployment_id=nope`,
    );
    expect(errorCodeOf(await dep.text())).toBe("unknown_deployment");
    const bad = await browser.fetch(`${base}/lti/login?iss=${encodeURIComponent(reg.lms.issuer)}`);
    expect(errorCodeOf(await bad.text())).toBe("invalid_login");
  });
});
