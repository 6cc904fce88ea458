// The requests the first DVR frame waits for, started from the app's entry (study/early-start.ts, called by
// main.tsx) when the page opens on /study/<id>: the catalogue, and as soon as it is in, that data set's volume.
// Without this they start only after the study page's code (three.js and all) has loaded and rendered, a second or
// more later on a slow machine. The study's deps (data/dataset-deps.ts) take these answers instead of asking again.
// Nothing here is trusted: the taker still parses the catalogue with DatasetCatalogueSchema, and a volume is only
// handed over for the exact URL the parsed catalogue names (and only a same-origin /api/ path is fetched at all).
import { matchPath } from "../../router/routes.ts";
import { fetchBytes, type ByteProgress } from "./http.ts";

/** An early answer nobody took within this long is dropped: a later open asks again rather than use old data. */
const EARLY_TTL_MS = 60_000;

interface EarlyVolume {
  url: string;
  bytes: Promise<Uint8Array>;
  progress: ByteProgress;
  listeners: Set<(p: ByteProgress) => void>;
  abort: AbortController;
}

let catalogue: { response: Promise<Response>; at: number } | null = null;
/** Settles once the early catalogue is read: the volume started from it, or null when none was. */
let volume: Promise<EarlyVolume | null> | null = null;

/** The dataset id and `var=` of a /study/<id> address; null elsewhere and for a browser's own volumes. */
export function studyTarget(pathname: string, search: string): { id: string; variable: string | null } | null {
  // The router's own matching, so the early requests start exactly where the study page will open.
  const id = matchPath("/study/:datasetId", pathname)?.["datasetId"];
  if (id === undefined) return null;
  // A volume opened in this browser (study/local/) is on no server.
  if (id.startsWith("local:")) return null;
  return { id, variable: new URLSearchParams(search).get("var") };
}

/** The volume URL and size the (still unvalidated) catalogue lists for this data set's variable, if any. */
export function volumeOf(
  json: unknown,
  id: string,
  variable: string | null,
): { url: string; bytes: number | undefined } | null {
  type V = { id?: unknown; fileBytes?: unknown; urls?: { volume?: unknown } };
  type D = { id?: unknown; defaultVariable?: unknown; variables?: V[] };
  const datasets = (json as { datasets?: D[] } | null)?.datasets;
  const d = Array.isArray(datasets) ? datasets.find((x) => x?.id === id) : undefined;
  if (!d || !Array.isArray(d.variables)) return null;
  // An unknown variable falls back to the default, as the dataset slice does.
  const v =
    d.variables.find((x) => x?.id === (variable ?? d.defaultVariable)) ??
    d.variables.find((x) => x?.id === d.defaultVariable);
  const url = v?.urls?.volume;
  if (typeof url !== "string" || !url.startsWith("/api/") || url.startsWith("//")) return null;
  return { url, bytes: typeof v?.fileBytes === "number" ? v.fileBytes : undefined };
}

/** Starts the catalogue (and then the volume) for this address; does nothing elsewhere. */
export function startEarlyStudyFetch(pathname: string, search: string): void {
  const target = studyTarget(pathname, search);
  if (!target || typeof fetch !== "function") return;
  const response = fetch("/api/datasets", { credentials: "same-origin" });
  catalogue = { response, at: Date.now() };
  volume = response
    .then(async (res) => {
      if (!res.ok) return null;
      const found = volumeOf(await res.clone().json(), target.id, target.variable);
      if (!found) return null;
      const abort = new AbortController();
      const early: EarlyVolume = {
        url: found.url,
        progress: { received: 0, total: found.bytes ?? null },
        listeners: new Set(),
        abort,
        bytes: fetchBytes(found.url, {
          signal: abort.signal,
          ...(found.bytes !== undefined ? { expected: found.bytes } : {}),
          onProgress: (p) => {
            early.progress = p;
            for (const l of early.listeners) l(p);
          },
        }),
      };
      // Whoever takes it sees a failure; untaken, it is nobody's.
      early.bytes.catch(() => undefined);
      return early;
    })
    .catch(() => null);
  setTimeout(() => {
    if (catalogue?.response === response) dropEarlyStudyFetch();
  }, EARLY_TTL_MS);
}

/** The early catalogue reply, once (the taker reads and parses it); null when none is waiting. */
export function takeEarlyCatalogue(): Promise<Response> | null {
  const c = catalogue;
  catalogue = null;
  return c && Date.now() - c.at < EARLY_TTL_MS ? c.response : null;
}

/**
 * The early volume's bytes when it was started for exactly `url`, once, reporting its progress so far and from now
 * on (rejects as that fetch failed); null when there is none for this URL (the caller fetches it itself). An abort
 * of `signal` cancels it.
 */
export async function takeEarlyVolume(
  url: string,
  onProgress: (p: ByteProgress) => void,
  signal?: AbortSignal,
): Promise<Uint8Array | null> {
  const pending = volume;
  if (!pending) return null;
  const early = await pending;
  if (!early || early.url !== url || volume !== pending) return null;
  volume = null;
  if (signal?.aborted) {
    early.abort.abort();
    return null;
  }
  signal?.addEventListener("abort", () => early.abort.abort(), { once: true });
  early.listeners.add(onProgress);
  onProgress(early.progress);
  return early.bytes;
}

/** Forgets anything started early (and cancels its volume); for tests and for answers nobody took in time. */
export function dropEarlyStudyFetch(): void {
  const pending = volume;
  catalogue = null;
  volume = null;
  void pending?.then((early) => early?.abort.abort());
}
