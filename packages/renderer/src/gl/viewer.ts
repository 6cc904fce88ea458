// The viewer: ONE WebGL2 context (three.js WebGLRenderer) on one canvas, drawing any number of panels, each a
// direct volume rendering or an isosurface, into the scissored part of the canvas under its DOM element (or an
// explicit rectangle). It renders on demand only: every change calls invalidate(), which schedules a single frame.
// It recovers from a lost context (the data stays on the CPU side and is uploaded again) and reports shader
// failures as ShaderCompileErrors. A "superimposed" panel draws the isosurface inside the volume (the paper's
// future work): the surface first, its depth into a texture, then rays that end at it.
import { Camera, Color, DepthTexture, FloatType, SRGBColorSpace, WebGLRenderTarget, WebGLRenderer } from "three";
import type { RenderParams } from "@volumevisual/quiz-schema";
import type { Volume } from "@volumevisual/volume";
import { cameraMatrices, volumeBox, type CameraMatrices, type VolumeBox } from "../core/camera.ts";
import { blockOccupancy, blockRanges, type BlockRanges } from "../core/empty-space.ts";
import { TRANSFER_TABLE_SIZE, buildTransferTable } from "../core/transfer-table.ts";
import { chooseVolumeEncoding, type GpuCapabilities, type VolumeEncoding } from "../core/volume-encoding.ts";
import type { ReferenceImage as PixelImage } from "../reference/dvr.ts";
import { SHIPPED_SHADERS, type ShaderSources } from "../shaders/programs.ts";
import type { ShaderCompileError } from "../shaders/shader-error.ts";
import { AxesPass } from "./axes-pass.ts";
import { DvrPass, type PanelFrame, type VolumeState } from "./dvr-pass.ts";
import { VolumeTooLargeError, WebGL2UnavailableError } from "./errors.ts";
import { MaterialCache } from "./materials.ts";
import type { IsoMesh } from "../core/iso-mesh.ts";
import { MeshPass } from "./mesh-pass.ts";
import { elementRect, panelViewport, type PanelRect } from "./panel-layout.ts";
import {
  createOccupancyTexture,
  createTransferTexture,
  createVolumeTexture,
  updateTransferTexture,
} from "./textures.ts";

export type { PanelRect } from "./panel-layout.ts";
/** "superimposed": direct volume rendering with the opaque isosurface inside it, depth-correct. */
export type PanelMode = "dvr" | "ir" | "superimposed";

/** Below this share of empty blocks, empty-space skipping costs more than it saves (measured on SwiftShader). */
const MIN_EMPTY_FRACTION = 0.1;

export interface Panel {
  readonly mode: PanelMode;
  /** The panel's current size in device pixels (0 x 0 while it has none). */
  readonly size: { width: number; height: number };
  setMode(mode: PanelMode): void;
  /** For rect panels: move or resize. */
  setRect(rect: PanelRect): void;
  remove(): void;
}

export interface ViewerOptions {
  /** Seeds the deterministic per-pixel jitter of the first sample (hides wood-grain artifacts); null is off, as
   *  for grading. Default null. */
  jitterSeed?: number | null;
  /** Correct opacity for the sampling rate (paper eq. 1). Off only to show what it is for. Default true. */
  opacityCorrection?: boolean;
  /** Skip blocks the transfer function makes transparent; changes no pixel, only speed. Default true. */
  skipEmptySpace?: boolean;
  /** Device pixels per CSS pixel; default window.devicePixelRatio. */
  pixelRatio?: number;
  /** Keep the drawing buffer after a frame (for screenshots outside render()). Default false. */
  preserveDrawingBuffer?: boolean;
  /** Store 16-bit and float data as this format (to exercise a fallback); default chooses per voxel type and GPU. */
  volumeFormat?: "r32f" | "r16f";
  /** The shaders to draw with: only the image tests' negative controls pass a broken copy. Default the shipped. */
  shaderSources?: ShaderSources;
  /** Frames scheduled by invalidate() that fail report here (render() throws instead). */
  onError?: (error: ShaderCompileError | Error) => void;
  onContextLost?: () => void;
  onContextRestored?: () => void;
  /** After each frame, with its duration in milliseconds (CPU side). */
  onFrame?: (ms: number) => void;
}

export interface ViewerCapabilities extends GpuCapabilities {
  max3DTextureSize: number;
}

