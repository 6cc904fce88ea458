// The render stage: ONE viewer (one WebGL2 context, the renderer's createViewer) behind every panel, the camera
// controller shared by the panels, and the store subscription that feeds the viewer (the renderer subscribes
// outside React and renders on demand: ARCHITECTURE.md, "Rendering"). React components only attach elements to it.
import { DEFAULT_VIEW, type View } from "@volumevisual/quiz-schema";
import {
  type CameraController,
  createCameraController,
  createViewer,
  type Panel,
  type PanelMode,
  type Viewer,
  WebGL2UnavailableError,
} from "@volumevisual/renderer";
import { markLoad } from "../data/load-marks.ts";
import type { StudyState, StudyStore } from "../store/study-store.ts";
import { createFrameMarker } from "./frame-marks.ts";

export type RendererStatus =
  | { state: "starting" }
  | { state: "ready" }
  | { state: "unavailable"; message: string }
  | { state: "error"; message: string }
  | { state: "lost" };

interface PanelEntry {
  element: HTMLElement;
  mode: PanelMode;
  handle: Panel | null;
}

export interface Stage {
  attachCanvas(canvas: HTMLCanvasElement): void;
  detachCanvas(): void;
  addPanel(id: string, element: HTMLElement, mode: PanelMode): void;
  setPanelMode(id: string, mode: PanelMode): void;
  removePanel(id: string): void;
  setViewingEnabled(enabled: boolean): void;
  /** The panel's pixels as drawn now (RGBA rows from the top), or null without a viewer. */
  capture(id: string): ImageData | null;
  /** Frames drawn so far (tests and the frame-time readout). */
  readonly frames: number;
  readonly lastFrameMs: number | null;
  dispose(): void;
}

/** Any fixed seed: the jitter pattern stays the same from frame to frame, so a still view does not shimmer. */
const JITTER_SEED = 1;

