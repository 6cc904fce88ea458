// The files the browser tests drop (written by scripts/write-e2e-fixtures.ts) open as the browser tests expect.
import { readdirSync, readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { openVolumeFiles } from "./open-files.ts";

const dir = new URL("../../../../e2e/fixtures/", import.meta.url);
const read = (name: string) => ({ name, bytes: new Uint8Array(readFileSync(new URL(name, dir))) });

describe("e2e fixtures", () => {
  it("the DICOM series is a 32x32x12 CT phantom in Hounsfield units", async () => {
    const names = readdirSync(new URL("dicom-series/", dir)).sort();
    expect(names.length).toBe(12);
    const r = await openVolumeFiles(names.map((n) => read(`dicom-series/${n}`)));
    if (r.kind !== "volume") throw new Error(r.kind);
    expect(r.format).toBe("dicom");
    expect(r.name).toBe("E2E phantom");
    expect(r.volume.dims).toEqual([32, 32, 12]);
    expect(r.volume.type).toBe("int16");
    expect(r.volume.spacing).toEqual([0.8, 0.8, 2.5]);
    expect(r.volume.range).toEqual([-1000, 1000]);
    expect(r.notes).toEqual([]);
  });

  it("the NRRD is a 48^3 uint8 phantom and the broken one is cut short", async () => {
    const r = await openVolumeFiles([read("local-volume.nrrd")]);
    if (r.kind !== "volume") throw new Error(r.kind);
    expect(r.volume.dims).toEqual([48, 48, 48]);
    expect(r.volume.type).toBe("uint8");
    expect(r.volume.range).toEqual([10, 220]);
    await expect(openVolumeFiles([read("broken-truncated.nrrd")])).rejects.toMatchObject({
      code: "truncated",
      message: "NRRD: sizes 16 16 16 of uint8 need 4096 bytes, the file holds 2048",
    });
  });
});
