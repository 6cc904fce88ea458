// The test LMS's LTI Advantage services: the OAuth 2 token endpoint (Security Framework 4.1: client credentials with
// a JWT assertion verified against the tool's JWKS, a jti used once), line items and scores (AGS 2.0, each with its
// media type and scope; like Moodle, a score must be newer than the last one), the roster (NRPS 2.0, two members
// a page, Link rel="next") and the groups (Course Groups Service 1.0: the group sets and groups containers, two a
// page, the groups endpoint's `user_id` filter, and each member's `group_enrollments` in the roster when asked
// with `groups=true` by a token that has the groups scope).
import { randomBytes } from "node:crypto";
import type { IncomingMessage, ServerResponse } from "node:http";
import { createRemoteJWKSet, jwtVerify } from "jose";
import type { LmsModel } from "./model.ts";
import { LineItemPostSchema, ScorePostSchema, TokenRequestSchema } from "./schemas.ts";
import { readBody, send, sendJson } from "./http.ts";

const SCOPE = {
  lineItem: "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem",
  lineItemReadonly: "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem.readonly",
  score: "https://purl.imsglobal.org/spec/lti-ags/scope/score",
  memberships: "https://purl.imsglobal.org/spec/lti-nrps/scope/contextmembership.readonly",
  groups: "https://purl.imsglobal.org/spec/lti-gs/scope/contextgroup.readonly",
};
const MEDIA = {
  lineItem: "application/vnd.ims.lis.v2.lineitem+json",
  container: "application/vnd.ims.lis.v2.lineitemcontainer+json",
  score: "application/vnd.ims.lis.v1.score+json",
  members: "application/vnd.ims.lti-nrps.v2.membershipcontainer+json",
  groups: "application/vnd.ims.lti-gs.v1.contextgroupcontainer+json",
  groupSets: "application/vnd.ims.lti-gs.v1.contextgroupsetcontainer+json",
};
const PAGE_SIZE = 2;

export interface ServiceContext {
  model: LmsModel;
  url: string;
  urls: { token: string };
  isDown(): boolean;
  /** A status to fail the next score post with, or null. */
  takeScoreFailure(): number | null;
  /** How long a score post waits before it is answered (a slow gradebook). */
  scoreDelayMs(): number;
}

