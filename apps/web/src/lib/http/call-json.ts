// One JSON call to the API, same-origin with the session cookie: a reply that is not ok becomes an HttpError with
// the server's code and message (http-error.ts), and an ok reply is parsed with the shared schema the route
// declares (packages/quiz-schema), never trusted as it comes.
import type { z } from "zod";
import { errorOf } from "./http-error.ts";

export async function callJson<S extends z.ZodType>(
  schema: S,
  method: string,
  url: string,
  body?: unknown,
  signal?: AbortSignal,
): Promise<z.output<S>> {
  return (await callJsonWithStatus(schema, method, url, body, signal)).body;
}

/** `callJson`, with the reply's status (201 and 200 mean different things on some routes); 204 parses `null`. */
export async function callJsonWithStatus<S extends z.ZodType>(
  schema: S,
  method: string,
  url: string,
  body?: unknown,
  signal?: AbortSignal,
): Promise<{ status: number; body: z.output<S> }> {
  const res = await fetch(url, {
    method,
    credentials: "same-origin",
    ...(body !== undefined && { headers: { "content-type": "application/json" }, body: JSON.stringify(body) }),
    ...(signal && { signal }),
  });
  if (!res.ok) throw await errorOf(res);
  return { status: res.status, body: schema.parse(res.status === 204 ? null : await res.json()) };
}
