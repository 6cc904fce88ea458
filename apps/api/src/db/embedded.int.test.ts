import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import { startTestServer } from "../testing/test-server.ts";

describe("embedded Postgres (no DATABASE_URL)", () => {
  const dataDir = mkdtempSync(join(tmpdir(), "vv-embedded-"));
  afterAll(() => rmSync(dataDir, { recursive: true, force: true }));

  it("migrates at start, serves, and keeps its data across a restart", async () => {
    const first = await startTestServer({ DATA_DIR: dataDir });
    try {
      expect((await first.fetch("/readyz")).status).toBe(200);
      await first.ctx.db().course.create({
        data: { issuer: "urn:test", clientId: "", deploymentId: "d", contextId: "kept", title: "Survives" },
      });
    } finally {
      await first.close();
    }

    const second = await startTestServer({ DATA_DIR: dataDir });
    try {
      expect((await second.fetch("/readyz")).status).toBe(200);
      const course = await second.ctx.db().course.findFirst({ where: { contextId: "kept" } });
      expect(course?.title).toBe("Survives");
    } finally {
      await second.close();
    }
  });

  it("refuses a data folder that another process holds", async () => {
    const first = await startTestServer({ DATA_DIR: dataDir });
    try {
      await expect(startTestServer({ DATA_DIR: dataDir })).rejects.toThrow(/in use by another VolumeVisual process/);
    } finally {
      await first.close();
    }
  });
});
