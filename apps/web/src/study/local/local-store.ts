// What the "Open your own volume" panel shows: the job in progress (its steps, Cancel), the question it may ask
// (the layout of a raw file, whether to downsample), the last failure with its file name, why a declined volume
// was not opened, the memory limit in force (local-limit.ts), and My volumes. The
// study store is not touched until the volume is parsed; then `onReady` navigates to it (so a failure to read or
// parse never takes the data set on screen away) while the job goes on building its similarity map and
// representatives, still with its steps and Cancel; Cancel then stops only that, and the volume stays open.
import type { RawGuess } from "@volumevisual/volume";
import { createStore, type StoreApi } from "zustand/vanilla";
import { pickedFolder } from "../../lib/dom/picked-files.ts";
import { listLocal, removeLocal, type LocalListEntry } from "./local-db.ts";
import { describeLimit } from "./local-limit.ts";
import { formatBytes, LOCAL_VOLUME_MAX_BYTES } from "./local-process.ts";
import {
  processLocalFiles,
  LocalVolumeError,
  type LocalOutcome,
  type LocalSession,
  type WorkerFactory,
} from "./local-client.ts";
import type { LocalVolumes } from "./local-deps.ts";
import { LOCAL_STEPS, type LocalStep } from "./local-protocol.ts";
import type { RawLayout } from "./open-files.ts";

export type StepState = { status: "waiting" | "running" | "done"; fraction: number; detail: string | null };

/** What the panel says of a job that failed: the file, the importer's typed code where there is one, and why. */
function failure(label: string | null, err: unknown): NonNullable<LocalPanelState["error"]> {
  return {
    file: label ?? "the file",
    code: err instanceof LocalVolumeError ? err.code : null,
    message: err instanceof Error ? err.message : String(err),
  };
}

export interface LocalPanelState {
  /** The files of the job (kept for the raw form and the downsample offer, which rerun it). */
  files: File[] | null;
  /** What the user dropped, for messages: "head.nrrd", "series (24 files)". */
  label: string | null;
  /** `opened`: the volume is on screen and the rest of its pipeline is still running. */
  job: { steps: Record<LocalStep, StepState>; opened: boolean } | null;
  question:
    | { kind: "raw"; name: string; bytes: number; guesses: RawGuess[] }
    | { kind: "downsample"; name: string; dims: readonly number[]; voxelType: string; bytes: number; halvings: number }
    | null;
  error: { file: string; code: string | null; message: string } | null;
  /** Why nothing was opened when the user declined the downsample offer; what a Cancel after opening left out. */
  notice: string | null;
  /** The voxel bytes above which downsampling is offered. */
  maxBytes: number;
  list: { status: "loading" | "ready" | "error"; entries: LocalListEntry[]; error: string | null };

  open: (files: File[]) => void;
  answerRaw: (layout: RawLayout) => void;
  downsample: () => void;
  /** Declines the downsample offer: nothing is opened, and `notice` says why. */
  decline: () => void;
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
  return `${pickedFolder(files) ?? files[0]!.name} (${files.length} files)`;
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

/** Said after Cancel once the volume was open: what is missing and how to get it. */
export const BUILD_STOPPED_NOTICE =
  "Stopped: the volume stays open without its similarity map and representative isosurfaces, and is not kept in My volumes. Open the file again to build them.";

export function createLocalPanelStore(options: LocalPanelOptions): LocalPanelStore {
  const maxBytes = options.maxBytes ?? LOCAL_VOLUME_MAX_BYTES;
  let job: { cancel(): void; opened: boolean } | null = null;
  /** Jobs started: a volume opens only if no later job has started before it could. */
  let runs = 0;
  /** The job whose answers count: a token set before the job starts, so even its first answer is recognized. */
  let token: object | null = null;
  return createStore<LocalPanelState>()((set, get) => {
    const run = (files: File[], extra: { raw?: RawLayout; downsample?: number }) => {
      job?.cancel();
      const mine = {};
      token = mine;
      const run = ++runs;
      const steps = freshSteps();
      set({ job: { steps, opened: false }, question: null, error: null, notice: null });
      let similarityMarked = false;
      const onProgress = (p: { step: LocalStep; fraction: number; detail?: string }) => {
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
        set({ job: { ...current, steps: next } });
      };
      const own = processLocalFiles(files, { ...extra, maxBytes }, onProgress, options.createWorker);
      let session: LocalSession | null = null;
      const handle = { opened: false, cancel: () => (session ? session.cancelBuild() : own.cancel()) };
      job = handle;
      /** Ends this job; false when another one has replaced it (then its answers are dropped). */
      const ended = () => {
        if (token !== mine) return false;
        job = null;
        token = null;
        return true;
      };
      const opened = (s: LocalSession) => {
        session = s;
        handle.opened = true;
        // Parsed: the volume opens now, in a task of its own after this mark, while the build goes on.
        mark("vv:local:opened");
        const current = get().job;
        if (current) set({ job: { ...current, opened: true } });
        const stop = s.watch(onProgress);
        setTimeout(() => {
          // Cancel or a failure of the build in between still shows the volume; a newer job does not.
          if (runs !== run) return s.dispose();
          options.volumes.adopt(s);
          options.onReady(s.id);
        }, 0);
        s.built.then(
          () => {
            stop();
            if (!ended()) return;
            mark("vv:local:processed");
            set({ job: null, files: null });
            void get().refreshList();
          },
          (err: unknown) => {
            stop();
            if (!ended()) return;
            if (err instanceof DOMException && err.name === "AbortError")
              set({ job: null, files: null, notice: BUILD_STOPPED_NOTICE });
            else
              set({
                job: null,
                error: failure(get().label, err),
              });
          },
        );
      };
      own.promise.then(
        (outcome: LocalOutcome) => {
          if (token !== mine) {
            if (outcome.kind === "opened") outcome.session.dispose();
            return;
          }
          if (outcome.kind === "opened") return opened(outcome.session);
          job = null;
          token = null;
          if (outcome.kind === "needs-raw")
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
            error: failure(get().label, err),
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
      notice: null,
      maxBytes,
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
      decline() {
        const { question } = get();
        if (question?.kind !== "downsample") return;
        set({
          question: null,
          files: null,
          notice:
            `${question.name} was not opened: its ${question.dims.join("×")} ${question.voxelType} voxels take ` +
            `${formatBytes(question.bytes)}, more than this browser can safely hold (up to ` +
            `${describeLimit(maxBytes)}). The data set on screen stays. To open it, pick it again and choose ` +
            `"Downsample and open".`,
        });
      },
      dismiss() {
        set({ question: null, error: null, notice: null, files: null });
      },
      cancel() {
        const wasOpen = job?.opened ?? false;
        job?.cancel();
        job = null;
        token = null;
        set({ job: null, question: null, ...(wasOpen ? { notice: BUILD_STOPPED_NOTICE, files: null } : {}) });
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
