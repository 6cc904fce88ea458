// The dataset slice: the catalogue, the data set on screen, its volume, histogram, similarity map and isosurface,
// and how far each has loaded. Opening a data set drops everything of the previous one at once (the panels go
// blank, never stale) and ignores any late answer for it. The isosurface follows the isovalue:
// the prebuilt representative mesh when there is one (its neighbours fetched next), else marching cubes in a worker
// on the loaded volume.
import type {
  DatasetRepresentative,
  DatasetSimilarity,
  DatasetStats,
  DatasetVariableView,
  DatasetView,
  RenderParams,
} from "@volumevisual/quiz-schema";
import type { IsoMesh } from "@volumevisual/renderer";
import type { Volume } from "@volumevisual/volume";
import type { StateCreator, StoreApi } from "zustand/vanilla";
import { variableOf } from "../data/catalogue.ts";
import type { DatasetDeps } from "../data/dataset-deps.ts";
import { isLocalId } from "../local/local-process.ts";
import { MeshCache } from "../data/mesh-cache.ts";
import { loadRepresentativeMesh, type MeshLevel } from "../data/mesh-levels.ts";
import { prefetchNeighbours } from "../data/mesh-prefetch.ts";
import type { ViewState } from "../state/url-state.ts";
import { idleLoad, type LoadState } from "./load-state.ts";
import type { StudyState } from "./study-store.ts";

export interface CatalogueState {
  status: "idle" | "loading" | "ready" | "error";
  datasets: DatasetView[];
  error: string | null;
}

export interface DatasetRef {
  id: string;
  /** A variable id; the data set's default when absent or unknown. */
  variable?: string | null;
}

export interface DatasetSlice {
  catalogue: CatalogueState;
  /** The data set and variable on screen or being loaded. */
  dataset: DatasetView | null;
  variable: DatasetVariableView | null;
  volume: Volume | null;
  stats: DatasetStats | null;
  similarity: DatasetSimilarity | null;
  /** The isosurface for `load.mesh.isovalue`; null while none belongs to the current data set. */
  mesh: IsoMesh | null;
  load: LoadState;

  loadCatalogue: () => Promise<void>;
  /**
   * Opens a data set: `initial` turns its defaults into the state to show (a link's view state, or a quiz
   * question's initial params). Resolves when the params are in; the rest keeps loading.
   */
  openDataset: (
    ref: DatasetRef,
    initial?: (defaults: RenderParams) => ViewState & { problems?: string[] },
  ) => Promise<void>;
  /** Something outside the slice failed for the current data set (the viewer refused the volume). */
  reportVolumeError: (message: string) => void;
}

const message = (err: unknown) => (err instanceof Error ? err.message : String(err));
const isAbort = (err: unknown) => err instanceof DOMException && err.name === "AbortError";

