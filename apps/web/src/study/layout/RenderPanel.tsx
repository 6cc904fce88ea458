// One rendering panel (paper Figure 1: DVR left, IR right): a title bar with Save image, the view the viewer draws
// into (and the camera controller listens on), what it is waiting for, and its pipeline strip. Without WebGL2 the
// view shows the server's picture of the same state instead.
import type { PanelMode } from "@volumevisual/renderer";
import { type ReactNode, useId, useRef, useState } from "react";
import { useElementSize } from "../../lib/dom/use-element-size.ts";
import { useThreeDView } from "../../shell/view-presence.ts";
import { PipelineStrip } from "../pipeline/PipelineStrip.tsx";
import { useStudy } from "../store/context.tsx";
import type { Technique } from "../state/pipeline.ts";
import { PanelStatus } from "./PanelStatus.tsx";
import { ServerImage } from "./ServerImage.tsx";
import { downloadBlob, downloadPng } from "./stage.ts";
import { useStage, useStagePanel } from "./stage-context.tsx";

export interface RenderPanelProps {
  /** Unique per page: "dvr", "ir". */
  id: string;
  mode: PanelMode;
  title: string;
  /** A short line beside the title ("GPU raycasting"). */
  subtitle?: string;
  /** Extra controls in the title bar (the quiz's DVR/IR switch). */
  actions?: ReactNode;
  tourId?: string;
}

const TECHNIQUE: Record<PanelMode, Technique> = { dvr: "dvr", superimposed: "dvr", ir: "ir" };

export function RenderPanel(props: RenderPanelProps) {
  const titleId = useId();
  const hintId = useId();
  const viewRef = useRef<HTMLDivElement>(null);
  const stage = useStage();
  useStagePanel(props.id, viewRef, props.mode);
  useThreeDView();
  const size = useElementSize(viewRef);
  const technique = TECHNIQUE[props.mode];
  const showPipeline = useStudy((s) => s.showPipeline);
  const renderer = useStudy((s) => s.renderer);
  const params = useStudy((s) => s.params);
  const datasetId = useStudy((s) => s.dataset?.id ?? "volume");
  const ready = useStudy((s) => (technique === "ir" ? s.mesh !== null : s.volume !== null));
  const [saving, setSaving] = useState<string | null>(null);

  async function save() {
    const name = `${datasetId}-${props.mode}.png`;
    setSaving("Saving…");
    try {
      if (renderer.state === "unavailable") {
        const img = viewRef.current?.querySelector("img");
        if (!img) throw new Error("No image to save yet.");
        const res = await fetch(img.src, { credentials: "same-origin" });
        if (!res.ok) throw new Error(`The server answered ${res.status}.`);
        downloadBlob(await res.blob(), name);
      } else {
        const image = stage.capture(props.id);
        if (!image) throw new Error("Nothing is drawn yet.");
        await downloadPng(image, name);
      }
      setSaving(`Saved ${name}`);
    } catch (err) {
      setSaving(`Could not save: ${err instanceof Error ? err.message : String(err)}`);
    }
    setTimeout(() => setSaving(null), 2500);
  }

  return (
    <section className="vv-panel" aria-labelledby={titleId} data-tour={props.tourId} data-mode={props.mode}>
      <header className="vv-panel__bar">
        <h2 id={titleId} className="vv-panel__title" data-technique={technique}>
          {props.title}
        </h2>
        {props.subtitle && <span className="vv-panel__subtitle">{props.subtitle}</span>}
        <span className="vv-panel__actions">
          {props.actions}
          <span className="vv-panel__saved" role="status">
            {saving}
          </span>
          <button
            type="button"
            className="vv-button vv-button--small"
            disabled={!ready || !params}
            onClick={() => void save()}
            data-tour={props.tourId ? `${props.tourId}-save` : undefined}
          >
            Save image
          </button>
        </span>
      </header>
      <div
        ref={viewRef}
        className="vv-panel__view"
        role="group"
        aria-roledescription="3D view"
        aria-label={`${props.title} view`}
        aria-describedby={hintId}
        tabIndex={0}
      >
        <span id={hintId} hidden>
          Drag to rotate, right-drag to pan, wheel to zoom. Keys: arrows rotate, Shift and arrows pan, plus and minus
          zoom, 0 resets the view. Both panels follow.
        </span>
        {renderer.state === "unavailable" && params && size && (
          <ServerImage
            params={params}
            mode={props.mode}
            width={size.width}
            height={size.height}
            alt={`${props.title} rendered by the server`}
          />
        )}
        <PanelStatus technique={technique} />
      </div>
      {showPipeline && <PipelineStrip technique={technique} />}
    </section>
  );
}
