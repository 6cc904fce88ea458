// The browser's packing of several picked files into one upload, read back as the server reads it.
import { describe, expect, it } from "vitest";
import { VolumeError } from "../errors.ts";
import { openVolumeFiles } from "./open-files.ts";
import { packedName, packedPath, packVolumeFiles } from "./pack.ts";
import { unzipFiles } from "./zip.ts";

const text = (s: string) => new TextEncoder().encode(s);
const voxels = Uint8Array.from({ length: 4 * 3 * 2 }, (_, i) => (i * 7) % 251);
const header = text(
  "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 3 2\nspacings: 1 1 2.5\nencoding: raw\ndata file: head.raw\n\n",
);

describe("packVolumeFiles", () => {
  it("packs a detached header with its data file into a zip that opens as the same volume", async () => {
    const files = [
      { name: "head.nhdr", bytes: header, lastModified: Date.UTC(2024, 4, 1) },
      { name: "head.raw", bytes: voxels, lastModified: Date.UTC(2024, 4, 1) },
    ];
    const zip = packVolumeFiles(files);
    const name = packedName(files.map((f) => f.name));
    expect(name).toBe("head.zip");
    const opened = await openVolumeFiles([{ name, bytes: zip }]);
    if (opened.kind !== "volume") throw new Error(opened.kind);
    expect(opened.format).toBe("nrrd");
    expect(opened.volume.dims).toEqual([4, 3, 2]);
    expect(opened.volume.spacing).toEqual([1, 1, 2.5]);
    expect(Array.from(opened.volume.data)).toEqual(Array.from(voxels));
    expect(opened.used.sort()).toEqual(["head.nhdr", "head.raw"]);
    // The same files make the same bytes (so a stopped upload of them resumes): the entry's date is the file's
    // (the DOS date of the first local header, bytes 12-13), not the clock's.
    expect(Array.from(packVolumeFiles(files.map((f) => ({ ...f }))))).toEqual(Array.from(zip));
    const when = new Date(Date.UTC(2024, 4, 1));
    const dosDate = ((when.getFullYear() - 1980) << 9) | ((when.getMonth() + 1) << 5) | when.getDate();
    expect(zip[12]! | (zip[13]! << 8)).toBe(dosDate);
  });

  it("keeps folder paths, tidies them, and leaves system clutter out", () => {
    const zip = packVolumeFiles([
      { name: "series/IM1.dcm", bytes: text("a") },
      { name: "series\\sub/../IM2.dcm", bytes: text("bb") },
      { name: "series/.DS_Store", bytes: text("x") },
      { name: "__MACOSX/series/._IM1.dcm", bytes: text("x") },
    ]);
    expect(unzipFiles("s.zip", zip).map((f) => [f.name, f.bytes.length])).toEqual([
      ["series/IM1.dcm", 1],
      ["series/IM2.dcm", 2],
    ]);
    expect(packedPath("/a/./b/../c.dcm")).toBe("a/c.dcm");
  });

  it("refuses a name picked twice and a pick with no files", () => {
    const twice = () =>
      packVolumeFiles([
        { name: "a/x.dcm", bytes: text("1") },
        { name: "a/./x.dcm", bytes: text("2") },
      ]);
    expect(twice).toThrow(VolumeError);
    expect(twice).toThrow('zip: two of the files are named "a/x.dcm": pick each file once');
    expect(() => packVolumeFiles([{ name: ".DS_Store", bytes: text("x") }])).toThrow(
      "zip: there are no files to pack (only folders or system files)",
    );
  });
});

describe("packedName", () => {
  it("names the zip for the picked folder, else for the first file", () => {
    expect(packedName(["series/IM0002.dcm", "series/IM0001.dcm"])).toBe("series.zip");
    expect(packedName(["ct.raw", "ct.mhd"])).toBe("ct.zip");
    expect(packedName(["a/x.dcm", "b/y.dcm"])).toBe("x.zip");
    expect(packedName(["brain.raw.gz", "brain.nhdr"])).toBe("brain.zip");
    expect(packedName([])).toBe("volume.zip");
  });
});
