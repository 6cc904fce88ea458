// What an uploaded file is, judged by its bytes (image-size reads the magic numbers and the header), never by the
// name or the Content-Type the browser sent: only PNG, JPEG, WebP and GIF pass. SVG never does, whatever it claims:
// an SVG may carry script, and it would run if someone opened the image's URL.
import type { CourseImage } from "@volumevisual/quiz-schema";
import { imageSize } from "image-size";

export interface InspectedImage {
  contentType: CourseImage["contentType"];
  ext: "png" | "jpg" | "webp" | "gif";
  width: number;
  height: number;
}

const KNOWN: Record<string, Omit<InspectedImage, "width" | "height">> = {
  png: { contentType: "image/png", ext: "png" },
  jpg: { contentType: "image/jpeg", ext: "jpg" },
  webp: { contentType: "image/webp", ext: "webp" },
  gif: { contentType: "image/gif", ext: "gif" },
};

/** The image's type and size, or a sentence saying why it is refused. */
export function inspectImage(bytes: Buffer): InspectedImage | { refused: string } {
  const head = bytes.subarray(0, 512).toString("latin1").trimStart().toLowerCase();
  if (head.startsWith("<svg") || (head.startsWith("<?xml") && head.includes("<svg")))
    return { refused: "SVG images are not accepted (they can carry script); export it as PNG instead." };
  let found: { type?: string | undefined; width?: number | undefined; height?: number | undefined };
  try {
    found = imageSize(bytes);
  } catch {
    return { refused: "This file is not an image of a kind we accept: use PNG, JPEG, WebP or GIF." };
  }
  if (found.type === "svg")
    return { refused: "SVG images are not accepted (they can carry script); export it as PNG instead." };
  const known = found.type ? KNOWN[found.type] : undefined;
  if (!known)
    return { refused: `${(found.type ?? "This").toUpperCase()} images are not accepted: use PNG, JPEG, WebP or GIF.` };
  if (!found.width || !found.height) return { refused: "The image's width and height could not be read." };
  return { ...known, width: found.width, height: found.height };
}
