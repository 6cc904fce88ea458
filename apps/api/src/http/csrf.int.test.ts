// Cross-site request forgery (http/api-route.ts): a write from another site that the session cookie signs in is
// refused, whatever Authorization header rides along (browsers attach Basic and NTLM credentials by themselves);
// only a request signed in by a bearer token alone, which no other site's page can read or send, skips the check.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;
beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "csrf");
});
afterAll(async () => {
  await server?.close();
});

const token = () => (course.instructor.cookie ?? "").replace(/^vv_session=/, "");

function putSettings(headers: Record<string, string>) {
  return server.fetch(`/api/placements/${course.placementId}/settings`, {
    method: "PUT",
    headers: { "content-type": "application/json", origin: "https://evil.example", ...headers },
    body: JSON.stringify({ attemptsAllowed: 5 }),
  });
}

describe("cross-site writes", () => {
  it("are refused with the session cookie even when an Authorization header that is not ours comes along", async () => {
    const cookie = course.instructor.cookie ?? "";
    expect((await putSettings({ cookie })).status).toBe(403);
    expect((await putSettings({ cookie, authorization: "Basic dXNlcjpwYXNz" })).status).toBe(403);
    expect(
      (await putSettings({ cookie, authorization: "NTLM TlRMTVNTUAABAAAAB4IIAAAAAAAAAAAAAAAAAAAAAAA=" })).status,
    ).toBe(403);
    expect((await putSettings({ cookie, authorization: "Bearer not-a-session" })).status).toBe(403);
    expect(
      (await putSettings({ cookie, authorization: `Bearer ${token()}`, "sec-fetch-site": "cross-site" })).status,
    ).toBe(403);
  });

  it("are allowed when a bearer token alone signs the request in (the web app inside an LMS iframe)", async () => {
    const res = await putSettings({ authorization: `Bearer ${token()}`, "sec-fetch-site": "cross-site" });
    expect(res.status).toBe(200);
  });
});
