// The filesystem storage of course volumes: what is put comes back byte for byte, list is by prefix and in key
// order, delete is quiet about a missing key, and no key reaches outside its folder.
import { mkdtempSync, readdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { Readable } from "node:stream";
import { text } from "node:stream/consumers";
import { afterAll, describe, expect, it } from "vitest";
import { localFileName } from "./accept.ts";
import { fileVolumeStorage } from "./storage.ts";

const root = mkdtempSync(join(tmpdir(), "vv-volume-storage-"));
afterAll(() => rmSync(root, { recursive: true, force: true }));

describe("fileVolumeStorage", () => {
  const storage = fileVolumeStorage(root);

  it("puts, gets, lists by prefix and deletes by key", async () => {
    await storage.put("volumes/course-a/value.nrrd", Readable.from([Buffer.from("NRRD0004\n")]));
    await storage.put("catalogue/course-a.json", Buffer.from("{}"));
    await storage.put("volumes/course-b/value.nrrd", Buffer.from("xy"));
    expect(await text((await storage.get("volumes/course-a/value.nrrd"))!)).toBe("NRRD0004\n");
    expect(await storage.list("volumes/")).toEqual([
      { key: "volumes/course-a/value.nrrd", bytes: 9 },
      { key: "volumes/course-b/value.nrrd", bytes: 2 },
    ]);
    await storage.delete("volumes/course-a/value.nrrd");
    await storage.delete("volumes/course-a/value.nrrd");
    expect(await storage.get("volumes/course-a/value.nrrd")).toBeNull();
    expect((await storage.list("")).map((o) => o.key)).toEqual([
      "catalogue/course-a.json",
      "volumes/course-b/value.nrrd",
    ]);
    // No temporary file is left beside what was put.
    expect(readdirSync(join(root, "volumes", "course-b"))).toEqual(["value.nrrd"]);
  });

  it("refuses keys that could leave its folder", async () => {
    for (const key of ["../x", "volumes/../../x", "/etc/passwd", "Volumes/A", ""])
      await expect(storage.put(key, Buffer.from("x"))).rejects.toThrow(`not a storage key: ${key}`);
  });
});

describe("localFileName", () => {
  it("keeps the extension the importers read and nothing a disk could take as a path", () => {
    expect(localFileName("CT head (1).nii.gz")).toBe("CT_head__1_.nii.gz");
    expect(localFileName("../../etc/passwd")).toBe("passwd");
    expect(localFileName("C:\\scans\\ball.nrrd")).toBe("ball.nrrd");
    expect(localFileName("...")).toBe("volume");
  });
});
