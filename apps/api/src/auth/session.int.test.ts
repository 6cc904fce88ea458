// Sessions as LTI will use them: createSession for concurrent first launches, the cookie's attributes over HTTP
// and HTTPS, the Bearer alternative, expiry and sign-out; the development sign-in is off when configured so.
import { randomUUID } from "node:crypto";
import type { SessionInfo } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { devSignIn } from "../testing/clients.ts";
import { TEST_REGISTRATION } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { createSession, hashToken } from "./session.ts";

let server: TestServer;
beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
});
afterAll(async () => {
  await server?.close();
});

const registration = TEST_REGISTRATION;
const course = () => ({
  deploymentId: "d1",
  contextId: `ctx-${randomUUID()}`,
  title: "Launch day",
});

describe("createSession", () => {
  it("survives a whole class launching at once into a course nobody has opened yet", async () => {
    const c = course();
    const sessions = await Promise.all(
      Array.from({ length: 12 }, (_, i) =>
        createSession(server.ctx.db(), {
          registration,
          user: { subject: `s-${i % 6}-${c.contextId}`, displayName: `Student ${i % 6}` },
          course: c,
          role: "student",
        }),
      ),
    );
    expect(new Set(sessions.map((s) => s.courseId)).size).toBe(1);
    expect(new Set(sessions.map((s) => s.userId)).size).toBe(6);
    const stored = await server.ctx.db().session.findUniqueOrThrow({ where: { id: sessions[0]!.sessionId } });
    expect(stored.tokenHash).toBe(hashToken(sessions[0]!.token));
    expect(stored.tokenHash).not.toContain(sessions[0]!.token);
  });

  it("updates the role and name to what the latest launch says", async () => {
    const c = course();
    const user = { subject: `u-${c.contextId}`, displayName: "Old Name" };
    await createSession(server.ctx.db(), { registration, user, course: c, role: "student" });
    const s = await createSession(server.ctx.db(), {
      registration,
      user: { ...user, displayName: "New Name" },
      course: c,
      role: "ta",
    });
    const res = await server.fetch("/api/session", { headers: { authorization: `Bearer ${s.token}` } });
    expect(((await res.json()) as SessionInfo).user.displayName).toBe("New Name");
    const enrollment = await server.ctx.db().enrollment.findUniqueOrThrow({
      where: { userId_courseId: { userId: s.userId, courseId: s.courseId } },
    });
    expect(enrollment.role).toBe("ta");
  });
});

describe("a new launch with another role", () => {
  it("changes the role of the person's other sessions in that course at once, cached ones included", async () => {
    const c = course();
    const user = { subject: `demoted-${c.contextId}`, displayName: "Dee Moted" };
    const db = server.ctx.db();
    const placement = async (courseId: string) =>
      (
        await db.resourceLink.upsert({
          where: { courseId_resourceLinkId: { courseId, resourceLinkId: "quiz-1" } },
          create: { courseId, resourceLinkId: "quiz-1", kind: "quiz", quizId: "volumevisual-paper" },
          update: {},
        })
      ).id;
    const old = await createSession(db, { registration, user, course: c, role: "instructor" });
    const other = await createSession(db, { registration, user, course: course(), role: "instructor" });
    const id = await placement(old.courseId);
    const settings = (token: string, placementId = id) =>
      server.fetch(`/api/placements/${placementId}/settings`, {
        method: "PUT",
        headers: { authorization: `Bearer ${token}`, "content-type": "application/json" },
        body: JSON.stringify({}),
      });
    expect((await settings(old.token)).status).toBe(200); // and now the old session is in the cache
    await createSession(db, { registration, user, course: c, role: "student" });
    const res = await settings(old.token);
    expect(res.status).toBe(403);
    const me = await server.fetch("/api/session", { headers: { authorization: `Bearer ${old.token}` } });
    expect(((await me.json()) as SessionInfo).role).toBe("student");
    // Another course of the same person keeps the role its own launches gave.
    expect((await settings(other.token, await placement(other.courseId))).status).toBe(200);
  });
});

