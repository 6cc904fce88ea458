// Test helpers for LTI integration tests: a browser-like HTTP client (cookies, manual redirects, form posts), the
// test LMS registered with a running tool, and launches either end to end through the LMS or with a hand-made
// id_token after a real login (for tampering and the certification cases).
import { startTestLms, type TestLms } from "@volumevisual/test-lms";
import { savePlatform } from "../platforms.ts";
import type { TestServer } from "../../testing/test-server.ts";

export { startTestLms, type TestLms };

/** A cookie jar per "browser" (one host; enough for the tool on a loopback address). */
export class Browser {
  readonly cookies = new Map<string, string>();
  constructor(readonly headers: Record<string, string> = {}) {}

  cookieHeader(): string {
    return [...this.cookies].map(([k, v]) => `${k}=${v}`).join("; ");
  }

  private keep(res: Response): void {
    for (const c of res.headers.getSetCookie()) {
      const [pair = ""] = c.split(";");
      const eq = pair.indexOf("=");
      const name = pair.slice(0, eq).trim();
      const value = pair.slice(eq + 1).trim();
      if (/max-age=0|expires=Thu, 01 Jan 1970/i.test(c) || value === "") this.cookies.delete(name);
      else this.cookies.set(name, value);
    }
  }

  async fetch(url: string, init: RequestInit = {}): Promise<Response> {
    const res = await fetch(url, {
      redirect: "manual",
      ...init,
      headers: { ...this.headers, ...(init.headers as Record<string, string>), cookie: this.cookieHeader() },
    });
    this.keep(res);
    return res;
  }

  postForm(url: string, fields: Record<string, string>, headers: Record<string, string> = {}): Promise<Response> {
    return this.fetch(url, {
      method: "POST",
      headers: { "content-type": "application/x-www-form-urlencoded", ...headers },
      body: new URLSearchParams(fields).toString(),
    });
  }
}

/** The fields of the first auto-submitted form on an HTML page (the LMS's form_post, the tool's DL return). */
export function formOf(html: string): { action: string; fields: Record<string, string> } {
  const action = /<form[^>]*action="([^"]+)"/.exec(html)?.[1];
  if (!action) throw new Error(`no form in page:\n${html.slice(0, 800)}`);
  const fields: Record<string, string> = {};
  for (const m of html.matchAll(/<input type="hidden" name="([^"]+)" value="([^"]*)"/g))
    fields[unescape(m[1]!)] = unescape(m[2]!);
  return { action: unescape(action), fields };
}

export const unescape = (s: string) =>
  s.replace(/&(#\d+|amp|lt|gt|quot|#39);/g, (e, code: string) =>
    code.startsWith("#")
      ? String.fromCharCode(Number(code.slice(1)))
      : (({ amp: "&", lt: "<", gt: ">", quot: '"' } as Record<string, string>)[code] ?? e),
  );

/** The `data-code` a refused launch's page names. */
export const errorCodeOf = (html: string) => /data-code="([a-z_]+)"/.exec(html)?.[1] ?? null;

export interface Registered {
  lms: TestLms;
  clientId: string;
  deploymentId: string;
  platformId: string;
}

/** Starts a test LMS and registers it and the tool with each other (as an administrator would by hand). */
export async function registeredLms(server: TestServer): Promise<Registered> {
  const lms = await startTestLms();
  const base = server.url.replace(/\/$/, "").replace("localhost", "127.0.0.1");
  const tool = lms.setTool({
    loginUrl: `${base}/lti/login`,
    redirectUris: [`${base}/lti/launch`],
    jwksUrl: `${base}/lti/jwks`,
    targetLinkUri: `${base}/lti/launch`,
    deepLinkUrl: `${base}/lti/launch`,
  });
  const p = await savePlatform(server.ctx.db(), {
    issuer: lms.issuer,
    clientId: tool.clientId,
    name: "Test LMS",
    authUrl: lms.urls.auth,
    tokenUrl: lms.urls.token,
    jwksUrl: lms.urls.jwks,
    deploymentIds: [tool.deploymentId],
    source: "cli",
  });
  return { lms, clientId: tool.clientId, deploymentId: tool.deploymentId, platformId: p.id };
}

export const toolBaseOf = (server: TestServer) => server.url.replace(/\/$/, "").replace("localhost", "127.0.0.1");

export interface LaunchOutcome {
  res: Response;
  html: string;
  location: string | null;
}

/**
 * A whole launch as a browser makes it: the LMS page, the tool's login, the LMS's authorization endpoint, the
 * form_post back to the tool. Returns the tool's answer to the form_post.
 */
export async function launchThroughLms(browser: Browser, lmsLaunchUrl: string): Promise<LaunchOutcome> {
  let res = await browser.fetch(lmsLaunchUrl);
  for (let hops = 0; res.status === 302 && hops < 5; hops++) res = await browser.fetch(res.headers.get("location")!);
  const page = await res.text();
  if (res.status !== 200)
    throw new Error(`the LMS's authorization endpoint answered ${res.status}: ${page.slice(0, 400)}`);
  const { action, fields } = formOf(page);
  const post = await browser.postForm(action, fields);
  return { res: post, html: await post.text(), location: post.headers.get("location") };
}

export interface StartedToolLogin {
  state: string;
  nonce: string;
  authUrl: URL;
}

/** Only the tool's half of the login (iss, login_hint, target_link_uri...), returning the state and nonce it made. */
export async function toolLogin(
  browser: Browser,
  toolBase: string,
  params: Record<string, string>,
): Promise<StartedToolLogin> {
  const res = await browser.fetch(`${toolBase}/lti/login?${new URLSearchParams(params).toString()}`);
  const location = res.headers.get("location");
  if (res.status !== 302 || !location)
    throw new Error(`login answered ${res.status}: ${(await res.text()).slice(0, 400)}`);
  const authUrl = new URL(location);
  return { state: authUrl.searchParams.get("state")!, nonce: authUrl.searchParams.get("nonce")!, authUrl };
}

export async function postLaunch(
  browser: Browser,
  toolBase: string,
  fields: Record<string, string>,
): Promise<LaunchOutcome> {
  const res = await browser.postForm(`${toolBase}/lti/launch`, fields);
  return { res, html: await res.text(), location: res.headers.get("location") };
}
