// Where the sign-in page sends someone back to: the `next` parameter, but only when it is a path of this app.
// Anything that could leave the origin is refused (no open redirect): a scheme ("https://evil.example",
// "javascript:"), a protocol-relative "//evil.example", and the backslash forms browsers read as "//"
// ("/\evil", "\\evil"), as are control characters, which URL parsing strips. Server paths (/api, /lti, /datasets)
// and the sign-in page itself are refused too: they are never somewhere to land after signing in.
import { matchRoute } from "../router/routes.ts";

const SERVER_PATH = /^\/(api|lti|datasets)(\/|$)/;

/** `raw` as a same-origin app path with its query and hash, or null when it is not one. */
export function safeReturnPath(raw: string | null | undefined): string | null {
  if (!raw || raw.length > 2000) return null;
  if (!raw.startsWith("/") || raw.startsWith("//") || raw.includes("\\")) return null;
  // eslint-disable-next-line no-control-regex -- refusing control characters is the point
  if (/[\u0000-\u001f\u007f]/.test(raw)) return null;
  const base = "https://volumevisual.invalid";
  let url: URL;
  try {
    url = new URL(raw, base);
  } catch {
    return null;
  }
  if (url.origin !== base) return null;
  if (SERVER_PATH.test(url.pathname) || matchRoute(url.pathname).name === "sign-in") return null;
  return url.pathname + url.search + url.hash;
}

/** The sign-in page's address, coming back to `path` (when that is somewhere to come back to). */
export function signInPath(path?: string | null): string {
  const next = safeReturnPath(path);
  return next && next !== "/" ? `/sign-in?next=${encodeURIComponent(next)}` : "/sign-in";
}
