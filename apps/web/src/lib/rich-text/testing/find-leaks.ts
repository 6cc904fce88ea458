// What of an HTML fragment could run script or leave the allowlist, judged the way a browser would read it: the
// fragment is parsed by parse5 (the WHATWG HTML parsing algorithm, with SVG and MathML foreign content), not by the
// sanitizer's own parser. This list is written from docs/rich-text.md on its own, not taken from sanitize.ts, so a
// too-wide sanitizer allowlist shows here.
import { parseFragment } from "parse5";

const ELEMENTS = new Set([
  ...["p", "br", "hr", "h1", "h2", "h3", "h4", "h5", "h6", "strong", "em", "s", "code", "pre", "blockquote"],
  ...["ul", "ol", "li", "a", "img", "table", "thead", "tbody", "tr", "th", "td", "span", "div"],
  ...["math", "semantics", "annotation", "mrow", "mi", "mn", "mo", "ms", "mtext", "mspace", "msqrt", "mroot"],
  ...["mfrac", "msub", "msup", "msubsup", "munder", "mover", "munderover", "mtable", "mtr", "mtd", "mstyle"],
  ...["mpadded", "menclose", "mphantom", "svg", "path", "line"],
]);

const ATTRIBUTES = new Set([
  ...["href", "title", "target", "rel", "src", "alt", "loading", "referrerpolicy", "start", "style", "class"],
  ...["aria-hidden", "xmlns", "display", "encoding", "mathvariant", "stretchy", "fence", "separator", "minsize"],
  ...["maxsize", "lspace", "rspace", "accent", "largeop", "movablelimits", "accentunder", "mathcolor"],
  ...["mathbackground", "scriptlevel", "displaystyle", "mathsize", "rowspacing", "columnalign", "columnspacing"],
  ...["columnlines", "rowlines", "frame", "framespacing", "height", "depth", "voffset", "width", "linebreak"],
  ...["notation", "linethickness", "viewBox", "preserveAspectRatio", "d", "x1", "y1", "x2", "y2", "stroke-width"],
]);

const URL_ATTRIBUTES = new Set(["href", "src"]);
const STYLED_ELEMENTS = new Set(["span", "svg", "th", "td"]);
// sanitize-html does not see nesting, so an <a> inside <svg> stays (an SVG link, under the same URL rules as any).
const SVG_CHILDREN = new Set(["path", "line", "a"]);
const DANGEROUS_CSS = /url\(|expression|javascript|@import|\\|\/\*|behavior|-moz-binding/i;

interface ParsedNode {
  nodeName: string;
  tagName?: string;
  attrs?: { name: string; value: string; prefix?: string }[];
  childNodes?: ParsedNode[];
  content?: ParsedNode;
  parentNode?: ParsedNode | null;
}

/** The scheme a browser would see: it drops ASCII whitespace and control characters before reading it. */
function urlScheme(value: string): string | undefined {
  // eslint-disable-next-line no-control-regex
  const cleaned = value.replace(/[\u0000-\u0020\u007f]/g, "");
  if (cleaned.startsWith("//") || cleaned.startsWith("\\\\") || cleaned.startsWith("/\\")) return "protocol-relative";
  return /^([a-zA-Z][a-zA-Z0-9+.-]*):/.exec(cleaned)?.[1]?.toLowerCase();
}

function attributeLeak(element: string, name: string, value: string): string | undefined {
  if (/^on/i.test(name)) return `event handler ${element}[${name}]`;
  if (!ATTRIBUTES.has(name)) return `attribute ${element}[${name}]`;
  if (URL_ATTRIBUTES.has(name)) {
    const scheme = urlScheme(value);
    if (scheme !== undefined && !["http", "https", "mailto"].includes(scheme))
      return `${scheme}: URL in ${element}[${name}]`;
  }
  if (name === "style") {
    if (!STYLED_ELEMENTS.has(element)) return `style on ${element}`;
    if (DANGEROUS_CSS.test(value)) return `dangerous CSS in ${element}[style]: ${value}`;
  }
  return undefined;
}

/** Every way the fragment leaves the allowlist, one line each; empty when it is safe. */
export function findLeaks(html: string): string[] {
  const leaks: string[] = [];
  const visit = (node: ParsedNode, parent: string | undefined) => {
    if (node.tagName !== undefined) {
      const element = node.tagName;
      if (!ELEMENTS.has(element)) leaks.push(`element <${element}>`);
      if (parent === "svg" && !SVG_CHILDREN.has(element)) leaks.push(`<${element}> inside <svg>`);
      for (const attribute of node.attrs ?? []) {
        const name =
          attribute.prefix === undefined || attribute.prefix === ""
            ? attribute.name
            : `${attribute.prefix}:${attribute.name}`;
        const leak = attributeLeak(element, name, attribute.value);
        if (leak !== undefined) leaks.push(leak);
      }
    }
    for (const child of node.childNodes ?? []) visit(child, node.tagName ?? parent);
    if (node.content !== undefined) visit(node.content, node.tagName);
  };
  visit(parseFragment(html), undefined);
  return leaks;
}
