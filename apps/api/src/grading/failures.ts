// Why an answer could not be graded, from the fixed list staff see (GradingFailureReasonSchema), and whether
// another try can help: a render that timed out or a browser that crashed may work next time; a shader that does
// not compile, a data set that is not installed or an answer that is not valid give the same result every time.
import type { GradingFailureReason } from "@volumevisual/quiz-schema";
import { RenderError } from "@volumevisual/renderer/headless";

export class GradingFailure extends Error {
  override name = "GradingFailure";
  constructor(
    readonly reason: GradingFailureReason,
    message: string,
  ) {
    super(message);
  }
}

const RETRYABLE: ReadonlySet<GradingFailureReason> = new Set([
  "timeout",
  "webgl-unavailable",
  "render-failed",
  "worker-lost",
  "internal",
]);

export const canRetry = (reason: GradingFailureReason): boolean => RETRYABLE.has(reason);

const BROWSER_GONE = /Target (page, context or browser )?closed|Browser has been closed|browserType\.launch|crashed/i;
const NO_WEBGL = /WebGL2UnavailableError|WebGL ?2[^\n]*(not |un)(available|supported)|Could not create a WebGL/i;

/** The failure an error of grading amounts to. */
export function failureOf(err: unknown): GradingFailure {
  if (err instanceof GradingFailure) return err;
  const message = err instanceof Error ? err.message : String(err);
  if (err instanceof RenderError) {
    switch (err.code) {
      case "timeout":
        return new GradingFailure("timeout", message);
      case "shader_error":
        return new GradingFailure("shader-compile", message);
      case "unknown_dataset":
      case "volume":
        return new GradingFailure("dataset-missing", message);
      case "page_error":
        return new GradingFailure(NO_WEBGL.test(message) ? "webgl-unavailable" : "render-failed", message);
    }
  }
  if (NO_WEBGL.test(message) || BROWSER_GONE.test(message)) return new GradingFailure("webgl-unavailable", message);
  return new GradingFailure("internal", message);
}
