// One declaration per API route: who may call it, the zod schemas of its path, query, body and responses, and its
// handler. The same declaration registers the Express route (validating every input with `parseOr400`, checking
// the session's role, serializing the reply through its response schema, which drops any field the schema does
// not name) and becomes the route's entry in /api/openapi.json, so the document cannot miss a route. A response may
// instead be declared as a body the handler writes itself (`{ binary: "image/png" }`: a PNG, a file streamed from
// disk), documented by its media type, and a route may answer conditional GETs (`etag`).
import { createHash } from "node:crypto";
import type { CourseRole } from "@volumevisual/quiz-schema";
import type { Request, Response, Router } from "express";
import type { z } from "zod";
import { findSession, type Auth } from "../auth/session.ts";
import { bearerToken, cookieSessionToken, sessionToken } from "../auth/cookies.ts";
import type { AppContext } from "../context.ts";
import { forbidden, HttpError, parseOr400, unauthorized } from "./errors.ts";

export type Method = "get" | "post" | "put" | "patch" | "delete";
/** `public`: no session needed; otherwise the roles whose sessions may call (ownership is the handler's job). */
export type Access = "public" | readonly CourseRole[];

type Schema = z.ZodType;
/**
 * A body the handler writes itself (with `res`), whole: its media type, and the schema of its content when that is
 * JSON (a file the data set build wrote). The handler returns `{ status, body: undefined }` once it has answered,
 * which may also be a 304 or an error it answers itself.
 */
export interface BinaryBody {
  binary: string;
  schema?: Schema;
  /** Other media types the handler writes when the query asks for them (a CSV download of the same figures). */
  alternatives?: readonly string[];
}
type Responses = Partial<Record<200 | 201 | 202 | 204, Schema | null | BinaryBody>>;
type Out<S> = S extends Schema ? z.output<S> : undefined;

export type Reply<R extends Responses> = {
  [K in keyof R & number]: { status: K; body: R[K] extends Schema ? z.input<R[K]> : undefined };
}[keyof R & number];

export const isBinary = (declared: Schema | null | BinaryBody | undefined): declared is BinaryBody =>
  declared !== null && declared !== undefined && "binary" in declared && typeof declared.binary === "string";

export interface HandlerInput<A extends Access, P, Q, B> {
  params: Out<P>;
  query: Out<Q>;
  body: Out<B>;
  auth: A extends "public" ? Auth | null : Auth;
  req: Request;
  res: Response;
}

export interface RouteSpec<
  A extends Access,
  P extends Schema | undefined,
  Q extends Schema | undefined,
  B extends Schema | undefined,
  R extends Responses,
> {
  method: Method;
  /** Express path below /api, e.g. "/attempts/:attemptId". */
  path: string;
  tag: string;
  summary: string;
  description?: string;
  access: A;
  params?: P;
  query?: Q;
  body?: B;
  responses: R;
  /** Error statuses this route answers besides 401/403 (documented; every error has the shape of errors.ts). */
  errors?: readonly number[];
  /**
   * Replies carry an ETag and a request whose If-None-Match names it gets 304. JSON replies get a content hash and
   * `Cache-Control: no-cache` here; a binary body's handler sets its own.
   */
  etag?: boolean;
  handler(input: HandlerInput<A, P, Q, B>): Promise<Reply<R>> | Reply<R>;
}

export interface RouteDoc {
  method: Method;
  path: string;
  tag: string;
  summary: string;
  description?: string | undefined;
  access: Access;
  params?: Schema | undefined;
  query?: Schema | undefined;
  body?: Schema | undefined;
  responses: Responses;
  errors: readonly number[];
  etag?: boolean | undefined;
}

const registries = new WeakMap<AppContext, RouteDoc[]>();

/** Every route declared for this app, in declaration order (read by the OpenAPI route). */
export function declaredRoutes(ctx: AppContext): RouteDoc[] {
  let list = registries.get(ctx);
  if (!list) registries.set(ctx, (list = []));
  return list;
}

