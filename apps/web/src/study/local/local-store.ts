// What the "Open your own volume" panel shows: the job in progress (its steps, Cancel), the question it may ask
// (the layout of a raw file, whether to downsample), the last failure with its file name, and My volumes. The
// study store is not touched until a volume is ready; then `onReady` navigates to it, so a failure never takes the
// data set on screen away.
import type { RawGuess } from "@volumevisual/volume";
import { createStore, type StoreApi } from "zustand/vanilla";
import { listLocal, removeLocal, type LocalListEntry } from "./local-db.ts";
import {
  processLocalFiles,
  LocalVolumeError,
  type LocalJob,
  type LocalOutcome,
  type WorkerFactory,
} from "./local-client.ts";
import type { LocalVolumes } from "./local-deps.ts";
import { LOCAL_STEPS, type LocalStep } from "./local-protocol.ts";
import type { RawLayout } from "./open-files.ts";

export type StepState = { status: "waiting" | "running" | "done"; fraction: number; detail: string | null };

export interface LocalPanelState {
  /** The files of the job (kept for the raw form and the downsample offer, which rerun it). */
  files: File[] | null;
  /** What the user dropped, for messages: "head.nrrd", "series (24 files)". */
  label: string | null;
  job: { steps: Record<LocalStep, StepState> } | null;
  question:
    | { kind: "raw"; name: string; bytes: number; guesses: RawGuess[] }
    | { kind: "downsample"; name: string; dims: readonly number[]; voxelType: string; bytes: number; halvings: number }
    | null;
  error: { file: string; code: string | null; message: string } | null;
  list: { status: "loading" | "ready" | "error"; entries: LocalListEntry[]; error: string | null };

  open: (files: File[]) => void;
  answerRaw: (layout: RawLayout) => void;
  downsample: () => void;
  dismiss: () => void;
  cancel: () => void;
  refreshList: () => Promise<void>;
  remove: (id: string) => Promise<void>;
}

export type LocalPanelStore = StoreApi<LocalPanelState>;

const freshSteps = () =>
  Object.fromEntries(LOCAL_STEPS.map((s) => [s, { status: "waiting", fraction: 0, detail: null }])) as Record<
    LocalStep,
    StepState
  >;

export function labelOf(files: File[]): string {
  if (files.length === 1) return files[0]!.name;
  const path = (files[0] as File & { webkitRelativePath?: string }).webkitRelativePath;
  const folder = path?.includes("/") ? path.split("/")[0] : null;
  return `${folder ?? files[0]!.name} (${files.length} files)`;
}

const mark = (name: string) => {
  if (typeof performance !== "undefined" && typeof performance.mark === "function") performance.mark(name);
};

export interface LocalPanelOptions {
  volumes: LocalVolumes;
  /** Called with the id of a processed volume: navigate there. */
  onReady: (id: string) => void;
  /** Called when a volume is removed from My volumes (close it if it is on screen). */
  onRemoved?: (id: string) => void;
  createWorker?: WorkerFactory;
  /** The voxel bytes above which downsampling is offered (default LOCAL_VOLUME_MAX_BYTES). */
  maxBytes?: number;
}

export function createLocalPanelStore(options: LocalPanelOptions): LocalPanelStore {
  let job: LocalJob | null = null;
  /** The job whose answers count: a token set before the job starts, so even its first answer is recognized. */
  let token: object | null = null;
  return createStore<LocalPanelState>()((set, get) => {
    const run = (files: File[], extra: { raw?: RawLayout; downsample?: number }) => {
      job?.cancel();
      const mine = {};
      token = mine;
      const steps = freshSteps();
      set({ job: { steps }, question: null, error: null });
      let similarityMarked = false;
      const own = processLocalFiles(
        files,
        { ...extra, ...(options.maxBytes ? { maxBytes: options.maxBytes } : {}) },
        (p) => {
          if (token !== mine) return;
          const current = get().job;
          if (!current) return;
          const next = { ...current.steps };
          for (const s of LOCAL_STEPS) {
            if (s === p.step) break;
            if (next[s].status !== "done") next[s] = { ...next[s], status: "done", fraction: 1 };
          }
          next[p.step] = {
            status: p.fraction >= 1 ? "done" : "running",
            fraction: p.fraction,
            detail: p.detail ?? null,
          };
          if (p.step === "meshes" && !similarityMarked) {
            similarityMarked = true;
            mark("vv:local:similarity-done");
          }
          set({ job: { steps: next } });
        },
        options.createWorker,
      );
      job = own;
      own.promise.then(
        (outcome: LocalOutcome) => {
          if (token !== mine) {
            if (outcome.kind === "ready") outcome.session.dispose();
            return;
          }
          job = null;
          token = null;
          if (outcome.kind === "ready") {
            // Processing ends with this mark; opening the volume (the panels' re-render, the GPU upload) is a task
            // of its own after it, so the bench and the e2e test tell the two apart.
            mark("vv:local:processed");
            setTimeout(() => {
              options.volumes.adopt(outcome.session);
              set({ job: null, files: null });
              void get().refreshList();
              options.onReady(outcome.meta.id);
            }, 0);
          } else if (outcome.kind === "needs-raw")
            set({
              job: null,
              question: { kind: "raw", name: outcome.name, bytes: outcome.bytes, guesses: outcome.guesses },
            });
          else
            set({
              job: null,
              question: {
                kind: "downsample",
                name: outcome.name,
                dims: outcome.dims,
                voxelType: outcome.voxelType,
                bytes: outcome.bytes,
                halvings: outcome.halvings,
              },
            });
        },
        (err: unknown) => {
          if (token !== mine) return;
          job = null;
          token = null;
          if (err instanceof DOMException && err.name === "AbortError") {
            set({ job: null });
            return;
          }
          set({
            job: null,
            error: {
              file: get().label ?? "the file",
              code: err instanceof LocalVolumeError ? err.code : null,
              message: err instanceof Error ? err.message : String(err),
            },
          });
        },
      );
    };

    return {
      files: null,
      label: null,
      job: null,
      question: null,
      error: null,
      list: { status: "loading", entries: [], error: null },

      open(files) {
        if (files.length === 0) return;
        mark("vv:local:dropped");
        set({ files, label: labelOf(files) });
        run(files, {});
      },
      answerRaw(layout) {
        const files = get().files;
        if (files) run(files, { raw: layout });
      },
      downsample() {
        const { files, question } = get();
        if (files && question?.kind === "downsample") run(files, { downsample: question.halvings });
      },
      dismiss() {
        set({ question: null, error: null, files: null });
      },
      cancel() {
        job?.cancel();
        job = null;
        token = null;
        set({ job: null, question: null });
      },
      async refreshList() {
        try {
          const entries = await listLocal();
          set({ list: { status: "ready", entries, error: null } });
        } catch (err) {
          set({ list: { status: "error", entries: [], error: err instanceof Error ? err.message : String(err) } });
        }
      },
      async remove(id) {
        await removeLocal(id);
        options.volumes.close(id);
        options.onRemoved?.(id);
        await get().refreshList();
      },
    };
  });
}