export interface Viewer {
  readonly canvas: HTMLCanvasElement;
  readonly capabilities: ViewerCapabilities;
  /** The texture format the current volume uses, and whether it keeps less than the data's precision. */
  readonly volumeEncoding: VolumeEncoding | null;
  setVolume(volume: Volume | null): void;
  setMesh(mesh: IsoMesh | null): void;
  setParams(params: RenderParams): void;
  setJitterSeed(seed: number | null): void;
  addPanel(target: HTMLElement | PanelRect, mode: PanelMode): Panel;
  /** Schedules one frame (coalesced); the only way the viewer draws by itself. */
  invalidate(): void;
  /** Draws every panel now; throws the first ShaderCompileError of the frame. */
  render(): void;
  /** Reads a panel's pixels (RGBA, rows from the top); call right after render(). */
  readPixels(panel: Panel): PixelImage;
  /** The view matrices a panel is drawn with (for picking and overlays). */
  cameraFor(panel: Panel): CameraMatrices | null;
  readonly contextLost: boolean;
  dispose(): void;
}

interface PanelState extends Panel {
  mode: PanelMode;
  target: HTMLElement | PanelRect;
  frame: PanelFrame | null;
}

export function createViewer(canvas: HTMLCanvasElement, options: ViewerOptions = {}): Viewer {
  const gl = canvas.getContext("webgl2", {
    alpha: false,
    antialias: false,
    depth: true,
    stencil: false,
    premultipliedAlpha: true,
    preserveDrawingBuffer: options.preserveDrawingBuffer ?? false,
    powerPreference: "high-performance",
  });
  if (!gl) throw new WebGL2UnavailableError();
  const renderer = new WebGLRenderer({ canvas, context: gl, antialias: false });
  renderer.setPixelRatio(1);
  renderer.autoClear = false;
  const capabilities: ViewerCapabilities = {
    floatLinear: renderer.extensions.has("OES_texture_float_linear"),
    norm16: renderer.extensions.has("EXT_texture_norm16"),
    max3DTextureSize: gl.getParameter(gl.MAX_3D_TEXTURE_SIZE) as number,
  };
  if (capabilities.norm16) renderer.extensions.get("EXT_texture_norm16");

  const camera = new Camera();
  const materials = new MaterialCache(renderer);
  const transfer = createTransferTexture(TRANSFER_TABLE_SIZE, capabilities.floatLinear);
  const sources = options.shaderSources ?? SHIPPED_SHADERS;
  const dvr = new DvrPass(materials, transfer, sources);
  const iso = new MeshPass(materials, sources);
  const axes = new AxesPass(materials, sources);
  const clearColor = new Color();
  const panels: PanelState[] = [];
  // The isosurface's depth for superimposed panels (float, so that rays end exactly where the surface is).
  let surfaceTarget: WebGLRenderTarget | null = null;
  function surfaceDepth(width: number, height: number): WebGLRenderTarget {
    if (!surfaceTarget) {
      surfaceTarget = new WebGLRenderTarget(width, height, {
        depthBuffer: true,
        depthTexture: new DepthTexture(width, height, FloatType),
      });
    } else if (surfaceTarget.width !== width || surfaceTarget.height !== height) {
      surfaceTarget.setSize(width, height);
    }
    surfaceTarget.viewport.set(0, 0, width, height);
    surfaceTarget.scissorTest = false;
    return surfaceTarget;
  }

  let volume: Volume | null = null;
  let box: VolumeBox | null = null;
  let volumeState: VolumeState | null = null;
  let ranges: BlockRanges | null = null;
  let occupancy: Uint8Array | null = null;
  let params: RenderParams | null = null;
  let jitterSeed = options.jitterSeed ?? null;
  const skipEmpty = options.skipEmptySpace ?? true;
  let frameRequest = 0;
  let lost = false;
  let disposed = false;

  const pixelRatio = () => options.pixelRatio ?? (typeof window === "undefined" ? 1 : window.devicePixelRatio || 1);

  function applyParams() {
    if (!params) return;
    const table = buildTransferTable(params.transferFunction, params.samplingRate, {
      correctOpacity: options.opacityCorrection ?? true,
    });
    updateTransferTexture(transfer, table);
    // Skipping costs a block test every few samples; it pays only where some blocks are empty.
    let worthSkipping = false;
    if (ranges && volumeState?.occupancy) {
      occupancy = blockOccupancy(ranges, table, occupancy ?? undefined);
      (volumeState.occupancy.image.data as Uint8Array).set(occupancy);
      volumeState.occupancy.needsUpdate = true;
      let empty = 0;
      for (const o of occupancy) if (o === 0) empty++;
      worthSkipping = empty >= MIN_EMPTY_FRACTION * occupancy.length;
    }
    dvr.setParams(params, box, { jitterSeed, skipEmpty: skipEmpty && worthSkipping });
    iso.setParams(params, box, volume?.range ?? null);
  }

  const onLost = (event: Event) => {
    event.preventDefault();
    lost = true;
    if (frameRequest) cancelAnimationFrame(frameRequest);
    frameRequest = 0;
    options.onContextLost?.();
  };
  const onRestored = () => {
    lost = false;
    // three.js has rebuilt its state; every texture and buffer is uploaded again from the CPU copies on first use.
    transfer.needsUpdate = true;
    if (volumeState) {
      volumeState.texture.needsUpdate = true;
      if (volumeState.occupancy) volumeState.occupancy.needsUpdate = true;
    }
    options.onContextRestored?.();
    viewer.invalidate();
  };
  canvas.addEventListener("webglcontextlost", onLost, false);
  canvas.addEventListener("webglcontextrestored", onRestored, false);

  // A resize draws again only when it changed what the last frame was laid out with (observing an element
  // reports its size once at the start, which is no change).
  let laidOut = "";
  const layoutKey = () =>
    [canvas.clientWidth, canvas.clientHeight]
      .concat(
        panels.flatMap((p) => (p.target instanceof HTMLElement ? [p.target.clientWidth, p.target.clientHeight] : [])),
      )
      .join(",");
  const resizeObserver =
    typeof ResizeObserver === "undefined"
      ? null
      : new ResizeObserver(() => {
          if (layoutKey() !== laidOut) viewer.invalidate();
        });
  resizeObserver?.observe(canvas);

  function layout(): void {
    laidOut = layoutKey();
    const dpr = pixelRatio();
    const cssW = canvas.clientWidth || canvas.width;
    const cssH = canvas.clientHeight || canvas.height;
    const w = Math.max(1, Math.round(cssW * dpr));
    const h = Math.max(1, Math.round(cssH * dpr));
    if (canvas.width !== w || canvas.height !== h) renderer.setSize(w, h, false);
    for (const p of panels) {
      const viewport = panelViewport(
        p.target instanceof HTMLElement ? elementRect(p.target, canvas) : p.target,
        dpr,
        w,
        h,
      );
      p.frame = viewport && params ? { ...viewport, camera: cameraMatrices(params.view, viewport) } : null;
    }
  }

  function draw(): ShaderCompileError | null {
    const started = performance.now();
    layout();
    renderer.setScissorTest(false);
    const background = params?.background ?? "#000000";
    // Colors are display values throughout (as in the paper's tool): sRGB in, sRGB out.
    clearColor.setStyle(background, SRGBColorSpace);
    renderer.setClearColor(clearColor, 1);
    renderer.clear(true, true, false);
    renderer.setScissorTest(true);
    for (const p of panels) {
      const f = p.frame;
      if (!f) continue;
      renderer.setViewport(f.x, f.y, f.width, f.height);
      renderer.setScissor(f.x, f.y, f.width, f.height);
      renderer.clear(true, true, false);
      if (p.mode === "dvr" && dvr.ready) dvr.render(renderer, camera, f);
      if (p.mode === "ir") iso.render(renderer, camera, f);
      if (p.mode === "superimposed" && dvr.ready) {
        if (iso.hasMesh) {
          const target = surfaceDepth(f.width, f.height);
          renderer.setRenderTarget(target);
          renderer.clear(true, true, false);
          iso.render(renderer, camera, f);
          renderer.setRenderTarget(null);
          iso.render(renderer, camera, f);
          dvr.render(renderer, camera, f, target.depthTexture);
        } else dvr.render(renderer, camera, f);
      }
      if (params?.axes) axes.render(renderer, camera, f, pixelRatio());
    }
    renderer.setScissorTest(false);
    options.onFrame?.(performance.now() - started);
    const errors = materials.takeErrors();
    return errors[0] ?? null;
  }

  const viewer: Viewer = {
    canvas,
    capabilities,
    get volumeEncoding() {
      return volumeState?.encoding ?? null;
    },
    get contextLost() {
      return lost;
    },

    setVolume(next) {
      if (volumeState) {
        volumeState.texture.dispose();
        volumeState.occupancy?.dispose();
      }
      volume = next;
      volumeState = null;
      ranges = null;
      occupancy = null;
      box = null;
      if (next) {
        const max = capabilities.max3DTextureSize;
        if (next.dims.some((d) => d > max)) {
          volume = null;
          dvr.setVolume(null);
          axes.setBox(null);
          throw new VolumeTooLargeError(
            `this GPU shows volumes up to ${max} samples per axis; this one is ${next.dims.join(" x ")}`,
          );
        }
        box = volumeBox(next.dims, next.spacing);
        const caps = options.volumeFormat ? forcedCapabilities(options.volumeFormat) : capabilities;
        const encoding = chooseVolumeEncoding(next, caps);
        ranges = skipEmpty ? blockRanges(next) : null;
        volumeState = {
          box,
          encoding,
          texture: createVolumeTexture(next, encoding),
          occupancy: ranges ? createOccupancyTexture(ranges) : null,
        };
      }
      dvr.setVolume(volumeState);
      axes.setBox(box);
      applyParams();
      viewer.invalidate();
    },

    setMesh(mesh) {
      iso.setMesh(mesh);
      viewer.invalidate();
    },

    setParams(next) {
      params = next;
      applyParams();
      viewer.invalidate();
    },

    setJitterSeed(seed) {
      jitterSeed = seed;
      applyParams();
      viewer.invalidate();
    },

    addPanel(target, mode) {
      const panel: PanelState = {
        target,
        mode,
        frame: null,
        get size() {
          return { width: panel.frame?.width ?? 0, height: panel.frame?.height ?? 0 };
        },
        setMode(m) {
          panel.mode = m;
          viewer.invalidate();
        },
        setRect(rect) {
          panel.target = rect;
          viewer.invalidate();
        },
        remove() {
          const i = panels.indexOf(panel);
          if (i >= 0) panels.splice(i, 1);
          if (target instanceof HTMLElement) resizeObserver?.unobserve(target);
          viewer.invalidate();
        },
      };
      panels.push(panel);
      if (target instanceof HTMLElement) resizeObserver?.observe(target);
      viewer.invalidate();
      return panel;
    },

    invalidate() {
      if (frameRequest || lost || disposed || typeof requestAnimationFrame === "undefined") return;
      frameRequest = requestAnimationFrame(() => {
        frameRequest = 0;
        try {
          const error = draw();
          if (error) options.onError?.(error);
        } catch (err) {
          options.onError?.(err instanceof Error ? err : new Error(String(err)));
        }
      });
    },

    render() {
      if (disposed) throw new Error("the viewer has been disposed");
      if (lost) throw new Error("the WebGL context is lost; the viewer draws again once it is restored");
      if (frameRequest) cancelAnimationFrame(frameRequest);
      frameRequest = 0;
      const error = draw();
      if (error) throw error;
    },

    readPixels(panel) {
      const f = (panel as PanelState).frame;
      if (!f) return { width: 0, height: 0, pixels: new Uint8ClampedArray(0) };
      const raw = new Uint8Array(f.width * f.height * 4);
      gl.readPixels(f.x, f.y, f.width, f.height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
      const pixels = new Uint8ClampedArray(raw.length);
      const row = f.width * 4;
      for (let y = 0; y < f.height; y++)
        pixels.set(raw.subarray((f.height - 1 - y) * row, (f.height - y) * row), y * row);
      return { width: f.width, height: f.height, pixels };
    },

    cameraFor(panel) {
      return (panel as PanelState).frame?.camera ?? null;
    },

    dispose() {
      disposed = true;
      if (frameRequest) cancelAnimationFrame(frameRequest);
      resizeObserver?.disconnect();
      canvas.removeEventListener("webglcontextlost", onLost, false);
      canvas.removeEventListener("webglcontextrestored", onRestored, false);
      volumeState?.texture.dispose();
      volumeState?.occupancy?.dispose();
      transfer.dispose();
      surfaceTarget?.dispose();
      materials.dispose();
      renderer.dispose();
    },
  };
  return viewer;
}

/** Capabilities under which chooseVolumeEncoding stores 16-bit and float data as `format`. */
function forcedCapabilities(format: "r32f" | "r16f"): GpuCapabilities {
  return format === "r16f" ? { floatLinear: false, norm16: false } : { floatLinear: true, norm16: false };
}
