// Fuzzing every importer: mutated headers, flipped bytes and truncated bodies must end in a Volume or a typed
// VolumeError, quickly; never another exception, a hang or an oversized allocation. DICOM slices and the
// file-group entry point (zips, header + data pairs) go through openVolumeFiles.
import { zipSync } from "fflate";
import { describe, expect, it } from "vitest";
import { VolumeError } from "../errors.ts";
import { openVolumeFiles } from "../files/open-files.ts";
import type { NamedBytes } from "../files/named-bytes.ts";
import { writeDicomSeries, writeDicomSlice } from "../testing/dicom-writer.ts";
import { legacyVtkFile, metaImageFile, niftiFile, nrrdFile, sampleVolume, vtiFile } from "../testing/fixtures.ts";
import { voxelCount, type Volume } from "../volume.ts";
import { importVolume } from "./import.ts";
import type { ImportOptions } from "./options.ts";

function rng(seed: number) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const WEIRD = ["0", "-1", "4294967296", "1e308", "nan", "", "65535", "3.5", "2147483647", "big", "-0", "999999999"];

/** Replaces one number in the header text, drops a line, or duplicates one, keeping the body. */
function mutateText(bytes: Uint8Array, headerLength: number, random: () => number): Uint8Array {
  const head = new TextDecoder("latin1").decode(bytes.subarray(0, headerLength));
  const body = bytes.subarray(headerLength);
  let out: string;
  const choice = random();
  if (choice < 0.6) {
    const numbers = [...head.matchAll(/-?\d+(\.\d+)?/g)];
    const pick = numbers[Math.floor(random() * numbers.length)];
    if (!pick) return bytes;
    const replacement = WEIRD[Math.floor(random() * WEIRD.length)] as string;
    out = head.slice(0, pick.index) + replacement + head.slice(pick.index + pick[0].length);
  } else {
    const lines = head.split("\n");
    const i = Math.floor(random() * lines.length);
    if (choice < 0.8) lines.splice(i, 1);
    else lines.splice(i, 0, lines[i] ?? "");
    out = lines.join("\n");
  }
  const headOut = new Uint8Array([...out].map((c) => c.charCodeAt(0) & 0xff));
  const result = new Uint8Array(headOut.length + body.length);
  result.set(headOut);
  result.set(body, headOut.length);
  return result;
}

function flipBytes(bytes: Uint8Array, within: number, random: () => number): Uint8Array {
  const out = bytes.slice();
  const n = 1 + Math.floor(random() * 4);
  for (let i = 0; i < n; i++) out[Math.floor(random() * Math.min(within, out.length))] = Math.floor(random() * 256);
  return out;
}

const outcomes = new Map<string, number>();
const outcomesByFile = new Map<string, Set<string>>();

/** Reads the (mutated) bytes as a volume, or as the answer of openVolumeFiles for a file group. */
type Reader = (bytes: Uint8Array) => Promise<Volume | null>;

async function expectTypedOutcome(bytes: Uint8Array, name: string, options: ImportOptions, read?: Reader) {
  const started = performance.now();
  let outcome = "volume";
  try {
    const volume = read ? await read(bytes) : await importVolume(bytes, name, { maxBytes: 1 << 20, ...options });
    if (volume) expect(volume.data.length).toBe(voxelCount(volume.dims));
  } catch (err) {
    if (!(err instanceof VolumeError)) throw new Error(`${name}: not a VolumeError: ${String(err)}`, { cause: err });
    expect(err.message.length).toBeGreaterThan(10);
    outcome = err.code;
  }
  outcomes.set(outcome, (outcomes.get(outcome) ?? 0) + 1);
  outcomesByFile.set(name, (outcomesByFile.get(name) ?? new Set()).add(outcome));
  expect(performance.now() - started).toBeLessThan(2000);
}

interface Case {
  name: string;
  file: Uint8Array;
  headerLength: number;
  text: boolean;
  options?: ImportOptions;
  read?: Reader;
}

/** openVolumeFiles over `others` plus the mutated file; a raw-layout question counts as an outcome too. */
function group(name: string, others: NamedBytes[]): Reader {
  return async (bytes) => {
    const r = await openVolumeFiles([...others, { name, bytes }], { maxBytes: 1 << 20 });
    return r.kind === "volume" ? r.volume : null;
  };
}

