// /api/openapi.json documents every declared route with its parameters, request body and responses, and every
// reference in it resolves.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { declaredRoutes } from "../http/api-route.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

type Json = Record<string, unknown>;
let server: TestServer;
let doc: Json;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  const res = await server.fetch("/api/openapi.json");
  expect(res.status).toBe(200);
  doc = (await res.json()) as Json;
});
afterAll(async () => {
  await server?.close();
});

function refs(value: unknown, out: string[] = []): string[] {
  if (Array.isArray(value)) value.forEach((v) => refs(v, out));
  else if (value && typeof value === "object")
    for (const [k, v] of Object.entries(value)) {
      if (k === "$ref" && typeof v === "string") out.push(v);
      else refs(v, out);
    }
  return out;
}

describe("GET /api/openapi.json", () => {
  it("is an OpenAPI 3.1 document whose references all resolve", () => {
    expect(doc["openapi"]).toBe("3.1.0");
    const schemas = (doc["components"] as Json)["schemas"] as Json;
    for (const ref of refs(doc)) {
      expect(ref).toMatch(/^#\/components\/schemas\//);
      expect(schemas[ref.slice("#/components/schemas/".length)], ref).toBeDefined();
    }
    expect(Object.keys(schemas)).toEqual(
      expect.arrayContaining(["AttemptView", "SavedAnswer", "StaffAttemptView", "Error"]),
    );
  });

  it("covers every route with its path parameters, body, responses and errors", () => {
    const paths = doc["paths"] as Record<string, Record<string, Json>>;
    const routes = declaredRoutes(server.ctx);
    expect(routes.length).toBeGreaterThan(20);
    for (const route of routes) {
      const path = `/api${route.path.replace(/:([A-Za-z0-9_]+)/g, "{$1}")}`;
      const op = paths[path]?.[route.method];
      expect(op, `${route.method} ${path}`).toBeDefined();
      if (!op) continue;
      const params = (op["parameters"] as { name: string; in: string }[])
        .filter((p) => p.in === "path")
        .map((p) => p.name);
      expect(params.sort()).toEqual([...path.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort());
      expect(Boolean(op["requestBody"])).toBe(Boolean(route.body));
      const responses = op["responses"] as Json;
      for (const status of Object.keys(route.responses)) expect(responses[status]).toBeDefined();
      if (route.access !== "public") expect(responses).toHaveProperty("401");
      expect(op["description"]).toMatch(/Who may call: /);
    }
  });

  it("documents the data set, render and image routes, a binary body by its media type", () => {
    const paths = doc["paths"] as Record<string, Record<string, Json>>;
    const content = (path: string, method = "get") =>
      Object.keys(((paths[path]?.[method]?.["responses"] as Json)["200"] as Json)["content"] ?? {});
    expect(content("/api/datasets")).toEqual(["application/json"]);
    expect(content("/api/datasets/{id}/variables/{variable}/volume")).toEqual(["application/octet-stream"]);
    expect(content("/api/datasets/{id}/variables/{variable}/meshes/{index}")).toEqual([
      "application/vnd.volumevisual.mesh",
    ]);
    expect(content("/api/render", "post")).toEqual(["image/png"]);
    expect(content("/api/render")).toEqual(["image/png"]);
    expect(content("/api/attempts/{attemptId}/questions/{questionId}/reference.png")).toEqual(["image/png"]);
    expect(content("/api/attempts/{attemptId}/questions/{questionId}/figures/{figureId}.png")).toEqual(["image/png"]);
    expect(content("/api/attempts/{attemptId}/questions/{questionId}/images/{name}.png")).toEqual(["image/png"]);
    // A JSON file the build wrote is streamed, and documented by its shared schema.
    const stats = paths["/api/datasets/{id}/variables/{variable}/stats.json"]?.["get"]?.["responses"] as Json;
    expect(stats["200"]).toMatchObject({
      content: { "application/json": { schema: { $ref: "#/components/schemas/DatasetStats" } } },
    });
    expect(stats).toHaveProperty("304");
    expect(stats).toHaveProperty("503");
  });

  it("describes the save request so that a client can be generated from it", () => {
    const put = (doc["paths"] as Record<string, Record<string, Json>>)[
      "/api/attempts/{attemptId}/answers/{questionId}"
    ]?.["put"];
    const body = ((put?.["requestBody"] as Json)["content"] as Json)["application/json"] as { schema: Json };
    expect(body.schema["required"]).toEqual(["version", "value"]);
    expect(JSON.stringify(body.schema)).toContain('"parameter-task"');
  });
});
