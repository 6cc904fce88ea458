// "Open your own volume" in the control panel: the file and folder pickers with the memory limit stated up front,
// the job's progress with Cancel, the raw-layout form and the downsample offer, the last failure with its file name,
// and My volumes (this browser's IndexedDB: name, dimensions, size on disk, open, remove).
import { useEffect, useId } from "react";
import { useStore } from "zustand";
import { LocalProgress } from "./LocalProgress.tsx";
import { LocalRawForm } from "./LocalRawForm.tsx";
import { describeLimit, downsampledDims } from "./local-limit.ts";
import { formatBytes } from "./local-process.ts";
import type { LocalPanelStore } from "./local-store.ts";
import "./local.css";

export interface LocalVolumePanelProps {
  store: LocalPanelStore;
  /** The data set on screen (its My volumes row says so). */
  currentId: string | null;
  onOpen: (id: string) => void;
}

function Pickers({ store }: { store: LocalPanelStore }) {
  const open = useStore(store, (s) => s.open);
  const busy = useStore(store, (s) => s.job !== null);
  const take = (input: HTMLInputElement) => {
    const files = [...(input.files ?? [])];
    input.value = "";
    open(files);
  };
  return (
    <div className="vv-local__pickers">
      <label className="vv-button vv-button--small vv-local__picker" aria-disabled={busy}>
        Open your own volume
        <input
          type="file"
          multiple
          className="vv-visually-hidden"
          disabled={busy}
          onChange={(e) => take(e.currentTarget)}
        />
      </label>
      <label className="vv-button vv-button--small vv-local__picker" aria-disabled={busy}>
        Open a folder
        <input
          type="file"
          className="vv-visually-hidden"
          disabled={busy}
          {...{ webkitdirectory: "", directory: "" }}
          onChange={(e) => take(e.currentTarget)}
        />
      </label>
    </div>
  );
}

function MyVolumes({ store, currentId, onOpen }: LocalVolumePanelProps) {
  const list = useStore(store, (s) => s.list);
  const remove = useStore(store, (s) => s.remove);
  const headingId = useId();
  if (list.status === "loading") return null;
  return (
    <section className="vv-local__list" aria-labelledby={headingId}>
      <h3 id={headingId} className="vv-local__heading">
        My volumes
      </h3>
      {list.status === "error" && (
        <p className="vv-local__error" role="alert">
          My volumes cannot be read in this browser: {list.error}
        </p>
      )}
      {list.status === "ready" && list.entries.length === 0 && (
        <p className="vv-local__hint">None yet: volumes you open are kept here, in this browser only.</p>
      )}
      {list.entries.length > 0 && (
        <ul className="vv-local__entries">
          {list.entries.map((e) => (
            <li
              key={e.id}
              className="vv-local__entry"
              data-id={e.id}
              aria-current={e.id === currentId ? "true" : undefined}
            >
              <span className="vv-local__entry-name">{e.name}</span>
              <span className="vv-local__entry-meta">
                {e.dims.join("×")} {e.type}, {formatBytes(e.bytesOnDisk)}
              </span>
              <span className="vv-local__entry-actions">
                <button
                  type="button"
                  className="vv-button vv-button--small"
                  aria-label={`Open ${e.name}`}
                  disabled={e.id === currentId}
                  onClick={() => onOpen(e.id)}
                >
                  Open
                </button>
                <button
                  type="button"
                  className="vv-button vv-button--small"
                  aria-label={`Remove ${e.name}`}
                  onClick={() => void remove(e.id)}
                >
                  Remove
                </button>
              </span>
            </li>
          ))}
        </ul>
      )}
    </section>
  );
}

export function LocalVolumePanel(props: LocalVolumePanelProps) {
  const { store } = props;
  const s = useStore(store);
  useEffect(() => {
    void store.getState().refreshList();
  }, [store]);
  return (
    <section className="vv-local" aria-label="Your own volume">
      <Pickers store={store} />
      <p className="vv-local__hint">
        Or drop files or a folder anywhere on the workspace. NRRD, NIfTI, VTI, MetaImage, VTK, raw and DICOM series open
        in this browser; nothing is uploaded. Up to {describeLimit(s.maxBytes)}; larger volumes can be downsampled.
      </p>
      {s.job && s.label && (
        <LocalProgress label={s.label} steps={s.job.steps} opened={s.job.opened} onCancel={s.cancel} />
      )}
      {s.error && (
        <div className="vv-local__error" role="alert">
          <p>
            <strong>{s.error.file}</strong> could not be opened: {s.error.message}
            {s.error.code ? ` (${s.error.code})` : ""}
          </p>
          <p>Nothing else changed. Check the file (or drop its data file with its header) and try again.</p>
          <button type="button" className="vv-button vv-button--small" onClick={s.dismiss}>
            Dismiss
          </button>
        </div>
      )}
      {s.question?.kind === "raw" && (
        <LocalRawForm
          key={s.question.name}
          name={s.question.name}
          bytes={s.question.bytes}
          guesses={s.question.guesses}
          onSubmit={s.answerRaw}
          onCancel={s.dismiss}
        />
      )}
      {s.question?.kind === "downsample" && (
        <div className="vv-local__offer" role="alertdialog" aria-label="Volume too large">
          <p>
            {s.question.name} is {s.question.dims.join("×")} {s.question.voxelType}, {formatBytes(s.question.bytes)} of
            voxels: more than this browser can safely hold ({formatBytes(s.maxBytes)}). Open a copy downsampled by{" "}
            {2 ** s.question.halvings} along each axis (
            {downsampledDims(s.question.dims, s.question.halvings).join("×")}
            )?
          </p>
          <div className="vv-local__actions">
            {/* An alertdialog takes the focus, so the keyboard answers it at once (Enter downsamples). */}
            <button
              type="button"
              className="vv-button vv-button--primary vv-button--small"
              autoFocus
              onClick={s.downsample}
            >
              Downsample and open
            </button>
            <button type="button" className="vv-button vv-button--small" onClick={s.decline}>
              Cancel
            </button>
          </div>
        </div>
      )}
      {s.notice && (
        <div className="vv-local__notice" role="status">
          <p>{s.notice}</p>
          {/* The declined offer's Cancel is gone: the focus goes here rather than to the page's start. */}
          <button type="button" className="vv-button vv-button--small" autoFocus onClick={s.dismiss}>
            Dismiss
          </button>
        </div>
      )}
      <MyVolumes {...props} />
    </section>
  );
}
