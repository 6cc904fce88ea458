import { describe, expect, it } from "vitest";
import { syntheticFromId } from "../synthetic/volumes.ts";
import { syntheticVolumeOffThread } from "./synthetic-volumes.ts";

describe("synthetic volumes for headless renders", () => {
  it("builds the same volume as in place, off the main thread, and keeps it for the next render", async () => {
    const id = "synthetic:marschner-lobb?size=160";
    let longestGap = 0;
    let last = performance.now();
    const ticker = setInterval(() => {
      const now = performance.now();
      longestGap = Math.max(longestGap, now - last);
      last = now;
    }, 10);
    const started = performance.now();
    const volume = await syntheticVolumeOffThread(id)!;
    const ms = performance.now() - started;
    clearInterval(ticker);
    // The main thread went on ticking while 4 million samples were computed elsewhere.
    expect(longestGap).toBeLessThan(Math.max(150, ms / 4));
    const inPlace = syntheticFromId(id)!;
    expect(volume.dims).toEqual(inPlace.dims);
    expect(volume.range).toEqual(inPlace.range);
    expect(Buffer.from(volume.data.buffer).equals(Buffer.from(inPlace.data.buffer))).toBe(true);
    expect(syntheticVolumeOffThread(id)).toBe(syntheticVolumeOffThread(id));
    expect(syntheticVolumeOffThread("nucleon")).toBeNull();
  });
});
