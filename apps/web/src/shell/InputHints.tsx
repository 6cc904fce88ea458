// How to change the view, in the header (paper section 4, Figure 1: "hints about how to change the view with
// mouse, keyboard, or touchpad"). The full key list comes from the renderer's camera controller (CAMERA_KEYS). They
// show only while a 3D view is on the page (view-presence.ts): hints for a view that is not there only confuse.
import { CAMERA_KEYS } from "@volumevisual/renderer/core";
import { useId, useState } from "react";
import { useThreeDViewPresent } from "./view-presence.ts";

const Mouse = () => (
  <svg width="14" height="18" viewBox="0 0 14 18" aria-hidden="true">
    <rect x="1" y="1" width="12" height="16" rx="6" fill="none" stroke="currentColor" strokeWidth="1.4" />
    <path d="M7 1v6" stroke="currentColor" strokeWidth="1.4" />
  </svg>
);
const Keyboard = () => (
  <svg width="20" height="14" viewBox="0 0 20 14" aria-hidden="true">
    <rect x="1" y="1" width="18" height="12" rx="2" fill="none" stroke="currentColor" strokeWidth="1.4" />
    <path d="M4 5h2M8 5h2M12 5h2M5 9h10" stroke="currentColor" strokeWidth="1.4" />
  </svg>
);
const Touch = () => (
  <svg width="16" height="18" viewBox="0 0 16 18" aria-hidden="true">
    <path
      d="M6 8V3a1.5 1.5 0 0 1 3 0v5l3.2.6a2 2 0 0 1 1.6 2.2l-.6 4.2a2 2 0 0 1-2 1.8H7.5a2 2 0 0 1-1.7-1L3 11"
      fill="none"
      stroke="currentColor"
      strokeWidth="1.4"
      strokeLinejoin="round"
    />
  </svg>
);

export function InputHints() {
  const [open, setOpen] = useState(false);
  const id = useId();
  const present = useThreeDViewPresent();
  if (!present) return null;
  return (
    <>
      <button
        type="button"
        className="vv-button vv-button--small vv-header__hints-toggle"
        aria-expanded={open}
        aria-controls={id}
        onClick={() => setOpen((o) => !o)}
      >
        How to move the view
      </button>
      <ul className="vv-hints" id={id} data-open={open} aria-label="How to change the view" data-tour="hints">
        <li>
          <Mouse />
          <span>
            drag rotates · right-drag or <kbd>Shift</kbd>+drag pans · wheel zooms
          </span>
        </li>
        <li>
          <Touch />
          <span>one finger rotates · pinch zooms · two fingers pan</span>
        </li>
        <li title={CAMERA_KEYS.map((k) => `${k.keys}: ${k.does}`).join("\n")}>
          <Keyboard />
          <span>
            on a panel: <kbd>←</kbd>
            <kbd>→</kbd> rotate · <kbd>+</kbd>
            <kbd>−</kbd> zoom · <kbd>0</kbd> resets
          </span>
        </li>
      </ul>
    </>
  );
}
