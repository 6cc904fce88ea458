// The app's Content-Security-Policy (apps/api routes/static.ts) has `style-src 'self'`, which refuses every style
// attribute the HTML parser meets (in the page, and in a DOMParser document too, which inherits the policy), and
// KaTeX positions its glyphs with style attributes. Styles set through the CSSOM are not governed by that policy.
// So the sanitized HTML's style attributes are renamed to `data-vv-style` before it reaches the page, and once the
// nodes are in, each declaration is applied with `style.setProperty`. Only declarations the sanitizer let through
// (sanitize.ts, its allowed KaTeX styles) ever get this far.
import sanitizeHtml from "sanitize-html";

export const STYLE_DATA_ATTRIBUTE = "data-vv-style";

/** One `property: value` pair of a style attribute, in order. */
export function parseDeclarations(style: string): [string, string][] {
  const out: [string, string][] = [];
  for (const part of style.split(";")) {
    const colon = part.indexOf(":");
    if (colon <= 0) continue;
    const property = part.slice(0, colon).trim().toLowerCase();
    const value = part.slice(colon + 1).trim();
    if (property !== "" && value !== "") out.push([property, value]);
  }
  return out;
}

/**
 * Already sanitized HTML with every `style` attribute renamed to `data-vv-style`; nothing else changes (the same
 * parser and serializer as the sanitizer's, with everything allowed, so it is the identity otherwise).
 */
export function moveInlineStyles(sanitizedHtml: string): string {
  if (!sanitizedHtml.includes("style=")) return sanitizedHtml;
  return sanitizeHtml(sanitizedHtml, {
    allowedTags: false,
    allowedAttributes: false,
    // Everything is allowed because the input is the sanitizer's own output; this pass only renames.
    allowVulnerableTags: true,
    transformTags: {
      "*": (tagName, attribs) => {
        const { style, ...rest } = attribs;
        return { tagName, attribs: style === undefined ? rest : { ...rest, [STYLE_DATA_ATTRIBUTE]: style } };
      },
    },
  });
}

/** Applies the moved declarations under `root` through the CSSOM. */
export function applyMovedStyles(root: HTMLElement): void {
  for (const el of root.querySelectorAll(`[${STYLE_DATA_ATTRIBUTE}]`)) {
    const style = (el as HTMLElement | SVGElement).style;
    for (const [property, value] of parseDeclarations(el.getAttribute(STYLE_DATA_ATTRIBUTE) ?? ""))
      style.setProperty(property, value);
  }
}
