// tus's FileStore makes its folder from its constructor, asynchronously, and throws from the callback when that
// fails: an uncaught exception. The store the server mounts must leave that to mountVolumeUploads.
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterEach, expect, it } from "vitest";
import { UploadFileStore } from "./uploads.ts";

const folders: string[] = [];
afterEach(() => {
  for (const f of folders.splice(0)) rmSync(f, { recursive: true, force: true });
});

it("starts no folder check of its own, so a folder that cannot be made throws nothing from a callback", async () => {
  const root = mkdtempSync(join(tmpdir(), "vv-upload-store-"));
  folders.push(root);
  writeFileSync(join(root, "a-file"), "not a folder");
  const uncaught: unknown[] = [];
  const onUncaught = (err: unknown) => uncaught.push(err);
  process.prependListener("uncaughtException", onUncaught);
  try {
    new UploadFileStore({ directory: join(root, "a-file", "uploads") });
    await new Promise((resolve) => setTimeout(resolve, 200));
  } finally {
    process.off("uncaughtException", onUncaught);
  }
  expect(uncaught).toEqual([]);
});
