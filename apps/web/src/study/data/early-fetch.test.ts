import { afterEach, describe, expect, it, vi } from "vitest";
import {
  dropEarlyStudyFetch,
  startEarlyStudyFetch,
  studyTarget,
  takeEarlyCatalogue,
  takeEarlyVolume,
  volumeOf,
} from "./early-fetch.ts";
import type { ByteProgress } from "./http.ts";

const VOLUME = "/api/datasets/engine/variables/value/volume";
const catalogue = {
  datasets: [
    {
      id: "engine",
      defaultVariable: "value",
      variables: [{ id: "value", fileBytes: 6, urls: { volume: VOLUME } }],
    },
    {
      id: "mri",
      defaultVariable: "t1",
      variables: [
        { id: "t1", fileBytes: 10, urls: { volume: "/api/datasets/mri/variables/t1/volume" } },
        { id: "t2", fileBytes: 20, urls: { volume: "/api/datasets/mri/variables/t2/volume" } },
      ],
    },
  ],
};

/** A fetch that answers the catalogue and the engine's volume, and records every URL asked for. */
function stubServer() {
  const asked: string[] = [];
  vi.stubGlobal("fetch", (url: string, init?: RequestInit) => {
    asked.push(url);
    if (init?.signal?.aborted) return Promise.reject(new DOMException("aborted", "AbortError"));
    if (url === "/api/datasets") return Promise.resolve(Response.json(catalogue));
    if (url === VOLUME) return Promise.resolve(new Response(new Uint8Array([1, 2, 3, 4, 5, 6])));
    return Promise.resolve(new Response("{}", { status: 404 }));
  });
  return asked;
}

afterEach(() => {
  dropEarlyStudyFetch();
  vi.unstubAllGlobals();
});

describe("studyTarget", () => {
  it("reads the data set and variable of a /study/<id> address, and nothing else", () => {
    expect(studyTarget("/study/engine", "")).toEqual({ id: "engine", variable: null });
    expect(studyTarget("/study/mri/", "?var=t2&iso=3")).toEqual({ id: "mri", variable: "t2" });
    expect(studyTarget("/study/course-a%20b", "")).toEqual({ id: "course-a b", variable: null });
    expect(studyTarget("/study", "")).toBeNull();
    expect(studyTarget("/quiz/engine", "")).toBeNull();
    expect(studyTarget("/study/engine/more", "")).toBeNull();
    // A browser's own volume is on no server.
    expect(studyTarget("/study/local:abc", "")).toBeNull();
  });
});

describe("volumeOf", () => {
  it("names the variable's volume, the default one for an unknown variable", () => {
    expect(volumeOf(catalogue, "mri", "t2")).toEqual({ url: "/api/datasets/mri/variables/t2/volume", bytes: 20 });
    expect(volumeOf(catalogue, "mri", null)).toEqual({ url: "/api/datasets/mri/variables/t1/volume", bytes: 10 });
    expect(volumeOf(catalogue, "mri", "nope")).toEqual({ url: "/api/datasets/mri/variables/t1/volume", bytes: 10 });
    expect(volumeOf(catalogue, "other", null)).toBeNull();
    expect(volumeOf({ error: "x" }, "mri", null)).toBeNull();
    expect(volumeOf(null, "mri", null)).toBeNull();
  });

  it("fetches nothing outside this origin's API, whatever the reply says", () => {
    const listing = (url: string) => ({
      datasets: [{ id: "x", defaultVariable: "v", variables: [{ id: "v", urls: { volume: url } }] }],
    });
    expect(volumeOf(listing("https://elsewhere.example/v"), "x", null)).toBeNull();
    expect(volumeOf(listing("//elsewhere.example/api/v"), "x", null)).toBeNull();
    expect(volumeOf(listing("/assets/v"), "x", null)).toBeNull();
    expect(volumeOf(listing("/api/v"), "x", null)).toEqual({ url: "/api/v", bytes: undefined });
  });
});

describe("the early fetch", () => {
  it("asks once for the catalogue and the volume, and hands each over once", async () => {
    const asked = stubServer();
    startEarlyStudyFetch("/study/engine", "");
    const res = takeEarlyCatalogue();
    expect(res).not.toBeNull();
    expect(await (await res!).json()).toEqual(catalogue);
    expect(takeEarlyCatalogue()).toBeNull();

    const seen: ByteProgress[] = [];
    const bytes = await takeEarlyVolume(VOLUME, (p) => seen.push(p));
    expect(Array.from(bytes!)).toEqual([1, 2, 3, 4, 5, 6]);
    expect(seen.at(-1)).toEqual({ received: 6, total: 6 });
    expect(await takeEarlyVolume(VOLUME, () => undefined)).toBeNull();
    expect(asked).toEqual(["/api/datasets", VOLUME]);
  });

  it("hands over no volume for another URL than the one it fetched", async () => {
    stubServer();
    startEarlyStudyFetch("/study/engine", "");
    expect(await takeEarlyVolume("/api/datasets/mri/variables/t1/volume", () => undefined)).toBeNull();
    // The right taker still gets it.
    expect(await takeEarlyVolume(VOLUME, () => undefined)).not.toBeNull();
  });

  it("starts nothing away from /study/<id>", async () => {
    const asked = stubServer();
    startEarlyStudyFetch("/quiz/3", "");
    startEarlyStudyFetch("/study/local:abc", "");
    expect(takeEarlyCatalogue()).toBeNull();
    expect(await takeEarlyVolume(VOLUME, () => undefined)).toBeNull();
    expect(asked).toEqual([]);
  });

  it("cancels the volume when the taker's request is aborted", async () => {
    stubServer();
    startEarlyStudyFetch("/study/engine", "");
    const abort = new AbortController();
    abort.abort();
    expect(await takeEarlyVolume(VOLUME, () => undefined, abort.signal)).toBeNull();
  });

  it("passes a refused catalogue on to its taker and fetches no volume", async () => {
    const asked: string[] = [];
    vi.stubGlobal("fetch", (url: string) => {
      asked.push(url);
      return Promise.resolve(Response.json({ error: { code: "unavailable", message: "down" } }, { status: 503 }));
    });
    startEarlyStudyFetch("/study/engine", "");
    expect((await takeEarlyCatalogue()!).status).toBe(503);
    expect(await takeEarlyVolume(VOLUME, () => undefined)).toBeNull();
    expect(asked).toEqual(["/api/datasets"]);
  });
});
