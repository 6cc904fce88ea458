// The public render route against a real server and Debian's Chromium, in small: anonymous visitors (each from its
// own address, as an attacker with many would) fill the public render queue with the most expensive images the
// budget allows, and a student's quiz figure is still drawn about as fast as alone; clients that give up leave the
// queue at once; a render past its time budget answers 503 and the next one works; volumes made in code are built
// off the main thread, so /healthz keeps answering while three of the largest are built at once.
import { rmSync, mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import {
  datasetRenderParams,
  defaultRenderParams,
  type AttemptView,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { loadCatalogueEntry } from "@volumevisual/renderer/headless";
import { datasetsRoot } from "@volumevisual/datasets";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { quizImageDir } from "./quiz-images.ts";

const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

/** The most expensive image the budget allows: 512 x 512 at the sampling-rate cap, of a 256^3 volume. */
async function expensive(): Promise<RenderParams> {
  return { ...datasetRenderParams(await loadCatalogueEntry(datasetsRoot, "aneurism")), samplingRate: 2 };
}
const url = (p: RenderParams, size = 512) =>
  `/api/render?params=${Buffer.from(JSON.stringify(p)).toString("base64url")}&width=${size}&height=${size}`;
/** A request from its own address (the test server trusts X-Forwarded-For from loopback, as behind a proxy). */
const from = (i: number) => ({ "x-forwarded-for": `198.51.100.${i}` });
/** The i-th variant of `p`: a view no other request asks for, so the render cache answers none of them. */
const variant = (p: RenderParams, i: number): RenderParams => ({ ...p, view: { ...p.view, scale: 1 + i / 1000 } });

async function timed<T>(work: () => Promise<T>): Promise<[T, number]> {
  const started = Date.now();
  const value = await work();
  return [value, Date.now() - started];
}

describe("quiz figures beside a burst of anonymous renders", () => {
  let server: TestServer;
  let dataDir: string;
  let student: Client;
  let figure: string;

  beforeAll(async () => {
    dataDir = mkdtempSync(join(tmpdir(), "vv-render-isolation-"));
    server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir });
    const course = await testCourse(server, "render-isolation");
    student = await course.member("Fig Student", "student");
    const attempt = (await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
    figure = `/api/attempts/${attempt.attempt.id}/questions/q21/figures/first.png?size=256`;
  });
  afterAll(async () => {
    await server?.close();
    rmSync(dataDir, { recursive: true, force: true });
  });

  const drawFigure = async () => {
    // Rendered anew each time: the figure's cached file goes first.
    rmSync(quizImageDir(server.ctx), { recursive: true, force: true });
    const [res, ms] = await timed(() => server.fetch(figure, { headers: { cookie: student.cookie! } }));
    expect(res.status).toBe(200);
    await res.arrayBuffer();
    return ms;
  };

  it("draws a student's figure about as fast as alone while anonymous renders fill the public queue", async () => {
    const p = await expensive();
    // Both browsers started and both volumes loaded, so neither measurement pays for a start.
    expect((await server.fetch(url(variant(p, 0)), { headers: from(200) })).status).toBe(200);
    await drawFigure();
    const alone = await drawFigure();

    const burst = Array.from({ length: 8 }, (_, i) =>
      server.fetch(url(variant(p, i + 1)), { headers: from(i + 1) }).then(async (r) => {
        await r.arrayBuffer();
        return r.status;
      }),
    );
    await sleep(300);
    const during = await drawFigure();
    const statuses = await Promise.all(burst);
    console.info(
      `quiz figure alone ${alone} ms, beside ${statuses.filter((s) => s === 200).length} anonymous renders ${during} ms`,
    );
    // One running and six waiting; the eighth finds the queue full.
    expect(statuses.filter((s) => s === 503)).toHaveLength(1);
    expect(during).toBeLessThan(alone * 3 + 2000);
  });

  it("takes a request out of the queue when its client goes away, so others may wait in its place", async () => {
    const p = await expensive();
    const ask = (i: number, signal?: AbortSignal) =>
      server
        .fetch(url(variant(p, i)), { headers: from(i), ...(signal && { signal }) })
        .then(async (r) => {
          await r.arrayBuffer();
          return r.status;
        })
        .catch(() => "gone");
    const running = ask(100);
    await sleep(300);
    const gone = Array.from({ length: 6 }, () => new AbortController());
    const waiting = gone.map((g, i) => ask(101 + i, g.signal));
    await sleep(300);
    // One renders and six wait: the queue is full.
    const full = await server.fetch(url(variant(p, 120)), { headers: from(120) });
    expect(full.status).toBe(503);
    expect(full.headers.get("retry-after")).toBe("5");
    // Three of the waiting clients leave; three newcomers get their places at once instead of 503.
    for (const g of gone.slice(3)) g.abort();
    await sleep(100);
    const newcomers = [0, 1, 2].map((i) => ask(130 + i));
    await sleep(100);
    for (const g of gone.slice(0, 3)) g.abort();
    expect(await Promise.all(waiting)).toEqual(Array(6).fill("gone"));
    expect(await running).toBe(200);
    expect(await Promise.all(newcomers)).toEqual([200, 200, 200]);
  });
});

describe("a render past its time budget", () => {
  let server: TestServer;

  beforeAll(async () => {
    server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), RENDER_TIMEOUT_SECONDS: "1" });
  });
  afterAll(async () => {
    await server?.close();
  });

  it("answers 503 soon after the budget, and the next render works", async () => {
    // The first render of a 256^3 volume loads and uploads it: well over a second.
    const [res, ms] = await timed(() => expensive().then((p) => server.fetch(url(p), { headers: from(1) })));
    expect(res.status).toBe(503);
    expect(((await res.json()) as { error: { code: string; message: string } }).error).toEqual({
      code: "render_timeout",
      message: "The image took longer than 1 s to render; ask for a smaller image or a lower sampling rate.",
    });
    console.info(`a render over its 1 s budget answered 503 after ${ms} ms`);
    expect(ms).toBeLessThan(8000);
    const small = { ...datasetRenderParams(await loadCatalogueEntry(datasetsRoot, "nucleon")), samplingRate: 1 };
    expect((await server.fetch(url(small, 64), { headers: from(2) })).status).toBe(200);
  });
});

