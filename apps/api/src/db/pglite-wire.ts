// The embedded PGlite served over the Postgres wire protocol to several connections (the API's pools, grading
// workers, the migration CLI). PGlite is one session, so the messages of all connections are queued and run one at
// a time; @electric-sql/pglite-socket's connection handler reads them off each socket. Its own queue keeps a
// connection's messages together only inside a transaction, so the extended-protocol messages of two connections
// (Parse, Bind, Execute ... Sync, which node-postgres and Prisma send for every parameterized query) interleave and
// one connection's Bind meets the other's statement ("bind message supplies 3 parameters, but prepared statement
// requires 1", a known bug of @electric-sql/pglite-socket up to 0.3.4). This queue also keeps a connection's batch together until its Sync,
// and carries on after a failed message instead of stopping.
import { chmodSync } from "node:fs";
import { createServer, type AddressInfo, type Server } from "node:net";
import type { PGlite } from "@electric-sql/pglite";
import { PGLiteSocketHandler, type PGLiteSocketHandlerOptions } from "@electric-sql/pglite-socket";

interface Queued {
  handlerId: number;
  message: Uint8Array;
  onData: (data: Uint8Array) => void;
  resolve: (bytes: number) => void;
  reject: (err: unknown) => void;
}

// Frontend messages that leave an extended-protocol batch open (PostgreSQL protocol, "Message Formats"): Parse,
// Bind, Describe, Execute, Close and Flush. Sync ends a batch; a simple Query is a batch of its own.
const BATCH_PARTS = new Set(["P", "B", "D", "E", "C", "H"].map((c) => c.charCodeAt(0)));

/** The queue the connection handlers feed: one message at a time, a connection's batch or transaction unbroken. */
export class BatchQueue {
  private readonly queue: Queued[] = [];
  private processing = false;
  /** The connection whose batch (or transaction) is open: only its messages may run until it ends. */
  private owner: number | null = null;

  constructor(private readonly db: PGlite) {}

  enqueue(handlerId: number, message: Uint8Array, onData: (data: Uint8Array) => void): Promise<number> {
    return new Promise((resolve, reject) => {
      this.queue.push({ handlerId, message, onData, resolve, reject });
      void this.run();
    });
  }

  getQueueLength(): number {
    return this.queue.length;
  }

  clearQueueForHandler(handlerId: number): void {
    for (let i = this.queue.length - 1; i >= 0; i--)
      if (this.queue[i]!.handlerId === handlerId) this.queue.splice(i, 1)[0]!.reject(new Error("Handler disconnected"));
    if (this.owner === handlerId && !this.db.isInTransaction()) {
      this.owner = null;
      void this.run();
    }
  }

  /** A connection that goes away inside a transaction must not leave it open for the others. */
  async clearTransactionIfNeeded(handlerId: number): Promise<void> {
    if (this.owner !== handlerId) return;
    if (this.db.isInTransaction()) await this.db.exec("ROLLBACK").catch(() => undefined);
    this.owner = null;
    void this.run();
  }

  private async run(): Promise<void> {
    if (this.processing) return;
    this.processing = true;
    try {
      while (this.queue.length > 0) {
        const index = this.owner === null ? 0 : this.queue.findIndex((q) => q.handlerId === this.owner);
        if (index === -1) return; // the owner's next message has not arrived yet
        const item = this.queue.splice(index, 1)[0]!;
        let bytes = 0;
        try {
          await this.db.runExclusive(() =>
            this.db.execProtocolRawStream(item.message, {
              onRawData: (data) => {
                bytes += data.length;
                item.onData(data);
              },
            }),
          );
        } catch (err) {
          item.reject(err);
          this.owner = this.db.isInTransaction() ? item.handlerId : null;
          continue;
        }
        const open = BATCH_PARTS.has(item.message[0]!) || this.db.isInTransaction();
        this.owner = open ? item.handlerId : null;
        item.resolve(bytes);
      }
    } finally {
      this.processing = false;
    }
  }
}

export interface WireServer {
  /** host:port, or the Unix socket's path */
  address: string;
  stop(): Promise<void>;
}

/**
 * Serves `db` to up to `maxConnections` clients, on `socketPath` (a Unix socket, made 0600) when given, else on a
 * loopback port. The wire protocol's authentication is not implemented here: every client is let in, so the socket
 * must sit where only this OS user can reach it (db/embedded.ts).
 */
export async function serveOverWire(db: PGlite, maxConnections = 32, socketPath?: string): Promise<WireServer> {
  const queue = new BatchQueue(db);
  const handlers = new Set<PGLiteSocketHandler>();
  // The handler's option names the library's own queue class; ours offers the same calls.
  const options = {
    queryQueue: queue as unknown as PGLiteSocketHandlerOptions["queryQueue"],
    closeOnDetach: true,
  };
  const server: Server = createServer((socket) => {
    if (handlers.size >= maxConnections) {
      socket.end("Too many connections\n");
      return;
    }
    const handler = new PGLiteSocketHandler(options);
    handlers.add(handler);
    const forget = () => handlers.delete(handler);
    handler.addEventListener("close", forget);
    handler.addEventListener("error", forget);
    handler.attach(socket).catch(() => {
      forget();
      socket.destroy();
    });
  });
  await new Promise<void>((resolve, reject) => {
    server.once("error", reject);
    if (socketPath) server.listen(socketPath, () => resolve());
    else server.listen(0, "127.0.0.1", () => resolve());
  });
  if (socketPath) chmodSync(socketPath, 0o600);
  const address = socketPath ?? `127.0.0.1:${(server.address() as AddressInfo).port}`;
  return {
    address,
    async stop() {
      await Promise.all([...handlers].map((h) => h.detach(true)));
      handlers.clear();
      await new Promise<void>((resolve) => server.close(() => resolve()));
    },
  };
}
