// The two settings a task is made of, each taken from the workspace: the reference (what the rubric compares
// against and the reference image shows) and the starting state (where a student's panel opens). Each card shows
// a thumbnail, whether the workspace shows it now, and loads it back.
import type { RenderParams } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { useStage } from "../../study/layout/stage-context.tsx";
import { useStudy } from "../../study/store/context.tsx";
import { DraftImage } from "./DraftImage.tsx";
import { parsedParams, showsParams, withReference, withStartingState, type Task } from "./task-edits.ts";
import { captureThumbnail } from "./thumbnail.ts";

export const DVR_PANEL = "author-dvr";

interface Thumb {
  params: RenderParams;
  url: string;
}

export interface SceneStatesProps {
  question: Task;
  onChange: (next: Task) => void;
  /** Puts drafted settings in the workspace. */
  show: (params: RenderParams) => void;
  /** The workspace is on the task's data set and its settings are in. */
  ready: boolean;
}

function StateCard(props: {
  title: string;
  what: string;
  useLabel: string;
  drafted: unknown;
  thumb: Thumb | null;
  ready: boolean;
  onUse: () => void;
  onShow: (p: RenderParams) => void;
  testId: string;
}) {
  const current = useStudy((s) => s.params);
  const drafted = parsedParams(props.drafted);
  const same = showsParams(current, props.drafted);
  const thumb = props.thumb && drafted && showsParams(props.thumb.params, drafted) ? props.thumb.url : null;
  return (
    <section className="vv-pt-state" aria-label={props.title} data-testid={props.testId} data-same={same}>
      <h4 className="vv-pt-state__title">{props.title}</h4>
      <p className="vv-muted vv-pt-hint">{props.what}</p>
      <div className="vv-pt-state__body">
        <div className="vv-pt-state__thumb">
          {thumb ? (
            <img src={thumb} alt={`${props.title}: the workspace when it was taken`} />
          ) : drafted ? (
            <DraftImage params={drafted} mode="dvr" size={256} alt={`${props.title}, rendered by the server`} />
          ) : (
            <p className="vv-muted">Not set yet.</p>
          )}
        </div>
        <div className="vv-pt-state__side">
          <p className={`vv-pt-state__same vv-pt-state__same--${same ? "yes" : "no"}`} role="status">
            {same ? "The workspace shows it." : "The workspace differs from it."}
          </p>
          <button type="button" className="vv-button vv-button--primary" disabled={!props.ready} onClick={props.onUse}>
            {props.useLabel}
          </button>
          <button
            type="button"
            className="vv-button"
            disabled={!props.ready || !drafted || same}
            onClick={() => drafted && props.onShow(drafted)}
          >
            Show in workspace
          </button>
        </div>
      </div>
    </section>
  );
}

export function SceneStates(props: SceneStatesProps) {
  const stage = useStage();
  const current = useStudy((s) => s.params);
  const [thumbs, setThumbs] = useState<{ reference: Thumb | null; initial: Thumb | null }>({
    reference: null,
    initial: null,
  });
  const take = (which: "reference" | "initial") => {
    if (!current) return;
    const url = captureThumbnail(stage, DVR_PANEL);
    setThumbs((t) => ({ ...t, [which]: url ? { params: current, url } : null }));
    props.onChange(
      which === "reference" ? withReference(props.question, current) : withStartingState(props.question, current),
    );
  };
  return (
    <div className="vv-pt-states">
      <StateCard
        title="Reference"
        what="What the rubric compares a student's answer against, and what the reference image shows."
        useLabel="Use as reference"
        drafted={props.question.reference}
        thumb={thumbs.reference}
        ready={props.ready}
        onUse={() => take("reference")}
        onShow={props.show}
        testId="pt-reference"
      />
      <StateCard
        title="Starting state"
        what="Where a student's panel opens (and where Reset All goes back to)."
        useLabel="Use as starting state"
        drafted={props.question.scene.initial}
        thumb={thumbs.initial}
        ready={props.ready}
        onUse={() => take("initial")}
        onShow={props.show}
        testId="pt-initial"
      />
    </div>
  );
}
