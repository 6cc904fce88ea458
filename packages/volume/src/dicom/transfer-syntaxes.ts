// DICOM transfer syntaxes (PS3.6 table A-1): which ones this importer reads, and names for the ones it does not,
// so a user is told "JPEG 2000 Image Compression" rather than a UID.

/** Native (uncompressed) pixel data, in the byte order given. Deflated is a zlib stream over the whole data set. */
export const NATIVE_SYNTAXES: Record<string, { name: string; littleEndian: boolean }> = {
  "1.2.840.10008.1.2": { name: "Implicit VR Little Endian", littleEndian: true },
  "1.2.840.10008.1.2.1": { name: "Explicit VR Little Endian", littleEndian: true },
  "1.2.840.10008.1.2.1.99": { name: "Deflated Explicit VR Little Endian", littleEndian: true },
  "1.2.840.10008.1.2.2": { name: "Explicit VR Big Endian", littleEndian: false },
};

/** Encapsulated (compressed) pixel data: named in messages; of these only RLE Lossless is decoded (rle.ts). */
export const COMPRESSED_SYNTAXES: Record<string, string> = {
  "1.2.840.10008.1.2.4.50": "JPEG Baseline (Process 1)",
  "1.2.840.10008.1.2.4.51": "JPEG Extended (Process 2 & 4)",
  "1.2.840.10008.1.2.4.57": "JPEG Lossless, Non-Hierarchical (Process 14)",
  "1.2.840.10008.1.2.4.70": "JPEG Lossless, Non-Hierarchical, First-Order Prediction",
  "1.2.840.10008.1.2.4.80": "JPEG-LS Lossless",
  "1.2.840.10008.1.2.4.81": "JPEG-LS Lossy (Near-Lossless)",
  "1.2.840.10008.1.2.4.90": "JPEG 2000 Image Compression (Lossless Only)",
  "1.2.840.10008.1.2.4.91": "JPEG 2000 Image Compression",
  "1.2.840.10008.1.2.4.92": "JPEG 2000 Part 2 Multi-component (Lossless Only)",
  "1.2.840.10008.1.2.4.93": "JPEG 2000 Part 2 Multi-component",
  "1.2.840.10008.1.2.4.94": "JPIP Referenced",
  "1.2.840.10008.1.2.4.100": "MPEG2 Main Profile / Main Level",
  "1.2.840.10008.1.2.4.102": "MPEG-4 AVC/H.264 High Profile",
  "1.2.840.10008.1.2.4.107": "HEVC/H.265 Main Profile",
  "1.2.840.10008.1.2.4.110": "JPEG XL Lossless",
  "1.2.840.10008.1.2.4.112": "JPEG XL",
  "1.2.840.10008.1.2.4.201": "High-Throughput JPEG 2000 (Lossless Only)",
  "1.2.840.10008.1.2.4.202": "High-Throughput JPEG 2000 with RPCL Options (Lossless Only)",
  "1.2.840.10008.1.2.4.203": "High-Throughput JPEG 2000",
  "1.2.840.10008.1.2.5": "RLE Lossless",
};

/** "JPEG 2000 Image Compression (1.2.840.10008.1.2.4.91)", or the bare UID for one we have no name for. */
export function transferSyntaxName(uid: string): string {
  const name = NATIVE_SYNTAXES[uid]?.name ?? COMPRESSED_SYNTAXES[uid];
  return name ? `${name} (${uid})` : uid;
}
