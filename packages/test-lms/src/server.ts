// A test LMS built from the LTI 1.3 specs, for the tool's integration and browser tests: it is the edge of the world
// the tool talks to. It signs real RS256 id_tokens with its own keys and serves their JWKS; runs the OIDC
// authorization endpoint (Security Framework 5.1.1.2-3); registers a tool by LTI Dynamic Registration; issues
// access tokens only for client assertions it verifies against the tool's JWKS (Security Framework 4.1); keeps line
// items and scores (AGS 2.0), a roster (NRPS 2.0, paged) and groups (Course Groups Service 1.0, offered in
// launches only to a tool registered with its scope); verifies deep-linking responses (Deep Linking 2.0)
// and turns their items into course links; and embeds launches in an iframe with platform storage.
import { randomBytes, randomUUID } from "node:crypto";
import { createServer, type IncomingMessage, type Server, type ServerResponse } from "node:http";
import type { AddressInfo } from "node:net";
import { createRemoteJWKSet, jwtVerify } from "jose";
import { makeKey, signJws, type LmsKey } from "./keys.ts";
import { LmsModel, type LmsLink, type PendingLaunch, type ToolRegistration } from "./model.ts";
import { autoPost, coursePage, iframeLaunch, page, registrationHost } from "./pages.ts";
import { readBody, send, sendJson } from "./http.ts";
import { DeepLinkingResponseSchema, RegistrationRequestSchema } from "./schemas.ts";
import { serviceRoutes } from "./services.ts";

export interface TestLms {
  url: string;
  issuer: string;
  model: LmsModel;
  urls: { auth: string; token: string; jwks: string; openidConfiguration: string; registration: string };
  /** The token a dynamic registration must present (a fresh one after each registration). */
  registrationToken: string;
  /** Signs an id_token (or anything) with the LMS's current key; `header` replaces the default header. */
  sign(payload: unknown, header?: Record<string, unknown>): string;
  /** A new signing key; the old one stays published unless `dropOld`. */
  rotateKey(dropOld?: boolean): LmsKey;
  currentKey(): LmsKey;
  /** Registers the tool by hand (what an administrator types in the LMS). */
  setTool(
    tool: Omit<ToolRegistration, "clientId" | "deploymentId" | "via" | "scopes"> & Partial<ToolRegistration>,
  ): ToolRegistration;
  /** The next `count` score posts answer `status` (a failing gradebook), or every one while `count` is Infinity. */
  failScores(count: number, status?: number): void;
  /** While down, the token and service endpoints drop the connection (the LMS is unreachable). */
  setDown(down: boolean): void;
  /** Score posts wait `ms` before they are answered (0: at once). */
  delayScores(ms: number): void;
  /** The LMS page that starts a launch: top-level (`window`) or inside an iframe with platform storage. */
  launchUrl(o: {
    userId: string;
    courseId: string;
    linkId?: string;
    deepLink?: boolean;
    mode: "window" | "iframe";
    /** Whether an iframe launch offers platform storage (default yes). */
    storage?: boolean;
  }): string;
  coursePageUrl(courseId: string, userId: string, mode: "window" | "iframe"): string;
  registrationPageUrl(toolRegisterUrl: string): string;
  close(): Promise<void>;
}

