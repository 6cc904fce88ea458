// "Insert image" beside a Markdown field: a panel to upload an image of the course (file picker, paste or drop),
// with the upload's progress and the server's refusal in its own words, the course's images to pick from, and the
// alt text asked for before `![alt](url)` goes in at the cursor. The URL is the course image route, which serves the
// file to members of the course only (apps/api/src/routes/course-images.ts).
import type { CourseImage, CourseImageList } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useId, useRef, useState, type ClipboardEvent, type DragEvent } from "react";
import { deleteCourseImage, formatBytes, listCourseImages, uploadCourseImage } from "./course-images-api.ts";
import { imageMarkdown } from "./image-markdown.ts";
import "./images.css";

type Upload = { name: string; fraction: number } | null;

export function ImageInsertButton({ onInsert }: { onInsert: (markdown: string) => void }) {
  const [open, setOpen] = useState(false);
  const button = useRef<HTMLButtonElement>(null);
  const close = () => {
    setOpen(false);
    requestAnimationFrame(() => button.current?.focus());
  };
  return (
    <span className="vv-image-insert">
      <button
        ref={button}
        type="button"
        className="vv-button vv-button--small"
        aria-expanded={open}
        onClick={() => setOpen((o) => !o)}
      >
        Insert image
      </button>
      {open && (
        <ImagePanel
          onClose={close}
          onInsert={(md) => {
            onInsert(md);
            setOpen(false);
          }}
        />
      )}
    </span>
  );
}

function ImagePanel({ onClose, onInsert }: { onClose: () => void; onInsert: (markdown: string) => void }) {
  const headingId = useId();
  const fileId = useId();
  const altId = useId();
  const [list, setList] = useState<CourseImageList | null>(null);
  const [loadError, setLoadError] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);
  const [upload, setUpload] = useState<Upload>(null);
  const [chosen, setChosen] = useState<CourseImage | null>(null);
  const [alt, setAlt] = useState("");
  const altInput = useRef<HTMLInputElement>(null);
  const panel = useRef<HTMLDivElement>(null);

  const load = useCallback(
    (signal?: AbortSignal) =>
      listCourseImages(signal).then(
        (l) => {
          setLoadError(null);
          setList(l);
        },
        (err: unknown) => {
          if (!signal?.aborted) setLoadError(`The course's images could not be loaded: ${(err as Error).message}`);
        },
      ),
    [],
  );
  useEffect(() => {
    const ctrl = new AbortController();
    void load(ctrl.signal);
    panel.current?.querySelector<HTMLElement>("input, button")?.focus();
    return () => ctrl.abort();
  }, [load]);

  async function send(file: File) {
    setError(null);
    setUpload({ name: file.name || "pasted image", fraction: 0 });
    try {
      const image = await uploadCourseImage(file, (fraction) => setUpload({ name: file.name, fraction }));
      setChosen(image);
      await load();
      requestAnimationFrame(() => altInput.current?.focus());
    } catch (err) {
      setError((err as Error).message);
    } finally {
      setUpload(null);
    }
  }
  const fromFiles = (files: FileList | null | undefined) => {
    const file = files?.[0];
    if (file) void send(file);
  };
  const onPaste = (e: ClipboardEvent) => {
    const file = [...e.clipboardData.files][0];
    if (file) {
      e.preventDefault();
      void send(file);
    }
  };
  const onDrop = (e: DragEvent) => {
    e.preventDefault();
    fromFiles(e.dataTransfer.files);
  };
  async function remove(image: CourseImage) {
    if (!window.confirm(`Delete ${image.originalName}? Texts that show it will show its alt text instead.`)) return;
    try {
      await deleteCourseImage(image.id);
      if (chosen?.id === image.id) setChosen(null);
      await load();
    } catch (err) {
      setError((err as Error).message);
    }
  }
  const canInsert = chosen !== null && alt.trim() !== "";

  return (
    <div
      ref={panel}
      className="vv-image-panel"
      role="dialog"
      aria-labelledby={headingId}
      onKeyDown={(e) => {
        if (e.key === "Escape") {
          e.stopPropagation();
          onClose();
        }
      }}
    >
      <h3 id={headingId}>Insert an image of this course</h3>
      <div
        className="vv-image-panel__drop"
        tabIndex={0}
        onPaste={onPaste}
        onDragOver={(e) => e.preventDefault()}
        onDrop={onDrop}
        aria-describedby={`${fileId}-hint`}
      >
        <label htmlFor={fileId}>Upload an image</label>{" "}
        <input
          id={fileId}
          type="file"
          accept="image/png,image/jpeg,image/webp,image/gif"
          disabled={upload !== null}
          onChange={(e) => {
            fromFiles(e.target.files);
            e.target.value = "";
          }}
        />
        <p id={`${fileId}-hint`} className="vv-muted">
          Or drop or paste one here. PNG, JPEG, WebP or GIF, at most 5 MB; the course may hold 100 MB.
        </p>
      </div>
      {upload && (
        <p className="vv-image-panel__progress" role="status">
          <label>
            Uploading {upload.name}: {Math.round(upload.fraction * 100)}% <progress value={upload.fraction} max={1} />
          </label>
        </p>
      )}
      {error && (
        <p className="vv-image-panel__error" role="alert">
          {error}
        </p>
      )}
      {loadError ? (
        <p role="alert">
          {loadError}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => void load()}>
            Try again
          </button>
        </p>
      ) : list === null ? (
        <p role="status">Loading the course's images…</p>
      ) : list.images.length === 0 ? (
        <p className="vv-muted">This course has no images yet; upload one above.</p>
      ) : (
        <fieldset className="vv-image-panel__list">
          <legend>
            Choose one ({formatBytes(list.usedBytes)} of {formatBytes(list.quotaBytes)} used)
          </legend>
          <ul>
            {list.images.map((image) => (
              <li key={image.id} data-image={image.id}>
                <label>
                  <input
                    type="radio"
                    name="vv-course-image"
                    checked={chosen?.id === image.id}
                    onChange={() => setChosen(image)}
                  />
                  <img src={image.url} alt="" width={48} height={48} loading="lazy" />
                  <span>
                    {image.originalName}{" "}
                    <span className="vv-muted">
                      ({image.width}×{image.height}, {formatBytes(image.bytes)})
                    </span>
                  </span>
                </label>
                <button
                  type="button"
                  className="vv-button vv-button--small vv-button--ghost"
                  aria-label={`Delete ${image.originalName}`}
                  onClick={() => void remove(image)}
                >
                  Delete
                </button>
              </li>
            ))}
          </ul>
        </fieldset>
      )}
      <p>
        <label htmlFor={altId}>Alt text: what the image shows, for people who cannot see it</label>
        <input
          id={altId}
          ref={altInput}
          type="text"
          maxLength={300}
          value={alt}
          onChange={(e) => setAlt(e.target.value)}
        />
      </p>
      <p className="vv-image-panel__actions">
        <button
          type="button"
          className="vv-button vv-button--primary"
          disabled={!canInsert}
          onClick={() => chosen && onInsert(imageMarkdown(alt, chosen.url))}
        >
          Insert
        </button>{" "}
        <button type="button" className="vv-button vv-button--ghost" onClick={onClose}>
          Cancel
        </button>
        {chosen && alt.trim() === "" && <span className="vv-muted"> Give the image an alt text first.</span>}
      </p>
    </div>
  );
}
