// The authoring editor's image cache: one render per content, least recently used images forgotten past the
// limits, concurrent requests sharing one render, one render at a time, a bounded wait, and askers who left.
import { defaultRenderParams, type RenderParams } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { createDraftRenders, DraftRendersBusyError, type RenderPng } from "./draft-renders.ts";

const base = defaultRenderParams({ dataset: { id: "engine" }, valueRange: [0, 255] });
const at = (isovalue: number): RenderParams => ({ ...base, isovalue });
const request = (isovalue: number) => ({ params: at(isovalue), mode: "dvr" as const, size: 256 as const });

/** A renderer that answers each call when told, recording what it was asked. */
function manualRenderer(bytes = 10) {
  const calls: number[] = [];
  const pending: (() => void)[] = [];
  let running = 0;
  let mostAtOnce = 0;
  const render: RenderPng = (params) => {
    calls.push(params.isovalue);
    running++;
    mostAtOnce = Math.max(mostAtOnce, running);
    return new Promise((resolve) =>
      pending.push(() => {
        running--;
        resolve(Buffer.alloc(bytes, params.isovalue));
      }),
    );
  };
  const flush = async () => {
    for (let i = 0; i < 20; i++) {
      await new Promise((r) => setTimeout(r, 0));
      pending.splice(0).forEach((f) => f());
    }
  };
  return { render, calls, flush, mostAtOnce: () => mostAtOnce };
}

describe("draft renders", () => {
  it("renders each content once and then answers from the cache", async () => {
    const r = manualRenderer();
    const renders = createDraftRenders({ render: r.render });
    const first = renders.get(request(0.4));
    await r.flush();
    expect((await first).rendered).toBe(true);
    const second = await renders.get(request(0.4));
    expect(second.rendered).toBe(false);
    expect(second.hash).toBe((await first).hash);
    expect(r.calls).toEqual([0.4]);
  });

  it("shares one render between concurrent requests and renders one at a time", async () => {
    const r = manualRenderer();
    const renders = createDraftRenders({ render: r.render });
    const all = [renders.get(request(0.1)), renders.get(request(0.1)), renders.get(request(0.2))];
    await r.flush();
    const got = await Promise.all(all);
    expect(got.map((g) => g.rendered)).toEqual([true, false, true]);
    expect(r.calls).toEqual([0.1, 0.2]);
    expect(r.mostAtOnce()).toBe(1);
  });

  it("forgets the least recently used image beyond the entry and byte limits", async () => {
    const r = manualRenderer(100);
    const renders = createDraftRenders({ render: r.render, maxEntries: 2, maxBytes: 250 });
    for (const v of [0.1, 0.2]) {
      const p = renders.get(request(v));
      await r.flush();
      await p;
    }
    await renders.get(request(0.1)); // 0.1 is now the most recently used
    const third = renders.get(request(0.3));
    await r.flush();
    await third;
    expect(renders.cached).toEqual({ entries: 2, bytes: 200 });
    expect((await renders.get(request(0.1))).rendered).toBe(false);
    const again = renders.get(request(0.2));
    await r.flush();
    expect((await again).rendered).toBe(true);
    expect(r.calls).toEqual([0.1, 0.2, 0.3, 0.2]);
  });

  it("refuses at once when too many renders wait, and drops a wait whose asker left", async () => {
    const r = manualRenderer();
    const renders = createDraftRenders({ render: r.render, maxWaiting: 2 });
    const gone = new AbortController();
    const a = renders.get(request(0.1));
    const b = renders.get(request(0.2), gone.signal).catch((err: unknown) => err);
    await expect(renders.get(request(0.3))).rejects.toBeInstanceOf(DraftRendersBusyError);
    gone.abort();
    // Someone else asks for the image whose first asker left: it is rendered for them.
    const c = renders.get(request(0.2));
    await r.flush();
    expect(((await b) as Error).name).toBe("AbortError");
    expect((await a).rendered).toBe(true);
    expect((await c).rendered).toBe(true);
    expect(r.calls).toEqual([0.1, 0.2]);
  });
});
