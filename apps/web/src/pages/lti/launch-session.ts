// The session of an LTI launch that cannot use cookies (an LMS iframe in a browser that blocks third-party cookies,
// or a cross-site frame over plain HTTP). The launch hands the session token over in the URL fragment
// (`#vv_session=...`, never sent to any server); this takes it out of the address at once, keeps it for this tab
// (sessionStorage where the browser allows it, else memory) and makes every same-origin /api/ request carry it as
// `Authorization: Bearer` (the API accepts either; apps/api auth/cookies.ts). With cookies this does nothing.
const FRAGMENT = /(?:^#|&)vv_session=([A-Za-z0-9_-]{20,100})(?:&|$)/;
const STORAGE_KEY = "vv_session";

function remember(t: string): void {
  try {
    window.sessionStorage.setItem(STORAGE_KEY, t);
  } catch {
    // Storage blocked in this frame (the usual case here): memory only; a reload needs a new launch.
  }
}

function recall(): string | null {
  try {
    return window.sessionStorage.getItem(STORAGE_KEY);
  } catch {
    return null;
  }
}

/** Wraps fetch so that same-origin API calls carry the token, unless the caller set an Authorization itself. */
export function bearerFetch(original: typeof fetch, bearer: string, origin: string): typeof fetch {
  return (input, init) => {
    const href = typeof input === "string" ? input : input instanceof URL ? input.href : input.url;
    const url = new URL(href, origin);
    if (url.origin !== origin || !url.pathname.startsWith("/api/")) return original(input, init);
    const headers = new Headers(init?.headers ?? (input instanceof Request ? input.headers : undefined));
    if (!headers.has("authorization")) headers.set("authorization", `Bearer ${bearer}`);
    return original(input, { ...init, headers });
  };
}

/** Call once, before the app renders. */
export function takeLaunchSession(): void {
  const m = FRAGMENT.exec(window.location.hash);
  let token: string | null;
  if (m?.[1]) {
    token = m[1];
    remember(token);
    const rest = window.location.hash
      .replace(FRAGMENT, (all) => (all.startsWith("#") ? "#" : "&"))
      .replace(/^#&?$/, "");
    window.history.replaceState(window.history.state, "", window.location.pathname + window.location.search + rest);
  } else {
    token = recall();
  }
  if (token) window.fetch = bearerFetch(window.fetch.bind(window), token, window.location.origin);
}
