// Downloads of a quiz: the shipped YAML format, a QTI 2.1 package and Moodle XML, of the draft and of each
// published version (listed when the menu opens). QTI and Moodle XML carry only choice and text questions; the
// menu says so, since parameter tasks (answered in the 3D view) have no equivalent there. The menu is a popover (the
// browser's top layer), so the quiz table, which scrolls sideways on narrow screens, cannot clip it; Escape or a
// click elsewhere closes it.
import type { PublishedVersion } from "@volumevisual/quiz-schema";
import { useId, useState } from "react";
import { fetchVersions } from "../authoring-api.ts";
import { exportUrl, type ExportFormat } from "./exchange-api.ts";
import "./exchange.css";

const FORMATS: { format: ExportFormat; label: string }[] = [
  { format: "yaml", label: "YAML" },
  { format: "qti.zip", label: "QTI 2.1" },
  { format: "moodle.xml", label: "Moodle XML" },
];

type Versions =
  | { kind: "idle" }
  | { kind: "loading" }
  | { kind: "done"; versions: PublishedVersion[] }
  | { kind: "error"; message: string };

function Links(props: { quizId: string; what: string; version?: number }) {
  return (
    <>
      {FORMATS.map((f, i) => (
        <span key={f.format}>
          {i > 0 ? " · " : ""}
          <a
            href={exportUrl(props.quizId, f.format, props.version)}
            download
            aria-label={`${f.label} of ${props.what}`}
          >
            {f.label}
          </a>
        </span>
      ))}
    </>
  );
}

export function ExportMenu(props: { quizId: string; /** For the menu's heading. */ title?: string }) {
  const [versions, setVersions] = useState<Versions>({ kind: "idle" });

  const load = () => {
    setVersions({ kind: "loading" });
    fetchVersions(props.quizId)
      .then((list) => setVersions({ kind: "done", versions: list.versions }))
      .catch((err: unknown) =>
        setVersions({ kind: "error", message: err instanceof Error ? err.message : String(err) }),
      );
  };

  const panelId = useId();
  const titleId = useId();
  return (
    <>
      <button
        type="button"
        className="vv-button vv-button--small"
        popoverTarget={panelId}
        {...(props.title !== undefined && { "aria-label": `Export ${props.title}` })}
      >
        Export
      </button>
      <div
        id={panelId}
        popover="auto"
        role="dialog"
        aria-labelledby={titleId}
        className="vv-exchange-export__panel"
        onToggle={(e) => {
          if (e.currentTarget.matches(":popover-open") && versions.kind === "idle") load();
        }}
      >
        <h3 id={titleId}>{props.title === undefined ? "Export" : `Export “${props.title}”`}</h3>
        <p>
          Draft: <Links quizId={props.quizId} what="the draft" />
        </p>
        {versions.kind === "loading" && <p role="status">Loading the published versions…</p>}
        {versions.kind === "error" && (
          <p className="vv-notice vv-notice--error" role="alert">
            The versions could not be listed: {versions.message}{" "}
            <button type="button" className="vv-button vv-button--small" onClick={load}>
              Try again
            </button>
          </p>
        )}
        {versions.kind === "done" &&
          (versions.versions.length === 0 ? (
            <p className="vv-muted">No published version yet.</p>
          ) : (
            <ul aria-label="Published versions">
              {versions.versions.map((v) => (
                <li key={v.id}>
                  Version {v.number}: <Links quizId={props.quizId} what={`version ${v.number}`} version={v.number} />
                </li>
              ))}
            </ul>
          ))}
        <p className="vv-muted">
          QTI 2.1 and Moodle XML hold the choice and text questions only: parameter tasks are left out (they are
          answered in the 3D view and have no equivalent there). YAML keeps everything and imports back here.
        </p>
        <div className="vv-dialog__buttons">
          <button
            type="button"
            className="vv-button vv-button--small"
            popoverTarget={panelId}
            popoverTargetAction="hide"
          >
            Close
          </button>
        </div>
      </div>
    </>
  );
}
