// A TCP proxy in front of Postgres that a test can freeze: while frozen nothing passes either way and new
// connections are held, as with a network partition or a server that stopped answering (no error, no reset, just
// silence). Thawed, what was held goes through.
import { createServer, connect, type Socket } from "node:net";
import type { AddressInfo } from "node:net";

export interface FrozenProxy {
  /** `target` with the proxy's host and port. */
  url: string;
  freeze(): void;
  thaw(): void;
  close(): Promise<void>;
}

export async function startFrozenProxy(target: string): Promise<FrozenProxy> {
  const upstream = new URL(target);
  let frozen = false;
  const held: (() => void)[] = [];
  const sockets = new Set<Socket>();

  const forward = (from: Socket, to: Socket) => {
    from.on("data", (chunk: Buffer) => {
      if (frozen) held.push(() => to.write(chunk));
      else to.write(chunk);
    });
    from.on("close", () => to.destroy());
    from.on("error", () => to.destroy());
  };

  const server = createServer((client) => {
    const open = () => {
      const pg = connect(Number(upstream.port || 5432), upstream.hostname || "127.0.0.1");
      sockets.add(client).add(pg);
      forward(client, pg);
      forward(pg, client);
    };
    if (frozen) held.push(open);
    else open();
  });
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  const url = new URL(target);
  url.hostname = "127.0.0.1";
  url.port = String((server.address() as AddressInfo).port);
  return {
    url: url.toString(),
    freeze() {
      frozen = true;
    },
    thaw() {
      frozen = false;
      for (const run of held.splice(0)) run();
    },
    async close() {
      for (const s of sockets) s.destroy();
      await new Promise<void>((resolve) => server.close(() => resolve()));
    },
  };
}
