import { parseFragment, serialize } from "parse5";
import { describe, expect, it } from "vitest";
import { markdownToHtml } from "./markdown.ts";
import { renderRichText } from "./render.ts";
import { sanitizeRichHtml } from "./sanitize.ts";
import { findLeaks } from "./testing/find-leaks.ts";
import { XSS_CORPUS } from "./testing/xss-corpus.ts";

const imageBase = "/api/courses/7/images/";
const entries = XSS_CORPUS.map((source, index) => [index, source] as const);
const leaking = (render: (source: string) => string) =>
  XSS_CORPUS.filter((source) => findLeaks(render(source)).length > 0);

describe("the rich-text XSS corpus", () => {
  it("holds 104 attack strings", () => {
    expect(XSS_CORPUS.length).toBe(104);
  });

  it.each(entries)("renders entry %i safely: %s", (_index, source) => {
    expect(findLeaks(renderRichText(source, { imageBase }))).toEqual([]);
  });

  it.each(entries)("the sanitizer alone makes raw HTML entry %i safe: %s", (_index, source) => {
    expect(findLeaks(sanitizeRichHtml(source))).toEqual([]);
  });

  it("bites: without the sanitizer, the raw entries leak", () => {
    // The control that the corpus and findLeaks catch what they are meant to: the same entries as raw HTML reach the
    // page unsanitized.
    expect(leaking((source) => source).length).toBe(73);
  });

  it("the markdown layer alone (no sanitizer) keeps raw HTML as text and refuses bad links and images", () => {
    expect(leaking((source) => markdownToHtml(source, imageBase))).toEqual([]);
  });
});

/**
 * An HTML fragment as the browser reads it, with inline styles written one way (KaTeX ends them with ";"). The one
 * thing the sanitizer drops on purpose, the border style of \fcolorbox on MathML's <mpadded> (that copy is for
 * screen readers and is not seen), is dropped here too.
 */
function normalized(html: string): string {
  const fragment = parseFragment(html);
  const walk = (node: { nodeName?: string; attrs?: { name: string; value: string }[]; childNodes?: unknown[] }) => {
    if (node.nodeName === "mpadded" && node.attrs)
      node.attrs = node.attrs.filter((attribute) => attribute.name !== "style");
    for (const attribute of node.attrs ?? []) {
      if (attribute.name === "style") {
        attribute.value = attribute.value
          .split(";")
          .map((declaration) => declaration.replace(/\s+/g, ""))
          .filter((declaration) => declaration !== "")
          .join(";");
      }
    }
    node.attrs?.sort((a, b) => a.name.localeCompare(b.name));
    for (const child of node.childNodes ?? []) walk(child as typeof node);
  };
  walk(fragment);
  return serialize(fragment);
}

describe("the sanitizer keeps KaTeX's output whole", () => {
  const formulas = [
    "\\sqrt{3}\\cdot 128",
    "\\frac{a}{b}",
    "\\overrightarrow{AB}",
    "\\widehat{xyz}",
    "\\color{red}{x} + \\textcolor{#0a0}{y}",
    "\\begin{pmatrix}1&2\\\\3&4\\end{pmatrix}",
    "\\int_0^1 f(x)\\,dx = \\sum_{i=1}^n w_i",
    "\\cancel{x}\\bcancel{y}\\xcancel{z}",
    "\\boxed{x}\\colorbox{yellow}{y}\\fcolorbox{red}{blue}{z}",
    "\\underbrace{abc}_{n}\\xrightarrow{f}",
    "\\begin{array}{|c|c|}\\hline a&b\\\\\\hline\\end{array}",
    "\\left(\\frac{1}{2}\\right)\\hspace{1em}\\raisebox{0.5em}{x}\\kern2em x",
    "\\mathbb{R}^3 \\vec{v}\\cdot\\hat{n} \\not= 0",
  ];
  it.each(formulas)("inline and display: %s", (tex) => {
    for (const source of [`$${tex}$`, `$$\n${tex}\n$$`]) {
      const raw = markdownToHtml(source, undefined);
      expect(raw).toContain('class="katex');
      expect(normalized(renderRichText(source))).toBe(normalized(raw));
    }
  });
});
