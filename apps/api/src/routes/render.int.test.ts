// The server-rendered image endpoint (routes/render.ts) against a real server, a real session and Debian's
// Chromium: PNGs for POST and GET, validation, unknown data sets, caching by ETag, anonymous renders of catalogue
// data sets, and the bounded queue with its cancellation.
import { defaultRenderParams, type RenderParams } from "@volumevisual/quiz-schema";
import { createRenderPool } from "@volumevisual/renderer/headless";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { devSignIn, type Client } from "../testing/clients.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

const params: RenderParams = {
  ...defaultRenderParams({ dataset: { id: "synthetic:sphere?size=24" }, valueRange: [0, 255] }),
  background: "#000000",
};

function pngSize(bytes: Uint8Array): [number, number] {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  expect(String.fromCharCode(...bytes.subarray(1, 4))).toBe("PNG");
  return [view.getUint32(16), view.getUint32(20)];
}

describe("/api/render", () => {
  let server: TestServer;
  let student: Client;

  beforeAll(async () => {
    server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DEV_SIGNIN: "on" });
    student = await devSignIn(server, "Render Student", "student");
  });
  afterAll(async () => {
    await server.close();
  });

  const post = (body: unknown, headers: Record<string, string> = {}) =>
    server.fetch("/api/render", {
      method: "POST",
      headers: { "content-type": "application/json", cookie: student.cookie!, ...headers },
      body: JSON.stringify(body),
    });

  it("renders a PNG of the requested size and mode", async () => {
    const res = await post({ params, mode: "both", width: 64, height: 48 });
    expect(res.status).toBe(200);
    expect(res.headers.get("content-type")).toBe("image/png");
    expect(pngSize(new Uint8Array(await res.arrayBuffer()))).toEqual([128, 48]);
  });

  it("answers GET with base64url parameters, and 304 for a known ETag", async () => {
    const q = Buffer.from(JSON.stringify(params)).toString("base64url");
    const url = `/api/render?params=${q}&width=40&height=40`;
    const first = await server.fetch(url, { headers: { cookie: student.cookie! } });
    expect(first.status).toBe(200);
    expect(pngSize(new Uint8Array(await first.arrayBuffer()))).toEqual([40, 40]);
    const etag = first.headers.get("etag")!;
    expect(etag).toMatch(/^".+"$/);
    const again = await server.fetch(url, { headers: { cookie: student.cookie!, "if-none-match": etag } });
    expect(again.status).toBe(304);
  });

  it("says which field is wrong, and refuses unknown data sets and strangers", async () => {
    const bad = await post({ params: { ...params, samplingRate: 99 } });
    expect(bad.status).toBe(400);
    const error = ((await bad.json()) as { error: { code: string; message: string } }).error;
    expect(error.code).toBe("invalid_params");
    expect(error.message).toMatch(/samplingRate/);
    const big = await post({ params, width: 5000 });
    expect(big.status).toBe(400);
    expect(((await big.json()) as { error: { message: string } }).error.message).toMatch(/^body\.width/);
    const missing = await post({ params: { ...params, dataset: { id: "no-such-volume" } } });
    expect(missing.status).toBe(404);
    const garbled = await server.fetch("/api/render?params=%%%", { headers: { cookie: student.cookie! } });
    expect(garbled.status).toBe(400);
    const anonymous = await server.fetch("/api/render", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify({ params }),
    });
    expect(anonymous.status).toBe(401);
  });

  it("renders catalogue data sets for visitors who have not signed in (the study component's no-WebGL2 view)", async () => {
    const nucleon: RenderParams = {
      ...defaultRenderParams({ dataset: { id: "nucleon" }, valueRange: [0, 255] }),
      isovalue: 124.51171875,
    };
    const q = Buffer.from(JSON.stringify(nucleon)).toString("base64url");
    for (const mode of ["dvr", "superimposed"]) {
      const res = await server.fetch(`/api/render?params=${q}&mode=${mode}&width=48&height=32`);
      expect(res.status).toBe(200);
      expect(pngSize(new Uint8Array(await res.arrayBuffer()))).toEqual([48, 32]);
    }
    const unknown = await server.fetch(
      `/api/render?params=${Buffer.from(JSON.stringify({ ...nucleon, dataset: { id: "no-such-volume" } })).toString("base64url")}`,
    );
    expect(unknown.status).toBe(404);
  });
});

describe("render pool", () => {
  it("renders one at a time and refuses more waiting requests than its queue holds", async () => {
    const pool = createRenderPool({ pages: 1, maxQueue: 1 });
    try {
      const source = { datasetId: "synthetic:sphere?size=16" };
      const results = await Promise.allSettled(
        [1, 2, 3].map((rate) =>
          pool.render({ ...params, samplingRate: rate }, source, "dvr", { width: 32, height: 32 }),
        ),
      );
      expect(results.map((r) => r.status)).toEqual(["fulfilled", "fulfilled", "rejected"]);
      expect((results[2] as PromiseRejectedResult).reason).toMatchObject({ code: "busy" });
      expect(pool.load).toEqual({ running: 0, waiting: 0 });
    } finally {
      await pool.close();
    }
  });

  it("takes a waiting render out of the queue when its caller gives up, and stops a running one", async () => {
    const pool = createRenderPool({ pages: 1, maxQueue: 2 });
    try {
      // Slow enough to be caught running: a 128^3 volume built in the page, sampled four times per step.
      const slow = { datasetId: "synthetic:marschner-lobb?size=128" };
      const running = new AbortController();
      const waiting = new AbortController();
      const first = pool.render({ ...params, samplingRate: 4 }, slow, "dvr", {
        width: 512,
        height: 512,
        signal: running.signal,
      });
      await new Promise((r) => setTimeout(r, 200));
      const second = pool.render(params, slow, "dvr", { width: 32, height: 32, signal: waiting.signal });
      const third = pool.render(params, { datasetId: "synthetic:sphere?size=16" }, "dvr", { width: 32, height: 32 });
      expect(pool.load).toEqual({ running: 1, waiting: 2 });
      waiting.abort();
      await expect(second).rejects.toMatchObject({ code: "aborted" });
      expect(pool.load).toEqual({ running: 1, waiting: 1 });
      const stopped = Date.now();
      running.abort();
      await expect(first).rejects.toMatchObject({ code: "aborted" });
      // The page is replaced, and the render behind it goes on.
      expect((await third).subarray(1, 4).toString()).toBe("PNG");
      console.info(
        `a running render was stopped and the next one done ${Date.now() - stopped} ms after its caller left`,
      );
    } finally {
      await pool.close();
    }
  });
});
