// The study component's layout (paper Figure 1), as slots the quiz player fills differently (Figure 5):
//   toolbar  above the panels (view mode, share link)       left / right   the two panels (the quiz: Q&A on the right)
//   leftTools / rightTools under them (TF editor, picker)    controls       the scrollable control panel
// The stage canvas spans the panels; on phones everything stacks (panels first, then tools, then controls).
import type { ReactNode } from "react";
import { StageCanvas } from "./stage-context.tsx";

export interface WorkspaceLayoutProps {
  toolbar?: ReactNode;
  /** Notices above the panels (a link that was not understood, no WebGL2). */
  notices?: ReactNode;
  left: ReactNode;
  right: ReactNode;
  leftTools?: ReactNode;
  rightTools?: ReactNode;
  controls: ReactNode;
  /** The control panel's accessible name. */
  controlsLabel?: string;
  /** The page's main landmark (default); false where the workspace is one part of a page (the authoring editor). */
  landmark?: boolean;
}

export function WorkspaceLayout(props: WorkspaceLayoutProps) {
  const Root = (props.landmark ?? true) ? "main" : "div";
  return (
    <Root {...((props.landmark ?? true) && { id: "main" })} className="vv-workspace">
      <div className="vv-workspace__main">
        {props.toolbar && <div className="vv-workspace__toolbar">{props.toolbar}</div>}
        {props.notices && <div className="vv-workspace__notices">{props.notices}</div>}
        <div className="vv-workspace__grid">
          <StageCanvas />
          <div className="vv-workspace__left">{props.left}</div>
          <div className="vv-workspace__right">{props.right}</div>
          {props.leftTools && <div className="vv-workspace__ltools">{props.leftTools}</div>}
          {props.rightTools && <div className="vv-workspace__rtools">{props.rightTools}</div>}
        </div>
      </div>
      <aside
        className="vv-workspace__controls"
        aria-label={props.controlsLabel ?? "Control panel"}
        data-tour="controls"
      >
        {props.controls}
      </aside>
    </Root>
  );
}
