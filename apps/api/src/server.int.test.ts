import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { startTestServer, type TestServer } from "./testing/test-server.ts";

describe("API on a real Postgres (DATABASE_URL)", () => {
  let server: TestServer;
  beforeAll(async () => {
    server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  });
  afterAll(async () => {
    await server?.close();
  });

  it("answers /healthz and /readyz once migrated", async () => {
    expect((await server.fetch("/healthz")).status).toBe(200);
    const ready = await server.fetch("/readyz");
    expect(ready.status).toBe(200);
    expect(await ready.json()).toEqual({ status: "ready" });
  });

  it("writes and reads back the LTI identity model through Prisma", async () => {
    const db = server.ctx.db();
    const subject = `sub-${Date.now()}-${Math.random()}`;
    const registration = { issuer: "https://lms.example.edu", clientId: "client-1" };
    const user = await db.user.create({ data: { ...registration, subject, displayName: "Ada" } });
    const course = await db.course.create({
      data: { ...registration, deploymentId: "dep-1", contextId: subject, title: "SciVis 101" },
    });
    await db.enrollment.create({ data: { userId: user.id, courseId: course.id, role: "ta" } });
    await db.resourceLink.create({
      data: { courseId: course.id, resourceLinkId: "rl-1", kind: "quiz", quizId: "volumevisual-paper" },
    });

    const found = await db.user.findUniqueOrThrow({
      where: { issuer_clientId_subject: { ...registration, subject } },
      include: { enrollments: { include: { course: { include: { resourceLinks: true } } } } },
    });
    expect(found.displayName).toBe("Ada");
    expect(found.enrollments).toHaveLength(1);
    expect(found.enrollments[0]?.role).toBe("ta");
    expect(found.enrollments[0]?.course.resourceLinks[0]?.quizId).toBe("volumevisual-paper");
    await expect(db.user.create({ data: { ...registration, subject, displayName: "twin" } })).rejects.toThrow();
    // The same `sub` through another registration of the issuer is another person.
    await db.user.create({ data: { ...registration, clientId: "client-2", subject, displayName: "namesake" } });
  });

  it("answers unknown API routes and bad JSON with the error shape, and no stack trace", async () => {
    const missing = await server.fetch("/api/no-such-thing");
    expect(missing.status).toBe(404);
    expect(await missing.json()).toEqual({ error: { code: "not_found", message: "No API route GET /no-such-thing." } });

    const bad = await server.fetch("/api/anything", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: "{oops",
    });
    expect(bad.status).toBe(400);
    const body = await bad.text();
    expect(JSON.parse(body)).toEqual({
      error: { code: "malformed_json", message: "The request body is not valid JSON." },
    });
    expect(body).not.toMatch(/at .*\.ts:\d+/);
  });

  it("tags every request log line with the request id it echoes back", async () => {
    const res = await server.fetch("/healthz", { headers: { "x-request-id": "lb-abc-123" } });
    expect(res.headers.get("x-request-id")).toBe("lb-abc-123");
    const generated = (await server.fetch("/healthz")).headers.get("x-request-id");
    expect(generated).toMatch(/^[0-9a-f-]{36}$/);
    const lines = server.logs.filter((l) => l["msg"] === "request");
    expect(lines.some((l) => l["reqId"] === "lb-abc-123" && l["path"] === "/healthz")).toBe(true);
    expect(lines.some((l) => l["reqId"] === generated)).toBe(true);
    expect(lines.every((l) => typeof l["reqId"] === "string")).toBe(true);
  });
});
