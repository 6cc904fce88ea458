// Without WebGL2 (packages/renderer/README.md, "Viewer") the viewer refuses with a typed error (never a black
// canvas), and the server-rendered image the app shows instead comes from GET /api/render at renderImageUrl(params).
import { defaultRenderParams } from "@volumevisual/quiz-schema";
import { renderImageUrl } from "@volumevisual/renderer/core";
import { createHeadlessRenderer } from "@volumevisual/renderer/headless";
import { expect, test } from "../../fixtures.ts";

test("without WebGL2 the viewer says so with WebGL2UnavailableError", async ({ page }) => {
  await page.addInitScript(() => {
    type GetContext = (this: HTMLCanvasElement, type: string, ...rest: unknown[]) => unknown;
    const original = Reflect.get(HTMLCanvasElement.prototype, "getContext") as GetContext;
    const blocked: GetContext = function (type, ...rest) {
      return type === "webgl2" ? null : original.call(this, type, ...rest);
    };
    Reflect.set(HTMLCanvasElement.prototype, "getContext", blocked);
  });
  await createHeadlessRenderer({ page, width: 32, height: 32 }).catch(() => undefined);
  const probe = await page.evaluate(() => window.volumeVisualHarness!.probeWebGL2());
  expect(probe).toEqual({ supported: false, viewerError: "WebGL2UnavailableError" });
});

test("the server renders the image for a signed-in user at renderImageUrl(params)", async ({ request }) => {
  const signIn = await request.post("/api/dev/sign-in", { data: { name: "No WebGL Student", role: "student" } });
  expect(signIn.status()).toBe(201);
  const params = { ...defaultRenderParams({ dataset: { id: "synthetic:sphere?size=24" }, valueRange: [0, 255] }) };
  const image = await request.get(renderImageUrl(params, { width: 96, height: 64, mode: "both" }));
  expect(image.status()).toBe(200);
  expect(image.headers()["content-type"]).toBe("image/png");
  const png = await image.body();
  expect(png.readUInt32BE(16)).toBe(192);
  expect(png.readUInt32BE(20)).toBe(64);
});
