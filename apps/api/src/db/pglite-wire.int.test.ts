// The embedded database under many connections at once, as `npm start` runs it (the API's two pools and grading
// workers on one PGlite): parameterized queries and transactions from 20 connections all get their own answers.
// The negative control runs the same load through @electric-sql/pglite-socket's own server, whose queue lets
// extended-protocol batches of different connections interleave (why pglite-wire.ts exists): it must fail there.
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { PGlite } from "@electric-sql/pglite";
import { PGLiteSocketServer } from "@electric-sql/pglite-socket";
import pg from "pg";
import { afterAll, describe, expect, it } from "vitest";
import { serveOverWire } from "./pglite-wire.ts";

const dirs: string[] = [];
afterAll(() => dirs.forEach((d) => rmSync(d, { recursive: true, force: true })));

async function fileDatabase(): Promise<PGlite> {
  const dir = mkdtempSync(join(tmpdir(), "vv-wire-"));
  dirs.push(dir);
  return PGlite.create(join(dir, "pglite"));
}

/** 2,000 queries of three shapes and small transactions over two pools of ten; counts errors and wrong rows. */
async function load(address: string): Promise<{ errors: number; wrong: number }> {
  const url = `postgresql://postgres:postgres@${address}/postgres?sslmode=disable`;
  const pools = [new pg.Pool({ connectionString: url, max: 10 }), new pg.Pool({ connectionString: url, max: 10 })];
  await pools[0]!.query("CREATE TABLE IF NOT EXISTS t (id serial PRIMARY KEY, v int)");
  let errors = 0;
  let wrong = 0;
  const check = (ok: boolean) => void (ok || wrong++);
  const first = (r: pg.QueryResult) => (r.rows[0] as { v: unknown } | undefined)?.v;
  await Promise.all(
    Array.from({ length: 2000 }, async (_, i) => {
      const pool = pools[i % 2]!;
      try {
        if (i % 3 === 0) check(first(await pool.query("INSERT INTO t (v) VALUES ($1) RETURNING v", [i])) === i);
        else if (i % 3 === 1) check(first(await pool.query("SELECT $1::text AS v", [`s${i}`])) === `s${i}`);
        else if (i % 5 === 0) {
          const c = await pool.connect();
          try {
            await c.query("BEGIN");
            await c.query("INSERT INTO t (v) VALUES ($1)", [i]);
            check(first(await c.query("SELECT $1::int * $2::int * $3::int AS v", [i, 2, 3])) === i * 6);
            await c.query("COMMIT");
          } finally {
            c.release();
          }
        } else check(first(await pool.query("SELECT $1::int * $2::int * $3::int AS v", [i, 2, 3])) === i * 6);
      } catch {
        errors++;
      }
    }),
  );
  await Promise.all(pools.map((p) => p.end()));
  return { errors, wrong };
}

describe("the embedded database over the wire", () => {
  it("answers every connection's queries and transactions correctly under load", async () => {
    const db = await fileDatabase();
    const server = await serveOverWire(db);
    try {
      expect(await load(server.address)).toEqual({ errors: 0, wrong: 0 });
    } finally {
      await server.stop();
      await db.close();
    }
  });

  it("negative control: the library's own server mixes up the same load", async () => {
    const db = await fileDatabase();
    const server = new PGLiteSocketServer({ db, host: "127.0.0.1", port: 0, maxConnections: 32 });
    await server.start();
    try {
      const result = await load(server.getServerConn());
      expect(result.errors + result.wrong).toBeGreaterThan(0);
    } finally {
      await server.stop();
      await db.close();
    }
  });
});
