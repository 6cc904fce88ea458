// /api/datasets on a real server, against a small catalogue made in code: listing, the shipped volumes with ETags,
// outputs built on first request in a real child process, gzip negotiation, and clear 404s.
import { mkdtemp, readFile, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { resolve } from "node:path";
import { gunzipSync } from "node:zlib";
import { writeTestCatalogue } from "@volumevisual/datasets/testing";
import {
  DatasetCatalogueSchema,
  DatasetSimilaritySchema,
  DatasetStatsSchema,
  DatasetViewSchema,
  RenderParamsSchema,
} from "@volumevisual/quiz-schema";
import { decodeCompressedMesh } from "@volumevisual/volume";
import { request } from "node:http";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

interface VariableView {
  id: string;
  fileName: string;
  urls: Record<"volume" | "renderParams" | "stats" | "similarity" | "similarityImage", string>;
  build: {
    state: string;
    representatives?: { isovalue: number; triangles: number; vertices: number; meshBytes?: number; url: string }[];
  };
}
interface DatasetView {
  id: string;
  set: string;
  variables: VariableView[];
}

/** A GET without Accept-Encoding (fetch always asks for gzip), to see the identity representation. */
function getIdentity(url: string): Promise<{ status: number; headers: Record<string, unknown>; body: Buffer }> {
  return new Promise((done, fail) => {
    request(url, { headers: { "accept-encoding": "identity" } }, (res) => {
      const chunks: Buffer[] = [];
      res.on("data", (c: Buffer) => chunks.push(c));
      res.on("end", () => done({ status: res.statusCode ?? 0, headers: res.headers, body: Buffer.concat(chunks) }));
    })
      .on("error", fail)
      .end();
  });
}

describe("GET /api/datasets", () => {
  let server: TestServer;
  let dir: string;
  beforeAll(async () => {
    dir = await mkdtemp(resolve(tmpdir(), "vv-api-datasets-"));
    await writeTestCatalogue({ root: resolve(dir, "root"), cache: resolve(dir, "data", "datasets") });
    server = await startTestServer({
      DATABASE_URL: inject("databaseUrl"),
      DATASETS_ROOT: resolve(dir, "root"),
      DATA_DIR: resolve(dir, "data"),
      DATASETS_PREBUILD: "off",
    });
  });
  afterAll(async () => {
    await server?.close();
    await rm(dir, { recursive: true, force: true });
  });

  it("lists the catalogue with each variable's files and build state", async () => {
    const res = await server.fetch("/api/datasets");
    expect(res.status).toBe(200);
    const json: unknown = await res.json();
    // The shared schema describes every field the server sends, no more and no fewer.
    expect(DatasetCatalogueSchema.parse(json)).toEqual(json);
    const body = json as { datasets: DatasetView[] };
    expect(body.datasets.map((d) => [d.id, d.set])).toEqual([
      ["blobs", "study"],
      ["pair", "quiz"],
    ]);
    const ramp = body.datasets[1]!.variables[0]!;
    expect(ramp.urls.volume).toBe("/api/datasets/pair/variables/ramp/volume");
    expect(ramp.fileName).toBe("pair-ramp.nrrd");
    expect(ramp.build.state).toBe("not built");
    const etag = res.headers.get("etag") ?? "";
    expect((await server.fetch("/api/datasets", { headers: { "if-none-match": etag } })).status).toBe(304);
  });

  it("serves the shipped volume byte for byte, with a content ETag and 304 on revalidation", async () => {
    const res = await server.fetch("/api/datasets/blobs/variables/value/volume");
    expect(res.status).toBe(200);
    const bytes = Buffer.from(await res.arrayBuffer());
    expect(bytes.equals(await readFile(resolve(dir, "root/volumes/blobs/value.nrrd")))).toBe(true);
    expect(res.headers.get("content-disposition")).toBe('inline; filename="blobs.nrrd"');
    const etag = res.headers.get("etag") ?? "";
    expect(etag).toMatch(/^"[0-9a-f]{32}"$/);
    expect(
      (await server.fetch("/api/datasets/blobs/variables/value/volume", { headers: { "if-none-match": etag } })).status,
    ).toBe(304);
  });

  it("answers the defaults as complete RenderParams", async () => {
    const params: unknown = await (await server.fetch("/api/datasets/pair/variables/waves/render-params")).json();
    expect(RenderParamsSchema.parse(params)).toMatchObject({
      dataset: { id: "pair", variable: "waves" },
      isovalue: 10,
    });
  });

  it(
    "builds statistics, the similarity map and meshes on first request, then serves them compressed",
    { timeout: 120_000 },
    async () => {
      const stats = await server.fetch("/api/datasets/blobs/variables/value/stats.json");
      expect(stats.status).toBe(200);
      expect(stats.headers.get("content-encoding")).toBe("gzip");
      const s = (await stats.json()) as { histogram: { counts: number[] }; gradient: { p99: number } };
      expect(s.histogram.counts).toHaveLength(256);
      // The file the build wrote is what the shared schema says, field for field.
      expect(DatasetStatsSchema.parse(s)).toEqual(s);

      const detailJson: unknown = await (await server.fetch("/api/datasets/blobs")).json();
      expect(DatasetViewSchema.parse(detailJson)).toEqual(detailJson);
      const detail = detailJson as DatasetView;
      const variable = detail.variables[0]!;
      expect(variable.build.state).toBe("built");
      const reps = variable.build.representatives ?? [];
      expect(reps.length).toBeGreaterThanOrEqual(4);
      expect(reps.length).toBeLessThanOrEqual(10);

      const map = (await (await server.fetch(variable.urls.similarity)).json()) as {
        matrix: number[][];
        representatives: number[];
      };
      expect(map.representatives).toHaveLength(reps.length);
      expect(DatasetSimilaritySchema.parse(map)).toEqual(map);
      expect(map.matrix.every((row, i) => row[i] === 1)).toBe(true);

      const mesh = await server.fetch(reps[0]!.url);
      expect(mesh.status).toBe(200);
      expect(mesh.headers.get("content-type")).toBe("application/vnd.volumevisual.mesh");
      const body = new Uint8Array(await mesh.arrayBuffer());
      const decoded = await decodeCompressedMesh(body);
      expect(decoded.indices.length / 3).toBe(reps[0]!.triangles);
      expect(decoded.positions.length / 3).toBe(reps[0]!.vertices);
      // The listing's meshBytes is the inflated size (a progress bar's total); bytes is what goes over the wire.
      expect(body.length).toBe(reps[0]!.meshBytes);
      expect(mesh.headers.get("content-encoding")).toBe("gzip");
      expect(mesh.headers.get("etag")).toMatch(/^"[0-9a-f]{32}"$/);

      const png = await server.fetch(variable.urls.similarityImage);
      expect(png.headers.get("content-type")).toBe("image/png");
      expect(
        Buffer.from(await png.arrayBuffer())
          .subarray(1, 4)
          .toString(),
      ).toBe("PNG");

      // A client that cannot take gzip gets the same bytes inflated, under a different ETag.
      const plain = await getIdentity(new URL(reps[0]!.url, server.url).href);
      expect(plain.headers["content-encoding"]).toBeUndefined();
      expect((await decodeCompressedMesh(new Uint8Array(plain.body))).indices.length / 3).toBe(reps[0]!.triangles);
      expect(plain.headers["etag"]).not.toBe(mesh.headers.get("etag"));
      const stored = await readFile(resolve(dir, "data/datasets/blobs/value/meshes/0.vvm2.gz"));
      expect(gunzipSync(stored).equals(plain.body)).toBe(true);
    },
  );

  it("names what is missing", async () => {
    const unknown = await server.fetch("/api/datasets/nope");
    expect(unknown.status).toBe(404);
    expect(await unknown.json()).toEqual({
      error: { code: "not_found", message: 'No data set "nope". GET /api/datasets lists them.' },
    });
    const variable = await server.fetch("/api/datasets/pair/variables/salt/volume");
    expect(((await variable.json()) as { error: { message: string } }).error.message).toBe(
      'Data set "pair" has no variable "salt"; it has ramp, waves.',
    );
    const mesh = await server.fetch("/api/datasets/blobs/variables/value/meshes/99");
    expect(mesh.status).toBe(404);
    // The blobs' meshes are far under the coarse budget (volume mesh/coarse-mesh.ts): none has a coarse level, the
    // listing says so, and asking for one names what is missing.
    const view = DatasetViewSchema.parse(await (await server.fetch("/api/datasets/blobs")).json());
    const reps = view.variables[0]!.build.state === "built" ? view.variables[0]!.build.representatives : [];
    expect(reps.length).toBeGreaterThan(0);
    expect(reps.filter((r) => r.coarse !== undefined)).toEqual([]);
    const coarse = await server.fetch(`${reps[0]!.url}/coarse`);
    expect(coarse.status).toBe(404);
    expect(await coarse.json()).toEqual({
      error: { code: "not_found", message: "This build has no meshes/0.coarse.vvm2.gz." },
    });
    expect((await server.fetch("/api/datasets/blobs/variables/value/meshes/x/coarse")).status).toBe(404);
  });
});
