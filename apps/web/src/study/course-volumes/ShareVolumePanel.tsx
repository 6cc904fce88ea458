// The instructor's "Share a volume with the course" panel on the study page: a file (or the several files or the
// folder of one volume, packed into one zip: pack-files.ts), a title and a description, then a resumable upload
// with its progress, Pause/Resume and Cancel; the server's reason when it refuses (the
// importer's message for a malformed file, the quota); and the course's shared volumes with their sizes and
// Delete (refused, with the questions named, while a published question uses one). Shown to instructors only.
import type { CourseVolume, CourseVolumeList } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useId, useRef, useState } from "react";
import { studyPath } from "../../router/routes.ts";
import { useSession } from "../../lib/session/session.ts";
import { deleteCourseVolume, listCourseVolumes, shareVolume, type Share } from "./course-volumes-api.ts";
import { pickedFolder } from "../../lib/dom/picked-files.ts";
import { missingPartner, uploadFileOf } from "./pack-files.ts";
import "./course-volumes.css";

export function formatSize(n: number): string {
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KB`;
  if (n < 1024 * 1024 * 1024) return `${(n / 1024 / 1024).toFixed(1)} MB`;
  return `${(n / 1024 / 1024 / 1024).toFixed(2)} GB`;
}

type Phase =
  | { kind: "idle" }
  | { kind: "packing"; count: number }
  | { kind: "sending"; sent: number; total: number; paused: boolean; resumed: boolean }
  | { kind: "checking" }
  | { kind: "done"; volume: CourseVolume }
  | { kind: "failed"; message: string };

export function ShareVolumePanel() {
  const session = useSession();
  if (session.status !== "ready" || session.session?.role !== "instructor") return null;
  return <SharePanel />;
}

function SharePanel() {
  const ids = { file: useId(), folder: useId(), title: useId(), description: useId(), progress: useId() };
  const [files, setFiles] = useState<File[]>([]);
  const [title, setTitle] = useState("");
  const [description, setDescription] = useState("");
  const [phase, setPhase] = useState<Phase>({ kind: "idle" });
  const [list, setList] = useState<CourseVolumeList | null>(null);
  const [listError, setListError] = useState<string | null>(null);
  const [deleteError, setDeleteError] = useState<string | null>(null);
  const share = useRef<Share | null>(null);

  const refresh = useCallback(() => {
    listCourseVolumes().then(
      (l) => (setList(l), setListError(null)),
      (err: unknown) => setListError(err instanceof Error ? err.message : String(err)),
    );
  }, []);
  useEffect(refresh, [refresh]);

  const left = list ? Math.max(0, list.quota.bytes - list.quota.usedBytes) : null;

  const fileInput = useRef<HTMLInputElement>(null);
  const folderInput = useRef<HTMLInputElement>(null);
  const pick = (input: HTMLInputElement) => {
    const picked = [...(input.files ?? [])];
    // One choice at a time: the other picker lets go of what it showed.
    for (const other of [fileInput.current, folderInput.current]) if (other && other !== input) other.value = "";
    setFiles(picked);
    setPhase({ kind: "idle" });
    const first = picked[0];
    if (!first || title) return;
    const name = (picked.length > 1 ? pickedFolder(picked) : null) ?? first.name;
    setTitle(name.replace(/\.(nii\.gz|[a-z0-9]+)$/i, "").slice(0, 80));
  };

  const start = async () => {
    if (files.length === 0) return;
    let file: File;
    if (files.length > 1) setPhase({ kind: "packing", count: files.length });
    try {
      file = await uploadFileOf(files);
    } catch (err) {
      setPhase({ kind: "failed", message: err instanceof Error ? err.message : String(err) });
      return;
    }
    if (left !== null && file.size > left) {
      setPhase({
        kind: "failed",
        message: `The files pack to ${formatSize(file.size)}; the course has ${formatSize(left)} left. Delete a volume the course no longer uses, or share a smaller one.`,
      });
      return;
    }
    setPhase({ kind: "sending", sent: 0, total: file.size, paused: false, resumed: false });
    const s = shareVolume({
      file,
      title: title.trim(),
      description: description.trim(),
      onProgress: (sent, total) =>
        setPhase((p) =>
          sent >= total
            ? { kind: "checking" }
            : { kind: "sending", sent, total, paused: false, resumed: p.kind === "sending" && p.resumed },
        ),
      onResume: () => setPhase((p) => (p.kind === "sending" ? { ...p, resumed: true } : p)),
    });
    share.current = s;
    s.done.then(
      (volume) => {
        setPhase({ kind: "done", volume });
        setFiles([]);
        setTitle("");
        setDescription("");
        refresh();
      },
      (err: unknown) => {
        setPhase({ kind: "failed", message: err instanceof Error ? err.message : String(err) });
        refresh();
      },
    );
  };

  const remove = async (v: CourseVolume) => {
    setDeleteError(null);
    try {
      await deleteCourseVolume(v.id);
    } catch (err) {
      setDeleteError(err instanceof Error ? err.message : String(err));
    }
    refresh();
  };

  const busy = phase.kind === "packing" || phase.kind === "sending" || phase.kind === "checking";
  // Several files are packed (and deflated) first, so only a single file's size is known to be what is uploaded.
  const file = files.length === 1 ? files[0]! : null;
  const tooLarge = file !== null && left !== null && file.size > left;
  const partner = missingPartner(files);
  return (
    <details className="vv-share-volume">
      <summary>Share a volume with the course</summary>
      <p className="vv-share-volume__intro">
        Students of this course (and nobody else) can then open it from the data set menu, and you can use it in
        placements and parameter tasks. NRRD, NIfTI, VTI, MetaImage and legacy VTK files; a header with its data file
        (.nhdr or .mhd with its .raw: choose both); the files or the folder of a DICOM series; or a zip of any of these.
        Several files are packed into one zip before they are sent.
        {list && ` The course has ${formatSize(left ?? 0)} left of its ${formatSize(list.quota.bytes)}.`}
      </p>
      <form
        className="vv-share-volume__form"
        onSubmit={(e) => {
          e.preventDefault();
          void start();
        }}
      >
        <label htmlFor={ids.file}>Volume files</label>
        <input
          id={ids.file}
          ref={fileInput}
          type="file"
          multiple
          disabled={busy}
          onChange={(e) => pick(e.currentTarget)}
        />
        <label htmlFor={ids.folder}>Or a folder (a DICOM series)</label>
        <input
          id={ids.folder}
          ref={folderInput}
          type="file"
          disabled={busy}
          {...{ webkitdirectory: "", directory: "" }}
          onChange={(e) => pick(e.currentTarget)}
        />
        {files.length > 1 && (
          <p className="vv-share-volume__picked">
            {files.length} files chosen ({formatSize(files.reduce((n, f) => n + f.size, 0))}); they are sent as one zip.
          </p>
        )}
        {partner && (
          <p className="vv-notice vv-notice--error" role="alert">
            {partner}
          </p>
        )}
        <label htmlFor={ids.title}>Title</label>
        <input
          id={ids.title}
          type="text"
          value={title}
          maxLength={80}
          required
          disabled={busy}
          onChange={(e) => setTitle(e.currentTarget.value)}
        />
        <label htmlFor={ids.description}>Description for students</label>
        <textarea
          id={ids.description}
          value={description}
          maxLength={1500}
          rows={3}
          disabled={busy}
          onChange={(e) => setDescription(e.currentTarget.value)}
        />
        {tooLarge && (
          <p className="vv-notice vv-notice--error" role="alert">
            This file is {formatSize(file.size)}; the course has {formatSize(left ?? 0)} left. Delete a volume the
            course no longer uses, or share a smaller file.
          </p>
        )}
        <button type="submit" className="vv-button" disabled={files.length === 0 || !title.trim() || busy || tooLarge}>
          Share
        </button>
      </form>
      {phase.kind === "sending" && (
        <div className="vv-share-volume__progress">
          <label htmlFor={ids.progress}>
            {phase.paused ? "Paused at" : phase.resumed ? "Resumed: uploading" : "Uploading"} {formatSize(phase.sent)}{" "}
            of {formatSize(phase.total)}
          </label>
          <progress id={ids.progress} max={phase.total} value={phase.sent} />
          {phase.paused ? (
            <button
              type="button"
              className="vv-button"
              onClick={() => (share.current?.resume(), setPhase({ ...phase, paused: false }))}
            >
              Resume
            </button>
          ) : (
            <button
              type="button"
              className="vv-button"
              onClick={() => (share.current?.pause(), setPhase({ ...phase, paused: true }))}
            >
              Pause
            </button>
          )}
          <button type="button" className="vv-button" onClick={() => void share.current?.cancel()}>
            Cancel
          </button>
        </div>
      )}
      {phase.kind === "packing" && (
        <p role="status" className="vv-notice vv-notice--info">
          Packing {phase.count} files into one zip…
        </p>
      )}
      {phase.kind === "checking" && (
        <p role="status" className="vv-notice vv-notice--info">
          Uploaded. Checking the file and preparing its defaults…
        </p>
      )}
      {phase.kind === "done" && (
        <p role="status" className="vv-notice vv-notice--info">
          Shared: <a href={studyPath(phase.volume.id, "")}>open {phase.volume.title}</a>. Its isosurfaces and similarity
          map are being built; they appear the first time it opens.
        </p>
      )}
      {phase.kind === "failed" && (
        <p role="alert" className="vv-notice vv-notice--error">
          {phase.message}
        </p>
      )}
      <h3 className="vv-share-volume__heading">This course&apos;s volumes</h3>
      {listError && (
        <p role="alert" className="vv-notice vv-notice--error">
          The course&apos;s volumes could not be listed: {listError}
        </p>
      )}
      {deleteError && (
        <p role="alert" className="vv-notice vv-notice--error">
          {deleteError}
        </p>
      )}
      {list && list.volumes.length === 0 && <p>None shared yet.</p>}
      {list && list.volumes.length > 0 && (
        <ul className="vv-share-volume__list">
          {list.volumes.map((v) => (
            <li key={v.id}>
              {v.state === "ready" ? <a href={studyPath(v.id, "")}>{v.title}</a> : <span>{v.title}</span>}{" "}
              <span className="vv-share-volume__meta">
                {formatSize(v.bytes)}
                {v.dims ? `, ${v.dims.join("×")} ${v.voxelType ?? ""}` : ""}
                {v.state === "uploading" ? ", upload not finished" : ""}
              </span>{" "}
              <button
                type="button"
                className="vv-button vv-button--small"
                aria-label={`Delete ${v.title}`}
                onClick={() => void remove(v)}
              >
                Delete
              </button>
            </li>
          ))}
        </ul>
      )}
    </details>
  );
}
