import { RENDER_MAX_PIXELS, RENDER_MAX_SAMPLING_RATE, defaultRenderParams } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { base64url, renderImageUrl } from "./render-url.ts";

describe("server-rendered image address", () => {
  it("carries the parameters as base64url JSON the server can read back", () => {
    const params = defaultRenderParams({ dataset: { id: "foot" }, valueRange: [0, 255] });
    const url = renderImageUrl(params, { mode: "both", width: 320.4, height: 240 });
    const q = new URL(url, "http://x").searchParams;
    expect(url.startsWith("/api/render?")).toBe(true);
    expect(JSON.parse(Buffer.from(q.get("params")!, "base64url").toString("utf8"))).toEqual(params);
    expect([q.get("mode"), q.get("width"), q.get("height")]).toEqual(["both", "320", "240"]);
  });

  it("keeps to the endpoint's budget: fewer pixels at the same aspect ratio, the sampling rate at its cap", () => {
    const params = { ...defaultRenderParams({ dataset: { id: "foot" }, valueRange: [0, 255] }), samplingRate: 16 };
    const q = new URL(renderImageUrl(params, { mode: "both", width: 1000, height: 500 }), "http://x").searchParams;
    const [width, height] = [Number(q.get("width")), Number(q.get("height"))];
    expect(width * height * 2).toBeLessThanOrEqual(RENDER_MAX_PIXELS);
    expect(width * height * 2).toBeGreaterThan(RENDER_MAX_PIXELS * 0.99);
    expect(width / height).toBeCloseTo(2, 1);
    const sent = JSON.parse(Buffer.from(q.get("params")!, "base64url").toString("utf8")) as { samplingRate: number };
    expect(sent.samplingRate).toBe(RENDER_MAX_SAMPLING_RATE);
  });

  it("encodes any Unicode like Node's base64url", () => {
    for (const s of ["", "a", "ab", "abc", "Größe ± µm 体积 🧠", "~~~???>>>"]) {
      expect(base64url(s)).toBe(Buffer.from(s, "utf8").toString("base64url"));
    }
  });
});