export function serviceRoutes(c: ServiceContext) {
  const tokens = new Map<string, { scopes: string[]; until: number }>();
  const jtis = new Set<string>();
  let jwks: { url: string; set: ReturnType<typeof createRemoteJWKSet> } | null = null;
  const toolKeys = () => {
    const u = c.model.tool!.jwksUrl;
    if (!jwks || jwks.url !== u) jwks = { url: u, set: createRemoteJWKSet(new URL(u), { cooldownDuration: 0 }) };
    return jwks.set;
  };

  const tokenOf = (req: IncomingMessage) => tokens.get((req.headers.authorization ?? "").replace(/^Bearer /, ""));

  /** Whether the bearer token may use the service, or an error sent (401 no or bad token, 403 missing scope). */
  function authorize(req: IncomingMessage, res: ServerResponse, anyOf: string[]): boolean {
    const t = tokenOf(req);
    if (!t || t.until < Date.now()) {
      sendJson(res, 401, { error: "invalid_token" });
      return false;
    }
    if (!anyOf.some((s) => t.scopes.includes(s))) {
      sendJson(res, 403, { error: "insufficient_scope" });
      return false;
    }
    return true;
  }

  async function token(req: IncomingMessage, res: ServerResponse): Promise<void> {
    const tool = c.model.tool;
    const form = TokenRequestSchema.safeParse(Object.fromEntries(new URLSearchParams(await readBody(req))));
    const record = (ok: boolean, scopes: string[]) => c.model.tokenRequests.push({ at: new Date(), ok, scopes });
    if (!tool || !form.success) {
      record(false, []);
      return sendJson(res, 400, { error: "invalid_request" });
    }
    try {
      const { payload } = await jwtVerify(form.data.client_assertion, toolKeys(), {
        issuer: tool.clientId,
        subject: tool.clientId,
        audience: c.urls.token,
        algorithms: ["RS256"],
      });
      if (typeof payload.jti !== "string" || jtis.has(payload.jti)) throw new Error("jti missing or reused");
      jtis.add(payload.jti);
    } catch (err) {
      record(false, []);
      c.model.errors.push(`token: ${String(err)}`);
      return sendJson(res, 401, { error: "invalid_client", error_description: String(err) });
    }
    const asked = form.data.scope.split(" ").filter(Boolean);
    const granted = asked.filter((s) => tool.scopes.includes(s));
    if (granted.length === 0) {
      record(false, asked);
      return sendJson(res, 400, { error: "invalid_scope" });
    }
    const access = randomBytes(24).toString("base64url");
    tokens.set(access, { scopes: granted, until: Date.now() + 3600_000 });
    record(true, granted);
    sendJson(res, 200, { access_token: access, token_type: "Bearer", expires_in: 3600, scope: granted.join(" ") });
  }

  const lineItemView = (courseId: string, id: string) => {
    const li = c.model.lineItems.get(id)!;
    return { ...li, id: `${c.url}/api/courses/${courseId}/lineitems/${id}` };
  };

  return async function route(req: IncomingMessage, res: ServerResponse, u: URL): Promise<boolean> {
    const path = u.pathname;
    const isService = path === "/token" || path.startsWith("/api/");
    if (!isService) return false;
    if (c.isDown()) {
      req.socket.destroy();
      return true;
    }
    if (req.method === "POST" && path === "/token") {
      await token(req, res);
      return true;
    }
    let m = /^\/api\/courses\/([^/]+)\/lineitems$/.exec(path);
    if (m) {
      const courseId = m[1]!;
      if (req.method === "GET") {
        if (!authorize(req, res, [SCOPE.lineItem, SCOPE.lineItemReadonly])) return true;
        const rl = u.searchParams.get("resource_link_id");
        const items = [...c.model.lineItems.values()].filter(
          (li) => li.courseId === courseId && (!rl || li.resourceLinkId === rl),
        );
        sendJson(
          res,
          200,
          items.map((li) => lineItemView(courseId, li.id)),
          MEDIA.container,
        );
        return true;
      }
      if (req.method === "POST") {
        if (!authorize(req, res, [SCOPE.lineItem])) return true;
        if (req.headers["content-type"] !== MEDIA.lineItem) {
          sendJson(res, 415, { error: `content type must be ${MEDIA.lineItem}` });
          return true;
        }
        const body = LineItemPostSchema.safeParse(JSON.parse(await readBody(req)));
        if (!body.success) {
          sendJson(res, 400, { error: body.error.message });
          return true;
        }
        const li = c.model.addLineItem({ courseId, ...stripUndefined(body.data) });
        sendJson(res, 201, lineItemView(courseId, li.id), MEDIA.lineItem);
        return true;
      }
    }
    m = /^\/api\/courses\/([^/]+)\/lineitems\/([^/]+)\/scores$/.exec(path);
    if (m && req.method === "POST") {
      const [, courseId = "", id = ""] = m;
      const delay = c.scoreDelayMs();
      if (delay > 0) await new Promise((resolve) => setTimeout(resolve, delay));
      const status = c.takeScoreFailure();
      if (status !== null) {
        c.model.scoreRequests.push({ at: new Date(), status });
        send(res, status, `the gradebook is unavailable (${status})`, "text/plain");
        return true;
      }
      if (!authorize(req, res, [SCOPE.score])) return true;
      if (!c.model.lineItems.has(id) || c.model.lineItems.get(id)!.courseId !== courseId) {
        c.model.scoreRequests.push({ at: new Date(), status: 404 });
        sendJson(res, 404, { error: "no such line item" });
        return true;
      }
      if (req.headers["content-type"] !== MEDIA.score) {
        c.model.scoreRequests.push({ at: new Date(), status: 415 });
        sendJson(res, 415, { error: `content type must be ${MEDIA.score}` });
        return true;
      }
      const body = ScorePostSchema.safeParse(JSON.parse(await readBody(req)));
      const course = c.model.courses.get(courseId);
      if (!body.success || !course?.members.has(body.data.userId)) {
        c.model.scoreRequests.push({ at: new Date(), status: 400 });
        sendJson(res, 400, { error: body.success ? "user is not in this course" : body.error.message });
        return true;
      }
      // As Moodle does, 409 for a score not newer than the last one accepted (AGS 2.0 section 3.4: an older score
      // must not replace a newer one).
      const previous = c.model.scores.filter((s) => s.lineItemId === id && s.userId === body.data.userId).at(-1);
      if (previous && Date.parse(body.data.timestamp) <= Date.parse(previous.timestamp)) {
        c.model.scoreRequests.push({ at: new Date(), status: 409 });
        sendJson(res, 409, { error: `timestamp ${body.data.timestamp} is not after ${previous.timestamp}` });
        return true;
      }
      c.model.scoreRequests.push({ at: new Date(), status: 200 });
      c.model.scores.push({ lineItemId: id, receivedAt: new Date(), ...stripUndefined(body.data) });
      res.writeHead(200).end();
      return true;
    }
    m = /^\/api\/courses\/([^/]+)\/memberships$/.exec(path);
    if (m && req.method === "GET") {
      if (!authorize(req, res, [SCOPE.memberships])) return true;
      const course = c.model.courses.get(m[1]!);
      if (!course) {
        sendJson(res, 404, { error: "no such course" });
        return true;
      }
      const all = [...course.members.entries()];
      const start = Number(u.searchParams.get("offset") ?? 0);
      const withGroups = u.searchParams.get("groups") === "true" && tokenOf(req)!.scopes.includes(SCOPE.groups);
      const members = all.slice(start, start + PAGE_SIZE).map(([userId, roles]) => {
        const user = c.model.users.get(userId)!;
        const groupEnrollments = course.groups.filter((g) => g.members.has(userId)).map((g) => ({ group_id: g.id }));
        return {
          ...(withGroups && { group_enrollments: groupEnrollments }),
          status: "Active",
          user_id: userId,
          name: user.name,
          given_name: user.givenName,
          family_name: user.familyName,
          email: user.email,
          roles,
        };
      });
      const headers: Record<string, string> = {};
      if (start + PAGE_SIZE < all.length)
        headers["link"] =
          `<${c.url}${path}?offset=${start + PAGE_SIZE}${withGroups ? "&groups=true" : ""}>; rel="next"`;
      sendJson(
        res,
        200,
        { id: `${c.url}${path}`, context: { id: course.id, label: course.label, title: course.title }, members },
        MEDIA.members,
        headers,
      );
      return true;
    }
    m = /^\/api\/courses\/([^/]+)\/(groups|group-sets)$/.exec(path);
    if (m && req.method === "GET") {
      if (!authorize(req, res, [SCOPE.groups])) return true;
      const course = c.model.courses.get(m[1]!);
      if (!course) {
        sendJson(res, 404, { error: "no such course" });
        return true;
      }
      const start = Number(u.searchParams.get("offset") ?? 0);
      const userId = u.searchParams.get("user_id");
      const isSets = m[2] === "group-sets";
      const all = isSets
        ? course.groupSets.map((s) => ({ id: s.id, name: s.name }))
        : course.groups
            .filter((g) => userId === null || g.members.has(userId))
            .map((g) => ({ id: g.id, name: g.name, ...(g.setIds.length > 0 && { set_ids: g.setIds }) }));
      const headers: Record<string, string> = {};
      if (start + PAGE_SIZE < all.length) {
        const next = new URLSearchParams({
          offset: String(start + PAGE_SIZE),
          ...(userId !== null && { user_id: userId }),
        });
        headers["link"] = `<${c.url}${path}?${next.toString()}>; rel="next"`;
      }
      const page = all.slice(start, start + PAGE_SIZE);
      sendJson(
        res,
        200,
        {
          id: `${c.url}${path}`,
          ...(isSets ? { sets: page } : { groups: page, ...(userId !== null && { user_id: userId }) }),
        },
        isSets ? MEDIA.groupSets : MEDIA.groups,
        headers,
      );
      return true;
    }
    sendJson(res, 404, { error: "no such service" });
    return true;
  };
}

function stripUndefined<T extends Record<string, unknown>>(o: T): { [K in keyof T]: Exclude<T[K], undefined> } {
  return Object.fromEntries(Object.entries(o).filter(([, v]) => v !== undefined)) as {
    [K in keyof T]: Exclude<T[K], undefined>;
  };
}
