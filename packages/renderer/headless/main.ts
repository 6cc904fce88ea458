// The headless harness: a page that owns one viewer and renders what the Node side asks for
// (src/headless/headless-renderer.ts drives it through Playwright). Built by Vite into headless/dist.
import { BufferAttribute, BufferGeometry, Camera, Mesh, Scene, WebGLRenderer } from "three";
import { createVolume, voxelArray, type Volume } from "@volumevisual/volume";
import { syntheticVolume } from "../src/synthetic/volumes.ts";
import { supportsWebGL2 } from "../src/gl/errors.ts";
import { createViewer, type Panel, type Viewer } from "../src/gl/viewer.ts";
import { MaterialCache } from "../src/gl/materials.ts";
import { createIsosurfaceExtractor, type IsosurfaceExtractor } from "../src/gl/isosurface-extractor.ts";
import { assembleShader } from "../src/shaders/assemble.ts";
import { CHUNKS, SHADERS } from "../src/shaders/index.ts";
import { patchShaderSources } from "../src/shaders/patch.ts";
import { SHIPPED_SHADERS, type ProgramSource } from "../src/shaders/programs.ts";
import type { RenderParams, View } from "@volumevisual/quiz-schema";
import { createCameraController } from "../src/interaction/camera-controller.ts";
import { HARNESS_ORIGIN, type ControllerProbe, type HarnessApi, type HeadlessMode } from "./protocol.ts";

const canvas = document.getElementById("view") as HTMLCanvasElement;
let viewer: Viewer | null = null;
let panels: { dvr: Panel; ir: Panel } | null = null;
let size = { width: 0, height: 0 };
let volume: Volume | null = null;
let loseExtension: WEBGL_lose_context | null = null;
let extractor: IsosurfaceExtractor | null = null;
let extractorVolume: Volume | null = null;

async function fetchBytes(path: string): Promise<ArrayBuffer> {
  const response = await fetch(HARNESS_ORIGIN + path);
  if (!response.ok) throw new Error(`could not fetch ${path}: ${response.status}`);
  return response.arrayBuffer();
}

