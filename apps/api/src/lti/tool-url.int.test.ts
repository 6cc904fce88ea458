// The URLs the tool gives an LMS (Canvas's developer key JSON, Moodle's values, dynamic registration) come from
// PUBLIC_URL, which production requires: a request's Host header cannot make the tool hand out login and launch URLs
// on someone else's host. Without PUBLIC_URL (development, tests) they follow the request, as before.
import { afterAll, describe, expect, inject, it } from "vitest";
import { ConfigError } from "../config.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

const servers: TestServer[] = [];
afterAll(async () => {
  for (const s of servers) await s.close();
});

const production = {
  NODE_ENV: "production",
  DATASETS_PREBUILD: "off",
  GRADER_WORKERS: "0",
  LTI_ALLOW_PRIVATE_URLS: "off",
};

describe("the tool's own URLs", () => {
  it("cannot be served in production without PUBLIC_URL", async () => {
    await expect(startTestServer({ DATABASE_URL: inject("databaseUrl"), ...production })).rejects.toThrow(ConfigError);
  });

  it("come from PUBLIC_URL whatever Host the request names", async () => {
    const s = await startTestServer({
      DATABASE_URL: inject("databaseUrl"),
      ...production,
      PUBLIC_URL: "https://vv.example.edu",
    });
    servers.push(s);
    const { request } = await import("node:http");
    const body = await new Promise<string>((resolve, reject) => {
      const req = request(
        new URL("/lti/canvas.json", s.url),
        { headers: { host: "evil.example", "x-forwarded-host": "evil.example" } },
        (res) => {
          let text = "";
          res.on("data", (d: Buffer) => (text += d.toString()));
          res.on("end", () => resolve(text));
        },
      );
      req.on("error", reject);
      req.end();
    });
    const json = JSON.parse(body) as { oidc_initiation_url: string; target_link_uri: string; public_jwk_url: string };
    expect(json.oidc_initiation_url).toBe("https://vv.example.edu/lti/login");
    expect(json.target_link_uri).toBe("https://vv.example.edu/lti/launch");
    expect(json.public_jwk_url).toBe("https://vv.example.edu/lti/jwks");
    expect(body).not.toContain("evil.example");
  });
});
