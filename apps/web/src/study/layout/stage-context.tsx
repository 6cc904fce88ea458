// The stage in React: a provider made once per page, the canvas behind the panels, and a hook that attaches a
// panel's element to the viewer for as long as it is mounted.
import type { PanelMode } from "@volumevisual/renderer";
import { createContext, type ReactNode, type RefObject, useCallback, useContext, useLayoutEffect } from "react";
import type { Stage } from "./stage.ts";

const StageContext = createContext<Stage | null>(null);

export function StageProvider({ stage, children }: { stage: Stage; children: ReactNode }) {
  return <StageContext.Provider value={stage}>{children}</StageContext.Provider>;
}

export function useStage(): Stage {
  const stage = useContext(StageContext);
  if (!stage) throw new Error("useStage needs a <StageProvider> above it");
  return stage;
}

/** The one canvas all panels draw into; it sits behind them and lets every pointer event through. */
export function StageCanvas() {
  const stage = useStage();
  // One callback for the stage's lifetime: a new one each render would make React detach and attach the canvas
  // again, and every attach makes a new WebGL context (uploads and shader compiles again, a second or more each).
  const attach = useCallback(
    (canvas: HTMLCanvasElement | null) => {
      if (canvas) stage.attachCanvas(canvas);
      else stage.detachCanvas();
    },
    [stage],
  );
  return <canvas className="vv-stage-canvas" aria-hidden="true" ref={attach} />;
}

export function useStagePanel(id: string, ref: RefObject<HTMLElement | null>, mode: PanelMode): void {
  const stage = useStage();
  useLayoutEffect(() => {
    const element = ref.current;
    if (!element) return;
    stage.addPanel(id, element, mode);
    return () => stage.removePanel(id);
    // The mode changes without re-attaching (below).
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [stage, id, ref]);
  useLayoutEffect(() => stage.setPanelMode(id, mode), [stage, id, mode]);
}