const UNSAFE = new Set(["post", "put", "patch", "delete"]);

/**
 * Cross-site request forgery: a cookie-carrying request from another site must not change anything. Browsers send
 * Origin on every cross-origin POST/PUT/PATCH/DELETE and Sec-Fetch-Site on all of them; either one is enough.
 */
export function assertSameSite(req: Request, publicUrl: string | undefined): void {
  const site = req.get("sec-fetch-site");
  if (site && site !== "same-origin" && site !== "none")
    throw forbidden("Cross-site requests may not change anything.");
  const origin = req.get("origin");
  if (!origin) return;
  const host = req.get("host");
  let allowed: boolean;
  try {
    const o = new URL(origin);
    allowed = o.host === host || (publicUrl !== undefined && o.origin === new URL(publicUrl).origin);
  } catch {
    allowed = false;
  }
  if (!allowed) throw forbidden("Cross-site requests may not change anything.");
}

/** A content ETag (the start of the body's sha256); a request that already holds it gets 304 and no body. */
function sendJsonWithEtag(req: Request, res: Response, text: string): void {
  const etag = `"${createHash("sha256").update(text).digest("hex").slice(0, 32)}"`;
  res.setHeader("ETag", etag);
  res.setHeader("Cache-Control", "no-cache");
  if (req.get("if-none-match") === etag) res.status(304).end();
  else res.type("application/json").send(text);
}

export function defineRoute<
  A extends Access,
  P extends Schema | undefined = undefined,
  Q extends Schema | undefined = undefined,
  B extends Schema | undefined = undefined,
  R extends Responses = Responses,
>(ctx: AppContext, router: Router, spec: RouteSpec<A, P, Q, B, R>): void {
  declaredRoutes(ctx).push({ ...spec, errors: spec.errors ?? [] });
  router[spec.method](spec.path, async (req, res) => {
    // A bearer token is only ever sent by our own script (a page of another site cannot read it), so a request it
    // alone signs in is no forgery; a session cookie is attached by the browser, so any request carrying one is
    // checked, whatever else it carries.
    const bearerOnly = bearerToken(req) !== null && cookieSessionToken(req) === null;
    if (UNSAFE.has(spec.method) && !bearerOnly) assertSameSite(req, ctx.config.PUBLIC_URL);
    let auth: Auth | null = null;
    const token = sessionToken(req);
    if (token) auth = await findSession(ctx.db(), token);
    if (spec.access !== "public") {
      if (!auth) throw unauthorized("Sign in first (your session may have expired).");
      if (!spec.access.includes(auth.role)) throw forbidden(`This needs the role ${spec.access.join(" or ")}.`);
    }
    const input = {
      params: (spec.params ? parseOr400(spec.params, req.params, "params") : undefined) as Out<P>,
      query: (spec.query ? parseOr400(spec.query, req.query, "query") : undefined) as Out<Q>,
      body: (spec.body ? parseOr400(spec.body, req.body ?? {}, "body") : undefined) as Out<B>,
      auth: auth as A extends "public" ? Auth | null : Auth,
      req,
      res,
    };
    const reply = await spec.handler(input);
    const declared = spec.responses[reply.status] as Schema | null | BinaryBody | undefined;
    if (declared === undefined) throw new HttpError(500, "internal", `undeclared status ${reply.status}`);
    if (isBinary(declared)) {
      // A client that went away gets nothing: the handler may end there, its reply unwritten.
      if (!res.headersSent && !res.destroyed)
        throw new HttpError(500, "internal", `${spec.method} ${spec.path} wrote no reply`);
      return;
    }
    res.status(reply.status);
    if (declared === null) res.end();
    else if (!spec.etag) res.json(declared.parse(reply.body));
    else sendJsonWithEtag(req, res, JSON.stringify(declared.parse(reply.body)));
  });
}
