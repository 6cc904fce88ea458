// API errors: one JSON shape, `{ "error": { "code", "message" } }`, with the right status and never a stack trace.
// An error may carry `details`, a value of a schema of packages/quiz-schema that the route's documentation names
// (e.g. the issues that keep a draft from being published), sent as `error.details`.
import type { ErrorRequestHandler, RequestHandler } from "express";
import { hasUnstorableCharacter, UNSTORABLE_MESSAGE } from "@volumevisual/quiz-schema";
import type { z } from "zod";
import { databaseUnavailable, type Unavailable } from "../db/unavailable.ts";
import type { Logger } from "../logger.ts";

export class HttpError extends Error {
  override name = "HttpError";
  constructor(
    readonly status: number,
    readonly code: string,
    message: string,
    readonly details?: unknown,
  ) {
    super(message);
  }
}

export const badRequest = (message: string, code = "invalid_request") => new HttpError(400, code, message);
export const unauthorized = (message = "Sign in first.") => new HttpError(401, "unauthenticated", message);
export const forbidden = (message = "You may not do this.") => new HttpError(403, "forbidden", message);
export const notFound = (message = "Not found.") => new HttpError(404, "not_found", message);
export const conflict = (message: string, code = "conflict", details?: unknown) =>
  new HttpError(409, code, message, details);
export const unprocessable = (message: string, code = "unprocessable", details?: unknown) =>
  new HttpError(422, code, message, details);

/** Formats zod issues as one readable sentence: `body.answers[0].value: Expected number, received string`. */
export function describeZodError(error: z.ZodError, root = "body"): string {
  return error.issues
    .slice(0, 5)
    .map((issue) => {
      const path = issue.path.reduce<string>(
        (acc, part) => (typeof part === "number" ? `${acc}[${part}]` : `${acc}.${String(part)}`),
        root,
      );
      return `${path}: ${issue.message}`;
    })
    .join("; ");
}

/**
 * Parses untrusted input with a schema, turning failure into a 400 that says which field is wrong. Free-text fields
 * refuse NULs and unpaired surrogates in their schemas (quiz-schema text.ts); any string the schemas let through
 * with one is refused here too, as a 400 rather than the server error Postgres would make of it.
 */
export function parseOr400<T extends z.ZodType>(schema: T, value: unknown, root = "body"): z.output<T> {
  const result = schema.safeParse(value);
  if (!result.success) throw badRequest(describeZodError(result.error, root));
  const bad = unstorableAt(result.data, root);
  if (bad) throw badRequest(`${bad}: ${UNSTORABLE_MESSAGE}`, "unstorable_character");
  return result.data;
}

function unstorableAt(value: unknown, path: string): string | null {
  if (typeof value === "string") return hasUnstorableCharacter(value) ? path : null;
  if (Array.isArray(value)) {
    for (let i = 0; i < value.length; i++) {
      const found = unstorableAt(value[i], `${path}[${i}]`);
      if (found) return found;
    }
  } else if (value !== null && typeof value === "object") {
    for (const [k, v] of Object.entries(value)) {
      const found = hasUnstorableCharacter(k) ? `${path}.${k}` : unstorableAt(v, `${path}.${k}`);
      if (found) return found;
    }
  }
  return null;
}

/** A dropped connection, a time limit or a broken deadlock is over in moments: the client is asked to retry. */
export const DATABASE_RETRY_AFTER_SECONDS = 2;
const UNAVAILABLE_TEXT: Record<Unavailable, string> = {
  timeout: "The database is busy and did not answer in time; try again in a few seconds.",
  connection: "The connection to the database was lost; try again in a few seconds.",
  conflict: "This collided with another change at the same moment; try again.",
};

export const apiNotFound: RequestHandler = (req, _res, next) => {
  next(notFound(`No API route ${req.method} ${req.path}.`));
};

export function errorHandler(log: Logger): ErrorRequestHandler {
  return (err: unknown, req, res, next) => {
    if (res.headersSent) {
      next(err);
      return;
    }
    if (err instanceof HttpError) {
      if (err.status >= 500) log.error({ err, path: req.path }, err.message);
      const details = err.details === undefined ? {} : { details: err.details };
      res.status(err.status).json({ error: { code: err.code, message: err.message, ...details } });
      return;
    }
    // Body-parser and friends signal client errors with `status`/`type` (e.g. malformed JSON, body too large).
    const status = typeof err === "object" && err !== null && "status" in err ? Number(err.status) : NaN;
    if (status >= 400 && status < 500) {
      const type = (err as { type?: unknown }).type;
      const code =
        type === "entity.parse.failed"
          ? "malformed_json"
          : type === "entity.too.large"
            ? "payload_too_large"
            : "bad_request";
      const message =
        code === "malformed_json"
          ? "The request body is not valid JSON."
          : code === "payload_too_large"
            ? "The request body is too large."
            : "Bad request.";
      res.status(status).json({ error: { code, message } });
      return;
    }
    const unavailable = databaseUnavailable(err);
    if (unavailable) {
      log.warn({ err, path: req.path, unavailable }, "the database could not answer");
      res.setHeader("Retry-After", String(DATABASE_RETRY_AFTER_SECONDS));
      res.status(503).json({ error: { code: "database_unavailable", message: UNAVAILABLE_TEXT[unavailable] } });
      return;
    }
    log.error({ err, path: req.path }, "unhandled error");
    res
      .status(500)
      .json({ error: { code: "internal", message: "Something went wrong on our side; it has been logged." } });
  };
}
