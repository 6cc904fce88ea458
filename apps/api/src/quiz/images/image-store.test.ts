import { mkdtempSync, readdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { defaultRenderParams, type RenderParams } from "@volumevisual/quiz-schema";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import type { QuizImageSpec } from "./image-spec.ts";
import { createQuizImageStore, type QuizImageRequest, type RenderPng } from "./image-store.ts";

let dir: string;
beforeEach(() => {
  dir = mkdtempSync(join(tmpdir(), "vv-image-store-"));
});
afterEach(() => rmSync(dir, { recursive: true, force: true }));

const params = (isovalue: number): RenderParams => ({
  ...defaultRenderParams({ dataset: { id: "foot" }, valueRange: [0, 255] }),
  isovalue,
});
const request = (questionId: string, isovalue: number, quizVersionId = "v1"): QuizImageRequest => {
  const spec: QuizImageSpec = { name: "reference", mode: "ir", params: params(isovalue) };
  return { quizVersionId, questionId, spec, size: 128 };
};

/** Waits until `check` holds (renders start after a read of the disk, so their moment is not fixed). */
async function until(what: string, check: () => boolean): Promise<void> {
  const end = Date.now() + 5000;
  while (!check()) {
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 5));
  }
}

/** A renderer that records what it was asked for, and renders only when the test lets it. */
function gatedRenderer() {
  const calls: number[] = [];
  const gates: (() => void)[] = [];
  const render: RenderPng = async (p) => {
    calls.push(p.isovalue);
    await new Promise<void>((go) => gates.push(go));
    return Buffer.from(`png of ${p.isovalue}`);
  };
  /** Lets the render under way finish; with `next`, waits until the next one has begun. */
  const release = async (next: boolean) => {
    await until("a render under way", () => gates.length > 0);
    const before = calls.length;
    gates.shift()!();
    if (next) await until("the next render", () => calls.length > before);
  };
  return { render, calls, release };
}

const instantRenderer = () => {
  const calls: number[] = [];
  const render: RenderPng = (p) => {
    calls.push(p.isovalue);
    if (p.isovalue === 66) return Promise.reject(new Error("the renderer fell over"));
    return Promise.resolve(Buffer.from(`png of ${p.isovalue}`));
  };
  return { render, calls };
};

describe("the quiz image store", () => {
  it("renders ahead only what is missing, then serves every image from disk without rendering", async () => {
    const r = instantRenderer();
    const store = createQuizImageStore({ dir, render: r.render });
    expect(await store.prepare([request("q1", 10), request("q2", 20)])).toEqual({ rendered: 2, present: 0, failed: 0 });
    // Once more (a restart): nothing to render; the same image asked twice in one list counts once.
    expect(await store.prepare([request("q1", 10), request("q2", 20), request("q2", 20)])).toEqual({
      rendered: 0,
      present: 2,
      failed: 0,
    });
    const got = await store.get(request("q2", 20));
    expect([got.cache, got.rendered, got.png.toString()]).toEqual(["hit", false, "png of 20"]);
    expect(r.calls).toEqual([10, 20]);
  });

  it("keeps an image once by its content: an unchanged question of a new version is not rendered again", async () => {
    const r = instantRenderer();
    const store = createQuizImageStore({ dir, render: r.render });
    await store.prepare([request("q1", 10, "v1"), request("q2", 20, "v1")]);
    // Version 2 changed q2's reference and left q1 alone.
    expect(await store.prepare([request("q1", 10, "v2"), request("q2", 25, "v2")])).toEqual({
      rendered: 1,
      present: 1,
      failed: 0,
    });
    expect(store.pathOf(request("q2", 25, "v2"))).not.toBe(store.pathOf(request("q2", 20, "v1")));
    expect(store.pathOf(request("q1", 10, "v2"))).toBe(store.pathOf(request("q1", 10, "v1")));
    expect(readdirSync(dir, { recursive: true }).filter((f) => String(f).endsWith(".png"))).toHaveLength(3);
    expect((await store.get(request("q2", 25, "v2"))).png.toString()).toBe("png of 25");
    expect(r.calls).toEqual([10, 20, 25]);
  });

  it("puts a person's request before the images rendered ahead, and shares a render already begun", async () => {
    const r = gatedRenderer();
    const store = createQuizImageStore({ dir, render: r.render });
    const ahead = store.prepare([request("q1", 1), request("q2", 2), request("q3", 3), request("q4", 4)]);
    await until("the first render", () => r.calls.length === 1);
    expect(r.calls).toEqual([1]);
    // A student opens q3 while q1 renders ahead: q3 is next, before q2 and q4.
    const student = store.get(request("q3", 3));
    // Another student asks for q1, which is rendering: they share it.
    const other = store.get(request("q1", 1));
    await new Promise((go) => setTimeout(go, 20));
    await r.release(true);
    expect(r.calls).toEqual([1, 3]);
    await r.release(true);
    expect(r.calls).toEqual([1, 3, 2]);
    const [q3, q1] = await Promise.all([student, other]);
    // Both waited (a miss); neither started a render of its own: q3's was the one queued ahead, moved forward.
    expect([q3.cache, q3.rendered, q3.png.toString()]).toEqual(["miss", false, "png of 3"]);
    expect([q1.cache, q1.rendered, q1.png.toString()]).toEqual(["miss", false, "png of 1"]);
    await r.release(true);
    await r.release(false);
    expect(await ahead).toEqual({ rendered: 4, present: 0, failed: 0 });
    expect(r.calls).toEqual([1, 3, 2, 4]);
  });

  it("counts an image that fails ahead, and renders it when someone asks", async () => {
    const r = instantRenderer();
    const warnings: string[] = [];
    const log = { warn: (_: unknown, msg: string) => warnings.push(msg), info: () => undefined };
    const store = createQuizImageStore({ dir, render: r.render, log: log as never });
    expect(await store.prepare([request("q1", 66), request("q2", 20)])).toEqual({ rendered: 1, present: 0, failed: 1 });
    expect(warnings).toEqual(["a quiz image could not be rendered ahead; the first request for it tries again"]);
    await expect(store.get(request("q1", 66))).rejects.toThrow("the renderer fell over");
    expect(r.calls).toEqual([66, 20, 66]);
  });

  it("drops what waits to be rendered ahead when closed, and finishes the render under way", async () => {
    const r = gatedRenderer();
    const store = createQuizImageStore({ dir, render: r.render });
    const ahead = store.prepare([request("q1", 1), request("q2", 2), request("q3", 3)]);
    await until("the first render", () => r.calls.length === 1);
    store.close();
    await r.release(false);
    expect(await ahead).toEqual({ rendered: 1, present: 0, failed: 0 });
    expect(r.calls).toEqual([1]);
  });
});
