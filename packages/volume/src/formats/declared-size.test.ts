// A header that declares far more data than its file holds is refused before the importer allocates room for it:
// a 200-byte file must not cost a tab a gigabyte. Each case declares about 1 GB (under the 2 GiB budget, so only
// the size check can stop it) and asserts the message of that check.
import { describe, expect, it } from "vitest";
import { VolumeError } from "../errors.ts";
import { deflate } from "../io/compression.ts";
import { importVolume } from "./import.ts";

const text = (s: string) => new TextEncoder().encode(s);
function join(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

async function failure(bytes: Uint8Array, name: string) {
  const started = performance.now();
  try {
    await importVolume(bytes, name);
  } catch (err) {
    if (!(err instanceof VolumeError)) throw err;
    expect(performance.now() - started).toBeLessThan(500);
    return { code: err.code, message: err.message };
  }
  throw new Error("expected a VolumeError");
}

describe("declared sizes beyond the file", () => {
  it("NRRD gzip: refused from the compressed size", async () => {
    const gz = await deflate(new Uint8Array(64), "gzip");
    const file = join(
      text("NRRD0004\ntype: uint16\ndimension: 3\nsizes: 1000 1000 500\nendian: little\nencoding: gzip\n\n"),
      gz,
    );
    expect(await failure(file, "big.nrrd")).toEqual({
      code: "truncated",
      message: `NRRD: the gzip data (sizes 1000 1000 500 of uint16) is ${gz.length} compressed bytes, which cannot hold the 1000000000 bytes the header promises`,
    });
  });

  it("NRRD ascii: refused from the text length", async () => {
    const file = text("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1000 1000 1000\nencoding: ascii\n\n1 2 3 4\n");
    expect(await failure(file, "big.nrrd")).toEqual({
      code: "truncated",
      message:
        "NRRD: sizes 1000 1000 1000 of uint8 need 1000000000 values, the file holds 8 characters, too few for them",
    });
  });

  it("MetaImage zlib: refused from the compressed size", async () => {
    const z = await deflate(new Uint8Array(16), "deflate");
    const head = text(
      "ObjectType = Image\nNDims = 3\nDimSize = 1000 1000 250\nElementType = MET_FLOAT\nCompressedData = True\nElementDataFile = LOCAL\n",
    );
    expect(await failure(join(head, z), "big.mha")).toEqual({
      code: "truncated",
      message: `MetaImage: the compressed data (DimSize 1000 1000 250 of MET_FLOAT) is ${z.length} compressed bytes, which cannot hold the 1000000000 bytes the header promises`,
    });
  });

  it("VTI zlib blocks: refused from the block sizes", async () => {
    const block = await deflate(new Uint8Array(8), "deflate");
    // One block header (UInt32): 1 block of 1e9 bytes, compressed to block.length bytes.
    const header = new Uint8Array(16);
    const view = new DataView(header.buffer);
    view.setUint32(0, 1, true);
    view.setUint32(4, 1_000_000_000, true);
    view.setUint32(8, 1_000_000_000, true);
    view.setUint32(12, block.length, true);
    const xml = text(
      '<?xml version="1.0"?><VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" compressor="vtkZLibDataCompressor">' +
        '<ImageData WholeExtent="0 999 0 999 0 999" Origin="0 0 0" Spacing="1 1 1"><Piece Extent="0 999 0 999 0 999">' +
        '<PointData Scalars="v"><DataArray type="UInt8" Name="v" format="appended" offset="0"/></PointData></Piece>' +
        '</ImageData><AppendedData encoding="raw">_',
    );
    const file = join(xml, header, block, text("</AppendedData></VTKFile>"));
    expect(await failure(file, "big.vti")).toEqual({
      code: "truncated",
      message: `VTI: WholeExtent 0 999 0 999 0 999 of UInt8: the compressed data is ${block.length} compressed bytes, which cannot hold the 1000000000 bytes the header promises`,
    });
  });

  it("raw-encoded NRRD: refused from the file size (readVoxels checks before it copies)", async () => {
    const nrrd = text("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1000 1000 1000\nencoding: raw\n\nabc");
    expect(await failure(nrrd, "big.nrrd")).toEqual({
      code: "truncated",
      message: "NRRD: sizes 1000 1000 1000 of uint8 need 1000000000 bytes, the file holds 3",
    });
  });
});
