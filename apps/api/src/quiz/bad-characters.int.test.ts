// Characters Postgres cannot store (a NUL, an unpaired surrogate) in what people type or what an LMS sends: a text
// answer, a name at the development sign-in, an accommodation note, a launch's name claim. Each is a 400 that says
// what is wrong, never a server error; and a name of 150,000 characters from an LMS is cut to the sign-in's 80.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ROLE } from "@volumevisual/test-lms";
import { CLAIM } from "../lti/claims.ts";
import {
  Browser,
  errorCodeOf,
  postLaunch,
  registeredLms,
  toolBaseOf,
  toolLogin,
  type Registered,
} from "../lti/testing/harness.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;
let reg: Registered;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "bad-characters");
  reg = await registeredLms(server);
});
afterAll(async () => {
  await reg?.lms.close();
  await server?.close();
});

const BAD = [
  ["a NUL", "before\u0000after"],
  ["a lone surrogate", "half a smiley: \ud83d"],
] as const;

describe("characters that cannot be stored", () => {
  it.each(BAD)("in a text answer (%s): 400 with a message", async (_what, text) => {
    const student = await course.member(`Student ${_what}`, "student");
    const start = await student.call<{ attempt: { id: string } }>(
      "POST",
      `/api/placements/${course.placementId}/attempts`,
    );
    const res = await student.call<{ error: { code: string; message: string } }>(
      "PUT",
      `/api/attempts/${start.body.attempt.id}/answers/q1`,
      { version: 1, value: { kind: "text", text } },
    );
    expect(res.status).toBe(400);
    expect(res.body.error.message).toMatch(/body\.value\.text: contains a character that cannot be stored/);
    const fine = await student.call("PUT", `/api/attempts/${start.body.attempt.id}/answers/q1`, {
      version: 2,
      value: { kind: "text", text: "fine 😀" },
    });
    expect(fine.status).toBe(200);
  });

  it.each(BAD)("in a name at the development sign-in (%s): 400", async (_what, text) => {
    const res = await server.fetch("/api/dev/sign-in", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify({ name: `Ada ${text}`, role: "student" }),
    });
    expect(res.status).toBe(400);
    expect(((await res.json()) as { error: { message: string } }).error.message).toMatch(/cannot be stored/);
  });

  it.each(BAD)("in an accommodation note (%s): 400", async (_what, text) => {
    const student = await course.member(`Accommodated ${_what}`, "student");
    const res = await course.instructor.call(
      "PUT",
      `/api/placements/${course.placementId}/accommodations/${student.userId}`,
      { extraTimeMinutes: 5, note: text },
    );
    expect(res.status).toBe(400);
  });
});

describe("names in a launch", () => {
  async function launch(name: string, sub: string) {
    const browser = new Browser();
    const base = toolBaseOf(server);
    const target = `${base}/lti/launch?quiz=volumevisual-paper`;
    const { state, nonce } = await toolLogin(browser, base, {
      iss: reg.lms.issuer,
      login_hint: sub,
      target_link_uri: target,
      client_id: reg.clientId,
    });
    const now = Math.floor(Date.now() / 1000);
    return postLaunch(browser, base, {
      state,
      id_token: reg.lms.sign({
        iss: reg.lms.issuer,
        aud: reg.clientId,
        sub,
        iat: now,
        exp: now + 300,
        nonce,
        name,
        [CLAIM.version]: "1.3.0",
        [CLAIM.messageType]: "LtiResourceLinkRequest",
        [CLAIM.deploymentId]: reg.deploymentId,
        [CLAIM.targetLinkUri]: target,
        [CLAIM.roles]: [ROLE.learner],
        [CLAIM.context]: { id: "names-course", title: "Names" },
        [CLAIM.resourceLink]: { id: "names-link", title: "Quiz" },
        [CLAIM.custom]: { volumevisual_quiz: "volumevisual-paper" },
      }),
    });
  }

  it.each(BAD)("refuses %s in the name claim with a page that says so", async (_what, text) => {
    const out = await launch(`Stan ${text}`, `bad-name-${_what}`);
    expect(out.res.status).toBe(400);
    expect(errorCodeOf(out.html)).toBe("invalid_claims");
    expect(out.html).toMatch(/name claim contains a character VolumeVisual cannot store/);
    expect(await server.ctx.db().user.count({ where: { subject: `bad-name-${_what}` } })).toBe(0);
  });

  it("cuts a 150,000-character name to the 80 the development sign-in allows", async () => {
    const out = await launch("N".repeat(150_000), "long-name");
    expect(out.res.status).toBe(303);
    const user = await server.ctx.db().user.findFirstOrThrow({ where: { subject: "long-name" } });
    expect(user.displayName).toBe("N".repeat(80));
  });
});
