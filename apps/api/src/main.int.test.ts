// Broken configuration fails fast: the real entry point, spawned as `npm start` would, exits 1 with one line
// that names what to fix.
import { spawn } from "node:child_process";
import { createServer } from "node:net";
import { fileURLToPath } from "node:url";
import { describe, expect, inject, it } from "vitest";

const repoRoot = fileURLToPath(new URL("../../../", import.meta.url));

function start(env: Record<string, string>): Promise<{ code: number | null; stderr: string; ms: number }> {
  return new Promise((resolve) => {
    const started = Date.now();
    const child = spawn(process.execPath, ["--import", "tsx", "apps/api/src/main.ts"], {
      cwd: repoRoot,
      env: { PATH: process.env["PATH"] ?? "", HOME: process.env["HOME"] ?? "/tmp", LOG_LEVEL: "silent", ...env },
      stdio: ["ignore", "ignore", "pipe"],
    });
    let stderr = "";
    child.stderr.on("data", (d: Buffer) => (stderr += d.toString()));
    const timer = setTimeout(() => child.kill("SIGKILL"), 30_000);
    child.on("exit", (code) => {
      clearTimeout(timer);
      resolve({ code, stderr, ms: Date.now() - started });
    });
  });
}

function oneLine(stderr: string): string {
  const lines = stderr.trim().split("\n");
  expect(lines).toHaveLength(1);
  return lines[0] ?? "";
}

describe("start-up with broken configuration", () => {
  it("rejects a malformed PORT", async () => {
    const result = await start({ PORT: "eighty" });
    expect(result.code).toBe(1);
    expect(oneLine(result.stderr)).toMatch(/^Configuration error: PORT must be a whole number \(got "eighty"\)/);
  });

  it("rejects a malformed DATABASE_URL", async () => {
    const result = await start({ PORT: "0", DATABASE_URL: "localhost:5432/volumevisual" });
    expect(result.code).toBe(1);
    expect(oneLine(result.stderr)).toMatch(
      /^Configuration error: DATABASE_URL must be a Postgres URL such as postgresql:\/\//,
    );
  });

  it("rejects a DATABASE_URL of another kind of database", async () => {
    const result = await start({ PORT: "0", DATABASE_URL: "mysql://root@localhost/volumevisual" });
    expect(result.code).toBe(1);
    expect(oneLine(result.stderr)).toMatch(/DATABASE_URL must be a Postgres URL/);
  });

  it("names an unreachable database and exits within seconds", async () => {
    const result = await start({ PORT: "0", DATABASE_URL: "postgresql://nobody:pw@127.0.0.1:9/volumevisual" });
    expect(result.code).toBe(1);
    expect(oneLine(result.stderr)).toBe(
      "DATABASE_URL: cannot use Postgres at 127.0.0.1:9/volumevisual (connection refused); start the server or fix DATABASE_URL.",
    );
    expect(result.ms).toBeLessThan(15_000);
  });

  it("names a port already in use", async () => {
    const blocker = createServer();
    await new Promise<void>((r) => blocker.listen(0, "0.0.0.0", r));
    const port = (blocker.address() as { port: number }).port;
    try {
      const result = await start({ PORT: String(port), DATABASE_URL: "postgresql://nobody:pw@127.0.0.1:9/x" });
      expect(result.code).toBe(1);
      expect(oneLine(result.stderr)).toBe(
        `PORT ${port} is already in use; stop the other process or set PORT to a free port.`,
      );
    } finally {
      blocker.close();
    }
  });

  it("refuses the development sign-in on an address other machines reach, unless confirmed", async () => {
    const result = await start({ PORT: "0", HOST: "0.0.0.0" });
    expect(result.code).toBe(1);
    expect(oneLine(result.stderr)).toMatch(
      /^Configuration error: HOST 0\.0\.0\.0 is reachable from other machines while the development sign-in .*DEV_ON_PUBLIC_HOST=confirm to serve like this anyway\.$/,
    );
  });

  it("requires PUBLIC_URL in production", async () => {
    const result = await start({ PORT: "0", NODE_ENV: "production" });
    expect(result.code).toBe(1);
    expect(oneLine(result.stderr)).toMatch(/^Configuration error: PUBLIC_URL is required in production \(/);
  });

  it("rejects a bad DEV_SIGNIN switch", async () => {
    const result = await start({ PORT: "0", DEV_SIGNIN: "yes" });
    expect(result.code).toBe(1);
    expect(oneLine(result.stderr)).toMatch(/^Configuration error: DEV_SIGNIN .*\(got "yes"\)/);
  });
});

describe("start-up of a newcomer's `npm start`", () => {
  it("listens on loopback only and says which development switches are on", async () => {
    const child = spawn(process.execPath, ["--import", "tsx", "apps/api/src/main.ts"], {
      cwd: repoRoot,
      env: {
        PATH: process.env["PATH"] ?? "",
        HOME: process.env["HOME"] ?? "/tmp",
        PORT: "0",
        DATABASE_URL: inject("databaseUrl"),
        GRADER_WORKERS: "0",
        DATASETS_PREBUILD: "off",
        LOG_LEVEL: "warn",
      },
      stdio: ["ignore", "pipe", "pipe"],
    });
    let out = "";
    child.stdout.on("data", (d: Buffer) => (out += d.toString()));
    const exited = new Promise((r) => child.on("exit", r));
    try {
      await expect.poll(() => out, { timeout: 60_000, interval: 200 }).toMatch(/VolumeVisual is ready at/);
      expect(out).toMatch(
        /\nWarning: for development only: the development sign-in .*; open LMS registration .*\. Listening on 127\.0\.0\.1; set NODE_ENV=production/,
      );
      const warning = out
        .split("\n")
        .filter((l) => l.startsWith("{"))
        .map((l) => JSON.parse(l) as { msg?: string; host?: string })
        .find((l) => l.msg === "development switches are on");
      expect(warning?.host).toBe("127.0.0.1");
    } finally {
      child.kill("SIGTERM");
      await exited;
    }
  });
});
