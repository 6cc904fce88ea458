// The camera controller shared by the panels: mouse, touch and keyboard on any number of DOM
// elements turn into new views through view-math.ts. It keeps no view of its own: it reads the current one from
// getView() when a gesture starts and reports every change through onViewChange, so the app's store stays the
// source of truth (and the sliders, which write the same store, stay in step).
//   mouse   left drag rotates; right or middle drag, or Shift/Ctrl + left drag, pans; the wheel zooms at the pointer
//   touch   one finger rotates; two fingers pinch to zoom (about their midpoint) and pan together
//   keys    see keys.ts (CAMERA_KEYS); the element needs focus (tabindex 0 is set when missing)
import type { View } from "@volumevisual/quiz-schema";
import { viewForKey } from "./keys.ts";
import { panByDrag, rotateByDrag, zoomAt, type PanelSize } from "./view-math.ts";

export type ViewChangeSource = "pointer" | "wheel" | "touch" | "keyboard";

export interface CameraControllerOptions {
  /** The panels the user can grab; all of them change the same view. */
  elements: readonly HTMLElement[];
  getView: () => View;
  onViewChange: (view: View, source: ViewChangeSource) => void;
  /** Where 0 / Home goes back to; default: the view when the controller was made. */
  homeView?: () => View;
  /** A gesture begins or ends (the app may lower the sampling rate while dragging). */
  onGesture?: (active: boolean) => void;
}

export interface CameraController {
  setEnabled(enabled: boolean): void;
  dispose(): void;
}

/** Keeps a drag going outside the element; a pointer that is already gone (or synthetic) has nothing to capture. */
function capture(element: HTMLElement, pointerId: number, on: boolean): void {
  try {
    if (on) element.setPointerCapture(pointerId);
    else if (element.hasPointerCapture(pointerId)) element.releasePointerCapture(pointerId);
  } catch {
    // NotFoundError: no active pointer with this id.
  }
}

interface Pointer {
  x: number;
  y: number;
  pan: boolean;
}

const WHEEL_ZOOM_PER_PIXEL = 0.0015;

export function createCameraController(options: CameraControllerOptions): CameraController {
  const initialHome = options.getView();
  const home = options.homeView ?? (() => initialHome);
  let enabled = true;
  const cleanups: (() => void)[] = [];

  for (const element of options.elements) {
    const pointers = new Map<number, Pointer>();
    const size = (): PanelSize => ({ width: element.clientWidth || 1, height: element.clientHeight || 1 });
    const local = (e: { clientX: number; clientY: number }) => {
      const r = element.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top };
    };
    const emit = (view: View, source: ViewChangeSource) => options.onViewChange(view, source);

    const onPointerDown = (e: PointerEvent) => {
      if (!enabled || (e.pointerType === "mouse" && e.button > 2)) return;
      capture(element, e.pointerId, true);
      const p = local(e);
      const pan = e.pointerType === "mouse" && (e.button === 1 || e.button === 2 || e.shiftKey || e.ctrlKey);
      if (pointers.size === 0) options.onGesture?.(true);
      pointers.set(e.pointerId, { ...p, pan });
      // preventDefault (no text selection, no native drag) also cancels the browser's focus-on-click, so focus the
      // panel here: a click must make the arrow keys work at once. A control inside the panel keeps its own focus.
      e.preventDefault();
      const control = e.target instanceof Element ? e.target.closest("button, a, input, select, textarea") : null;
      if (!(control && element.contains(control))) element.focus({ preventScroll: true });
    };

    const onPointerMove = (e: PointerEvent) => {
      const previous = pointers.get(e.pointerId);
      if (!enabled || !previous) return;
      const p = local(e);
      const panel = size();
      if (pointers.size >= 2) {
        // Two fingers: the change of their distance zooms about their midpoint, the midpoint's motion pans.
        const [a, b] = [...pointers.entries()];
        const other = a![0] === e.pointerId ? b![1] : a![1];
        const before = { x: (previous.x + other.x) / 2, y: (previous.y + other.y) / 2 };
        const after = { x: (p.x + other.x) / 2, y: (p.y + other.y) / 2 };
        const d0 = Math.hypot(previous.x - other.x, previous.y - other.y);
        const d1 = Math.hypot(p.x - other.x, p.y - other.y);
        let view = options.getView();
        if (d0 > 0 && d1 > 0) view = zoomAt(view, d1 / d0, panel, before);
        view = panByDrag(view, after.x - before.x, after.y - before.y, panel);
        emit(view, "touch");
      } else {
        const dx = p.x - previous.x;
        const dy = p.y - previous.y;
        if (dx === 0 && dy === 0) return;
        const view = options.getView();
        emit(
          previous.pan ? panByDrag(view, dx, dy, panel) : rotateByDrag(view, dx, dy, panel),
          e.pointerType === "touch" ? "touch" : "pointer",
        );
      }
      pointers.set(e.pointerId, { ...p, pan: previous.pan });
      e.preventDefault();
    };

    const onPointerUp = (e: PointerEvent) => {
      if (!pointers.delete(e.pointerId)) return;
      capture(element, e.pointerId, false);
      if (pointers.size === 0) options.onGesture?.(false);
    };

    const onWheel = (e: WheelEvent) => {
      if (!enabled) return;
      e.preventDefault();
      // Lines and pages (Firefox) count as 16 and 400 pixels.
      const pixels = e.deltaY * (e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1);
      emit(zoomAt(options.getView(), Math.exp(-pixels * WHEEL_ZOOM_PER_PIXEL), size(), local(e)), "wheel");
    };

    const onKeyDown = (e: KeyboardEvent) => {
      if (!enabled) return;
      const view = viewForKey(options.getView(), e, size(), home());
      if (!view) return;
      e.preventDefault();
      emit(view, "keyboard");
    };

    const onContextMenu = (e: Event) => e.preventDefault();

    if (!element.hasAttribute("tabindex")) element.tabIndex = 0;
    element.style.touchAction = "none";
    element.addEventListener("pointerdown", onPointerDown);
    element.addEventListener("pointermove", onPointerMove);
    element.addEventListener("pointerup", onPointerUp);
    element.addEventListener("pointercancel", onPointerUp);
    element.addEventListener("wheel", onWheel, { passive: false });
    element.addEventListener("keydown", onKeyDown);
    element.addEventListener("contextmenu", onContextMenu);
    cleanups.push(() => {
      element.removeEventListener("pointerdown", onPointerDown);
      element.removeEventListener("pointermove", onPointerMove);
      element.removeEventListener("pointerup", onPointerUp);
      element.removeEventListener("pointercancel", onPointerUp);
      element.removeEventListener("wheel", onWheel);
      element.removeEventListener("keydown", onKeyDown);
      element.removeEventListener("contextmenu", onContextMenu);
    });
  }

  return {
    setEnabled(next) {
      enabled = next;
    },
    dispose() {
      for (const cleanup of cleanups.splice(0)) cleanup();
    },
  };
}