export function createStage(store: StudyStore, onStatus: (status: RendererStatus) => void): Stage {
  let viewer: Viewer | null = null;
  let canvas: HTMLCanvasElement | null = null;
  let controller: CameraController | null = null;
  let unsubscribe: (() => void) | null = null;
  let viewingEnabled = true;
  let frames = 0;
  let lastFrameMs: number | null = null;
  let appliedMesh: unknown = null;
  let appliedJitter: number | null = null;
  let appliedVolume: unknown = null;
  /** The volume the last frame showed (with params): until then its isosurface waits (meshHeld below). */
  let drawnVolume: unknown = null;
  const marker = createFrameMarker();
  const panels = new Map<string, PanelEntry>();

  const view = (): View => store.getState().params?.view ?? DEFAULT_VIEW;

  function rebuildController() {
    controller?.dispose();
    const elements = [...panels.values()].map((p) => p.element);
    controller = createCameraController({
      elements,
      getView: view,
      onViewChange: (next) => store.getState().setView(next),
      homeView: () => store.getState().defaults?.view ?? DEFAULT_VIEW,
    });
    controller.setEnabled(viewingEnabled);
  }

  function apply(s: StudyState, prev: StudyState | null) {
    if (!viewer) return;
    if (!prev || s.volume !== prev.volume) {
      try {
        viewer.setVolume(s.volume);
        appliedVolume = s.volume;
        if (s.volume) markLoad("vv:study:volume-set", { dataset: s.dataset?.id ?? null });
      } catch (err) {
        s.reportVolumeError(err instanceof Error ? err.message : String(err));
      }
    }
    // The data set's defaults say whether the rays' first samples are jittered (DatasetDefaults.jitter).
    const jitter = s.dataset?.defaults.jitter === true ? JITTER_SEED : null;
    if (jitter !== appliedJitter) {
      appliedJitter = jitter;
      viewer.setJitterSeed(jitter);
    }
    // A mesh is only shown with its own data set's volume (its placement comes from the volume's box).
    const mesh = s.volume && !meshHeld(s) ? s.mesh : null;
    if (mesh !== appliedMesh) {
      appliedMesh = mesh;
      viewer.setMesh(mesh);
    }
    if (s.params && (!prev || s.params !== prev.params)) viewer.setParams(s.params);
  }

  /**
   * The isosurface waits for the first frame of its volume: drawn in that frame too, its upload and shading (a
   * million triangles on a software GPU) would hold back the first DVR frame, and the next frame shows it anyway.
   * Not in superimposed mode, whose first frame is only complete with the surface inside.
   */
  function meshHeld(s: StudyState): boolean {
    if (drawnVolume === s.volume) return false;
    return ![...panels.values()].some((p) => p.mode === "superimposed");
  }

  /** After a frame: one that showed the volume lets its isosurface in (drawn by the frame that follows). */
  function frameDrawn() {
    const s = store.getState();
    if (!appliedVolume || drawnVolume === appliedVolume || !s.params) return;
    drawnVolume = appliedVolume;
    if (s.volume === appliedVolume) apply(s, s);
  }

  function start(target: HTMLCanvasElement) {
    // No separate WebGL2 probe first (supportsWebGL2): createViewer says so itself (WebGL2UnavailableError), and a
    // probe's throwaway context cost as much as the real one (a second or more on SwiftShader) before the first frame.
    try {
      viewer = createViewer(target, {
        // Phones report 3 device pixels per CSS pixel; 2 is as sharp to the eye at less than half the rays.
        pixelRatio: Math.min(2, window.devicePixelRatio || 1),
        onError: (err) => onStatus({ state: "error", message: err.message }),
        onContextLost: () => onStatus({ state: "lost" }),
        onContextRestored: () => onStatus({ state: "ready" }),
        onFrame: (ms) => {
          frames++;
          lastFrameMs = ms;
          target.dataset["frames"] = String(frames);
          marker.drawn(store.getState(), appliedVolume, appliedMesh, ms);
          frameDrawn();
        },
      });
    } catch (err) {
      onStatus(
        err instanceof WebGL2UnavailableError
          ? { state: "unavailable", message: err.message }
          : { state: "error", message: err instanceof Error ? err.message : String(err) },
      );
      return;
    }
    markLoad("vv:study:viewer-ready");
    for (const p of panels.values()) p.handle = viewer.addPanel(p.element, p.mode);
    appliedMesh = null;
    appliedJitter = null;
    drawnVolume = null;
    apply(store.getState(), null);
    unsubscribe = store.subscribe((s, prev) => apply(s, prev));
    onStatus({ state: "ready" });
  }

  function stop() {
    unsubscribe?.();
    unsubscribe = null;
    for (const p of panels.values()) p.handle = null;
    viewer?.dispose();
    viewer = null;
  }

  return {
    attachCanvas(target) {
      if (canvas === target) return;
      stop();
      canvas = target;
      start(target);
    },
    detachCanvas() {
      stop();
      canvas = null;
    },
    addPanel(id, element, mode) {
      const old = panels.get(id);
      if (old?.element === element) {
        this.setPanelMode(id, mode);
        return;
      }
      old?.handle?.remove();
      panels.set(id, { element, mode, handle: viewer ? viewer.addPanel(element, mode) : null });
      rebuildController();
    },
    setPanelMode(id, mode) {
      const p = panels.get(id);
      if (!p || p.mode === mode) return;
      p.mode = mode;
      p.handle?.setMode(mode);
      // Superimposed shows the surface at once (meshHeld).
      if (mode === "superimposed") apply(store.getState(), store.getState());
    },
    removePanel(id) {
      const p = panels.get(id);
      if (!p) return;
      p.handle?.remove();
      panels.delete(id);
      rebuildController();
    },
    setViewingEnabled(enabled) {
      viewingEnabled = enabled;
      controller?.setEnabled(enabled);
    },
    capture(id) {
      const p = panels.get(id);
      if (!viewer || !p?.handle) return null;
      // A saved image shows everything there is: the isosurface too, even before the volume's first frame.
      if (appliedVolume) {
        drawnVolume = appliedVolume;
        apply(store.getState(), store.getState());
      }
      viewer.render();
      const image = viewer.readPixels(p.handle);
      if (image.width === 0 || image.height === 0) return null;
      return new ImageData(new Uint8ClampedArray(image.pixels), image.width, image.height);
    },
    get frames() {
      return frames;
    },
    get lastFrameMs() {
      return lastFrameMs;
    },
    dispose() {
      stop();
      controller?.dispose();
      controller = null;
      panels.clear();
    },
  };
}

/** A panel's image as a PNG file download ("Save image" of either panel). */
export async function downloadPng(image: ImageData, fileName: string): Promise<void> {
  const c = document.createElement("canvas");
  c.width = image.width;
  c.height = image.height;
  c.getContext("2d")!.putImageData(image, 0, 0);
  const blob = await new Promise<Blob | null>((resolve) => c.toBlob(resolve, "image/png"));
  if (!blob) throw new Error("The browser could not encode the image.");
  downloadBlob(blob, fileName);
}

export function downloadBlob(blob: Blob, fileName: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = fileName;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