export async function startTestLms(options: { host?: string; port?: number } = {}): Promise<TestLms> {
  const host = options.host ?? "localhost";
  const model = new LmsModel();
  let keys: LmsKey[] = [makeKey()];
  let failing = { count: 0, status: 503 };
  let down = false;
  let scoreDelayMs = 0;
  let registrationToken = randomBytes(24).toString("base64url");
  const server: Server = createServer((req, res) => {
    handle(req, res).catch((err: unknown) => {
      model.errors.push(String(err));
      if (!res.headersSent) send(res, 500, `test LMS error: ${String(err)}`, "text/plain");
    });
  });
  // Every interface, IPv4 and IPv6: "localhost" may resolve to either.
  await new Promise<void>((resolve) => server.listen(options.port ?? 0, resolve));
  const { port } = server.address() as AddressInfo;
  const url = `http://${host}:${port}`;
  const urls = {
    auth: `${url}/auth`,
    token: `${url}/token`,
    jwks: `${url}/jwks`,
    openidConfiguration: `${url}/.well-known/openid-configuration`,
    registration: `${url}/register`,
  };
  const current = () => keys[keys.length - 1]!;
  const sign = (payload: unknown, header?: Record<string, unknown>) => signJws(payload, current(), header);
  const toolJwks = () => createRemoteJWKSet(new URL(model.tool!.jwksUrl), { cooldownDuration: 0 });

  const services = serviceRoutes({
    model,
    url,
    urls,
    isDown: () => down,
    takeScoreFailure: () => {
      if (failing.count <= 0) return null;
      failing.count--;
      return failing.status;
    },
    scoreDelayMs: () => scoreDelayMs,
  });

  function launchUrl(o: Parameters<TestLms["launchUrl"]>[0]): string {
    const q = new URLSearchParams({ user: o.userId, course: o.courseId, mode: o.mode });
    if (o.storage === false) q.set("storage", "0");
    if (o.linkId) q.set("link", o.linkId);
    if (o.deepLink) q.set("dl", "1");
    return `${url}/launch?${q.toString()}`;
  }

  function idTokenFor(launch: PendingLaunch, nonce: string): string {
    const tool = model.tool!;
    const user = model.users.get(launch.userId)!;
    const course = model.courses.get(launch.courseId)!;
    const link = launch.linkId ? model.links.get(launch.linkId)! : null;
    const now = Math.floor(Date.now() / 1000);
    const claims: Record<string, unknown> = {
      iss: url,
      aud: tool.clientId,
      azp: tool.clientId,
      sub: user.id,
      iat: now,
      exp: now + 300,
      nonce,
      name: user.name,
      given_name: user.givenName,
      family_name: user.familyName,
      email: user.email,
      "https://purl.imsglobal.org/spec/lti/claim/version": "1.3.0",
      "https://purl.imsglobal.org/spec/lti/claim/deployment_id": tool.deploymentId,
      "https://purl.imsglobal.org/spec/lti/claim/target_link_uri": launch.targetLinkUri,
      "https://purl.imsglobal.org/spec/lti/claim/roles": course.members.get(user.id) ?? [],
      "https://purl.imsglobal.org/spec/lti/claim/context": {
        id: course.id,
        label: course.label,
        title: course.title,
        type: ["http://purl.imsglobal.org/vocab/lis/v2/course#CourseOffering"],
      },
      "https://purl.imsglobal.org/spec/lti/claim/tool_platform": {
        guid: "test-lms",
        name: "Test LMS",
        product_family_code: "test-lms",
      },
      "https://purl.imsglobal.org/spec/lti-nrps/claim/namesroleservice": {
        context_memberships_url: `${url}/api/courses/${course.id}/memberships`,
        service_versions: ["2.0"],
      },
      "https://purl.imsglobal.org/spec/lti-ags/claim/endpoint": {
        scope: tool.scopes.filter((s) => s.includes("lti-ags")),
        lineitems: `${url}/api/courses/${course.id}/lineitems`,
        ...(link?.lineItemId && { lineitem: `${url}/api/courses/${course.id}/lineitems/${link.lineItemId}` }),
      },
    };
    const groupsScope = "https://purl.imsglobal.org/spec/lti-gs/scope/contextgroup.readonly";
    if (tool.scopes.includes(groupsScope))
      claims["https://purl.imsglobal.org/spec/lti-gs/claim/groupsservice"] = {
        scope: [groupsScope],
        context_groups_url: `${url}/api/courses/${course.id}/groups`,
        context_group_sets_url: `${url}/api/courses/${course.id}/group-sets`,
        service_versions: ["1.0"],
      };
    if (launch.kind === "resource" && link) {
      claims["https://purl.imsglobal.org/spec/lti/claim/message_type"] = "LtiResourceLinkRequest";
      claims["https://purl.imsglobal.org/spec/lti/claim/resource_link"] = { id: link.id, title: link.title };
      if (Object.keys(link.custom).length > 0) claims["https://purl.imsglobal.org/spec/lti/claim/custom"] = link.custom;
    } else {
      claims["https://purl.imsglobal.org/spec/lti/claim/message_type"] = "LtiDeepLinkingRequest";
      claims["https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings"] = {
        deep_link_return_url: `${url}/deep-link-return?course=${course.id}&launch=${launch.id}`,
        accept_types: ["ltiResourceLink"],
        accept_presentation_document_targets: ["iframe", "window"],
        accept_multiple: true,
        accept_lineitem: true,
        data: `dl-${launch.id}`,
      };
    }
    return sign(claims);
  }

  async function handle(req: IncomingMessage, res: ServerResponse): Promise<void> {
    const u = new URL(req.url ?? "/", url);
    const path = u.pathname;
    if (await services(req, res, u)) return;

    if (req.method === "GET" && path === "/jwks") {
      model.jwksRequests++;
      return sendJson(res, 200, { keys: keys.map((k) => k.publicJwk) });
    }

    if (req.method === "GET" && path === "/.well-known/openid-configuration")
      return sendJson(res, 200, {
        issuer: url,
        authorization_endpoint: urls.auth,
        registration_endpoint: urls.registration,
        jwks_uri: urls.jwks,
        token_endpoint: urls.token,
        token_endpoint_auth_methods_supported: ["private_key_jwt"],
        token_endpoint_auth_signing_alg_values_supported: ["RS256"],
        scopes_supported: [
          "openid",
          "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem",
          "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem.readonly",
          "https://purl.imsglobal.org/spec/lti-ags/scope/result.readonly",
          "https://purl.imsglobal.org/spec/lti-ags/scope/score",
          "https://purl.imsglobal.org/spec/lti-nrps/scope/contextmembership.readonly",
        ],
        response_types_supported: ["id_token"],
        subject_types_supported: ["public"],
        id_token_signing_alg_values_supported: ["RS256"],
        claims_supported: ["sub", "iss", "name", "given_name", "family_name", "email"],
        "https://purl.imsglobal.org/spec/lti-platform-configuration": {
          product_family_code: "test-lms",
          version: "1.0",
          messages_supported: [{ type: "LtiResourceLinkRequest" }, { type: "LtiDeepLinkingRequest" }],
        },
      });

    if (req.method === "POST" && path === "/register") {
      if (req.headers.authorization !== `Bearer ${registrationToken}`)
        return sendJson(res, 401, { error: "invalid_token", error_description: "registration token missing or used" });
      const body = RegistrationRequestSchema.safeParse(JSON.parse(await readBody(req)));
      if (!body.success) {
        model.errors.push(`registration: ${body.error.message}`);
        return sendJson(res, 400, { error: "invalid_client_metadata", error_description: body.error.message });
      }
      const r = body.data;
      const config = r["https://purl.imsglobal.org/spec/lti-tool-configuration"];
      const dl = config.messages.find((m) => m.type === "LtiDeepLinkingRequest");
      model.tool = {
        clientId: `client-${randomUUID()}`,
        deploymentId: `deployment-${randomUUID().slice(0, 8)}`,
        loginUrl: r.initiate_login_uri,
        redirectUris: r.redirect_uris,
        jwksUrl: r.jwks_uri,
        targetLinkUri: config.target_link_uri,
        deepLinkUrl: dl?.target_link_uri ?? config.target_link_uri,
        scopes: r.scope.split(" ").filter(Boolean),
        via: "dynamic",
      };
      registrationToken = randomBytes(24).toString("base64url");
      return sendJson(res, 200, {
        ...r,
        client_id: model.tool.clientId,
        "https://purl.imsglobal.org/spec/lti-tool-configuration": { ...config, deployment_id: model.tool.deploymentId },
      });
    }

    if (req.method === "GET" && path === "/admin/register-tool") {
      const target = new URL(u.searchParams.get("url") ?? "");
      target.searchParams.set("openid_configuration", urls.openidConfiguration);
      target.searchParams.set("registration_token", registrationToken);
      return send(res, 200, registrationHost(target.toString()));
    }

    if (req.method === "GET" && path === "/launch") {
      const tool = model.tool;
      if (!tool) return send(res, 409, page("No tool", "<p>No tool is registered.</p>"));
      const userId = u.searchParams.get("user") ?? "";
      const courseId = u.searchParams.get("course") ?? "";
      const linkId = u.searchParams.get("link");
      const mode = u.searchParams.get("mode") === "iframe" ? "iframe" : "window";
      const link: LmsLink | null = linkId ? (model.links.get(linkId) ?? null) : null;
      const deepLink = u.searchParams.get("dl") === "1";
      if (!model.users.has(userId) || !model.courses.has(courseId) || (!deepLink && !link))
        return send(res, 404, page("Not found", "<p>No such user, course or link.</p>"));
      const launch: PendingLaunch = {
        id: randomUUID(),
        userId,
        courseId,
        kind: deepLink ? "deep-link" : "resource",
        linkId: link?.id ?? null,
        targetLinkUri: deepLink ? tool.deepLinkUrl : (link?.url ?? tool.targetLinkUri),
        createdAt: Date.now(),
      };
      model.launches.set(launch.id, launch);
      const login = new URL(tool.loginUrl);
      login.searchParams.set("iss", url);
      login.searchParams.set("login_hint", userId);
      login.searchParams.set("target_link_uri", launch.targetLinkUri);
      login.searchParams.set("lti_message_hint", launch.id);
      login.searchParams.set("client_id", tool.clientId);
      login.searchParams.set("lti_deployment_id", tool.deploymentId);
      if (mode === "iframe") {
        const storage = u.searchParams.get("storage") !== "0";
        if (storage) login.searchParams.set("lti_storage_target", "_parent");
        return send(res, 200, iframeLaunch(link?.title ?? "Add an activity", login.toString(), storage));
      }
      res.writeHead(302, { location: login.toString() });
      res.end();
      return;
    }

    if (path === "/auth" && (req.method === "GET" || req.method === "POST")) {
      const p = req.method === "POST" ? new URLSearchParams(await readBody(req)) : u.searchParams;
      const tool = model.tool;
      const launch = model.launches.get(p.get("lti_message_hint") ?? "");
      const problems = [
        !tool && "no tool registered",
        p.get("scope")?.split(" ").includes("openid") !== true && "scope must include openid",
        p.get("response_type") !== "id_token" && "response_type must be id_token",
        p.get("response_mode") !== "form_post" && "response_mode must be form_post",
        p.get("prompt") !== "none" && "prompt must be none",
        tool && p.get("client_id") !== tool.clientId && "unknown client_id",
        tool && !tool.redirectUris.includes(p.get("redirect_uri") ?? "") && "redirect_uri not registered",
        !p.get("state") && "state missing",
        !p.get("nonce") && "nonce missing",
        !launch && "unknown lti_message_hint",
        launch && p.get("login_hint") !== launch.userId && "login_hint does not match the launch",
      ].filter(Boolean);
      if (problems.length > 0 || !launch) {
        model.errors.push(`auth: ${problems.join("; ")}`);
        return send(res, 400, page("Bad authentication request", `<p>${problems.join("; ")}</p>`));
      }
      model.launches.delete(launch.id);
      const fields: Record<string, string> = { id_token: idTokenFor(launch, p.get("nonce")!), state: p.get("state")! };
      return send(res, 200, autoPost(p.get("redirect_uri")!, fields));
    }

    if (req.method === "POST" && path === "/deep-link-return") {
      const tool = model.tool!;
      const form = new URLSearchParams(await readBody(req));
      const jwt = form.get("JWT") ?? "";
      let payload: Record<string, unknown>;
      try {
        ({ payload } = await jwtVerify(jwt, toolJwks(), {
          issuer: tool.clientId,
          audience: url,
          algorithms: ["RS256"],
        }));
      } catch (err) {
        model.errors.push(`deep link response: ${String(err)}`);
        return send(res, 400, page("Refused", `<p>The deep linking response does not verify: ${String(err)}</p>`));
      }
      const dl = DeepLinkingResponseSchema.safeParse(payload);
      const launchId = u.searchParams.get("launch");
      const courseId = u.searchParams.get("course") ?? "";
      const problems = [
        !dl.success && `malformed: ${dl.error?.message ?? ""}`,
        dl.success &&
          dl.data["https://purl.imsglobal.org/spec/lti/claim/deployment_id"] !== tool.deploymentId &&
          "wrong deployment",
        dl.success &&
          dl.data["https://purl.imsglobal.org/spec/lti-dl/claim/data"] !== `dl-${launchId}` &&
          "data not echoed",
        !model.courses.has(courseId) && "unknown course",
      ].filter(Boolean);
      if (problems.length > 0 || !dl.success) {
        model.errors.push(`deep link response: ${problems.join("; ")}`);
        return send(res, 400, page("Refused", `<p>${problems.join("; ")}</p>`));
      }
      const items = dl.data["https://purl.imsglobal.org/spec/lti-dl/claim/content_items"];
      model.deepLinkResponses.push({
        at: new Date(),
        items,
        data: dl.data["https://purl.imsglobal.org/spec/lti-dl/claim/data"],
      });
      const made: LmsLink[] = [];
      for (const item of items) {
        if (item.type !== "ltiResourceLink") continue;
        const link = model.addLink(courseId, {
          title: item.title ?? "Untitled",
          url: item.url ?? tool.targetLinkUri,
          custom: item.custom ?? {},
          lineItemId: null,
        });
        if (item.lineItem) {
          const li = model.addLineItem({
            courseId,
            scoreMaximum: item.lineItem.scoreMaximum,
            label: item.lineItem.label ?? link.title,
            resourceLinkId: link.id,
            ...(item.lineItem.resourceId !== undefined && { resourceId: item.lineItem.resourceId }),
            ...(item.lineItem.tag !== undefined && { tag: item.lineItem.tag }),
          });
          link.lineItemId = li.id;
        }
        made.push(link);
      }
      return send(
        res,
        200,
        page(
          "Added",
          `<h1>Added ${made.length} item(s)</h1><ul aria-label="Added items">${made.map((l) => `<li data-link="${l.id}">${l.title}</li>`).join("")}</ul>`,
        ),
      );
    }

    if (req.method === "GET" && path.startsWith("/course/")) {
      const course = model.courses.get(path.slice("/course/".length));
      const userId = u.searchParams.get("user") ?? "";
      const mode = u.searchParams.get("mode") === "iframe" ? "iframe" : "window";
      if (!course || !model.users.has(userId)) return send(res, 404, page("Not found", "<p>No such course.</p>"));
      const links = [...model.links.values()].filter((l) => l.courseId === course.id);
      const teaches = (course.members.get(userId) ?? []).some((r) => r.includes("Instructor"));
      return send(
        res,
        200,
        coursePage(
          course.title,
          links.map((l) => {
            const g = l.lineItemId ? model.grade(l.lineItemId, userId) : null;
            return {
              id: l.id,
              title: l.title,
              launchHref: launchUrl({ userId, courseId: course.id, linkId: l.id, mode }),
              grade: g ? `${g.scoreGiven ?? "–"} / ${g.scoreMaximum ?? "–"} (${g.gradingProgress})` : "",
            };
          }),
          teaches ? launchUrl({ userId, courseId: course.id, deepLink: true, mode }) : null,
        ),
      );
    }
    send(res, 404, page("Not found", `<p>No page ${path}</p>`));
  }

  return {
    url,
    issuer: url,
    model,
    urls,
    get registrationToken() {
      return registrationToken;
    },
    sign,
    rotateKey(dropOld = false) {
      const k = makeKey();
      keys = dropOld ? [k] : [...keys, k];
      return k;
    },
    currentKey: current,
    setTool(t) {
      model.tool = {
        clientId: t.clientId ?? `client-${randomUUID()}`,
        deploymentId: t.deploymentId ?? `deployment-${randomUUID().slice(0, 8)}`,
        scopes: t.scopes ?? [
          "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem",
          "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem.readonly",
          "https://purl.imsglobal.org/spec/lti-ags/scope/score",
          "https://purl.imsglobal.org/spec/lti-nrps/scope/contextmembership.readonly",
        ],
        via: "manual",
        loginUrl: t.loginUrl,
        redirectUris: t.redirectUris,
        jwksUrl: t.jwksUrl,
        targetLinkUri: t.targetLinkUri,
        deepLinkUrl: t.deepLinkUrl,
      };
      return model.tool;
    },
    failScores(count, status = 503) {
      failing = { count, status };
    },
    setDown(d) {
      down = d;
    },
    delayScores(ms) {
      scoreDelayMs = ms;
    },
    launchUrl,
    coursePageUrl: (courseId, userId, mode) =>
      `${url}/course/${courseId}?user=${encodeURIComponent(userId)}&mode=${mode}`,
    registrationPageUrl: (toolRegisterUrl) => `${url}/admin/register-tool?url=${encodeURIComponent(toolRegisterUrl)}`,
    close: () =>
      new Promise<void>((resolve) => {
        server.close(() => resolve());
        server.closeAllConnections();
      }),
  };
}
