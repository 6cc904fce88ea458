// Shows a rich-text source as the student sees it. The HTML comes from renderRichText alone, which sanitizes it
// (sanitize.ts), so setting it as inner HTML is safe; nothing else is ever passed here. Its style attributes travel
// as data attributes and are applied through the CSSOM (inline-styles.ts), so KaTeX's layout survives the page's
// Content-Security-Policy.
import "katex/dist/katex.min.css";
import "./rich-text.css";
import { useLayoutEffect, useMemo, useRef } from "react";
import { applyMovedStyles, moveInlineStyles } from "./inline-styles.ts";
import { renderRichText } from "./render.ts";

export interface RichTextProps {
  source: string;
  /** The folder of the course's uploaded images, e.g. `/api/courses/42/images/`. */
  imageBase?: string;
  className?: string;
}

export function RichText({ source, imageBase, className }: RichTextProps) {
  const html = useMemo(
    () => moveInlineStyles(renderRichText(source, imageBase === undefined ? {} : { imageBase })),
    [source, imageBase],
  );
  const classes = className === undefined ? "rich-text" : `rich-text ${className}`;
  const ref = useRef<HTMLDivElement>(null);
  useLayoutEffect(() => {
    if (ref.current) applyMovedStyles(ref.current);
  }, [html]);
  return <div ref={ref} className={classes} dangerouslySetInnerHTML={{ __html: html }} />;
}
