// node-postgres pools with the API's time limits, and without the one failure that ends a process: a connection that
// Postgres drops (a failover, an idle-connection killer, pg_terminate_backend) makes its client emit `error`, and an
// `error` event nobody listens to ends Node. pg-pool listens on idle clients only, and re-emits on the pool; a client
// checked out for a transaction has no listener at all. So every client gets one of its own when it connects, and the
// pool one too: the query in flight fails (the request answers 503, http/errors.ts), the pool drops the client and
// opens a new one for the next query.
// A client checked out with connect() (Prisma's interactive transactions, the job queue's transactions) is also given
// back, with its error, the moment its connection fails. Its holder may never give it back itself: Prisma releases
// a transaction's client only after its COMMIT or ROLLBACK succeeds, which on a dropped connection it never does, so
// every transaction caught by a drop would keep a pool slot for good until none were left.
import pg from "pg";

export interface PoolOptions {
  /** Postgres `statement_timeout` of every connection; 0 turns it off. */
  statementTimeoutMs?: number;
  /** How long a query waits for a connection: a free one of the pool, or a new one. Default 5000 ms. */
  connectTimeoutMs?: number;
  /** Told of every connection that fails (logged as a warning by the API and the grading worker). */
  onConnectionError?: (err: Error) => void;
}

export function createPool(url: string, max: number, options: PoolOptions): pg.Pool {
  const pool = new pg.Pool({
    connectionString: url,
    max,
    connectionTimeoutMillis: options.connectTimeoutMs ?? 5000,
    ...(options.statementTimeoutMs ? { statement_timeout: options.statementTimeoutMs } : {}),
  });
  const report = (err: Error) => options.onConnectionError?.(err);
  pool.on("connect", (client) => client.on("error", report));
  // The client's own listener has reported it; this one keeps pg-pool's re-emit from ending the process.
  pool.on("error", () => undefined);
  releaseBrokenClients(pool);
  return pool;
}

function releaseBrokenClients(pool: pg.Pool): void {
  const connect = pool.connect.bind(pool) as (cb?: unknown) => Promise<pg.PoolClient> | undefined;
  // pool.query() checks clients out with a callback and handles their errors itself; only the promise form is wrapped.
  pool.connect = ((cb?: unknown) => {
    if (cb) return connect(cb);
    return connect()!.then((client) => {
      const release = client.release.bind(client);
      let released = false;
      const giveBack = (err?: Error | boolean) => {
        if (released) return;
        released = true;
        client.off("error", onError);
        release(err);
      };
      const onError = (err: Error) => giveBack(err);
      client.on("error", onError);
      client.release = giveBack;
      return client;
    });
  }) as typeof pool.connect;
}
