import { createElement } from "react";
import { renderToStaticMarkup } from "react-dom/server";
import { describe, expect, it } from "vitest";
import { REFUSED_IMAGE_TITLE } from "./markdown.ts";
import { renderRichText } from "./render.ts";
import { RichText } from "./RichText.tsx";
import { courseImageBase } from "./url-policy.ts";

const imageBase = "/api/courses/42/images/";
const render = (source: string) => renderRichText(source, { imageBase });
const refused = (alt: string) => `<span class="rich-text-refused-image" title="${REFUSED_IMAGE_TITLE}">${alt}</span>`;

describe("rich text", () => {
  it("renders headings, emphasis, lists and code", () => {
    expect(render("## Step 1\n\n*Set* the **isovalue** to `0.5`:\n\n1. open\n2. drag\n\n- a\n\n```\nx < 1\n```")).toBe(
      "<h2>Step 1</h2>\n<p><em>Set</em> the <strong>isovalue</strong> to <code>0.5</code>:</p>\n" +
        "<ol>\n<li>open</li>\n<li>drag</li>\n</ol>\n<ul>\n<li>a</li>\n</ul>\n<pre><code>x &lt; 1\n</code></pre>\n",
    );
  });

  it("keeps raw HTML as text", () => {
    expect(render('<b onclick="x()">bold</b>')).toBe('<p>&lt;b onclick="x()"&gt;bold&lt;/b&gt;</p>\n');
  });

  it("renders inline math as KaTeX markup and leaves prices alone", () => {
    const html = render("The diagonal is $\\sqrt{3}\\,a$ long; it costs $5 and $10.");
    expect(html.match(/<span class="katex">/g)?.length).toBe(1);
    expect(html).toContain('<annotation encoding="application/x-tex">\\sqrt{3}\\,a</annotation>');
    expect(html).toContain('<span class="mord sqrt">');
    expect(html).toContain("<path d=");
    expect(html).toMatch(/<\/span> long; it costs \$5 and \$10\.<\/p>\n$/);
    expect(render("Fees: US$5 and US$6.")).toBe("<p>Fees: US$5 and US$6.</p>\n");
  });

  it("renders $$ blocks and inline $$ in display mode", () => {
    const block = render("$$\n\\frac{1}{2}\n$$");
    expect(
      block.startsWith('<div class="rich-text-math-display"><span class="katex-display"><span class="katex">'),
    ).toBe(true);
    expect(block).toContain('<math xmlns="http://www.w3.org/1998/Math/MathML" display="block">');
    expect(render("so $$x^2$$ here")).toContain('<p>so <span class="katex-display">');
  });

  it("shows a bad formula's TeX and the reason where it stands", () => {
    expect(render("bad $\\frac{1$ here")).toBe(
      '<p>bad <span class="rich-text-math-error"><code>\\frac{1</code> <span class="rich-text-math-error-reason">' +
        "(TeX error: Unexpected end of input in a macro argument, expected '}')</span></span> here</p>\n",
    );
    expect(render("$\\notacommand{x}$")).toContain("(TeX error: Undefined control sequence: \\notacommand)");
  });

  it("does not let TeX make links, classes or huge boxes", () => {
    expect(render("$\\href{https://example.org}{x}$")).not.toMatch(/<a[\s>]/);
    const rule = render("$\\rule{500em}{500em}$");
    expect(rule).toContain("border-right-width:20em");
    expect(rule).toContain("border-top-width:20em");
  });

  it("shows the course's images and https images, and refused ones as their alt text", () => {
    expect(render("![A slice](/api/courses/42/images/slice-1.png)")).toBe(
      '<p><img src="/api/courses/42/images/slice-1.png" alt="A slice" loading="lazy" referrerpolicy="no-referrer" /></p>\n',
    );
    expect(render('![CT](https://example.org/ct.png "Head")')).toBe(
      '<p><img src="https://example.org/ct.png" alt="CT" title="Head" loading="lazy" referrerpolicy="no-referrer" /></p>\n',
    );
    expect(render("![Other course](/api/courses/43/images/a.png)")).toBe(`<p>${refused("Other course")}</p>\n`);
    expect(render("![Plain http](http://example.org/a.png)")).toBe(`<p>${refused("Plain http")}</p>\n`);
    expect(render("![Up](/api/courses/42/images/../secret.png)")).toBe(`<p>${refused("Up")}</p>\n`);
    expect(render("![Data](data:image/png;base64,iVBORw0KGgo=)")).toBe(`<p>${refused("Data")}</p>\n`);
    expect(renderRichText("![Course](/api/courses/42/images/a.png)")).toBe(`<p>${refused("Course")}</p>\n`);
  });

  it("shows an uploaded course image (CourseImage.url) under courseImageBase, and not another course's", () => {
    const course = "0b7e4c52-6f1d-4a7e-9d2b-3c1f8e5a9b10";
    const other = "5d2a1f93-8c4e-4b6a-a0f7-1e9c3b2d4f68";
    const file = `${"ab12".repeat(16)}.png`;
    const at = (source: string) => renderRichText(source, { imageBase: courseImageBase(course) });
    expect(courseImageBase(course)).toBe(`/api/course-images/${course}/`);
    expect(at(`![Slice](/api/course-images/${course}/${file})`)).toBe(
      `<p><img src="/api/course-images/${course}/${file}" alt="Slice" loading="lazy" referrerpolicy="no-referrer" /></p>\n`,
    );
    expect(at(`![Theirs](/api/course-images/${other}/${file})`)).toBe(`<p>${refused("Theirs")}</p>\n`);
    expect(at(`![Up](/api/course-images/${course}/../${other}/${file})`)).toBe(`<p>${refused("Up")}</p>\n`);
  });

  it("refuses an image base outside /api/", () => {
    expect(() => renderRichText("x", { imageBase: "https://evil.example/" })).toThrow(/image base must be a folder/);
  });

  it("opens http(s) and mailto links outside the tool, and keeps other links as text", () => {
    expect(render("[docs](https://example.org/a?b=1) <mailto:ta@example.org> see https://example.org/b.")).toBe(
      '<p><a href="https://example.org/a?b=1" target="_blank" rel="noopener noreferrer">docs</a> ' +
        '<a href="mailto:ta@example.org" target="_blank" rel="noopener noreferrer">mailto:ta@example.org</a> see ' +
        '<a href="https://example.org/b" target="_blank" rel="noopener noreferrer">https://example.org/b</a>.</p>\n',
    );
    expect(render("[logout](/api/session/logout) [ftp](ftp://example.org)")).toBe("<p>logout ftp</p>\n");
  });
});

describe("RichText", () => {
  it("puts the sanitized HTML in a rich-text block", () => {
    expect(renderToStaticMarkup(createElement(RichText, { source: "*hi* <script>x</script>", imageBase }))).toBe(
      '<div class="rich-text"><p><em>hi</em> &lt;script&gt;x&lt;/script&gt;</p>\n</div>',
    );
    expect(renderToStaticMarkup(createElement(RichText, { source: "$x$", className: "prompt" }))).toMatch(
      /^<div class="rich-text prompt"><p><span class="katex">.* data-vv-style="height:/,
    );
  });
});