describe("the session cookie", () => {
  const signIn = (headers: Record<string, string> = {}) =>
    server.fetch("/api/dev/sign-in", {
      method: "POST",
      headers: { "content-type": "application/json", ...headers },
      body: JSON.stringify({ name: "Cookie Tester", role: "student" }),
    });

  it("is HttpOnly and SameSite=Lax over plain HTTP", async () => {
    const cookie = (await signIn()).headers.get("set-cookie") ?? "";
    expect(cookie).toMatch(/^vv_session=[A-Za-z0-9_-]{43}; /);
    expect(cookie).toMatch(/HttpOnly/);
    expect(cookie).toMatch(/SameSite=Lax/);
    expect(cookie).not.toMatch(/Secure/);
  });

  it("is SameSite=None; Secure (and partitioned) over HTTPS, as an LMS iframe needs", async () => {
    const cookie = (await signIn({ "x-forwarded-proto": "https" })).headers.get("set-cookie") ?? "";
    expect(cookie).toMatch(/HttpOnly/);
    expect(cookie).toMatch(/SameSite=None/);
    expect(cookie).toMatch(/Secure/);
    expect(cookie).toMatch(/Partitioned/);
  });

  it("ends with sign-out, and expired sessions are refused", async () => {
    const client = await devSignIn(server, "Leaving", "student");
    expect((await client.call("GET", "/api/session")).status).toBe(200);
    const out = await client.call("DELETE", "/api/session");
    expect(out.status).toBe(204);
    expect(out.headers.get("set-cookie")).toMatch(/vv_session=;/);
    expect((await client.call("GET", "/api/session")).status).toBe(401);

    const s = await createSession(server.ctx.db(), {
      registration,
      user: { subject: `expired-${randomUUID()}`, displayName: "Late" },
      course: course(),
      role: "student",
      ttlMs: -1000,
    });
    const res = await server.fetch("/api/session", { headers: { cookie: `vv_session=${s.token}` } });
    expect(res.status).toBe(401);
    expect(((await res.json()) as { error: { code: string } }).error.code).toBe("unauthenticated");
  });

  it("can be replaced by Authorization: Bearer (iframes without third-party cookies)", async () => {
    const s = await createSession(server.ctx.db(), {
      registration,
      user: { subject: `bearer-${randomUUID()}`, displayName: "Bea" },
      course: course(),
      role: "instructor",
    });
    const res = await server.fetch("/api/session", { headers: { authorization: `Bearer ${s.token}` } });
    expect(res.status).toBe(200);
    expect(((await res.json()) as SessionInfo).role).toBe("instructor");
  });
});

describe("the development sign-in", () => {
  it("signs in to the demo course, where the shipped quiz is placed", async () => {
    const ada = await devSignIn(server, "  Ada   Lovelace ", "student");
    const me = await ada.call<SessionInfo>("GET", "/api/session");
    const info = await ada.call<{ enabled: boolean; session: SessionInfo | null }>("GET", "/api/dev/sign-in");
    expect(info.body).toMatchObject({ enabled: true, session: { user: { id: ada.userId } } });
    expect(me.body).toMatchObject({
      user: { displayName: "Ada   Lovelace" },
      role: "student",
      course: { title: "Demo course: Volume Visualization" },
    });
    const again = await devSignIn(server, "ada lovelace", "student");
    expect(again.userId).toBe(ada.userId);
    const teacher = await devSignIn(server, "Ada Lovelace", "instructor");
    expect(teacher.userId).not.toBe(ada.userId);
    const list = await ada.call<{ placements: { quiz: { id: string } }[] }>("GET", "/api/placements");
    expect(list.body.placements.map((p) => p.quiz.id)).toContain("volumevisual-paper");
    const bad = await server.fetch("/api/dev/sign-in", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify({ name: " ", role: "admin" }),
    });
    expect(bad.status).toBe(400);
  });

  it("is off when configured off: it says so, and signing in answers 404", async () => {
    const off = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DEV_SIGNIN: "off" });
    try {
      const info = await off.fetch("/api/dev/sign-in");
      expect(info.status).toBe(200);
      expect(await info.json()).toEqual({ enabled: false, course: null, roles: [], session: null });
      const post = await off.fetch("/api/dev/sign-in", {
        method: "POST",
        headers: { "content-type": "application/json" },
        body: JSON.stringify({ name: "Eve", role: "instructor" }),
      });
      expect(post.status).toBe(404);
      expect(post.headers.get("set-cookie")).toBeNull();
    } finally {
      await off.close();
    }
  });
});
