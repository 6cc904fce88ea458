// The session cookie. HttpOnly always; SameSite=Lax over plain HTTP (local development), and SameSite=None; Secure
// over HTTPS, which an LMS iframe needs (the tool is a third party there; LTI 1.3 implementation guide, "cookies").
import type { Request, Response } from "express";

export const SESSION_COOKIE = "vv_session";

export function isHttps(req: Request, publicUrl: string | undefined): boolean {
  return req.secure || publicUrl?.startsWith("https:") === true;
}

export function setSessionCookie(res: Response, token: string, expiresAt: Date, https: boolean): void {
  res.cookie(SESSION_COOKIE, token, {
    httpOnly: true,
    path: "/",
    expires: expiresAt,
    ...(https ? { sameSite: "none", secure: true, partitioned: true } : { sameSite: "lax" }),
  });
}

export function clearSessionCookie(res: Response, https: boolean): void {
  res.clearCookie(SESSION_COOKIE, {
    httpOnly: true,
    path: "/",
    ...(https ? { sameSite: "none", secure: true, partitioned: true } : { sameSite: "lax" }),
  });
}

/** The session token from the cookie, or from `Authorization: Bearer` (for iframes without third-party cookies). */
export function sessionToken(req: Request): string | null {
  return bearerToken(req) ?? cookieSessionToken(req);
}

/** An `Authorization: Bearer` token; other schemes (Basic, NTLM: browsers send them by themselves) are not ours. */
export function bearerToken(req: Request): string | null {
  const auth = req.get("authorization");
  return auth?.startsWith("Bearer ") ? auth.slice(7).trim() || null : null;
}

/** The session token of the `vv_session` cookie, which the browser attaches to every request, cross-site ones too. */
export function cookieSessionToken(req: Request): string | null {
  const header = req.get("cookie");
  if (!header) return null;
  for (const part of header.split(";")) {
    const eq = part.indexOf("=");
    if (eq < 0) continue;
    if (part.slice(0, eq).trim() === SESSION_COOKIE) {
      const value = part.slice(eq + 1).trim();
      try {
        return decodeURIComponent(value) || null;
      } catch {
        return null;
      }
    }
  }
  return null;
}
