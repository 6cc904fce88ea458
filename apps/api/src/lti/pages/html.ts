// Server-rendered LTI pages (launch relays, errors, the deep-linking picker, set-up and admin pages): a tagged
// template that escapes every interpolated value, one page shell with a strict Content-Security-Policy (the inline
// script and style only with the response's nonce, nothing else inline), and framing as the route allows
// (`res.locals.frameAncestors`, set by the routes from lti/frame-ancestors.ts: these pages live in LMS iframes).
import { randomBytes } from "node:crypto";
import type { Response } from "express";

export class Html {
  constructor(readonly value: string) {}
  toString(): string {
    return this.value;
  }
}

const ESCAPES: Record<string, string> = { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" };
export const escapeHtml = (s: string) => s.replace(/[&<>"']/g, (c) => ESCAPES[c] ?? c);

function render(value: unknown): string {
  if (value instanceof Html) return value.value;
  if (Array.isArray(value)) return value.map(render).join("");
  if (value === null || value === undefined || value === false) return "";
  return escapeHtml(
    typeof value === "string"
      ? value
      : typeof value === "number" || typeof value === "boolean"
        ? String(value)
        : JSON.stringify(value),
  );
}

/** `html\`<p>${text}</p>\``: values are escaped unless they are Html themselves (nested templates, lists). */
export function html(strings: TemplateStringsArray, ...values: unknown[]): Html {
  let out = strings[0] ?? "";
  values.forEach((v, i) => {
    out += render(v) + (strings[i + 1] ?? "");
  });
  return new Html(out);
}

/** JSON for a <script type="application/json"> block: `<` escaped so no value can end the element. */
export const jsonData = (value: unknown) => new Html(JSON.stringify(value).replace(/</g, "\\u003c"));

const STYLE = `
:root { color-scheme: light dark; --fg: #1b1f24; --muted: #57606a; --bg: #fff; --card: #f6f8fa; --line: #d0d7de;
  --accent: #0b5fd6; --bad: #b3261e; --ok: #1a7f37; font-family: system-ui, -apple-system, "Segoe UI", sans-serif; }
@media (prefers-color-scheme: dark) { :root { --fg: #e6edf3; --muted: #9da7b3; --bg: #0d1117; --card: #161b22;
  --line: #30363d; --accent: #4c9bff; --bad: #ff7b72; --ok: #3fb950; } }
body { margin: 0; background: var(--bg); color: var(--fg); line-height: 1.5; }
main { max-width: 860px; margin: 0 auto; padding: 24px 20px 48px; }
h1 { font-size: 1.45rem; margin: 0 0 12px; } h2 { font-size: 1.1rem; margin: 28px 0 8px; }
p, li { max-width: 70ch; } .muted { color: var(--muted); } code, .mono { font-family: ui-monospace, monospace; font-size: .92em; }
.card { background: var(--card); border: 1px solid var(--line); border-radius: 8px; padding: 14px 16px; margin: 12px 0; }
.error { border-left: 4px solid var(--bad); } .ok { border-left: 4px solid var(--ok); }
button, .button { font: inherit; padding: 7px 14px; border-radius: 6px; border: 1px solid var(--accent); background: var(--accent);
  color: #fff; cursor: pointer; text-decoration: none; display: inline-block; }
button.secondary, .button.secondary { background: transparent; color: var(--accent); }
button:focus-visible, a:focus-visible, input:focus-visible, select:focus-visible { outline: 3px solid var(--accent); outline-offset: 2px; }
table { border-collapse: collapse; width: 100%; margin: 8px 0; } th, td { text-align: left; padding: 6px 8px; border-bottom: 1px solid var(--line); vertical-align: top; }
label { display: block; margin: 10px 0 4px; font-weight: 600; } input[type=text], input[type=url], select { font: inherit; width: 100%;
  box-sizing: border-box; padding: 6px 8px; border: 1px solid var(--line); border-radius: 6px; background: var(--bg); color: var(--fg); }
fieldset { border: 1px solid var(--line); border-radius: 8px; margin: 14px 0; } legend { font-weight: 600; padding: 0 6px; }
.choice { display: flex; gap: 10px; align-items: flex-start; padding: 8px 4px; border-bottom: 1px solid var(--line); font-weight: 400; margin: 0; }
.choice:last-child { border-bottom: 0; } .copy { display: flex; gap: 8px; align-items: center; } .copy code { flex: 1; word-break: break-all; }
[role=status] { min-height: 1.5em; }
`;

export interface PageOptions {
  title: string;
  body: Html;
  /** Inline script (the page's nonce is added); it reads its data from <script type="application/json"> blocks. */
  script?: string;
  status?: number;
}

/** Who may frame a page when its route says nothing: this origin only. */
const DEFAULT_FRAME_ANCESTORS = "'self'";

export function sendPage(res: Response, options: PageOptions): void {
  const nonce = randomBytes(16).toString("base64");
  const frameAncestors =
    typeof res.locals["frameAncestors"] === "string" ? res.locals["frameAncestors"] : DEFAULT_FRAME_ANCESTORS;
  res.status(options.status ?? 200);
  res.setHeader("Content-Type", "text/html; charset=utf-8");
  res.setHeader("Cache-Control", "no-store");
  res.setHeader("Referrer-Policy", "no-referrer");
  res.setHeader("X-Content-Type-Options", "nosniff");
  // form-action allows any http(s) target: the deep-linking return posts to the LMS's own URL.
  res.setHeader(
    "Content-Security-Policy",
    `default-src 'self'; script-src 'nonce-${nonce}'; style-src 'nonce-${nonce}'; img-src 'self' data:; ` +
      `connect-src 'self'; form-action 'self' https: http:; base-uri 'none'; object-src 'none'; ` +
      `frame-ancestors ${frameAncestors}`,
  );
  const script = options.script
    ? html`<script nonce="${nonce}">
        ${new Html(options.script)};
      </script>`
    : "";
  res.send(
    html`<!doctype html>
      <html lang="en">
        <head>
          <meta charset="utf-8" />
          <meta name="viewport" content="width=device-width, initial-scale=1" />
          <link rel="icon" href="/favicon.svg" type="image/svg+xml" />
          <title>${options.title} · VolumeVisual</title>
          <style nonce="${nonce}">
            ${new Html(STYLE)}
          </style>
        </head>
        <body>
          <main>${options.body}</main>
          ${script}
        </body>
      </html>`.value,
  );
}
