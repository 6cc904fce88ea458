// Shows a rich-text source as the student sees it. The HTML comes from renderRichText alone, which sanitizes it
// (sanitize.ts), so setting it as inner HTML is safe; nothing else is ever passed here.
import "katex/dist/katex.min.css";
import "./rich-text.css";
import { useMemo } from "react";
import { renderRichText } from "./render.ts";

export interface RichTextProps {
  source: string;
  /** The folder of the course's uploaded images, e.g. `/api/courses/42/images/`. */
  imageBase?: string;
  className?: string;
}

export function RichText({ source, imageBase, className }: RichTextProps) {
  const html = useMemo(() => renderRichText(source, imageBase === undefined ? {} : { imageBase }), [source, imageBase]);
  const classes = className === undefined ? "rich-text" : `rich-text ${className}`;
  return <div className={classes} dangerouslySetInnerHTML={{ __html: html }} />;
}
