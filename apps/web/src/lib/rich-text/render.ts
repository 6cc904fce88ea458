// Rich text for prompts, explanations and feedback: markdown with TeX, to sanitized HTML (docs/rich-text.md).
import { markdownToHtml } from "./markdown.ts";
import { sanitizeRichHtml } from "./sanitize.ts";
import { checkImageBase } from "./url-policy.ts";

export interface RichTextOptions {
  /** The folder of the course's uploaded images, e.g. `/api/courses/42/images/`; without it only https images show. */
  imageBase?: string;
}

/** Sanitized HTML for a rich-text source; safe to put in the page. */
export function renderRichText(source: string, options: RichTextOptions = {}): string {
  const imageBase = options.imageBase === undefined ? undefined : checkImageBase(options.imageBase);
  return sanitizeRichHtml(markdownToHtml(source, imageBase));
}
