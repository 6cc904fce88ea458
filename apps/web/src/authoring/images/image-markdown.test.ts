// What "Insert image" puts in a text is what the student then sees: the alt text whole, whatever characters it
// has, and the image itself (the course image URL passes the rich text's image policy).
import { describe, expect, it } from "vitest";
import { renderRichText } from "../../lib/rich-text/render.ts";
import { courseImageBase } from "../../lib/rich-text/url-policy.ts";
import { imageMarkdown } from "./image-markdown.ts";

const course = "0b7e4c52-6f1d-4a7e-9d2b-3c1f8e5a9b10";
const url = `/api/course-images/${course}/${"c".repeat(64)}.png`;

describe("imageMarkdown", () => {
  it("escapes brackets and backslashes and flattens line breaks", () => {
    expect(imageMarkdown("  A [slice]\nof C:\\data ", url)).toBe(`![A \\[slice\\] of C:\\\\data](${url})`);
  });

  it("renders to the image with the alt text as typed", () => {
    const html = renderRichText(imageMarkdown("Slice 3] of C:\\data", url), { imageBase: courseImageBase(course) });
    expect(html).toBe(
      `<p><img src="${url}" alt="Slice 3] of C:\\data" loading="lazy" referrerpolicy="no-referrer" /></p>\n`,
    );
  });
});
