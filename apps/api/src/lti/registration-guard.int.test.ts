// Dynamic registration fetches URLs that whoever opens /lti/register names, so it must not be a way into this
// machine's network: without the development allowance a loopback configuration URL is refused before anything is
// sent to it, and in production registration takes an invite and https. The allowance the other LTI tests use to
// register the test LMS (on loopback) is LTI_ALLOW_PRIVATE_URLS=on, set by testing/test-server.ts.
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { createAdminToken } from "./admin-auth.ts";

let intranet: Server;
let intranetUrl: string;
const hits: string[] = [];
const servers: TestServer[] = [];

beforeAll(async () => {
  intranet = createServer((req, res) => {
    hits.push(req.url ?? "");
    res.setHeader("content-type", "application/json");
    res.end("{}");
  });
  await new Promise<void>((r) => intranet.listen(0, "127.0.0.1", r));
  intranetUrl = `http://127.0.0.1:${(intranet.address() as AddressInfo).port}`;
});
afterAll(async () => {
  for (const s of servers) await s.close();
  await new Promise((r) => intranet.close(r));
});

async function server(env: Record<string, string>): Promise<TestServer> {
  const s = await startTestServer({ DATABASE_URL: inject("databaseUrl"), LTI_ALLOW_PRIVATE_URLS: "off", ...env });
  servers.push(s);
  return s;
}

const registerPage = (s: TestServer, configUrl: string, extra: Record<string, string> = {}) =>
  s.fetch(`/lti/register?${new URLSearchParams({ openid_configuration: configUrl, ...extra }).toString()}`);

describe("dynamic registration's fetches", () => {
  it("never reach loopback or private addresses without the development allowance", async () => {
    const s = await server({});
    for (const url of [
      `${intranetUrl}/.well-known/openid-configuration`,
      `http://localhost:${new URL(intranetUrl).port}/admin`,
      "http://169.254.169.254/latest/meta-data/",
      "http://[::1]:22/",
    ]) {
      const res = await registerPage(s, url);
      expect(res.status, url).toBe(502);
      expect(await res.text()).toMatch(/loopback, link-local or private address|this machine/);
    }
    expect(hits).toEqual([]);
  });

  it("in production take an invite, then https only", async () => {
    const s = await server({
      NODE_ENV: "production",
      PUBLIC_URL: "https://vv.example.edu",
      DATASETS_PREBUILD: "off",
      GRADER_WORKERS: "0",
    });
    expect(s.ctx.config.ltiRegistration).toBe("invite");
    const uninvited = await registerPage(s, "https://lms.example.edu/openid-configuration");
    expect(uninvited.status).toBe(403);
    const { token } = await createAdminToken(s.ctx.db(), "registration");
    const plain = await registerPage(s, `${intranetUrl}/config`, { invite: token });
    expect(plain.status).toBe(502);
    expect(await plain.text()).toMatch(/only https URLs are accepted/);
    expect(hits).toEqual([]);
  });
});
