// Every importer against files written in the test from each format's spec, for every voxel type.
import { describe, expect, it } from "vitest";
import { VolumeError } from "../errors.ts";
import {
  legacyVtkFile,
  metaImageFile,
  niftiFile,
  nrrdFile,
  sampleVolume,
  voxelBytes,
  vtiFile,
} from "../testing/fixtures.ts";
import { VOXEL_TYPES, type Volume } from "../volume.ts";
import { detectFormat, importVolume } from "./import.ts";

function expectSame(actual: Volume, expected: Volume, { origin = true } = {}) {
  expect(actual.type).toBe(expected.type);
  expect(actual.dims).toEqual(expected.dims);
  expect(actual.spacing).toEqual(expected.spacing);
  if (origin) expect(actual.origin).toEqual(expected.origin);
  expect(Array.from(actual.data as ArrayLike<number>)).toEqual(Array.from(expected.data as ArrayLike<number>));
  expect(actual.range).toEqual(expected.range);
}

const files = (entries: Record<string, Uint8Array>) => (name: string) => {
  const f = entries[name];
  return f ? Promise.resolve(f) : Promise.reject(new Error(`no ${name}`));
};

describe.each(VOXEL_TYPES)("%s", (type) => {
  const v = sampleVolume(type);

  it("raw, both byte orders, layout from options and from the file name", async () => {
    expectSame(
      await importVolume(voxelBytes(v), "x.raw", { dims: v.dims, type, spacing: v.spacing, origin: v.origin }),
      v,
    );
    const be = await importVolume(voxelBytes(v, false), `head_5x4x3_${type}.raw`, { endian: "big" });
    expectSame(be, { ...v, spacing: [1, 1, 1] }, { origin: false });
  });

  it.each([
    ["raw", "little"],
    ["raw", "big"],
    ["gzip", "little"],
    ["gzip", "big"],
    ["ascii", "little"],
  ] as const)("NRRD attached, %s %s-endian", async (encoding, endian) => {
    const { header } = await nrrdFile(v, { encoding, endian });
    expectSame(await importVolume(header, "v.nrrd"), v, { origin: false });
  });

  it("NRRD detached header with space directions and origin", async () => {
    const { header, data } = await nrrdFile(v, { encoding: "gzip", detached: "v.raw.gz", directions: true });
    expectSame(await importVolume(header, "v.nhdr", { detachedData: files({ "v.raw.gz": data }) }), v);
  });

  it.each([
    [false, true],
    [true, true],
    [false, false],
  ])("NIfTI-1 (gzip %s, little-endian %s)", async (gzip, littleEndian) => {
    const { file } = await niftiFile(v, { gzip, littleEndian });
    expectSame(await importVolume(file, gzip ? "v.nii.gz" : "v.nii"), v);
  });

  it("NIfTI-1 .hdr/.img pair", async () => {
    const { file, img } = await niftiFile(v, { pair: true });
    expectSame(await importVolume(file, "dir/v.hdr", { detachedData: files({ "v.img": img as Uint8Array }) }), v);
  });

  it.each([
    { format: "ascii" },
    { format: "binary" },
    { format: "binary", compressed: true },
    { format: "binary", compressed: true, headerType: "UInt64" },
    { format: "appended" },
    { format: "appended", headerType: "UInt64" },
    { format: "appended", compressed: true },
    { format: "appended", compressed: true, headerType: "UInt64", blockSize: 7 },
    { format: "appended", compressed: true, appendedEncoding: "base64" },
    { format: "appended", appendedEncoding: "base64", bigEndian: true },
    { format: "binary", bigEndian: true, headerType: "UInt64" },
  ] as const)("VTI %j", async (opts) => {
    expectSame(await importVolume(await vtiFile(v, opts), "v.vti"), v);
  });

  it.each([
    { local: true },
    { local: true, compressed: true },
    { local: false },
    { local: false, compressed: true, msb: true },
  ])("MetaImage %j", async (opts) => {
    const { header, data } = await metaImageFile(v, { ...opts, dataFile: "v.zraw" });
    const name = opts.local ? "v.mha" : "v.mhd";
    expectSame(await importVolume(header, name, { detachedData: files({ "v.zraw": data }) }), v);
  });

  it.each([{ binary: true }, { binary: false }, { binary: true, version1: true }])(
    "legacy VTK STRUCTURED_POINTS %j",
    async (opts) => {
      expectSame(await importVolume(legacyVtkFile(v, opts), "v.vtk"), v);
    },
  );
});

describe("NIfTI scaling", () => {
  it("applies scl_slope and scl_inter and becomes float32", async () => {
    const v = sampleVolume("uint8");
    const { file } = await niftiFile(v, { slope: 2, intercept: -10 });
    const out = await importVolume(file, "v.nii");
    expect(out.type).toBe("float32");
    expect(Array.from(out.data)).toEqual(Array.from(v.data, (x) => 2 * x - 10));
    expect(out.range).toEqual([2 * v.range[0] - 10, 2 * v.range[1] - 10]);
  });
  it("treats slope 0 as unscaled", async () => {
    const v = sampleVolume("int16");
    const out = await importVolume((await niftiFile(v, { slope: 0, intercept: 5 })).file, "v.nii");
    expect(out.type).toBe("int16");
  });
});

describe("format detection and clear errors", () => {
  it("trusts magic bytes over a misleading name", async () => {
    const { header } = await nrrdFile(sampleVolume("uint8"), { encoding: "raw" });
    expect(detectFormat(header, "volume.raw")).toBe("nrrd");
  });

  it("says which layout a raw file needs", async () => {
    await expect(importVolume(new Uint8Array(10), "mystery.raw")).rejects.toMatchObject({
      code: "bad_option",
      message: expect.stringContaining("dimensions and voxel type") as unknown,
    });
  });

  it("reports a truncated NRRD body with the bytes it needs and the bytes the file holds", async () => {
    const header = new TextEncoder().encode(
      "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 256 256 256\nencoding: raw\n\n",
    );
    const file = new Uint8Array(header.length + 1000);
    file.set(header);
    const err = await importVolume(file, "big.nrrd").catch((e: unknown) => e);
    expect(err).toBeInstanceOf(VolumeError);
    expect(err).toMatchObject({ code: "truncated" });
    expect((err as Error).message).toBe("NRRD: sizes 256 256 256 of uint8 need 16777216 bytes, the file holds 1000");
  });

  it("asks for the data file of a detached header", async () => {
    const { header } = await nrrdFile(sampleVolume("uint8"), { encoding: "raw", detached: "v.raw" });
    await expect(importVolume(header, "v.nhdr")).rejects.toMatchObject({ code: "missing_data_file" });
  });

  it("refuses a volume over the size limit before allocating it", async () => {
    const header = new TextEncoder().encode(
      "NRRD0004\ntype: float\ndimension: 3\nsizes: 100000 100000 100000\nencoding: raw\nendian: little\n\n",
    );
    await expect(importVolume(header, "huge.nrrd")).rejects.toMatchObject({ code: "too_large" });
  });

  it("names an unknown format", async () => {
    await expect(importVolume(new Uint8Array([1, 2, 3]), "notes.txt")).rejects.toMatchObject({
      code: "unknown_format",
    });
  });

  it("rejects a raw file whose size does not match its dimensions", async () => {
    await expect(importVolume(new Uint8Array(70), "v_4x4x4_uint8.raw")).rejects.toMatchObject({
      code: "bad_option",
      message: "raw: 4x4x4 of uint8 need 64 bytes, the file holds 70: check the dimensions and type",
    });
  });
});
