// The allowlist every rich-text HTML goes through before it reaches the page (docs/rich-text.md, "Sanitizing").
// sanitize-html parses with htmlparser2 and writes its own serialization, so it runs the same in the browser and in
// Node with no DOM. Only the elements markdown and KaTeX make are kept; style attributes survive only on KaTeX's
// spans and SVG and only with the properties KaTeX writes, each value a plain length or color (no url(), no
// expression()); SVG keeps only the shapes KaTeX draws (\sqrt, arrows, \cancel) with their geometry.
import sanitizeHtml from "sanitize-html";

const LENGTH = /^-?(?:\d{1,3}(?:\.\d{1,4})?|\.\d{1,4})(?:em)?$/;
const LENGTHS = /^-?(?:\d{1,3}(?:\.\d{1,4})?|\.\d{1,4})(?:em)?(?: -?(?:\d{1,3}(?:\.\d{1,4})?|\.\d{1,4})(?:em)?){0,3}$/;
const COLOR = /^(?:#[0-9a-fA-F]{3,8}|[a-zA-Z]{1,30})$/;

/** The inline style properties KaTeX writes on its spans (katex.renderToString, htmlAndMathml output). */
const KATEX_SPAN_STYLES: Record<string, RegExp[]> = {
  ...Object.fromEntries(
    [
      "height",
      "width",
      "min-width",
      "vertical-align",
      "top",
      "bottom",
      "left",
      "margin-left",
      "margin-right",
      "padding-left",
      "border-width",
      "border-top-width",
      "border-right-width",
      "border-bottom-width",
    ].map((property) => [property, [LENGTH]]),
  ),
  margin: [LENGTHS],
  position: [/^relative$/],
  "border-style": [/^solid$/],
  "border-right-style": [/^solid$/],
  color: [COLOR],
  "background-color": [COLOR],
  "border-color": [COLOR],
};

const MATHML_TAGS = [
  "math",
  "semantics",
  "annotation",
  "mrow",
  "mi",
  "mn",
  "mo",
  "ms",
  "mtext",
  "mspace",
  "msqrt",
  "mroot",
  "mfrac",
  "msub",
  "msup",
  "msubsup",
  "munder",
  "mover",
  "munderover",
  "mtable",
  "mtr",
  "mtd",
  "mstyle",
  "mpadded",
  "menclose",
  "mphantom",
];

export const SANITIZE_OPTIONS: sanitizeHtml.IOptions = {
  allowedTags: [
    ...["p", "br", "hr", "h1", "h2", "h3", "h4", "h5", "h6", "strong", "em", "s", "code", "pre", "blockquote"],
    ...["ul", "ol", "li", "a", "img", "table", "thead", "tbody", "tr", "th", "td", "span", "div"],
    ...MATHML_TAGS,
    ...["svg", "path", "line"],
  ],
  allowedAttributes: {
    a: ["href", "title", "target", "rel"],
    img: ["src", "alt", "title", "loading", "referrerpolicy"],
    ol: ["start"],
    th: ["style"],
    td: ["style"],
    code: ["class"],
    span: ["class", "style", "aria-hidden", "title"],
    div: ["class"],
    math: ["xmlns", "display"],
    annotation: ["encoding"],
    mi: ["mathvariant"],
    mtext: ["mathvariant"],
    mo: [
      "stretchy",
      "fence",
      "separator",
      "minsize",
      "maxsize",
      "lspace",
      "rspace",
      "accent",
      "largeop",
      "movablelimits",
    ],
    mover: ["accent"],
    munder: ["accentunder"],
    munderover: ["accent", "accentunder"],
    mstyle: ["mathcolor", "mathbackground", "scriptlevel", "displaystyle", "mathsize"],
    mtable: ["rowspacing", "columnalign", "columnspacing", "columnlines", "rowlines", "frame", "framespacing"],
    mtd: ["columnalign"],
    mpadded: ["height", "depth", "voffset", "width", "lspace", "mathbackground"],
    mspace: ["width", "height", "depth", "mathbackground", "linebreak"],
    menclose: ["notation"],
    mfrac: ["linethickness"],
    // htmlparser2 lowercases names; the browser's parser gives SVG attributes their case back.
    svg: ["xmlns", "width", "height", "viewbox", "preserveaspectratio", "style"],
    path: ["d"],
    line: ["x1", "y1", "x2", "y2", "stroke-width"],
  },
  allowedClasses: {
    code: [/^language-[\w-]+$/],
    span: [/^[a-z][a-z0-9-]*$/],
    div: [/^rich-text-[a-z-]+$/],
  },
  allowedStyles: {
    span: KATEX_SPAN_STYLES,
    svg: { width: [LENGTH] },
    th: { "text-align": [/^(?:left|right|center)$/] },
    td: { "text-align": [/^(?:left|right|center)$/] },
  },
  allowedSchemes: ["http", "https", "mailto"],
  allowedSchemesByTag: { img: ["https"] },
  allowedSchemesAppliedToAttributes: ["href", "src"],
  allowProtocolRelative: false,
  // Elements whose content is not text for the reader: dropped whole, content included.
  nonTextTags: [
    "script",
    "style",
    "textarea",
    "option",
    "noscript",
    "title",
    "xmp",
    "iframe",
    "noembed",
    "noframes",
    "template",
    "object",
    "embed",
  ],
  disallowedTagsMode: "discard",
  transformTags: {
    // Every link opens outside the tool's frame and cannot reach back to it, whoever made it.
    a: (tagName, attribs) => ({ tagName, attribs: { ...attribs, target: "_blank", rel: "noopener noreferrer" } }),
  },
};

/** Keeps only what the allowlist above allows of an HTML fragment. */
export function sanitizeRichHtml(html: string): string {
  return sanitizeHtml(html, SANITIZE_OPTIONS);
}
