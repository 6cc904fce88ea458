// The tus protocol by hand, for the API's tests: create an upload, ask how much arrived, append from an offset.
// Written from the tus 1.0 specification (not with tus-js-client, which the web app uses), so a test cannot pass by
// agreeing with one client's habits.
import { gzipSync } from "node:zlib";
import { createVolume, encodeNrrd } from "@volumevisual/volume";
import type { Client } from "../../testing/clients.ts";
import type { TestServer } from "../../testing/test-server.ts";

export const UPLOADS = "/api/course-volumes/uploads";

const metadata = (fields: Record<string, string>) =>
  Object.entries(fields)
    .map(([k, v]) => `${k} ${Buffer.from(v).toString("base64")}`)
    .join(",");

export interface TusReply {
  status: number;
  headers: Headers;
  text: string;
  /** The API's error JSON, when the body is one. */
  error?: { code: string; message: string; details?: unknown };
  json?: unknown;
}

async function reply(res: Response): Promise<TusReply> {
  const text = await res.text();
  let json: unknown;
  try {
    json = text ? JSON.parse(text) : undefined;
  } catch {
    json = undefined;
  }
  const error = (json as { error?: TusReply["error"] } | undefined)?.error;
  return {
    status: res.status,
    headers: res.headers,
    text,
    ...(json !== undefined && { json }),
    ...(error && { error }),
  };
}

const headersOf = (who: Pick<Client, "cookie"> | null, more: Record<string, string>) => ({
  "Tus-Resumable": "1.0.0",
  ...(who?.cookie ? { cookie: who.cookie } : {}),
  ...more,
});

export async function createUpload(
  server: TestServer,
  who: Pick<Client, "cookie"> | null,
  length: number,
  fields: Record<string, string> = { filename: "sphere.nrrd", title: "A sphere" },
): Promise<TusReply & { url?: string; id?: string }> {
  const res = await server.fetch(UPLOADS, {
    method: "POST",
    headers: headersOf(who, { "Upload-Length": String(length), "Upload-Metadata": metadata(fields) }),
  });
  const r = await reply(res);
  const location = res.headers.get("location");
  if (!location) return r;
  const url = new URL(location, server.url).pathname;
  return { ...r, url, id: url.split("/").pop() as string };
}

export async function uploadOffset(server: TestServer, who: Pick<Client, "cookie"> | null, url: string) {
  const res = await server.fetch(url, { method: "HEAD", headers: headersOf(who, {}) });
  return { status: res.status, offset: Number(res.headers.get("upload-offset")) };
}

export async function appendBytes(
  server: TestServer,
  who: Pick<Client, "cookie"> | null,
  url: string,
  offset: number,
  bytes: Uint8Array,
): Promise<TusReply> {
  const res = await server.fetch(url, {
    method: "PATCH",
    headers: headersOf(who, {
      "Upload-Offset": String(offset),
      "Content-Type": "application/offset+octet-stream",
    }),
    body: bytes,
  });
  return reply(res);
}

/** Creates and finishes an upload in one go; the reply is the final PATCH's. */
export async function shareVolume(
  server: TestServer,
  who: Pick<Client, "cookie">,
  bytes: Uint8Array,
  fields?: Record<string, string>,
): Promise<TusReply & { id?: string }> {
  const created = await createUpload(server, who, bytes.length, fields);
  if (!created.url) return created;
  return { ...(await appendBytes(server, who, created.url, 0, bytes)), id: created.id as string };
}

/** A gzip NRRD of a 16^3 uint8 ball (kept as it is by the importer, so the stored file is these bytes). */
export async function ballNrrd(size = 16): Promise<Uint8Array> {
  const data = new Uint8Array(size ** 3);
  const c = (size - 1) / 2;
  for (let z = 0; z < size; z++)
    for (let y = 0; y < size; y++)
      for (let x = 0; x < size; x++) {
        const r = Math.hypot(x - c, y - c, z - c) / c;
        data[x + size * (y + size * z)] = Math.max(0, Math.round(255 * (1 - r)));
      }
  const volume = createVolume({ dims: [size, size, size], data, type: "uint8" });
  return encodeNrrd(volume, { encoding: "gzip", gzip: (b) => Promise.resolve(gzipSync(b)) });
}
