import { parseFragment } from "parse5";
import { describe, expect, it } from "vitest";
import { STYLE_DATA_ATTRIBUTE, moveInlineStyles, parseDeclarations } from "./inline-styles.ts";
import { renderRichText } from "./render.ts";

interface Node {
  nodeName: string;
  attrs?: { name: string; value: string }[];
  value?: string;
  childNodes?: Node[];
  content?: Node;
}

/** Every element and text of a fragment as it reaches the page (parse5: the browser's parsing algorithm). */
/** `readMoved`: read the moved data attribute as the style it carries. */
function flatten(html: string, readMoved = false): string[] {
  const out: string[] = [];
  const walk = (n: Node) => {
    if (n.nodeName === "#text") out.push(`text:${n.value}`);
    else if (!n.nodeName.startsWith("#"))
      out.push(
        `${n.nodeName}[${(n.attrs ?? [])
          .map((a) => `${readMoved && a.name === STYLE_DATA_ATTRIBUTE ? "style" : a.name}=${a.value}`)
          .sort()
          .join(" ")}]`,
      );
    for (const c of n.childNodes ?? []) walk(c);
  };
  walk(parseFragment(html));
  return out;
}

const math = 'Opacity $\\alpha(v) = \\frac{v - a}{b^2}$ and $$\\int_0^1 f(x)\\,dx$$ *done* style="x"';

describe("moveInlineStyles", () => {
  it("leaves no style attribute for the page's parser, and changes nothing else", () => {
    const html = renderRichText(math);
    const moved = moveInlineStyles(html);
    const before = flatten(html);
    const after = flatten(moved);
    const elements = (list: string[]) => list.filter((e) => !e.startsWith("text:"));
    expect(elements(before).some((e) => /[[ ]style=/.test(e))).toBe(true);
    expect(elements(after).some((e) => /[[ ]style=/.test(e))).toBe(false);
    // The same tree once the data attribute is read as the style it carries: nothing dropped, nothing added.
    expect(flatten(moved, true)).toEqual(before);
    // Text that merely reads like an attribute stays text.
    expect(after).toContain("text: and ");
    expect(after.some((e) => e.includes('style="x"'))).toBe(true);
  });
});

describe("parseDeclarations", () => {
  it("splits KaTeX's style attributes into property and value pairs, in order", () => {
    expect(parseDeclarations("height:0.6944em;vertical-align:-0.0833em;")).toEqual([
      ["height", "0.6944em"],
      ["vertical-align", "-0.0833em"],
    ]);
    expect(parseDeclarations(" Margin-Right : 0.05em ; ;bad; :x")).toEqual([["margin-right", "0.05em"]]);
  });
});
