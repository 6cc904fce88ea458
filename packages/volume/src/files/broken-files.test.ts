// Every named broken drop gets its typed error and a message naming the problem.
import { describe, expect, it } from "vitest";
import { VolumeError } from "../errors.ts";
import { brokenVolumeFiles } from "../testing/broken-files.ts";
import { openVolumeFiles } from "./open-files.ts";

describe("named broken files", () => {
  it("each drop is refused with its code and a message that names the problem", async () => {
    const drops = await brokenVolumeFiles();
    expect(drops.length).toBe(13);
    for (const drop of drops) {
      const error = await openVolumeFiles(drop.files, { maxZipBytes: 2048 }).then(
        () => null,
        (err: unknown) => err,
      );
      expect(error, drop.id).toBeInstanceOf(VolumeError);
      expect({ id: drop.id, code: (error as VolumeError).code }).toEqual({ id: drop.id, code: drop.code });
      expect((error as VolumeError).message, drop.id).toContain(drop.says);
    }
  });
});