describe("volumes made in code", () => {
  let server: TestServer;
  // Three of them: one student may have only RENDER_PER_CLIENT renders at once.
  const students: Client[] = [];

  beforeAll(async () => {
    server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
    const course = await testCourse(server, "render-synthetic");
    for (const name of ["Syn", "Sym", "Sys"]) students.push(await course.member(`${name} Student`, "student"));
  });
  afterAll(async () => {
    await server?.close();
  });

  it("are built off the main thread: /healthz keeps answering while three of the largest are built", async () => {
    const render = (who: Client, size: number) =>
      who.call("POST", "/api/render", {
        params: defaultRenderParams({ dataset: { id: `synthetic:marschner-lobb?size=${size}` }, valueRange: [0, 1] }),
        width: 32,
        height: 32,
      });
    // The browser started first, so what is measured is the builds.
    expect((await render(students[0]!, 8)).status).toBe(200);
    let slowest = 0;
    let building = true;
    const probe = (async () => {
      while (building) {
        const [res, ms] = await timed(() => server.fetch("/healthz"));
        expect(res.status).toBe(200);
        slowest = Math.max(slowest, ms);
        await sleep(20);
      }
    })();
    const renders = await Promise.all([254, 255, 256].map((size, i) => render(students[i]!, size)));
    building = false;
    await probe;
    expect(renders.map((r) => r.status)).toEqual([200, 200, 200]);
    console.info(`/healthz took at most ${slowest} ms while three 256^3 volumes were built`);
    // Built on the main thread it was 2.4 s on a 2-core machine; what is left is handing 64 MB to the browser.
    expect(slowest).toBeLessThan(1500);
  });
});
