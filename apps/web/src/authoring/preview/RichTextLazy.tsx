// RichText (lib/rich-text/, markdown-it, KaTeX and sanitize-html: about 200 KB) loaded when the editor first
// shows rich text, so that opening the editor does not wait for it.
import { lazy, Suspense } from "react";
import type { RichTextProps } from "../../lib/rich-text/RichText.tsx";

const RichText = lazy(() => import("../../lib/rich-text/RichText.tsx").then((m) => ({ default: m.RichText })));

export function RichTextLazy(props: RichTextProps) {
  return (
    <Suspense fallback={<p className="vv-muted">{props.source}</p>}>
      <RichText {...props} />
    </Suspense>
  );
}
