// What `npm start` keeps in DATA_DIR is its user's alone: the embedded database answers on a Unix socket inside it
// (no port anyone on the machine can connect to, without a password, as before), the folder is 0700 and its files
// 0600 (fixed at start where an older version left them open), and the tool's private keys are encrypted at rest
// when LTI_KEY_ENCRYPTION_KEY is set (keys stored before are encrypted at the next start). Each case runs on a data
// folder of its own, never the shared test database: encrypting its keys would lock out the other test files.
import { chmodSync, mkdirSync, mkdtempSync, readdirSync, rmSync, statSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import pg from "pg";
import { afterAll, describe, expect, it } from "vitest";
import { signToolJwt, verifyToolJwt } from "../lti/keys.ts";
import { startChildServer } from "../testing/child-server.ts";
import { startTestServer } from "../testing/test-server.ts";
import { startEmbeddedPostgres } from "./embedded.ts";
import { applyMigrations } from "./migrations.ts";

const dirs: string[] = [];
const dataDir = () => {
  const d = mkdtempSync(join(tmpdir(), "vv-private-"));
  dirs.push(d);
  return d;
};
afterAll(() => {
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
});

/** Every path under `dir` (itself included) whose mode lets group or others in, with its mode. */
function openToOthers(dir: string): string[] {
  const found: string[] = [];
  const visit = (p: string) => {
    const st = statSync(p);
    if (st.mode & 0o077) found.push(`${p} ${(st.mode & 0o777).toString(8)}`);
    if (st.isDirectory()) for (const n of readdirSync(p)) visit(join(p, n));
  };
  visit(dir);
  return found;
}

describe("the embedded database", () => {
  it("listens on a 0600 Unix socket in DATA_DIR, where the migration runner and node-postgres reach it", async () => {
    const dir = dataDir();
    const embedded = await startEmbeddedPostgres(dir);
    try {
      const url = new URL(embedded.url);
      expect(url.searchParams.get("host")).toBe(dir);
      expect(url.port).toBe("");
      expect(embedded.url).not.toMatch(/127\.0\.0\.1|:\d+\//);
      const socket = statSync(join(dir, ".s.PGSQL.5432"));
      expect(socket.isSocket()).toBe(true);
      expect(socket.mode & 0o777).toBe(0o600);
      expect(statSync(dir).mode & 0o777).toBe(0o700);
      await applyMigrations(embedded.url);
      const client = new pg.Client({ connectionString: embedded.url });
      await client.connect();
      const { rows } = await client.query<{ n: string }>(`SELECT count(*) AS n FROM "_prisma_migrations"`);
      expect(Number(rows[0]?.n)).toBeGreaterThan(0);
      await client.end();
    } finally {
      await embedded.stop();
    }
  });

  it("makes DATA_DIR 0700 and its files 0600, those an older version left open included", async () => {
    const dir = dataDir();
    mkdirSync(join(dir, "datasets", "old"), { recursive: true });
    writeFileSync(join(dir, "datasets", "old", "stats.json"), "{}");
    chmodSync(join(dir, "datasets", "old", "stats.json"), 0o666);
    chmodSync(join(dir, "datasets", "old"), 0o777);
    chmodSync(dir, 0o755);
    const server = await startChildServer({ DATA_DIR: dir, DATABASE_URL: "", GRADER_WORKERS: "0" }, 120_000);
    try {
      const signIn = await fetch(`${server.url}/api/dev/sign-in`, {
        method: "POST",
        headers: { "content-type": "application/json" },
        body: JSON.stringify({ name: "Writes Something", role: "student" }),
      });
      expect(signIn.status).toBe(201);
      expect(openToOthers(dir)).toEqual([]);
    } finally {
      server.process.kill("SIGTERM");
      await server.exited;
    }
    expect(openToOthers(dir)).toEqual([]);
  });
});

describe("the tool's private keys at rest", () => {
  const key = Buffer.alloc(32, 42).toString("base64");

  it("are encrypted with LTI_KEY_ENCRYPTION_KEY, keys stored before it included, and still sign", async () => {
    const dir = dataDir();
    const plain = await startTestServer({ DATA_DIR: dir });
    const before = await plain.ctx.db().ltiToolKey.findFirstOrThrow();
    expect(before.privateJwk).toHaveProperty("d"); // stored as a plain JWK without the variable, as before
    await plain.close();

    const sealed = await startTestServer({ DATA_DIR: dir, LTI_KEY_ENCRYPTION_KEY: key });
    try {
      const rows = await sealed.ctx.db().ltiToolKey.findMany();
      for (const row of rows) {
        expect(row.privateJwk).not.toHaveProperty("d");
        expect(row.privateJwk).toMatchObject({ sealed: "A256GCM" });
        expect(JSON.stringify(row.privateJwk)).not.toContain((before.privateJwk as { d: string }).d);
      }
      const token = await signToolJwt(sealed.ctx.db(), { aud: "me" }, { expiresInSeconds: 60 });
      expect((await verifyToolJwt(sealed.ctx.db(), token, "me")).aud).toBe("me");
      // A key made while the variable is set (a rotation) is sealed from the start.
      const { rotateToolKey } = await import("../lti/keys.ts");
      const rotated = await rotateToolKey(sealed.ctx.db());
      const row = await sealed.ctx.db().ltiToolKey.findUniqueOrThrow({ where: { kid: rotated.kid } });
      expect(row.privateJwk).toMatchObject({ sealed: "A256GCM" });
      await signToolJwt(sealed.ctx.db(), { aud: "me" }, { expiresInSeconds: 60 });
    } finally {
      await sealed.close();
    }

    await expect(startTestServer({ DATA_DIR: dir })).rejects.toThrow(/LTI_KEY_ENCRYPTION_KEY is not set/);
    await expect(
      startTestServer({ DATA_DIR: dir, LTI_KEY_ENCRYPTION_KEY: Buffer.alloc(32, 1).toString("base64") }),
    ).rejects.toThrow(/does not open the tool's stored key/);
  });
});