function base64(bytes: Uint8ClampedArray): string {
  let s = "";
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

function need(): Viewer {
  if (!viewer) throw new Error("call init() first");
  return viewer;
}

function layout(mode: HeadlessMode) {
  if (!panels) return;
  const { width, height } = size;
  const cssWidth = mode === "both" ? 2 * width : width;
  if (canvas.style.width !== `${cssWidth}px`) {
    canvas.style.width = `${cssWidth}px`;
    canvas.style.height = `${height}px`;
  }
  const off = { x: -10 * width, y: 0, width: 0, height: 0 };
  const dvrMode = mode === "superimposed" ? "superimposed" : "dvr";
  if (panels.dvr.mode !== dvrMode) panels.dvr.setMode(dvrMode);
  panels.dvr.setRect(mode === "ir" ? off : { x: 0, y: 0, width, height });
  panels.ir.setRect(
    mode === "dvr" || mode === "superimposed" ? off : { x: mode === "both" ? width : 0, y: 0, width, height },
  );
}

async function domPanelFrames(params: RenderParams, idleMs: number) {
  const host = document.createElement("div");
  host.style.cssText = "position:relative;width:200px;height:100px";
  const glCanvas = document.createElement("canvas");
  glCanvas.style.cssText = "position:absolute;inset:0;width:100%;height:100%";
  const left = document.createElement("div");
  left.style.cssText = "position:absolute;left:0;top:0;width:100px;height:100px";
  const right = document.createElement("div");
  right.style.cssText = "position:absolute;left:100px;top:0;width:100px;height:100px";
  host.append(glCanvas, left, right);
  document.body.append(host);
  let frames = 0;
  const second = createViewer(glCanvas, { pixelRatio: 1, onFrame: () => frames++ });
  const dvrPanel = second.addPanel(left, "dvr");
  const irPanel = second.addPanel(right, "ir");
  second.setVolume(syntheticVolume("sphere", { size: 16 }));
  const nextFrame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  second.setParams(params);
  await nextFrame();
  const first = frames;
  await new Promise((r) => setTimeout(r, idleMs));
  const idle = frames - first;
  second.setParams({ ...params, samplingRate: params.samplingRate * 2 });
  second.setParams({ ...params, samplingRate: params.samplingRate * 3 });
  await nextFrame();
  const again = frames - first - idle;
  const sizes: [number, number][] = [
    [dvrPanel.size.width, dvrPanel.size.height],
    [irPanel.size.width, irPanel.size.height],
  ];
  second.dispose();
  host.remove();
  return { first, idle, second: again, sizes };
}

function controllerProbe(): ControllerProbe {
  let current: View | null = null;
  const sources: string[] = [];
  let target: HTMLElement | null = null;
  return {
    attach(view) {
      current = view;
      target = document.createElement("div");
      target.id = "controller-target";
      target.style.cssText = "position:absolute;left:0;top:0;width:200px;height:200px;z-index:2";
      document.body.append(target);
      createCameraController({
        elements: [target],
        getView: () => current!,
        onViewChange: (next, source) => {
          current = next;
          sources.push(source);
        },
      });
    },
    view: () => current!,
    sources: () => [...sources],
    touch(fingers) {
      const steps = Math.max(...fingers.map((f) => f.length));
      const fire = (type: string, id: number, [x, y]: [number, number]) =>
        target!.dispatchEvent(
          new PointerEvent(type, {
            pointerId: 10 + id,
            pointerType: "touch",
            clientX: x,
            clientY: y,
            bubbles: true,
            isPrimary: id === 0,
          }),
        );
      fingers.forEach((path, id) => fire("pointerdown", id, path[0]!));
      for (let k = 1; k < steps; k++)
        fingers.forEach((path, id) => {
          const point = path[k];
          if (point) fire("pointermove", id, point);
        });
      fingers.forEach((path, id) => fire("pointerup", id, path[path.length - 1]!));
    },
  };
}

const api: HarnessApi = {
  controller: controllerProbe(),
  probeWebGL2() {
    const supported = supportsWebGL2();
    try {
      createViewer(document.createElement("canvas")).dispose();
      return { supported, viewerError: null };
    } catch (err) {
      return { supported, viewerError: err instanceof Error ? err.name : String(err) };
    }
  },
  domPanelFrames,
  init(options) {
    viewer?.dispose();
    size = { width: options.width, height: options.height };
    canvas.style.width = `${options.width}px`;
    canvas.style.height = `${options.height}px`;
    viewer = createViewer(canvas, {
      pixelRatio: 1,
      preserveDrawingBuffer: true,
      jitterSeed: options.jitterSeed ?? null,
      skipEmptySpace: options.skipEmptySpace ?? true,
      opacityCorrection: options.opacityCorrection ?? true,
      ...(options.volumeFormat ? { volumeFormat: options.volumeFormat } : {}),
      ...(options.shaderPatches?.length
        ? { shaderSources: patchShaderSources(SHIPPED_SHADERS, options.shaderPatches) }
        : {}),
    });
    panels = {
      dvr: viewer.addPanel({ x: 0, y: 0, width: options.width, height: options.height }, "dvr"),
      ir: viewer.addPanel({ x: 0, y: 0, width: 0, height: 0 }, "ir"),
    };
    return viewer.capabilities;
  },

  async loadVolume(meta) {
    const bytes = await fetchBytes(meta.url);
    const data = voxelArray(meta.type, bytes);
    volume = createVolume({ ...meta, data });
    need().setVolume(volume);
    const encoding = need().volumeEncoding!;
    return { format: encoding.format, lossy: encoding.lossy };
  },

  async loadMesh(meta) {
    if (!meta) {
      need().setMesh(null);
      return;
    }
    const bytes = await fetchBytes(meta.url);
    const v = meta.vertexCount * 3;
    need().setMesh({
      positions: new Float32Array(bytes, 0, v),
      normals: new Float32Array(bytes, v * 4, v),
      indices: new Uint32Array(bytes, v * 8, meta.indexCount),
    });
  },

  async extractIsosurface(isovalue) {
    if (!volume) throw new Error("load a volume first");
    extractor ??= createIsosurfaceExtractor();
    if (extractorVolume !== volume) {
      extractor.setVolume(volume);
      extractorVolume = volume;
    }
    const mesh = await extractor.extract(isovalue);
    need().setMesh(mesh);
    return mesh.positions.length / 3;
  },

  render(params, mode, output, nextSize) {
    const v = need();
    if (nextSize) size = { width: nextSize.width, height: nextSize.height };
    v.setParams(params);
    layout(mode);
    const started = performance.now();
    v.render();
    const shown = mode === "both" ? [panels!.dvr, panels!.ir] : [mode === "ir" ? panels!.ir : panels!.dvr];
    const images = shown.map((p) => v.readPixels(p));
    const ms = performance.now() - started;
    return {
      panels: images.map((img) => ({
        width: img.width,
        height: img.height,
        ...(output.rgba ? { rgba: base64(img.pixels) } : {}),
      })),
      ...(output.png ? { png: canvas.toDataURL("image/png") } : {}),
      ms,
    };
  },

  async loseContext() {
    // Kept from before the loss: a lost context hands out no extensions.
    loseExtension ??= canvas.getContext("webgl2")?.getExtension("WEBGL_lose_context") ?? null;
    if (!loseExtension) throw new Error("WEBGL_lose_context is not available");
    const lost = new Promise((resolve) => canvas.addEventListener("webglcontextlost", resolve, { once: true }));
    loseExtension.loseContext();
    await lost;
  },

  async restoreContext() {
    if (!loseExtension) throw new Error("loseContext() first");
    const restored = new Promise((resolve) => canvas.addEventListener("webglcontextrestored", resolve, { once: true }));
    loseExtension.restoreContext();
    await restored;
  },

  compileBrokenShader() {
    // The real path (assembly, three.js, ANGLE, onShaderError, diagnosis) on a second, short-lived context.
    const probe = document.createElement("canvas");
    probe.width = probe.height = 4;
    const renderer = new WebGLRenderer({ canvas: probe });
    const materials = new MaterialCache(renderer);
    const chunks = {
      ...CHUNKS,
      lighting: CHUNKS["lighting"]!.replace("abs(dot(n, l))", "abs(dot(n, lightDirection))"),
    };
    const defines = {
      LIGHTING: true,
      TF_SIZE: 1024,
      MIN_DIRECTION: 1e-8,
      GRADIENT_FULL_NORMAL: 0.002,
      EARLY_TERMINATION_ALPHA: 0.99,
    };
    const source: ProgramSource = {
      name: "dvr",
      id: "broken",
      vertex: assembleShader("box.vert", SHADERS["box.vert"], chunks, defines),
      fragment: assembleShader("dvr.frag", SHADERS["dvr.frag"], chunks, defines),
    };
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
    const scene = new Scene();
    const mesh = new Mesh(geometry, materials.get(source, {}));
    mesh.frustumCulled = false;
    scene.add(mesh);
    renderer.render(scene, new Camera());
    const [error] = materials.takeErrors();
    renderer.dispose();
    renderer.forceContextLoss();
    return error ? error.toJSON() : null;
  },
};

window.volumeVisualHarness = api;
document.title = "ready";
