// How large to ask the server for an answer's rendering and its reference, for a place on the page `cssWidth` CSS
// pixels wide on a screen of `pixelRatio` device pixels per CSS pixel: as many pixels as the screen shows there,
// within /api/render's budget (quiz-schema api/render.ts). Where the budget gives fewer, the picture is shown
// smaller, at its own size, never stretched: the image always has at least as many pixels as it covers.
import { RENDER_MAX_PIXELS, RENDER_MAX_SIDE, quizImageSizeFor, type QuizImageSize } from "@volumevisual/quiz-schema";

export interface SharpSize {
  /** Side in pixels of the square /api/render image. */
  render: number;
  /** Side in pixels of the reference image (one of the sizes the server keeps), at least `render`. */
  reference: QuizImageSize;
  /** Side in CSS pixels to show both at. */
  display: number;
}

/** Renders come in steps, so a window resized by a few pixels asks for the image it already has. */
const STEP = 32;
const MIN_SIDE = 64;

export function sharpSize(cssWidth: number, pixelRatio: number): SharpSize {
  const ratio = pixelRatio > 0 && Number.isFinite(pixelRatio) ? pixelRatio : 1;
  const budget = Math.min(RENDER_MAX_SIDE, Math.floor(Math.sqrt(RENDER_MAX_PIXELS)));
  const wanted = Math.ceil(Math.max(0, cssWidth) * ratio);
  const render = Math.max(MIN_SIDE, Math.min(budget, Math.ceil(wanted / STEP) * STEP));
  const display = Math.max(1, Math.floor(Math.min(cssWidth, render / ratio)));
  return { render, reference: quizImageSizeFor(render), display };
}
