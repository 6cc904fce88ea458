// The guarded fetch of registration URLs: private addresses refused by literal, by name and by every address a name
// resolves to, https only where http is not allowed, and replies bounded in time and size. The listeners here are on
// loopback, so the tests that must reach them allow private addresses; the ones that must not record every hit.
import { createServer, type Server, type ServerResponse } from "node:http";
import type { AddressInfo } from "node:net";
import { afterEach, describe, expect, it } from "vitest";
import { guardedFetch, guardedLookup, isPrivateAddress, urlProblem, type FetchPolicy } from "./safe-fetch.ts";

const open: Server[] = [];
afterEach(async () => {
  for (const s of open.splice(0)) {
    s.closeAllConnections();
    await new Promise((r) => s.close(r));
  }
});

/** A loopback HTTP server that counts the requests it gets. */
async function listener(handler: (res: ServerResponse) => void) {
  const hits: string[] = [];
  const server = createServer((req, res) => {
    hits.push(req.url ?? "");
    handler(res);
  });
  open.push(server);
  await new Promise<void>((r) => server.listen(0, "127.0.0.1", r));
  return { port: (server.address() as AddressInfo).port, hits };
}

const strict: FetchPolicy = { allowPrivate: false, allowHttp: true, timeoutMs: 2000, maxBytes: 10_000 };
const loopbackAllowed: FetchPolicy = { ...strict, allowPrivate: true };

describe("isPrivateAddress", () => {
  it.each([
    "127.0.0.1",
    "127.255.1.2",
    "10.1.2.3",
    "172.16.0.1",
    "172.31.255.255",
    "192.168.1.1",
    "169.254.169.254",
    "100.64.0.1",
    "0.0.0.0",
    "224.0.0.1",
    "::1",
    "::",
    "fe80::1",
    "fd12:3456::1",
    "::ffff:127.0.0.1",
    "::ffff:a9fe:a9fe",
    "64:ff9b::a00:1",
    "2002:c0a8:101::1",
    "not-an-address",
  ])("refuses %s", (a) => expect(isPrivateAddress(a)).toBe(true));

  it.each(["93.184.216.34", "8.8.8.8", "172.32.0.1", "2606:4700:4700::1111", "64:ff9b::808:808"])("allows %s", (a) =>
    expect(isPrivateAddress(a)).toBe(false),
  );
});

describe("urlProblem", () => {
  it("takes https only where http is not allowed, and no credentials in the URL", () => {
    const production = { allowHttp: false, allowPrivate: false };
    expect(urlProblem("http://lms.example.edu/config", production)).toMatch(/only https/);
    expect(urlProblem("https://lms.example.edu/config", production)).toBeNull();
    expect(urlProblem("file:///etc/passwd", strict)).toMatch(/http and https/);
    expect(urlProblem("https://u:p@lms.example.edu/", production)).toMatch(/credentials/);
  });

  it("refuses loopback and private literals and localhost names unless private addresses are allowed", () => {
    expect(urlProblem("http://127.0.0.1:9/x", strict)).toMatch(/private address/);
    expect(urlProblem("http://[::1]:9/x", strict)).toMatch(/private address/);
    expect(urlProblem("http://169.254.169.254/latest/meta-data/", strict)).toMatch(/private address/);
    expect(urlProblem("http://localhost:9/x", strict)).toMatch(/this machine/);
    expect(urlProblem("http://127.0.0.1:9/x", loopbackAllowed)).toBeNull();
  });
});

describe("guardedLookup", () => {
  const resolveTo =
    (...addresses: string[]) =>
    (_h: string, _o: unknown, cb: (e: null, a: { address: string; family: number }[]) => void) =>
      cb(
        null,
        addresses.map((address) => ({ address, family: address.includes(":") ? 6 : 4 })),
      );
  const run = (lookup: ReturnType<typeof guardedLookup>, all = false) =>
    new Promise<{ err: Error | null; address: unknown }>((resolve) =>
      lookup("lms.example.edu", { all }, (err, address) => resolve({ err, address })),
    );

  it("refuses a name when any of its addresses is private (the connection could land on it)", async () => {
    const { err } = await run(guardedLookup(false, resolveTo("93.184.216.34", "10.0.0.5")));
    expect(err?.message).toMatch(/resolves to 10\.0\.0\.5/);
  });

  it("connects to the very addresses it checked", async () => {
    expect(await run(guardedLookup(false, resolveTo("93.184.216.34")))).toEqual({
      err: null,
      address: "93.184.216.34",
    });
    const all = await run(guardedLookup(false, resolveTo("93.184.216.34", "2606:4700::1")), true);
    expect(all.address).toEqual([
      { address: "93.184.216.34", family: 4 },
      { address: "2606:4700::1", family: 6 },
    ]);
  });
});

describe("guardedFetch", () => {
  it("never reaches a loopback service unless private addresses are allowed", async () => {
    const l = await listener((res) => res.end("{}"));
    await expect(guardedFetch(`http://127.0.0.1:${l.port}/admin`, {}, strict)).rejects.toThrow(/private address/);
    await expect(guardedFetch(`http://localhost:${l.port}/admin`, {}, strict)).rejects.toThrow(/this machine/);
    expect(l.hits).toEqual([]);
    const allowed = await guardedFetch(`http://127.0.0.1:${l.port}/ok`, {}, loopbackAllowed);
    expect(allowed).toEqual({ status: 200, ok: true, text: "{}" });
    expect(l.hits).toEqual(["/ok"]);
  });

  it("gives up on a reply that takes too long", async () => {
    const l = await listener(() => undefined);
    const started = Date.now();
    await expect(
      guardedFetch(`http://127.0.0.1:${l.port}/slow`, {}, { ...loopbackAllowed, timeoutMs: 300 }),
    ).rejects.toThrow(/did not answer within 0.3 s/);
    expect(Date.now() - started).toBeLessThan(2000);
  });

  it("refuses a reply larger than the cap, declared or streamed", async () => {
    const declared = await listener((res) => {
      res.setHeader("content-length", "50000");
      res.end("x".repeat(50_000));
    });
    await expect(guardedFetch(`http://127.0.0.1:${declared.port}/`, {}, loopbackAllowed)).rejects.toThrow(
      /50000 bytes/,
    );
    const streamed = await listener((res) => {
      res.write("x".repeat(8000));
      res.write("x".repeat(8000));
      res.end();
    });
    await expect(guardedFetch(`http://127.0.0.1:${streamed.port}/`, {}, loopbackAllowed)).rejects.toThrow(
      /more than 10000 bytes/,
    );
  });

  it("does not follow redirects (a public URL cannot send it to a private one)", async () => {
    const l = await listener((res) => {
      res.statusCode = 302;
      res.setHeader("location", "http://169.254.169.254/latest/meta-data/");
      res.end();
    });
    const res = await guardedFetch(`http://127.0.0.1:${l.port}/`, {}, loopbackAllowed);
    expect(res.status).toBe(302);
  });
});
