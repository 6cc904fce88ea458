// The reference image of a drafted question as students will see it, rendered by the server's headless renderer
// (POST /api/authoring/render, apps/api/src/routes/authoring-render.ts). The request is checked with the shared
// schema before it is sent, so a draft whose settings are not valid yet says so instead of asking the server.
import { DraftRenderRequestSchema, type DraftRenderRequest } from "@volumevisual/quiz-schema";
import { errorOf } from "../../lib/http/http-error.ts";

export const DRAFT_RENDER_PATH = "/api/authoring/render";

/** The request for `params` in `mode`, or the reason it cannot be made (the drafted settings are not valid). */
export function draftRenderRequest(
  params: unknown,
  mode: DraftRenderRequest["mode"],
  size: DraftRenderRequest["size"],
): { request: DraftRenderRequest } | { invalid: string } {
  const parsed = DraftRenderRequestSchema.safeParse({ params, mode, size });
  if (parsed.success) return { request: parsed.data };
  const first = parsed.error.issues[0];
  return { invalid: `${first?.path.join(".") ?? "params"}: ${first?.message ?? "not valid"}` };
}

export async function fetchDraftImage(request: DraftRenderRequest, signal?: AbortSignal): Promise<Blob> {
  const res = await fetch(DRAFT_RENDER_PATH, {
    method: "POST",
    credentials: "same-origin",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(request),
    ...(signal && { signal }),
  });
  if (!res.ok) throw await errorOf(res);
  const type = res.headers.get("content-type") ?? "";
  if (!type.startsWith("image/png")) throw new Error(`The server sent ${type || "no content type"}, not a PNG.`);
  return res.blob();
}
