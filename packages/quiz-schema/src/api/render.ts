// The server-rendered image of /api/render (apps/api/src/routes/render.ts): what may be asked for, and the budget one
// request may spend. Anyone may call it (it is the study component's picture where the browser has no WebGL2), so
// its cost is bounded here, where the web app can fit its requests to the same numbers: the cost of a raycast grows
// with the pixels times the samples per ray.
import { z } from "zod";

/** The most pixels one render may have, all panels together ("both" is two panels side by side): 512 x 512. */
export const RENDER_MAX_PIXELS = 512 * 512;
/** The highest samplingRate a render may ask for (RenderParams allows up to 16, for the GPU in the browser). */
export const RENDER_MAX_SAMPLING_RATE = 2;
/** The longest side of one panel. */
export const RENDER_MAX_SIDE = 1024;

export const RenderImageModeSchema = z.enum(["dvr", "ir", "both", "superimposed"]);
export type RenderImageMode = z.output<typeof RenderImageModeSchema>;

const side = z.coerce.number().int().min(16).max(RENDER_MAX_SIDE).default(512);
const mode = RenderImageModeSchema.default("dvr");

/** Pixels of the image a request asks for. */
export const renderPixels = (r: { mode: RenderImageMode; width: number; height: number }) =>
  r.width * r.height * (r.mode === "both" ? 2 : 1);

const withinBudget = <T extends { mode: RenderImageMode; width: number; height: number }>(
  r: T,
  ctx: z.RefinementCtx,
) => {
  const pixels = renderPixels(r);
  if (pixels > RENDER_MAX_PIXELS)
    ctx.addIssue({
      code: "custom",
      path: ["width"],
      message: `${r.width} x ${r.height}${r.mode === "both" ? " x 2 panels" : ""} is ${pixels} pixels; a render may have at most ${RENDER_MAX_PIXELS} (512 x 512), so ask for a smaller image`,
    });
};

export const RenderRequestSchema = z
  .object({
    /** RenderParams of any schema version; migrated before rendering. */
    params: z.unknown(),
    mode,
    width: side,
    height: side,
  })
  .superRefine(withinBudget);
export type RenderRequest = z.output<typeof RenderRequestSchema>;

export const RenderQuerySchema = z
  .object({
    /** base64url of the RenderParams JSON. */
    params: z.string().min(2).max(16_000),
    mode,
    width: side,
    height: side,
  })
  .superRefine(withinBudget);
export type RenderQuery = z.output<typeof RenderQuerySchema>;

/** The largest size of the same aspect ratio within the budget, for a panel of `width` x `height` CSS pixels. */
export function fitRenderSize(width: number, height: number, mode: RenderImageMode): { width: number; height: number } {
  const clamp = (n: number) => Math.max(16, Math.min(RENDER_MAX_SIDE, Math.round(n)));
  let w = clamp(width);
  let h = clamp(height);
  const scale = Math.sqrt(RENDER_MAX_PIXELS / renderPixels({ mode, width: w, height: h }));
  if (scale < 1) {
    w = Math.max(16, Math.floor(w * scale));
    h = Math.max(16, Math.floor(h * scale));
  }
  return { width: w, height: h };
}