async function cases(): Promise<Case[]> {
  const v = sampleVolume("int16", [6, 5, 4]);
  const out: Case[] = [];
  for (const encoding of ["raw", "gzip", "ascii"] as const) {
    const { header } = await nrrdFile(v, { encoding });
    const blank = new TextDecoder("latin1").decode(header).indexOf("\n\n");
    out.push({ name: `v-${encoding}.nrrd`, file: header, headerLength: blank + 2, text: true });
  }
  const detached = await nrrdFile(v, { encoding: "gzip", detached: "d.raw.gz" });
  out.push({
    name: "d.nhdr",
    file: detached.header,
    headerLength: detached.header.length,
    text: true,
    options: { detachedData: () => Promise.resolve(detached.data) },
  });
  out.push({ name: "v.nii", file: (await niftiFile(v)).file, headerLength: 348, text: false });
  out.push({ name: "v.nii.gz", file: (await niftiFile(v, { gzip: true })).file, headerLength: 40, text: false });
  for (const opts of [
    { format: "ascii" },
    { format: "binary", compressed: true },
    { format: "appended", compressed: true, headerType: "UInt64" },
    { format: "appended", appendedEncoding: "base64" },
  ] as const) {
    const file = await vtiFile(v, opts);
    const xmlEnd = file.indexOf(95 /* _ */) > 0 ? file.indexOf(95) : file.length;
    out.push({ name: `v-${opts.format}.vti`, file, headerLength: xmlEnd, text: true });
  }
  const mha = await metaImageFile(v, { local: true, compressed: true });
  out.push({ name: "v.mha", file: mha.header, headerLength: mha.header.length - mha.data.length, text: true });
  const mhd = await metaImageFile(v, { local: false, dataFile: "v.raw" });
  out.push({
    name: "v.mhd",
    file: mhd.header,
    headerLength: mhd.header.length,
    text: true,
    options: { detachedData: () => Promise.resolve(mhd.data) },
  });
  for (const binary of [true, false]) {
    const file = legacyVtkFile(v, { binary });
    out.push({
      name: `v-${binary}.vtk`,
      file,
      headerLength: file.length - (binary ? v.data.byteLength : 200),
      text: true,
    });
  }
  // DICOM: one slice of a series mutated (its header is the first ~600 bytes), the other slices intact.
  const slices = writeDicomSeries({
    dims: [6, 5, 4],
    pixels: new Int16Array(v.data as Int16Array),
    slope: 2,
    intercept: -5,
  });
  const target = slices[1] as NamedBytes;
  const rest = slices.filter((f) => f !== target);
  out.push({
    name: target.name,
    file: target.bytes,
    headerLength: target.bytes.length - 60,
    text: false,
    read: group(target.name, rest),
  });
  // The same through the RLE decoder: mutated segment offsets and PackBits codes.
  const rleSlices = [0, 1].map((z) => ({
    name: `rle${z}.dcm`,
    bytes: writeDicomSlice({
      rows: 5,
      columns: 6,
      pixels: new Int16Array((v.data as Int16Array).subarray(30 * z, 30 * z + 30)),
      position: [0, 0, z],
      orientation: [1, 0, 0, 0, 1, 0],
      transferSyntax: "1.2.840.10008.1.2.5",
    }),
  }));
  const rle = rleSlices[1] as NamedBytes;
  out.push({
    name: rle.name,
    file: rle.bytes,
    headerLength: rle.bytes.length,
    text: false,
    read: group(rle.name, [rleSlices[0] as NamedBytes]),
  });
  // File groups: a zipped series (the zip mutated), and a detached NRRD header beside its data.
  const zip = zipSync(Object.fromEntries(slices.map((f) => [`s/${f.name}`, f.bytes])));
  out.push({ name: "series.zip", file: zip, headerLength: zip.length, text: false, read: group("series.zip", []) });
  const pair = await nrrdFile(v, { encoding: "raw", detached: "d.raw" });
  out.push({
    name: "d.nhdr",
    file: pair.header,
    headerLength: pair.header.length,
    text: true,
    read: group("d.nhdr", [{ name: "d.raw", bytes: pair.data }]),
  });
  return out;
}

describe("importer fuzzing", () => {
  it("survives mutated headers, flipped bytes and truncated bodies in every format", { timeout: 60_000 }, async () => {
    const random = rng(20260313);
    let rounds = 0;
    for (const c of await cases()) {
      await expectTypedOutcome(c.file, c.name, c.options ?? {}, c.read);
      for (let i = 0; i < 60; i++) {
        const mutated =
          c.text && random() < 0.6
            ? mutateText(c.file, c.headerLength, random)
            : flipBytes(c.file, c.headerLength, random);
        await expectTypedOutcome(mutated, c.name, c.options ?? {}, c.read);
        const cut = Math.floor(random() * c.file.length);
        await expectTypedOutcome(c.file.subarray(0, cut), c.name, c.options ?? {}, c.read);
        await expectTypedOutcome(flipBytes(c.file, c.file.length, random), c.name, c.options ?? {}, c.read);
        rounds += 3;
      }
    }
    expect(rounds).toBe(18 * 180);
    // The mutations reach the importers' checks, not only their first line.
    for (const code of ["volume", "bad_header", "truncated", "bad_compression"])
      expect(outcomes.get(code)).toBeGreaterThan(20);
    // The DICOM and file-group cases are read whole when intact and refused in more than one way when broken.
    for (const name of ["IM0002.dcm", "rle1.dcm", "series.zip", "d.nhdr"]) {
      const seen = outcomesByFile.get(name) ?? new Set();
      expect(seen.has("volume"), name).toBe(true);
      expect(seen.size, `${name}: ${[...seen].join(", ")}`).toBeGreaterThan(2);
    }
  });

  it("reads a truncated body as `truncated`, not as a crash", async () => {
    const { header } = await nrrdFile(sampleVolume("float32", [8, 8, 8]), { encoding: "gzip" });
    await expect(importVolume(header.subarray(0, header.length - 40), "v.nrrd")).rejects.toMatchObject({
      code: expect.stringMatching(/truncated|bad_compression/) as unknown,
    });
  });
});
