// @volumevisual/renderer/headless: Node-only rendering in Debian's Chromium (SwiftShader) for the CLI, the grader
// and the server-side image endpoint. The browser bundle never imports this. One public name a line.
export type {
  HeadlessRenderer,
  HeadlessRendererOptions,
  RenderCallOptions,
  RenderSource,
} from "./headless-renderer.ts";
export { RenderError, createHeadlessRenderer, launchRenderBrowser } from "./headless-renderer.ts";
export { HarnessData, ensureHarnessBuilt, openHarness } from "./harness.ts";
export type { RenderPool, RenderPoolOptions } from "./render-pool.ts";
export { RenderBusyError, createRenderPool } from "./render-pool.ts";
export { loadCatalogueEntry, loadCatalogueVolume } from "./catalogue.ts";
export { CHROMIUM_ARGS, CHROMIUM_PATH } from "./chromium.ts";
export type { HeadlessMode } from "../../headless/protocol.ts";
export type { ShaderPatch } from "../shaders/patch.ts";