export function createDatasetSlice(deps: DatasetDeps): StateCreator<StudyState, [], [], DatasetSlice> {
  return (set, get, api: StoreApi<StudyState>) => {
    let controller: AbortController | null = null;
    let catalogueLoad: Promise<void> | null = null;
    let meshRequest = 0;
    const meshes = new MeshCache();

    /** Sets load fields if `generation` is still the current one; false when it is not (drop the result). */
    const current = (generation: number) => get().load.generation === generation;
    const patchLoad = (generation: number, patch: (l: LoadState) => Partial<LoadState>) => {
      if (!current(generation)) return false;
      set({ load: { ...get().load, ...patch(get().load) } });
      return true;
    };

    const representatives = (): DatasetRepresentative[] => {
      const b = get().variable?.build;
      return b && b.state === "built" ? b.representatives : [];
    };

    async function ensureMesh(): Promise<void> {
      const { dataset, variable, volume, params, load } = get();
      if (!dataset || !variable || !params || load.params !== "ready") return;
      const isovalue = params.isovalue;
      if (load.mesh.isovalue === isovalue && (load.mesh.status === "ready" || load.mesh.status === "loading")) return;
      const generation = load.generation;
      const request = ++meshRequest;
      const key = MeshCache.key(dataset.id, variable.id, isovalue);
      const wanted = () => current(generation) && request === meshRequest;
      const show = (mesh: IsoMesh, source: "prebuilt" | "worker", level: MeshLevel) => {
        if (!wanted()) return false;
        // A coarse level stays "loading": the full mesh is on its way, and the page is settled only with it.
        const status = level === "full" ? "ready" : "loading";
        set({ mesh, load: { ...get().load, mesh: { status, isovalue, source, level, progress: null, error: null } } });
        return true;
      };
      const cached = meshes.get(key);
      if (cached) {
        show(cached.mesh, cached.source, "full");
        return;
      }
      const rep = representatives().find((r) => r.isovalue === isovalue);
      // Every representative has its prebuilt mesh (compressed, decoded in a worker: data/mesh-worker.ts).
      const prebuilt = rep ?? null;
      if (!prebuilt && !volume) {
        // Marching cubes needs the volume; ensureMesh runs again when it arrives.
        patchLoad(generation, () => ({
          mesh: { status: "loading", isovalue: null, source: "worker", level: null, progress: null, error: null },
        }));
        return;
      }
      const source = prebuilt ? "prebuilt" : "worker";
      patchLoad(generation, () => ({
        mesh: { status: "loading", isovalue, source, level: null, progress: null, error: null },
      }));
      try {
        const signal = controller?.signal;
        if (prebuilt) {
          // Coarse first when the mesh is large (data/mesh-levels.ts), then the full one in its place.
          await loadRepresentativeMesh(
            deps,
            meshes,
            prebuilt,
            key,
            (mesh, level) => show(mesh, "prebuilt", level),
            (progress) => {
              if (request === meshRequest) patchLoad(generation, (l) => ({ mesh: { ...l.mesh, progress } }));
            },
            signal,
          );
        } else {
          const mesh = await deps.extractMesh(volume!, isovalue);
          if (wanted()) meshes.set(key, { mesh, source: "worker" });
          show(mesh, "worker", "full");
        }
        // Neighbours only once this mesh is in, so they never compete with it.
        if (prebuilt && current(generation) && signal)
          void prefetchNeighbours(
            deps,
            meshes,
            representatives(),
            prebuilt,
            (r) => MeshCache.key(dataset.id, variable.id, r.isovalue),
            signal,
          );
      } catch (err) {
        if (isAbort(err) || request !== meshRequest) return;
        patchLoad(generation, (l) => ({ mesh: { ...l.mesh, status: "error", error: message(err) } }));
      }
    }

    // The isosurface follows the isovalue (the slider, Reset All, undo), whoever changed it.
    api.subscribe((s, prev) => {
      if (s.params && s.params.isovalue !== prev.params?.isovalue && s.load.params === "ready") void ensureMesh();
    });

    async function loadDerived(
      generation: number,
      dataset: DatasetView,
      variable: DatasetVariableView,
      signal: AbortSignal,
    ) {
      const building = variable.build.state !== "built";
      patchLoad(generation, () => ({
        derived: { status: building ? "building" : "loading", stage: null, fraction: null, message: null },
      }));
      const onWait = (w: { stage: string | null; fraction: number; message: string }) =>
        patchLoad(generation, () => ({
          derived: { status: "building", stage: w.stage, fraction: w.fraction, message: w.message },
        }));
      // The long-poll answers only when done (or after 25 s): the data set's own view says how far it is meanwhile.
      let polling = building;
      const poll = async () => {
        while (polling && current(generation)) {
          await new Promise((r) => setTimeout(r, 1500));
          if (!polling || !current(generation)) return;
          try {
            const view = await deps.fetchDataset(dataset.id, signal);
            const b = variableOf(view, variable.id)?.build;
            if (polling && b && b.state !== "built")
              patchLoad(generation, (l) => ({
                derived: {
                  ...l.derived,
                  status: "building",
                  stage: b.stage ?? null,
                  fraction: b.fraction ?? null,
                },
              }));
          } catch {
            // Progress is a courtesy; the requests themselves report real failures.
          }
        }
      };
      void poll();
      try {
        const [stats, similarity] = await Promise.all([
          deps.fetchStats(variable, onWait, signal),
          deps.fetchSimilarity(variable, onWait, signal),
        ]);
        polling = false;
        if (!current(generation)) return;
        set({ stats, similarity });
        if (building) {
          // The representatives (and their meshes) are in the data set's view once built.
          const view = await deps.fetchDataset(dataset.id, signal);
          if (!current(generation)) return;
          const v = variableOf(view, variable.id);
          set({
            dataset: view,
            variable: v ?? variable,
            catalogue: {
              ...get().catalogue,
              datasets: get().catalogue.datasets.map((d) => (d.id === view.id ? view : d)),
            },
          });
          // A volume opened in this browser learns its default isovalue (its most representative one) only now:
          // an isovalue nobody has moved from the placeholder default goes there (study/local/local-process.ts).
          const { params, defaults } = get();
          const next = v?.defaults.isovalue;
          if (isLocalId(dataset.id) && params && defaults && next !== undefined)
            if (params.isovalue === defaults.isovalue && defaults.isovalue !== next)
              set({ defaults: { ...defaults, isovalue: next }, params: { ...params, isovalue: next } });
        }
        patchLoad(generation, () => ({ derived: { status: "ready", stage: null, fraction: 1, message: null } }));
        void ensureMesh();
      } catch (err) {
        polling = false;
        if (isAbort(err)) return;
        patchLoad(generation, () => ({
          derived: { status: "error", stage: null, fraction: null, message: message(err) },
        }));
        void ensureMesh();
      }
    }

    return {
      catalogue: { status: "idle", datasets: [], error: null },
      dataset: null,
      variable: null,
      volume: null,
      stats: null,
      similarity: null,
      mesh: null,
      load: idleLoad(),

      loadCatalogue() {
        const c = get().catalogue;
        if (c.status === "ready") return Promise.resolve();
        if (catalogueLoad && c.status === "loading") return catalogueLoad;
        set({ catalogue: { ...c, status: "loading", error: null } });
        catalogueLoad = deps.fetchCatalogue().then(
          (catalogue) => set({ catalogue: { status: "ready", datasets: catalogue.datasets, error: null } }),
          (err: unknown) => set({ catalogue: { status: "error", datasets: [], error: message(err) } }),
        );
        return catalogueLoad;
      },

      async openDataset(ref, initial = (defaults) => ({ params: defaults, viewMode: "side-by-side" })) {
        controller?.abort();
        const ownController = new AbortController();
        controller = ownController;
        const signal = ownController.signal;
        const generation = get().load.generation + 1;
        meshRequest++;
        // Everything of the previous data set goes at once: the panels are blank until the new one is in.
        set({
          dataset: null,
          variable: null,
          volume: null,
          stats: null,
          similarity: null,
          mesh: null,
          params: null,
          defaults: null,
          tfHistory: null,
          tfSelection: null,
          load: { ...idleLoad(generation), datasetId: ref.id, variableId: ref.variable ?? null, params: "loading" },
        });
        await get().loadCatalogue();
        if (!current(generation)) return;
        const { catalogue } = get();
        if (catalogue.status !== "ready") {
          patchLoad(generation, () => ({
            error: `The data sets could not be listed: ${catalogue.error ?? "unknown error"}`,
          }));
          return;
        }
        let dataset = catalogue.datasets.find((d) => d.id === ref.id);
        if (!dataset && isLocalId(ref.id)) {
          // A volume opened in this browser (study/local/) is in no server catalogue: the deps answer it.
          try {
            dataset = await deps.fetchDataset(ref.id, signal);
          } catch (err) {
            if (isAbort(err)) return;
            patchLoad(generation, () => ({ error: message(err), params: "error" }));
            return;
          }
          if (!current(generation)) return;
        }
        if (!dataset) {
          patchLoad(generation, () => ({ error: `There is no data set "${ref.id}".`, params: "error" }));
          return;
        }
        const notices: string[] = [];
        let variable = variableOf(dataset, ref.variable);
        if (!variable) {
          notices.push(
            `${dataset.title} has no variable "${ref.variable ?? ""}"; showing ${variableOf(dataset)!.name}.`,
          );
          variable = variableOf(dataset)!;
        }
        set({ dataset, variable });
        patchLoad(generation, () => ({ variableId: variable.id, notices }));

        void loadDerived(generation, dataset, variable, signal);
        const volumeLoad = (async () => {
          patchLoad(generation, () => ({ volume: { status: "loading", progress: null, error: null } }));
          try {
            const volume = await deps.fetchVolume(
              variable,
              (progress) => patchLoad(generation, (l) => ({ volume: { ...l.volume, progress } })),
              signal,
            );
            if (!current(generation)) return;
            set({ volume });
            patchLoad(generation, (l) => ({ volume: { ...l.volume, status: "ready", error: null } }));
            void ensureMesh();
          } catch (err) {
            if (isAbort(err)) return;
            patchLoad(generation, (l) => ({ volume: { ...l.volume, status: "error", error: message(err) } }));
          }
        })();

        try {
          const defaults = await deps.fetchRenderParams(variable, signal);
          if (!current(generation)) return;
          const shown = initial(defaults);
          get().startParams(defaults, { params: shown.params, viewMode: shown.viewMode });
          const problems = shown.problems ?? [];
          patchLoad(generation, (l) => ({
            params: "ready",
            notices: problems.length
              ? [...l.notices, `Parts of this link could not be read (${problems.join(", ")}); they show the defaults.`]
              : l.notices,
          }));
          void ensureMesh();
        } catch (err) {
          if (isAbort(err)) return;
          patchLoad(generation, () => ({
            params: "error",
            error: `The defaults could not be loaded: ${message(err)}`,
          }));
        }
        void volumeLoad;
      },

      reportVolumeError(text) {
        set({ load: { ...get().load, volume: { ...get().load.volume, status: "error", error: text } } });
      },
    };
  };
}
