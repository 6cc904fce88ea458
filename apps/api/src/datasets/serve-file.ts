// Sends a built or shipped file with a strong ETag from its content hash, 304 for a matching If-None-Match, and
// gzip negotiation: files stored gzip-compressed go out with Content-Encoding: gzip to clients that accept it and
// are inflated on the fly for the few that do not.
import { createReadStream } from "node:fs";
import { pipeline } from "node:stream/promises";
import { createGunzip } from "node:zlib";
import type { Request, Response } from "express";

export interface ServedFile {
  path: string;
  sha256: string;
  bytes: number;
  contentType: string;
  /** The file on disk is gzip-compressed content of contentType. */
  gzip: boolean;
  /** Offer it as a download under this name. */
  downloadName?: string;
  /** For some callers only (a course's own volume): no shared cache may keep it. */
  private?: boolean;
}

function acceptsGzip(req: Request): boolean {
  const header = req.headers["accept-encoding"];
  if (!header) return false;
  return String(header)
    .split(",")
    .some((part) => {
      const [coding = "", ...params] = part.trim().split(";");
      const q = params.map((p) => p.trim()).find((p) => p.startsWith("q="));
      return (coding === "gzip" || coding === "*") && (q === undefined || Number(q.slice(2)) > 0);
    });
}

function matches(ifNoneMatch: string | undefined, etag: string): boolean {
  if (!ifNoneMatch) return false;
  if (ifNoneMatch.trim() === "*") return true;
  const bare = etag.replace(/^W\//, "");
  return ifNoneMatch.split(",").some((tag) => tag.trim().replace(/^W\//, "") === bare);
}

export async function sendFile(req: Request, res: Response, file: ServedFile): Promise<void> {
  const gzipOut = file.gzip && acceptsGzip(req);
  const etag = `"${file.sha256.slice(0, 32)}${file.gzip && !gzipOut ? "-identity" : ""}"`;
  res.setHeader("ETag", etag);
  // Outputs are rebuilt in place under the same URL: let caches keep them, but revalidate (a cheap 304).
  res.setHeader("Cache-Control", file.private ? "private, no-cache" : "public, no-cache");
  if (file.gzip) res.setHeader("Vary", "Accept-Encoding");
  if (matches(req.headers["if-none-match"], etag)) {
    res.status(304).end();
    return;
  }
  res.setHeader("Content-Type", file.contentType);
  if (file.downloadName)
    res.setHeader("Content-Disposition", `inline; filename="${file.downloadName.replace(/["\\\r\n]/g, "_")}"`);
  if (gzipOut) {
    res.setHeader("Content-Encoding", "gzip");
    res.setHeader("Content-Length", String(file.bytes));
  } else if (!file.gzip) {
    res.setHeader("Content-Length", String(file.bytes));
  }
  if (req.method === "HEAD") {
    res.end();
    return;
  }
  const source = createReadStream(file.path);
  try {
    await (file.gzip && !gzipOut ? pipeline(source, createGunzip(), res) : pipeline(source, res));
  } catch (err) {
    // A client that goes away mid-download is not a server error.
    if ((err as NodeJS.ErrnoException).code === "ERR_STREAM_PREMATURE_CLOSE" || res.destroyed) return;
    throw err;
  }
}
