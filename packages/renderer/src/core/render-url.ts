// The address of a server-rendered image (GET /api/render, apps/api/src/routes/render.ts) for an <img src>, where the
// browser has no WebGL2: the parameters as base64url JSON, which the endpoint validates and migrates. The address
// always keeps to the endpoint's budget (quiz-schema api/render.ts): the size scaled down to its pixels, keeping the
// aspect ratio (the page scales the picture up), and the sampling rate lowered to its cap.
import { RENDER_MAX_SAMPLING_RATE, fitRenderSize, type RenderParams } from "@volumevisual/quiz-schema";

export interface RenderImageUrlOptions {
  mode?: "dvr" | "ir" | "both" | "superimposed";
  width?: number;
  height?: number;
  /** The endpoint; default "/api/render" (same origin). */
  base?: string;
}

export function base64url(text: string): string {
  const bytes = new TextEncoder().encode(text);
  let binary = "";
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

export function renderImageUrl(params: RenderParams, options: RenderImageUrlOptions = {}): string {
  const sampled =
    params.samplingRate > RENDER_MAX_SAMPLING_RATE ? { ...params, samplingRate: RENDER_MAX_SAMPLING_RATE } : params;
  const query = new URLSearchParams({ params: base64url(JSON.stringify(sampled)) });
  if (options.mode) query.set("mode", options.mode);
  if (options.width || options.height) {
    const size = fitRenderSize(options.width ?? 512, options.height ?? 512, options.mode ?? "dvr");
    if (options.width) query.set("width", String(size.width));
    if (options.height) query.set("height", String(size.height));
  }
  return `${options.base ?? "/api/render"}?${query.toString()}`;
}
