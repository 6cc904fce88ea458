// The request log never holds a secret that came in a URL: the administrator's one-time sign-in link, registration
// invites and the LMS's registration token, and the deep-linking and link set-up tokens. The line still says which
// path was asked for, and which parameters came.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
});
afterAll(async () => {
  await server?.close();
});

const SECRETS = {
  adminLink: "adminlink0secretA1b2C3d4E5f6G7h8I9j0K1l2M3n4O5p6Q7",
  invite: "invite0secretZ9y8X7w6V5u4T3s2R1q0P9o8N7m6L5k4J3i2",
  registrationToken: "regtoken0secretQwErTyUiOpAsDfGhJkL",
  deepLink: "eyJhbGciOiJSUzI1NiJ9.deeplink0secret.signature0secret",
  linkSetup: "eyJhbGciOiJSUzI1NiJ9.linksetup0secret.signature1secret",
};

async function requestLines(path: string): Promise<string[]> {
  await server.fetch(path, { redirect: "manual" });
  // The line is written when the response finishes, which may be just after the client has it.
  await new Promise((r) => setTimeout(r, 50));
  return server.logs.filter((l) => l["msg"] === "request").map((l) => String(l["path"]));
}

describe("the request log", () => {
  it("redacts the values of query parameters that carry tokens, and keeps the rest", async () => {
    const paths = [
      `/lti/admin/sign-in?token=${SECRETS.adminLink}`,
      `/lti/register?openid_configuration=${encodeURIComponent("http://127.0.0.1:9/conf")}&registration_token=${SECRETS.registrationToken}&invite=${SECRETS.invite}`,
      `/lti/deep-link?t=${encodeURIComponent(SECRETS.deepLink)}`,
      `/lti/link-setup?t=${encodeURIComponent(SECRETS.linkSetup)}`,
    ];
    for (const p of paths) await requestLines(p);
    const all = JSON.stringify(server.logs);
    for (const secret of Object.values(SECRETS)) {
      expect(all).not.toContain(secret);
      expect(all).not.toContain(encodeURIComponent(secret));
    }
    const lines = server.logs.filter((l) => l["msg"] === "request").map((l) => String(l["path"]));
    expect(lines).toContain("/lti/admin/sign-in?token=[redacted]");
    expect(lines).toContain(
      `/lti/register?openid_configuration=${encodeURIComponent("http://127.0.0.1:9/conf")}&registration_token=[redacted]&invite=[redacted]`,
    );
    expect(lines).toContain("/lti/deep-link?t=[redacted]");
    expect(lines).toContain("/lti/link-setup?t=[redacted]");
  });
});
