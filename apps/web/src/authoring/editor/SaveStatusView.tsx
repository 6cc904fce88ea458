// How saving goes, always in view: saving, saved, failed (with the reason and a retry), or refused because another
// tab or window saved the quiz (reload that version, or keep this one over it).
import { useDraft } from "./draft-context.tsx";

export function SaveStatusView() {
  const save = useDraft((s) => s.save);
  const { flush, reload, overwrite } = useDraft((s) => s);
  switch (save.kind) {
    case "saved":
      return (
        <p className="vv-author-save" data-state="saved" role="status">
          {save.at === null ? "Saved." : "All changes saved."}
        </p>
      );
    case "pending":
      return (
        <p className="vv-author-save" data-state="pending" role="status">
          Unsaved changes…
        </p>
      );
    case "saving":
      return (
        <p className="vv-author-save" data-state="saving" role="status">
          Saving…
        </p>
      );
    case "failed":
      return (
        <div className="vv-author-save vv-notice vv-notice--error" data-state="failed" role="alert">
          Not saved: {save.message} Your changes are kept in this tab.{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => void flush()}>
            Try again
          </button>
        </div>
      );
    case "conflict":
      return (
        <div className="vv-author-save vv-notice vv-notice--error" data-state="conflict" role="alert">
          Not saved: this quiz was changed in another tab or window after this one opened it. Your changes are kept here
          until you choose.{" "}
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => {
              if (window.confirm("Reload the other version? The changes made in this tab will be lost.")) void reload();
            }}
          >
            Reload the other version
          </button>{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => void overwrite()}>
            Keep mine and save it over the other
          </button>
        </div>
      );
  }
}
