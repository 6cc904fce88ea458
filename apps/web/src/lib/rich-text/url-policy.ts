// Which addresses rich text may link to and which images it may show (docs/rich-text.md, "Links and images").
// Links leave the tool, so only web and mail addresses; images load inside the page, so only the course's own
// uploads (one file name under the base the caller gives) and https, never data:, javascript: or a path that climbs
// out of the course's folder.

/**
 * The folder of a course's uploaded images, which the API serves to members of that course only
 * (apps/api/src/routes/course-images.ts; CourseImage.url is `<this><sha256>.<ext>`).
 */
export const courseImageBase = (courseId: string) => `/api/course-images/${courseId}/`;

/** A folder under /api/ that may hold a course's images, for example `/api/course-images/<courseId>/`. */
const IMAGE_BASE = /^\/api\/(?:[A-Za-z0-9_-]+\/)+$/;
/** One file name in that folder: no slash, no percent escape, no `..`. */
const IMAGE_NAME = /^[A-Za-z0-9_-][A-Za-z0-9._-]{0,199}$/;
const LINK_PROTOCOLS = new Set(["http:", "https:", "mailto:"]);

/** Throws on an image base that is not a same-origin folder under `/api/` (a programming mistake, not user input). */
export function checkImageBase(imageBase: string): string {
  if (!IMAGE_BASE.test(imageBase)) {
    throw new Error(
      `Rich text: the image base must be a folder under /api/ ending in "/", got ${JSON.stringify(imageBase)}`,
    );
  }
  return imageBase;
}

function parseAbsolute(url: string): URL | undefined {
  try {
    return new URL(url);
  } catch {
    return undefined;
  }
}

/** A link target: an absolute http(s) or mailto address. Relative links are refused (they would act on the tool). */
export function isAllowedLink(href: string): boolean {
  const url = parseAbsolute(href);
  if (url === undefined || !LINK_PROTOCOLS.has(url.protocol)) return false;
  return url.protocol === "mailto:" || (url.username === "" && url.password === "");
}

/** An image source: a file of the course's images (when the caller gives their folder) or an https address. */
export function isAllowedImage(src: string, imageBase: string | undefined): boolean {
  if (imageBase !== undefined && src.startsWith(imageBase)) {
    const name = src.slice(imageBase.length);
    return IMAGE_NAME.test(name) && !name.includes("..");
  }
  const url = parseAbsolute(src);
  return url !== undefined && url.protocol === "https:" && url.username === "" && url.password === "";
}
