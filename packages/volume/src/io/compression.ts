// zlib and gzip through the Compression Streams API, which Node (>= 18) and every browser and worker provide, so
// the importers stay free of Node-only modules. Output is bounded: a header that promises N bytes never gets a
// decompressor that is allowed to produce more (a corrupted or hostile file cannot exhaust memory).
import { VolumeError } from "../errors.ts";

export type CompressionFormat = "gzip" | "deflate";

export interface InflateOptions {
  /** Names the format in errors ("NRRD", "VTI", ...). */
  format: string;
  /** What is being decompressed, for messages: "the data", "block 3". */
  what: string;
  /** The exact size the header promises; a different size is an error. */
  expectedBytes?: number;
  /** Stop with `too_large` beyond this many bytes (when the size is not known in advance). */
  maxBytes: number;
}

/**
 * Deflate cannot expand input by more than 1032:1 (RFC 1951: the longest match, 258 bytes, costs at least 2 bits),
 * so a stream can never decompress to more than this; the zip reader (fflate) uses the same bound.
 */
export const MAX_DEFLATE_RATIO = 1032;

/** Throws `truncated` when `compressedBytes` cannot possibly hold `expectedBytes`, before anything is allocated. */
export function checkInflatable(format: string, what: string, compressedBytes: number, expectedBytes: number): void {
  if (expectedBytes > compressedBytes * MAX_DEFLATE_RATIO + 1024) {
    throw new VolumeError(
      "truncated",
      format,
      `${what} is ${compressedBytes} compressed bytes, which cannot hold the ${expectedBytes} bytes the header promises`,
    );
  }
}

/** Decompresses a whole zlib ("deflate") or gzip stream. */
export async function inflate(
  input: Uint8Array,
  compression: CompressionFormat,
  options: InflateOptions,
): Promise<Uint8Array> {
  const { format, what, expectedBytes, maxBytes } = options;
  const limit = expectedBytes ?? maxBytes;
  if (expectedBytes !== undefined) checkInflatable(format, what, input.length, expectedBytes);
  const stream = new DecompressionStream(compression);
  const writer = stream.writable.getWriter();
  // Errors surface on the readable side; these promises only need to be settled.
  writer.write(ownBuffer(input)).catch(() => undefined);
  writer.close().catch(() => undefined);
  const reader = stream.readable.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  let out: Uint8Array | null = expectedBytes !== undefined ? new Uint8Array(expectedBytes) : null;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      if (total + value.length > limit) {
        await reader.cancel().catch(() => undefined);
        if (expectedBytes !== undefined) {
          throw new VolumeError(
            "bad_compression",
            format,
            `${what} decompresses to more than the ${expectedBytes} bytes the header promises`,
          );
        }
        throw new VolumeError("too_large", format, `${what} decompresses to more than ${maxBytes} bytes`);
      }
      if (out) out.set(value, total);
      else chunks.push(value);
      total += value.length;
    }
  } catch (err) {
    if (err instanceof VolumeError) throw err;
    const detail = err instanceof Error ? err.message : String(err);
    if (expectedBytes !== undefined && total < expectedBytes && /unexpected end|incomplete|truncat/i.test(detail)) {
      throw new VolumeError(
        "truncated",
        format,
        `${what} is cut short: it decompresses to ${total} of the ${expectedBytes} bytes the header promises`,
      );
    }
    throw new VolumeError("bad_compression", format, `${what} is not valid ${compression} data (${detail})`);
  }
  if (expectedBytes !== undefined && total !== expectedBytes) {
    throw new VolumeError(
      "truncated",
      format,
      `${what} decompresses to ${total} bytes, the header promises ${expectedBytes}`,
    );
  }
  if (!out) {
    out = new Uint8Array(total);
    let at = 0;
    for (const c of chunks) {
      out.set(c, at);
      at += c.length;
    }
  }
  return out;
}

/** Compresses with the platform's zlib (default level). */
export async function deflate(input: Uint8Array, compression: CompressionFormat): Promise<Uint8Array> {
  const stream = new CompressionStream(compression);
  const writer = stream.writable.getWriter();
  writer.write(ownBuffer(input)).catch(() => undefined);
  writer.close().catch(() => undefined);
  const buffer = await new Response(stream.readable).arrayBuffer();
  return new Uint8Array(buffer);
}

/** Compression streams take views of plain ArrayBuffers only; copy a view of a SharedArrayBuffer. */
function ownBuffer(bytes: Uint8Array): Uint8Array<ArrayBuffer> {
  return bytes.buffer instanceof ArrayBuffer ? (bytes as Uint8Array<ArrayBuffer>) : new Uint8Array(bytes);
}
