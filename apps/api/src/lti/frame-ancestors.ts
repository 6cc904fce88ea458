// Who may frame the tool's pages (Content-Security-Policy frame-ancestors). The LMS shows VolumeVisual in an iframe,
// and its page's origin is not always an origin the registration names: a school's cloud Canvas runs on
// school.instructure.com or its own domain (canvas.school.edu) while its issuer is canvas.instructure.com and its
// endpoints are on sso.canvaslms.com. So the pages where a click changes something (the web app, the deep-linking
// and link set-up pickers) may be framed by:
//   - this origin itself;
//   - the origins of every registration's issuer and authorization endpoint;
//   - every *.instructure.com host where a registration's issuer is cloud Canvas's;
//   - the LMS origins that registration's own signed launches named (launch_presentation.return_url, the deep
//     linking return URL, the AGS and NRPS endpoints, tool_platform.url), learned at each launch. A form post's
//     Origin header is not used: anyone holding a launch of their own could send it with any Origin.
// Pages that only relay a launch (the login and platform-storage pages, launch errors) have nothing to click that
// changes anything, and must work in a frame the tool has not seen yet (the first launch from a new Canvas domain
// starts there), so they may be framed by any page; the admin pages by none.
import type { Db } from "../db/client.ts";
import type { Launch } from "./claims.ts";

/** The relay pages: framed by any http(s) page. */
export const ANY_FRAME = "*";
export const NO_FRAME = "'none'";
export const SELF_FRAME = "'self'";

/** How many launch-named origins one registration keeps (the newest; an LMS has a handful of hosts). */
const MAX_LEARNED = 20;
/** Another API process's registration or launch shows here within this long. */
const CACHE_MS = 5_000;

const CLOUD_CANVAS = /^canvas(\.beta|\.test)?\.instructure\.com$/;

const cache = new WeakMap<Db, { value: string; until: number }>();

/** The origin of an http(s) URL as CSP writes a source, or null. */
export function originOf(url: string | null | undefined): string | null {
  if (!url || !URL.canParse(url)) return null;
  const u = new URL(url);
  return u.protocol === "https:" || u.protocol === "http:" ? u.origin : null;
}

/** The frame-ancestors sources of the pages LMSs frame (see the top of this file). */
export async function lmsFrameAncestors(db: Db): Promise<string> {
  const hit = cache.get(db);
  if (hit && hit.until > Date.now()) return hit.value;
  const platforms = await db.ltiPlatform.findMany({ select: { issuer: true, authUrl: true, frameOrigins: true } });
  const sources = new Set<string>([SELF_FRAME]);
  for (const p of platforms) {
    for (const o of [originOf(p.issuer), originOf(p.authUrl), ...p.frameOrigins.map(originOf)]) if (o) sources.add(o);
    if (URL.canParse(p.issuer) && CLOUD_CANVAS.test(new URL(p.issuer).hostname))
      sources.add("https://*.instructure.com");
  }
  const value = [...sources].join(" ");
  cache.set(db, { value, until: Date.now() + CACHE_MS });
  return value;
}

/** After a registration changes here: the next page uses the new list. */
export function forgetFrameAncestors(db: Db): void {
  cache.delete(db);
}

/** The LMS origins a verified launch names in its signed claims. */
export function launchOrigins(launch: Launch): string[] {
  const urls = [
    launch.launchPresentation?.return_url,
    launch.deepLinking?.deep_link_return_url,
    launch.ags?.lineitems,
    launch.ags?.lineitem,
    launch.nrps?.context_memberships_url,
    launch.toolPlatform?.url,
  ];
  return [...new Set(urls.map(originOf).filter((o): o is string => o !== null))];
}

/** Remembers the LMS origins of a verified launch for its registration (kept: the newest MAX_LEARNED). */
export async function learnFrameOrigins(db: Db, platformId: string, launch: Launch): Promise<void> {
  const origins = launchOrigins(launch);
  if (origins.length === 0) return;
  const platform = await db.ltiPlatform.findUnique({ where: { id: platformId }, select: { frameOrigins: true } });
  if (!platform || origins.every((o) => platform.frameOrigins.includes(o))) return;
  const next = [...platform.frameOrigins.filter((o) => !origins.includes(o)), ...origins].slice(-MAX_LEARNED);
  await db.ltiPlatform.update({ where: { id: platformId }, data: { frameOrigins: next } });
  forgetFrameAncestors(db);
}
