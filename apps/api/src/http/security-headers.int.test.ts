// Response headers that keep a page of another site from running code in ours, framing it or sniffing our replies:
// the web app's Content-Security-Policy (its own scripts, styles and workers only, and frames by the registered
// LMSs), the server-written pages' (the inline script and style only with the response's nonce), nosniff
// everywhere, and framing as each page needs it: relays anywhere (the first launch from a new LMS host starts
// there), pickers and the web app by registered LMSs and the hosts their own signed launches named, the admin pages
// nowhere. The web app must be built (`npm run build`, which `npm test` runs first).
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ROLE } from "@volumevisual/test-lms";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { CLAIM } from "../lti/claims.ts";
import { forgetFrameAncestors } from "../lti/frame-ancestors.ts";
import { Browser, postLaunch, registeredLms, toolBaseOf, toolLogin, type Registered } from "../lti/testing/harness.ts";

let server: TestServer;
let reg: Registered;
beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  reg = await registeredLms(server);
});
afterAll(async () => {
  await reg?.lms.close();
  await server?.close();
});

/** The directives of a Content-Security-Policy header, by name. */
function csp(res: Response): Map<string, string[]> {
  const header = res.headers.get("content-security-policy");
  expect(header, `no CSP on ${res.url}`).toBeTruthy();
  return new Map(
    header!
      .split(";")
      .map((d) => d.trim().split(/\s+/))
      .filter((d) => d[0])
      .map(([name, ...values]) => [name!, values]),
  );
}

const lmsOrigin = () => new URL(reg.lms.url).origin;

describe("the web app", () => {
  it("runs only its own scripts, styles and workers, and only registered LMSs may frame it", async () => {
    const res = await server.fetch("/quiz/anything", { headers: { accept: "text/html" } });
    expect(res.status).toBe(200);
    expect(res.headers.get("x-content-type-options")).toBe("nosniff");
    const p = csp(res);
    expect(p.get("script-src")).toEqual(["'self'", "'wasm-unsafe-eval'"]);
    expect(p.get("style-src")).toEqual(["'self'"]);
    expect(p.get("worker-src")).toEqual(["'self'"]);
    expect(p.get("object-src")).toEqual(["'none'"]);
    expect(p.get("base-uri")).toEqual(["'none'"]);
    expect(p.get("frame-ancestors")).toEqual(expect.arrayContaining(["'self'", lmsOrigin()]));
    expect(p.get("frame-ancestors")).not.toContain("*");
    for (const values of p.values()) {
      expect(values).not.toContain("'unsafe-inline'");
      expect(values).not.toContain("'unsafe-eval'");
    }
    // What the policy allows is what the build uses: no inline script or style in the page.
    const html = await res.text();
    for (const tag of html.match(/<script\b[^>]*>/g) ?? []) expect(tag).toMatch(/\bsrc=/);
    expect(html).not.toMatch(/<style\b|\sstyle=/);
    // The file itself never goes out without the policy.
    const direct = await server.fetch("/index.html", { redirect: "manual" });
    expect(direct.status).toBe(301);
  });

  it("may be framed by an LMS host that the registration's own signed launches name", async () => {
    const school = "https://canvas.school.example";
    const before = csp(await server.fetch("/", { headers: { accept: "text/html" } }));
    expect(before.get("frame-ancestors")).not.toContain(school);
    const browser = new Browser();
    const base = toolBaseOf(server);
    const target = `${base}/lti/launch?quiz=volumevisual-paper`;
    const { state, nonce } = await toolLogin(browser, base, {
      iss: reg.lms.issuer,
      login_hint: "framed",
      target_link_uri: target,
      client_id: reg.clientId,
    });
    const now = Math.floor(Date.now() / 1000);
    const out = await postLaunch(browser, base, {
      state,
      id_token: reg.lms.sign({
        iss: reg.lms.issuer,
        aud: reg.clientId,
        sub: "framed-student",
        iat: now,
        exp: now + 300,
        nonce,
        [CLAIM.version]: "1.3.0",
        [CLAIM.messageType]: "LtiResourceLinkRequest",
        [CLAIM.deploymentId]: reg.deploymentId,
        [CLAIM.targetLinkUri]: target,
        [CLAIM.roles]: [ROLE.learner],
        [CLAIM.context]: { id: "framed-course" },
        [CLAIM.resourceLink]: { id: "framed-link" },
        [CLAIM.custom]: { volumevisual_quiz: "volumevisual-paper" },
        [CLAIM.launchPresentation]: {
          return_url: `${school}/courses/1/external_content/success/external_tool_redirect`,
        },
      }),
    });
    expect(out.res.status).toBe(303);
    forgetFrameAncestors(server.ctx.db());
    const after = csp(await server.fetch("/", { headers: { accept: "text/html" } }));
    expect(after.get("frame-ancestors")).toContain(school);
  });
});

describe("the server-written pages", () => {
  it("allow their inline script and style by the response's nonce only", async () => {
    const res = await server.fetch("/lti/moodle");
    const p = csp(res);
    const nonce = /<script nonce="([^"]+)"/.exec(await res.text())?.[1];
    expect(nonce).toBeTruthy();
    expect(p.get("script-src")).toEqual([`'nonce-${nonce}'`]);
    expect(p.get("style-src")).toEqual([`'nonce-${nonce}'`]);
    expect(res.headers.get("x-content-type-options")).toBe("nosniff");
  });

  it("may be framed as each needs: launch relays anywhere, pickers by LMSs, the admin pages nowhere", async () => {
    const relay = await server.fetch(
      `/lti/login?${new URLSearchParams({ iss: "https://unknown.example", login_hint: "x", target_link_uri: "x" }).toString()}`,
    );
    expect(csp(relay).get("frame-ancestors")).toEqual(["*"]);
    const picker = await server.fetch("/lti/deep-link?t=not-a-token");
    expect(csp(picker).get("frame-ancestors")).toEqual(expect.arrayContaining(["'self'", lmsOrigin()]));
    expect(csp(picker).get("frame-ancestors")).not.toContain("*");
    const admin = await server.fetch("/lti/admin");
    expect(csp(admin).get("frame-ancestors")).toEqual(["'none'"]);
    const register = await server.fetch(
      `/lti/register?openid_configuration=${encodeURIComponent(reg.lms.urls.openidConfiguration)}`,
    );
    expect(csp(register).get("frame-ancestors")).toEqual(["'self'", lmsOrigin()]);
  });
});

describe("API replies", () => {
  it("are never sniffed, run nothing and are framed by nobody", async () => {
    const res = await server.fetch("/api/session");
    expect(res.headers.get("x-content-type-options")).toBe("nosniff");
    expect(csp(res).get("default-src")).toEqual(["'none'"]);
    expect(csp(res).get("frame-ancestors")).toEqual(["'none'"]);
  });
});
