import { describe, expect, it } from "vitest";
import { databaseUnavailable } from "./unavailable.ts";

/** An error as node-postgres makes it from a server ErrorResponse. */
const pgError = (code: string, message: string) => Object.assign(new Error(message), { code, severity: "ERROR" });

describe("which failures mean the database cannot answer now", () => {
  it("recognises time limits, dropped connections and broken deadlocks, as node-postgres and Prisma report them", () => {
    expect(databaseUnavailable(pgError("57014", "canceling statement due to statement timeout"))).toBe("timeout");
    expect(databaseUnavailable(pgError("55P03", "canceling statement due to lock timeout"))).toBe("timeout");
    expect(databaseUnavailable(pgError("57P01", "terminating connection due to administrator command"))).toBe(
      "connection",
    );
    expect(databaseUnavailable(new Error("Connection terminated unexpectedly"))).toBe("connection");
    expect(databaseUnavailable(new Error("timeout exceeded when trying to connect"))).toBe("timeout");
    expect(databaseUnavailable(Object.assign(new Error("refused"), { code: "ECONNREFUSED" }))).toBe("connection");
    expect(databaseUnavailable(pgError("08006", "connection failure"))).toBe("connection");
    // Prisma: its own codes, and a driver adapter's error carried as the cause.
    expect(
      databaseUnavailable(Object.assign(new Error("Timed out fetching a new connection"), { code: "P2024" })),
    ).toBe("timeout");
    const adapter = Object.assign(new Error("deadlock"), {
      name: "DriverAdapterError",
      cause: { kind: "postgres", code: "40P01", message: "deadlock detected" },
    });
    expect(databaseUnavailable(Object.assign(new Error("wrapped"), { cause: adapter }))).toBe("conflict");
    expect(
      databaseUnavailable({ code: "P2010", meta: { driverAdapterError: { cause: { originalCode: "57014" } } } }),
    ).toBe("timeout");
  });

  it("leaves every other failure alone, so a bug is still a 500 that gets logged", () => {
    expect(databaseUnavailable(pgError("23505", "duplicate key value violates unique constraint"))).toBeNull();
    expect(databaseUnavailable(Object.assign(new Error("Unique constraint failed"), { code: "P2002" }))).toBeNull();
    expect(databaseUnavailable(new TypeError("Cannot read properties of undefined"))).toBeNull();
    expect(databaseUnavailable("a string")).toBeNull();
    expect(databaseUnavailable(null)).toBeNull();
  });
});
