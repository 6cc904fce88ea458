// Access tokens for the LTI Advantage services (Security Framework 4.1, OAuth 2 client credentials with a JWT
// client assertion, RFC 7523): the tool signs an assertion with its own key, the platform answers with a bearer
// token for the scopes asked. Tokens are cached per platform and scope set until shortly before they expire.
import { z } from "zod";
import type { Db } from "../../db/client.ts";
import { signToolJwt } from "../keys.ts";

export const SCOPES = {
  lineItem: "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem",
  lineItemReadonly: "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem.readonly",
  resultReadonly: "https://purl.imsglobal.org/spec/lti-ags/scope/result.readonly",
  score: "https://purl.imsglobal.org/spec/lti-ags/scope/score",
  memberships: "https://purl.imsglobal.org/spec/lti-nrps/scope/contextmembership.readonly",
  contextGroups: "https://purl.imsglobal.org/spec/lti-gs/scope/contextgroup.readonly",
} as const;

const TIMEOUT_MS = 15_000;
/** A token is used until this long before its expiry, so a request never goes out with one about to lapse. */
const EXPIRY_MARGIN_MS = 60_000;

/** A failed service call: `status` is the platform's HTTP status (absent when it could not be reached). */
export class ServiceError extends Error {
  override name = "ServiceError";
  constructor(
    message: string,
    readonly status: number | null = null,
  ) {
    super(message);
  }
}

export interface ServicePlatform {
  id: string;
  clientId: string;
  tokenUrl: string;
  tokenAudience: string | null;
}

const TokenResponseSchema = z.object({
  access_token: z.string().min(1),
  token_type: z.string().optional(),
  expires_in: z.coerce.number().positive().optional(),
  scope: z.string().optional(),
});

const cache = new Map<string, { token: string; until: number }>();
const keyOf = (platformId: string, scopes: readonly string[]) => `${platformId} ${[...scopes].sort().join(" ")}`;

export async function serviceToken(db: Db, platform: ServicePlatform, scopes: readonly string[]): Promise<string> {
  const key = keyOf(platform.id, scopes);
  const hit = cache.get(key);
  if (hit && hit.until > Date.now()) return hit.token;
  const aud = platform.tokenAudience ?? platform.tokenUrl;
  const assertion = await signToolJwt(
    db,
    { iss: platform.clientId, sub: platform.clientId, aud },
    { expiresInSeconds: 300 },
  );
  const body = new URLSearchParams({
    grant_type: "client_credentials",
    client_assertion_type: "urn:ietf:params:oauth:client-assertion-type:jwt-bearer",
    client_assertion: assertion,
    scope: scopes.join(" "),
  });
  let res: Response;
  try {
    res = await fetch(platform.tokenUrl, {
      method: "POST",
      headers: { "content-type": "application/x-www-form-urlencoded", accept: "application/json" },
      body,
      signal: AbortSignal.timeout(TIMEOUT_MS),
    });
  } catch (err) {
    throw new ServiceError(`the token endpoint ${platform.tokenUrl} could not be reached (${describe(err)})`);
  }
  const text = await res.text();
  if (!res.ok) throw new ServiceError(`the token endpoint answered ${res.status}: ${text.slice(0, 300)}`, res.status);
  const parsed = TokenResponseSchema.safeParse(safeJson(text));
  if (!parsed.success) throw new ServiceError("the token endpoint's answer has no access_token", res.status);
  const lifetimeMs = (parsed.data.expires_in ?? 3600) * 1000;
  cache.set(key, { token: parsed.data.access_token, until: Date.now() + Math.max(0, lifetimeMs - EXPIRY_MARGIN_MS) });
  return parsed.data.access_token;
}

export function forgetServiceToken(platformId: string, scopes: readonly string[]): void {
  cache.delete(keyOf(platformId, scopes));
}

export interface ServiceRequest {
  method?: "GET" | "POST" | "PUT";
  accept?: string;
  contentType?: string;
  body?: unknown;
}

/**
 * One service call with a cached token; a 401 drops the token and retries once with a new one (the platform may
 * have revoked it early).
 */
export async function serviceCall(
  db: Db,
  platform: ServicePlatform,
  scopes: readonly string[],
  url: string,
  request: ServiceRequest = {},
): Promise<Response> {
  for (let attempt = 1; ; attempt++) {
    const token = await serviceToken(db, platform, scopes);
    let res: Response;
    try {
      res = await fetch(url, {
        method: request.method ?? "GET",
        headers: {
          authorization: `Bearer ${token}`,
          ...(request.accept && { accept: request.accept }),
          ...(request.contentType && { "content-type": request.contentType }),
        },
        ...(request.body !== undefined && { body: JSON.stringify(request.body) }),
        signal: AbortSignal.timeout(TIMEOUT_MS),
      });
    } catch (err) {
      throw new ServiceError(`${url} could not be reached (${describe(err)})`);
    }
    if (res.status === 401 && attempt === 1) {
      forgetServiceToken(platform.id, scopes);
      continue;
    }
    return res;
  }
}

export function safeJson(text: string): unknown {
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}

function describe(err: unknown): string {
  if (err instanceof Error) {
    const cause = (err as { cause?: { code?: string } }).cause?.code;
    return cause ? `${err.message}: ${cause}` : err.message;
  }
  return String(err);
}

/** The URL of the next page (RFC 8288 Link header, rel="next"), used by AGS and NRPS containers. */
export function nextLink(res: Response): string | null {
  const header = res.headers.get("link");
  if (!header) return null;
  for (const part of header.split(",")) {
    const m = /<([^>]+)>\s*;(.*)/.exec(part.trim());
    if (m && /rel\s*=\s*"?next"?/i.test(m[2] ?? "")) return m[1] ?? null;
  }
  return null;
}
