// A question's still images: a parameter task's reference image (rendered on the server from parameters the
// browser never receives) and the author's figures (the paper's Q11, Q15, Q21 show two side by side). The server
// renders a quiz's images when it is installed or published (apps/api/src/quiz/images/quiz-image-service.ts), so
// they mostly arrive at once; a student who comes before that waits for a render, and is told so in words.
import type { StudentQuestion } from "@volumevisual/quiz-schema";
import { useEffect, useState } from "react";
import { figureImageUrl, referenceImageUrl } from "../api/quiz-api.ts";

/** An image from the server's cache arrives well within this; past it, the server is still rendering it. */
const PREPARING_AFTER_MS = 1500;

function ServerPicture({ src, alt, caption }: { src: string; alt: string; caption: string }) {
  const [state, setState] = useState<"loading" | "ready" | "error">("loading");
  const [retry, setRetry] = useState(0);
  const url = retry === 0 ? src : `${src}&retry=${retry}`;
  // The address that has been loading for longer than a cached image takes.
  const [slowFor, setSlowFor] = useState<string | null>(null);
  const slow = state === "loading" && slowFor === url;
  useEffect(() => {
    if (state !== "loading") return;
    const timer = setTimeout(() => setSlowFor(url), PREPARING_AFTER_MS);
    return () => clearTimeout(timer);
  }, [state, url]);
  return (
    <figure className="vv-quiz-figure" data-state={state}>
      <div className="vv-quiz-figure__frame">
        {state === "loading" && (
          <span className="vv-quiz-figure__wait" role="status">
            {slow
              ? "The server is still preparing this image (it renders each image once, then keeps it); it will appear here."
              : "Loading the image…"}
          </span>
        )}
        {state === "error" ? (
          <span className="vv-quiz-figure__wait" role="alert">
            The image could not be loaded.{" "}
            <button
              type="button"
              className="vv-button vv-button--small"
              onClick={() => {
                setState("loading");
                setRetry((n) => n + 1);
              }}
            >
              Try again
            </button>
          </span>
        ) : (
          <img
            key={url}
            src={url}
            alt={alt}
            width={512}
            height={512}
            onLoad={() => setState("ready")}
            onError={() => setState("error")}
          />
        )}
      </div>
      <figcaption>{caption}</figcaption>
    </figure>
  );
}

export function QuestionImages({ question, attemptId }: { question: StudentQuestion; attemptId: string }) {
  const reference = question.kind === "parameter-task" && question.referenceImage !== "none";
  if (!reference && question.figures.length === 0) return null;
  const technique =
    question.kind === "parameter-task" && question.referenceImage === "ir"
      ? "isosurface rendering"
      : "direct volume rendering";
  return (
    <div className="vv-quiz-figures" data-count={question.figures.length + (reference ? 1 : 0)}>
      {reference && (
        <ServerPicture
          src={referenceImageUrl(attemptId, question.id)}
          alt={`Reference image (${technique}) to match`}
          caption={`Reference image (${technique})`}
        />
      )}
      {question.figures.map((f) => (
        <ServerPicture
          key={f.id}
          src={figureImageUrl(attemptId, question.id, f.id)}
          alt={f.caption ? `Figure: ${f.caption}` : "Figure"}
          caption={f.caption}
        />
      ))}
    </div>
  );
}
