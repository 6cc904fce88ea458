// Question texts (Markdown with `$...$` and `$$...$$` math) as the XHTML that QTI 2.1 items and Moodle's html
// format carry. markdown-it with raw HTML off (an author's `<script>` stays text) and XHTML output; the math is
// kept out of Markdown's hands and written as `\(...\)` and `\[...\]`, the delimiters MathJax (Moodle's filter and
// most QTI players) reads. Only elements QTI 2.1's XHTML subset has are produced: strikethrough (no <s> there) is
// off and table cells lose their style attribute. Links to the course's images are made absolute on `baseUrl`.
import MarkdownIt from "markdown-it";
import { xmlChars } from "./xml-text.ts";

const md = new MarkdownIt("default", { html: false, xhtmlOut: true, linkify: false, typographer: false }).disable(
  "strikethrough",
);

const DISPLAY_MATH = /\$\$([\s\S]+?)\$\$/g;
const INLINE_MATH = /(?<![\\$])\$(?!\s)([^$\n]+?)(?<!\s)\$/g;

interface Protected {
  text: string;
  math: string[];
}

/** Replaces each formula with a token Markdown leaves alone (letters and digits only). */
function protectMath(source: string): Protected {
  const math: string[] = [];
  const keep = (tex: string) => `MATHTOKEN${math.push(tex) - 1}X`;
  const text = source
    .replace(DISPLAY_MATH, (_, tex: string) => keep(`\\[${tex.trim()}\\]`))
    .replace(INLINE_MATH, (_, tex: string) => keep(`\\(${tex}\\)`));
  return { text, math };
}

function restore(html: string, math: readonly string[], baseUrl: string): string {
  const escape = md.utils.escapeHtml;
  return html
    .replace(/MATHTOKEN(\d+)X/g, (_, i: string) => escape(math[Number(i)] ?? ""))
    .replace(/ style="[^"]*"/g, "")
    .replace(/ src="\/api\//g, ` src="${escape(baseUrl)}/api/`)
    .replace(/ href="\/api\//g, ` href="${escape(baseUrl)}/api/`)
    .trim();
}

/** Block XHTML (paragraphs, lists, tables, code) of a Markdown text. */
export function markdownToXhtml(source: string, baseUrl: string): string {
  const { text, math } = protectMath(xmlChars(source));
  return restore(md.render(text), math, baseUrl);
}

/** Inline XHTML (no paragraph around it) of a short Markdown text such as an option. */
export function markdownToInlineXhtml(source: string, baseUrl: string): string {
  const { text, math } = protectMath(xmlChars(source));
  return restore(md.renderInline(text), math, baseUrl);
}

/**
 * The XHTML of `markdownToXhtml` within QTI 2.1's XHTML subset, which has no `title` on links and images and no
 * `start` on ordered lists (qti-v2p1-items.xsd): the titles go (an image keeps its alt text), and a list that
 * starts at another number starts at 1, the one thing QTI cannot say.
 */
export function qtiXhtml(html: string): string {
  return html.replace(/<(a|img)\b([^>]*?) title="[^"]*"/g, "<$1$2").replace(/<ol start="\d+">/g, "<ol>");
}
