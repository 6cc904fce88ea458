// Without WebGL2 (packages/renderer/README.md, "Headless"): the server renders the panel (GET /api/render at
// renderImageUrl, the grader's own renderer) and the page shows that picture, a moment after each change.
import type { RenderParams } from "@volumevisual/quiz-schema";
import { renderImageUrl } from "@volumevisual/renderer/core";
import { useEffect, useState } from "react";

const DEBOUNCE_MS = 350;

export function ServerImage(props: {
  params: RenderParams;
  mode: "dvr" | "ir" | "superimposed";
  width: number;
  height: number;
  alt: string;
}) {
  // renderImageUrl keeps to the server's budget (fewer pixels, scaled up by the page; a capped sampling rate).
  const url = renderImageUrl(props.params, { mode: props.mode, width: props.width, height: props.height });
  const [shown, setShown] = useState(url);
  const [state, setState] = useState<"loading" | "ready" | "error">("loading");
  useEffect(() => {
    const timer = setTimeout(() => setShown(url), DEBOUNCE_MS);
    return () => clearTimeout(timer);
  }, [url]);
  return (
    <>
      <img
        className="vv-server-image"
        src={shown}
        alt={props.alt}
        data-state={state}
        onLoadStart={() => setState("loading")}
        onLoad={() => setState("ready")}
        onError={() => setState("error")}
      />
      {state === "error" && (
        <p className="vv-panel-status vv-panel-status__error" role="status">
          The server could not render this view (it may be busy); change a control to try again.
        </p>
      )}
    </>
  );
}
