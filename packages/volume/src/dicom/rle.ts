// RLE Lossless (PS3.5 annex G): each frame is one fragment holding a 64-byte header (the segment count and up to
// 15 segment offsets, little-endian uint32) and one PackBits-coded segment per byte of the sample, the most
// significant byte first. Decoded here into little-endian native samples, so the rest of the importer reads RLE
// series like uncompressed ones.
import { VolumeError } from "../errors.ts";

const F = "DICOM";

/** One segment, PackBits (G.3.1): n in 0..127 copies n + 1 bytes, -127..-1 repeats the next byte 1 - n times. */
function unpackBits(src: Uint8Array, start: number, end: number, out: Uint8Array, what: string): void {
  let at = start;
  let o = 0;
  while (o < out.length && at < end) {
    const n = ((src[at++] as number) << 24) >> 24;
    if (n >= 0) {
      const count = n + 1;
      if (at + count > end || o + count > out.length)
        throw new VolumeError("bad_compression", F, `${what}: a literal run passes the end of its segment`);
      out.set(src.subarray(at, at + count), o);
      at += count;
      o += count;
    } else if (n !== -128) {
      const count = 1 - n;
      if (at >= end || o + count > out.length)
        throw new VolumeError("bad_compression", F, `${what}: a repeat run passes the end of its segment`);
      out.fill(src[at++] as number, o, o + count);
      o += count;
    }
  }
  if (o < out.length)
    throw new VolumeError("truncated", F, `${what} decodes to ${o} of the ${out.length} bytes a frame needs`);
}

/**
 * Decodes the frames (each one fragment's bytes) of `samplesPerFrame` samples of `bytesPerSample` bytes into one
 * little-endian buffer, frame after frame.
 */
export function decodeRleFrames(
  name: string,
  fragments: Uint8Array[],
  samplesPerFrame: number,
  bytesPerSample: number,
): Uint8Array {
  // A PackBits pair (2 bytes) yields at most 128: refuse impossible sizes before allocating for them.
  const compressed = fragments.reduce((n, f) => n + f.length, 0);
  const need = samplesPerFrame * bytesPerSample * fragments.length;
  if (need > compressed * 64 + 1024)
    throw new VolumeError(
      "truncated",
      F,
      `"${name}": ${compressed} bytes of RLE data cannot hold the ${need} bytes the header promises`,
    );
  const out = new Uint8Array(need);
  const segment = new Uint8Array(samplesPerFrame);
  fragments.forEach((frag, f) => {
    const what = `"${name}" frame ${f + 1} (RLE)`;
    if (frag.length < 64) throw new VolumeError("truncated", F, `${what}: the fragment is shorter than its header`);
    const view = new DataView(frag.buffer, frag.byteOffset, frag.byteLength);
    const segments = view.getUint32(0, true);
    if (segments !== bytesPerSample)
      throw new VolumeError(
        "bad_compression",
        F,
        `${what} has ${segments} segments, ${bytesPerSample} expected for ${bytesPerSample * 8}-bit grey-scale`,
      );
    for (let s = 0; s < segments; s++) {
      const start = view.getUint32(4 + 4 * s, true);
      const end = s + 1 < segments ? view.getUint32(8 + 4 * s, true) : frag.length;
      if (start < 64 || end > frag.length || end < start)
        throw new VolumeError("bad_compression", F, `${what}: segment ${s + 1} lies outside the fragment`);
      unpackBits(frag, start, end, segment, `${what} segment ${s + 1}`);
      // Segment 0 is the most significant byte; little-endian order puts it last.
      const byte = bytesPerSample - 1 - s;
      const base = f * samplesPerFrame * bytesPerSample;
      for (let i = 0; i < samplesPerFrame; i++) out[base + i * bytesPerSample + byte] = segment[i] as number;
    }
  });
  return out;
}
