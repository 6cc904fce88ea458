// The OpenAPI 3.1 document of the API, generated from the route declarations (api-route.ts) and their zod schemas.
// zod's JSON Schema output is draft 2020-12, which OpenAPI 3.1 uses as is. Response schemas are named components
// (the `named` registry below gives each its name); request bodies are inlined in their input form, where
// defaults may be left out.
import { z } from "zod";
import { isBinary, type RouteDoc } from "./api-route.ts";

export type JsonObject = Record<string, unknown>;

/** Names of the schemas that routes return; a response schema must be named here to be documented. */
export const named = z.registry<{ id: string }>();

const ErrorSchema = z.object({
  error: z.object({
    code: z.string().meta({ description: "Stable, machine-readable, e.g. stale_version" }),
    message: z.string().meta({ description: "A sentence for people" }),
    details: z
      .unknown()
      .optional()
      .meta({ description: "Where the route says so: what the error is about, e.g. a draft's issues" }),
  }),
});
named.add(ErrorSchema, { id: "Error" });

const errorText: Record<number, string> = {
  400: "The request is invalid; the message names the field",
  401: "No session, or it expired",
  403: "The session's role may not do this",
  404: "No such resource in this course (or not yours)",
  409: "Conflicts with the current state (the code says which)",
  422: "Understood but cannot be done as it is (details says why)",
  429: "Too many requests of this client at once; Retry-After says when to ask again",
  503: "The server is starting, busy, or its database cannot answer now; Retry-After says when to ask again",
};

function strip(schema: unknown): unknown {
  if (Array.isArray(schema)) return schema.map(strip);
  if (schema && typeof schema === "object") {
    return Object.fromEntries(
      Object.entries(schema)
        .filter(([k]) => k !== "$schema")
        .map(([k, v]) => [k, strip(v)]),
    );
  }
  return schema;
}

function inline(schema: z.ZodType, io: "input" | "output"): JsonObject {
  return strip(z.toJSONSchema(schema, { io, unrepresentable: "any", metadata: z.registry() })) as JsonObject;
}

function parameters(route: RouteDoc): JsonObject[] {
  const out: JsonObject[] = [];
  for (const [where, schema] of [
    ["path", route.params],
    ["query", route.query],
  ] as const) {
    if (!schema) continue;
    const json = inline(schema, "input");
    const props = (json["properties"] ?? {}) as Record<string, JsonObject>;
    const required = new Set((json["required"] ?? []) as string[]);
    for (const [name, prop] of Object.entries(props))
      out.push({ name, in: where, required: where === "path" || required.has(name), schema: prop });
  }
  return out;
}

function componentRef(schema: z.ZodType): JsonObject {
  const meta = named.get(schema);
  if (!meta) throw new Error("every response schema must be registered in `named` (http/openapi.ts)");
  return { $ref: `#/components/schemas/${meta.id}` };
}

export function openApiDocument(
  routes: readonly RouteDoc[],
  info: { version: string; serverUrl?: string },
): JsonObject {
  const components = z.toJSONSchema(named, {
    io: "output",
    unrepresentable: "any",
    uri: (id) => `#/components/schemas/${id}`,
  }).schemas;
  const paths: Record<string, Record<string, JsonObject>> = {};
  for (const route of routes) {
    const path = `/api${route.path.replace(/:([A-Za-z0-9_]+)/g, "{$1}")}`;
    const responses: Record<string, JsonObject> = {};
    for (const [status, declared] of Object.entries(route.responses)) {
      if (isBinary(declared)) {
        const schema = declared.schema
          ? componentRef(declared.schema)
          : { type: "string", contentMediaType: declared.binary };
        const others = (declared.alternatives ?? []).map((type) => [
          type,
          { schema: { type: "string", contentMediaType: type } },
        ]);
        responses[status] = {
          description: "OK",
          content: { [declared.binary]: { schema }, ...Object.fromEntries(others) },
        };
      } else
        responses[status] = declared
          ? { description: "OK", content: { "application/json": { schema: componentRef(declared) } } }
          : { description: "Done, no content" };
    }
    if (route.etag) responses["304"] = { description: "Not modified: the If-None-Match ETag is still current" };
    const errors = new Set(route.errors);
    if (route.params || route.query || route.body) errors.add(400);
    if (route.access !== "public") {
      errors.add(401);
      errors.add(403);
    }
    errors.add(503);
    for (const status of [...errors].sort())
      responses[String(status)] = {
        description: errorText[status] ?? "Error",
        content: { "application/json": { schema: { $ref: "#/components/schemas/Error" } } },
      };
    const who = route.access === "public" ? "anyone" : route.access.join(", ");
    (paths[path] ??= {})[route.method] = {
      tags: [route.tag],
      summary: route.summary,
      description: `${route.description ? `${route.description}\n\n` : ""}Who may call: ${who}.`,
      operationId: `${route.method}${path.replace(/[{}]/g, "").replace(/[^A-Za-z0-9]+(.)?/g, (_, c: string | undefined) => (c ?? "").toUpperCase())}`,
      ...(route.access === "public" ? { security: [] } : {}),
      parameters: parameters(route),
      ...(route.body && {
        requestBody: { required: true, content: { "application/json": { schema: inline(route.body, "input") } } },
      }),
      responses,
    };
  }
  return {
    openapi: "3.1.0",
    info: {
      title: "VolumeVisual API",
      version: info.version,
      description:
        "Quizzes, attempts and grading for VolumeVisual. Errors are always { error: { code, message } }. " +
        "Requests that change state from a browser must be same-origin.",
    },
    ...(info.serverUrl && { servers: [{ url: info.serverUrl }] }),
    security: [{ sessionCookie: [] }, { bearer: [] }],
    paths,
    components: {
      schemas: Object.fromEntries(
        Object.entries(components).map(([id, schema]) => {
          const { id: _id, ...rest } = strip(schema) as JsonObject;
          return [id, rest];
        }),
      ),
      securitySchemes: {
        sessionCookie: { type: "apiKey", in: "cookie", name: "vv_session" },
        bearer: { type: "http", scheme: "bearer", description: "The same session token, for iframes without cookies" },
      },
    },
  };
}
