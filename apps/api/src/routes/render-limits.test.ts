// The bounds of the public render route, with a render pool that renders nothing until the test lets it (so the
// counts are exact and no browser runs): requests over the pixel budget or the sampling-rate cap answer 400 and never
// reach the pool; a client with RENDER_PER_CLIENT renders in flight gets 429 with Retry-After while other clients
// are served; a client that goes away has its render cancelled and its slot back.
import type { AddressInfo } from "node:net";
import { defaultRenderParams, RENDER_MAX_PIXELS, RENDER_MAX_SAMPLING_RATE } from "@volumevisual/quiz-schema";
import { RenderError, type RenderPool } from "@volumevisual/renderer/headless";
import express from "express";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import { loadConfig } from "../config.ts";
import { createContext } from "../context.ts";
import { errorHandler } from "../http/errors.ts";
import { createLogger } from "../logger.ts";
import { waitFor } from "../testing/wait.ts";
import { RENDER_PER_CLIENT, renderRoutes } from "./render.ts";

interface Call {
  signal: AbortSignal | undefined;
  finish(): void;
}

function heldPool() {
  const calls: Call[] = [];
  const pool = {
    load: { running: 0, waiting: 0 },
    render: (_params: unknown, _source: unknown, _mode: unknown, call?: { signal?: AbortSignal }) =>
      new Promise<Buffer>((resolve, reject) => {
        calls.push({ signal: call?.signal, finish: () => resolve(Buffer.from("\x89PNG")) });
        call?.signal?.addEventListener("abort", () => reject(new RenderError("aborted", "cancelled")));
      }),
    renderImages: () => Promise.reject(new Error("not used")),
    close: () => Promise.resolve(),
  };
  return { pool: pool as unknown as RenderPool, calls };
}

let base: string;
let calls: Call[];
let close: () => Promise<void>;

beforeEach(async () => {
  const log = createLogger("silent");
  const ctx = createContext(loadConfig({ NODE_ENV: "test" }), log);
  const held = heldPool();
  calls = held.calls;
  const app = express();
  app.set("trust proxy", "loopback"); // as app.ts: X-Forwarded-For from a local proxy names the client
  app.use("/api", express.json(), renderRoutes(ctx, held.pool));
  app.use(errorHandler(log));
  const server = app.listen(0, "127.0.0.1");
  await new Promise((done) => server.once("listening", done));
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  close = async () => {
    for (const c of calls) c.finish();
    server.closeAllConnections();
    await new Promise((done) => server.close(done));
  };
});
afterEach(async () => {
  await close();
});

const nucleon = (isovalue = 100) => ({
  ...defaultRenderParams({ dataset: { id: "nucleon" }, valueRange: [0, 255] }),
  isovalue,
});

function render(body: unknown, from: string, signal?: AbortSignal) {
  return fetch(`${base}/api/render`, {
    method: "POST",
    headers: { "content-type": "application/json", "x-forwarded-for": from },
    body: JSON.stringify(body),
    ...(signal && { signal }),
  });
}

const errorOf = async (res: Response) => ((await res.json()) as { error: { code: string; message: string } }).error;

describe("the public render route's budget", () => {
  it("refuses more pixels than the budget, with a message that says how many are allowed", async () => {
    const res = await render({ params: nucleon(), width: 1024, height: 1024, mode: "dvr" }, "198.51.100.1");
    expect(res.status).toBe(400);
    expect((await errorOf(res)).message).toBe(
      `body.width: 1024 x 1024 is 1048576 pixels; a render may have at most ${RENDER_MAX_PIXELS} (512 x 512), so ask for a smaller image`,
    );
    const both = await render({ params: nucleon(), width: 512, height: 512, mode: "both" }, "198.51.100.1");
    expect((await errorOf(both)).message).toMatch(/512 x 512 x 2 panels is 524288 pixels/);
    expect(calls).toHaveLength(0);
  });

  it("refuses a sampling rate above the cap", async () => {
    const res = await render({ params: { ...nucleon(), samplingRate: 16 }, width: 64, height: 64 }, "198.51.100.1");
    expect(res.status).toBe(400);
    expect(await errorOf(res)).toEqual({
      code: "over_budget",
      message: `params.samplingRate: a server-rendered image samples at most ${RENDER_MAX_SAMPLING_RATE} per step (got 16); lower it`,
    });
    expect(calls).toHaveLength(0);
  });
});

describe("per-client limits", () => {
  it("answers 429 with Retry-After to a client with renders in flight, and serves the others", async () => {
    const a = "198.51.100.7";
    const pending = Array.from({ length: RENDER_PER_CLIENT }, (_, i) =>
      render({ params: nucleon(10 + i), width: 64, height: 64 }, a),
    );
    await waitFor("the first renders to reach the pool", () => calls.length === RENDER_PER_CLIENT, 5000, 10);
    const third = await render({ params: nucleon(50), width: 64, height: 64 }, a);
    expect(third.status).toBe(429);
    expect(third.headers.get("retry-after")).toBe("5");
    expect((await errorOf(third)).code).toBe("too_many_renders");
    // Another address is another client.
    const other = render({ params: nucleon(60), width: 64, height: 64 }, "203.0.113.9");
    await waitFor(
      "the other client's render to reach the pool",
      () => calls.length === RENDER_PER_CLIENT + 1,
      5000,
      10,
    );
    // Once one of A's renders is done, A may ask again.
    calls[0]!.finish();
    expect((await pending[0]!).status).toBe(200);
    const again = render({ params: nucleon(70), width: 64, height: 64 }, a);
    await waitFor("A's next render to reach the pool", () => calls.length === RENDER_PER_CLIENT + 2, 5000, 10);
    for (const c of calls) c.finish();
    expect((await again).status).toBe(200);
    expect((await other).status).toBe(200);
  });

  it("cancels the render of a client that goes away, and gives its slot back", async () => {
    const c = "198.51.100.20";
    const gone = new AbortController();
    const first = render({ params: nucleon(11), width: 64, height: 64 }, c, gone.signal).catch(() => "aborted");
    await waitFor("the render to reach the pool", () => calls.length === 1, 5000, 10);
    gone.abort();
    expect(await first).toBe("aborted");
    await waitFor("the server to cancel the render", () => calls[0]!.signal?.aborted === true, 5000, 10);
    // Both of its slots are free again.
    const next = [
      render({ params: nucleon(12), width: 64, height: 64 }, c),
      render({ params: nucleon(13), width: 64, height: 64 }, c),
    ];
    await waitFor("both new renders to reach the pool", () => calls.length === 3, 5000, 10);
    for (const call of calls) call.finish();
    expect((await Promise.all(next)).map((r) => r.status)).toEqual([200, 200]);
  });
});
