// A parameter answer rendered by the server (/api/render) beside the question's reference image, as the results
// page and staff's answer view show them before the grader has its own images: each asked for at the size it is
// shown times the screen's pixel ratio, within the render budget, and shown no larger than its pixels
// (sharp-size.ts), so neither is a small image stretched across the column.
import type { RenderMode, RenderParams } from "@volumevisual/quiz-schema";
import { renderImageUrl } from "@volumevisual/renderer/core";
import { useRef } from "react";
import { useElementSize } from "../../lib/dom/use-element-size.ts";
import { sharpSize } from "./sharp-size.ts";
import "./answer-renderings.css";

const GAP = 10;

export function AnswerRenderings(props: {
  params: RenderParams;
  mode: RenderMode;
  /** The reference image at a size, or null where the question shows none. */
  referenceUrl: ((size: number) => string) | null;
  alt: string;
  caption: string;
  lazy?: boolean;
}) {
  const box = useRef<HTMLDivElement>(null);
  const measured = useElementSize(box);
  const count = props.referenceUrl ? 2 : 1;
  const ratio = measured && measured.width > 0 ? measured.deviceWidth / measured.width : 1;
  const size = measured ? sharpSize((measured.width - GAP * (count - 1)) / count, ratio) : null;
  const loading = props.lazy ? "lazy" : undefined;
  return (
    <div ref={box} className="vv-answer-renderings" style={{ gap: GAP }}>
      {size && (
        <>
          <figure className="vv-answer-renderings__figure" style={{ width: size.display }}>
            <img
              src={renderImageUrl(props.params, { mode: props.mode, width: size.render, height: size.render })}
              alt={props.alt}
              width={size.display}
              height={size.display}
              loading={loading}
            />
            <figcaption>{props.caption}</figcaption>
          </figure>
          {props.referenceUrl && (
            <figure className="vv-answer-renderings__figure" style={{ width: size.display }}>
              <img
                src={props.referenceUrl(size.reference)}
                alt="The reference image"
                width={size.display}
                height={size.display}
                loading={loading}
              />
              <figcaption>Reference</figcaption>
            </figure>
          )}
        </>
      )}
    </div>
  );
}
