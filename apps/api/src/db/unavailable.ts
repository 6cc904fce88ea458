// Which failures mean "the database cannot answer this now, try again" rather than a bug: a connection that was
// dropped or could not be made, a statement or lock wait that ran past its time limit (db/pools.ts,
// quiz/save-answer.ts), a deadlock or serialization failure Postgres broke by cancelling one side, or a pool with no
// free connection in time. They reach the error handler (http/errors.ts) as node-postgres errors, or wrapped by
// Prisma and its driver adapter, so the whole chain of causes is searched.

/** SQLSTATE classes and codes (PostgreSQL, "Appendix A. Error Codes"). */
const TRANSIENT_SQLSTATES = new Set([
  "57014", // query_canceled: statement_timeout
  "55P03", // lock_not_available: lock_timeout
  "57P01", // admin_shutdown: pg_terminate_backend, a server shutting down
  "57P02", // crash_shutdown
  "57P03", // cannot_connect_now: starting up, in recovery
  "53300", // too_many_connections
  "40001", // serialization_failure
  "40P01", // deadlock_detected
]);
const CONNECTION_EXCEPTION_CLASS = "08";

/** Prisma's codes for the same failures (prisma.io/docs/orm/reference/error-reference). */
const TRANSIENT_PRISMA_CODES = new Set([
  "P1001", // can't reach the database server
  "P1002", // the server was reached but timed out
  "P1008", // operations timed out
  "P1017", // the server closed the connection
  "P2024", // timed out fetching a connection from the pool
  "P2028", // transaction API error (e.g. a transaction that could not start in time)
  "P2034", // write conflict or deadlock
  "P2037", // too many connections
]);

const SOCKET_CODES = new Set(["ECONNREFUSED", "ECONNRESET", "ETIMEDOUT", "EPIPE", "ENOTFOUND", "EHOSTUNREACH"]);

// node-postgres and pg-pool say these in words only.
const MESSAGES = [
  /Connection terminated/i,
  /timeout exceeded when trying to connect/i,
  /Client has encountered a connection error and is not queryable/i,
  /Server has closed the connection/i,
  /Can't reach database server/i,
  /terminating connection due to administrator command/i,
  /canceling statement due to (statement|lock) timeout/i,
];

export type Unavailable = "timeout" | "connection" | "conflict";

function codeOf(value: unknown): string | undefined {
  return typeof value === "string" ? value : undefined;
}

function classify(code: string | undefined): Unavailable | null {
  if (!code) return null;
  if (["57014", "55P03", "P1002", "P1008", "P2024", "P2028"].includes(code)) return "timeout";
  if (code === "40001" || code === "40P01" || code === "P2034") return "conflict";
  if (TRANSIENT_SQLSTATES.has(code) || TRANSIENT_PRISMA_CODES.has(code) || SOCKET_CODES.has(code)) return "connection";
  if (/^[0-9A-Z]{5}$/.test(code) && code.startsWith(CONNECTION_EXCEPTION_CLASS)) return "connection";
  return null;
}

/** Why the database could not answer, or null when `err` is some other failure. */
export function databaseUnavailable(err: unknown): Unavailable | null {
  const seen = new Set<unknown>();
  const queue: unknown[] = [err];
  while (queue.length > 0) {
    const e = queue.shift();
    if (!e || typeof e !== "object" || seen.has(e)) continue;
    seen.add(e);
    const o = e as Record<string, unknown>;
    const found =
      classify(codeOf(o["code"])) ??
      classify(codeOf(o["originalCode"])) ??
      (typeof o["kind"] === "string" &&
      ["DatabaseNotReachable", "ConnectionClosed", "SocketTimeout"].includes(o["kind"])
        ? "connection"
        : null);
    if (found) return found;
    if (typeof o["message"] === "string" && MESSAGES.some((m) => m.test(o["message"] as string)))
      return /timeout/i.test(o["message"]) ? "timeout" : "connection";
    queue.push(o["cause"], (o["meta"] as Record<string, unknown> | undefined)?.["driverAdapterError"]);
  }
  return null;
}
