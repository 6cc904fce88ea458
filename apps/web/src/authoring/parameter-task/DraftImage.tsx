// A server-rendered image of drafted settings with its state in words: rendering (with a progress bar), ready,
// out of date while a newer one renders, or why it could not be made and a retry.
import type { DraftRenderRequest } from "@volumevisual/quiz-schema";
import { useDraftImage } from "./use-draft-image.ts";

export interface DraftImageProps {
  params: unknown;
  mode: DraftRenderRequest["mode"];
  size: DraftRenderRequest["size"];
  alt: string;
  className?: string;
}

export function DraftImage(props: DraftImageProps) {
  const image = useDraftImage(props.params, props.mode, props.size);
  return (
    <figure
      className={`vv-pt-image ${props.className ?? ""}`}
      data-state={image.status}
      aria-busy={image.status === "rendering"}
    >
      <div className="vv-pt-image__frame">
        {image.url && <img src={image.url} alt={props.alt} data-stale={image.status === "rendering" || undefined} />}
      </div>
      <figcaption role="status" className="vv-pt-image__status">
        {image.status === "rendering" && (
          <>
            <span className="vv-progress vv-progress--indeterminate" aria-hidden="true">
              <span className="vv-progress__bar" />
            </span>
            Rendering on the server (a few seconds)…
          </>
        )}
        {image.status === "error" && (
          <span className="vv-pt-image__error">
            The image could not be rendered: {image.message}{" "}
            <button type="button" className="vv-button vv-button--small" onClick={image.retry}>
              Try again
            </button>
          </span>
        )}
        {image.status === "invalid" && <>The settings are not valid yet ({image.message}).</>}
      </figcaption>
    </figure>
  );
}
