// The parts of the lease queue that need no database: the retry backoff and the polling loop (on fake timers).
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { backoffMs, startPoller } from "./lease-queue.ts";

describe("backoffMs", () => {
  const policy = { baseMs: 1000, maxMs: 60_000 };
  const middle = () => 0.5;

  it("doubles with each try from the base, and stops at the maximum", () => {
    expect([1, 2, 3, 4, 5, 6, 7, 8].map((n) => backoffMs(n, policy, middle))).toEqual([
      1000, 2000, 4000, 8000, 16_000, 32_000, 60_000, 60_000,
    ]);
    expect(backoffMs(0, policy, middle)).toBe(1000);
    expect(backoffMs(10_000, policy, middle)).toBe(60_000);
  });

  it("jitters within 20% either way", () => {
    expect(backoffMs(3, policy, () => 0)).toBe(3200);
    expect(backoffMs(3, policy, () => 0.999_999)).toBe(4800);
    expect(backoffMs(20, policy, () => 0)).toBe(48_000);
    expect(backoffMs(20, policy, () => 0.999_999)).toBe(72_000);
    const seen = Array.from({ length: 2000 }, () => backoffMs(2, policy));
    expect(Math.min(...seen)).toBeGreaterThanOrEqual(1600);
    expect(Math.max(...seen)).toBeLessThanOrEqual(2400);
    // Spread over the range, not stuck at one value.
    expect(Math.min(...seen)).toBeLessThan(1700);
    expect(Math.max(...seen)).toBeGreaterThan(2300);
  });
});

describe("startPoller", () => {
  beforeEach(() => {
    vi.useFakeTimers();
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  /** A round that reports the next of `results` (0 when they run out) and counts its calls. */
  function rounds(results: number[] = []) {
    const calls: number[] = [];
    return {
      calls,
      round: () => {
        calls.push(Date.now());
        return Promise.resolve(results.shift() ?? 0);
      },
    };
  }

  it("runs at once, again at once while rounds do work, then every pollMs", async () => {
    const r = rounds([3, 1, 2]);
    const poller = startPoller({ name: "t", pollMs: 1000, round: r.round, onError: () => undefined });
    const start = Date.now();
    // "At once" is a 0 ms timer, which fake timers (like Node) fire 1 ms later when set while timers run.
    await vi.advanceTimersByTimeAsync(3);
    expect(r.calls.map((t) => t - start)).toEqual([0, 1, 2, 3]);
    await vi.advanceTimersByTimeAsync(999);
    expect(r.calls).toHaveLength(4);
    await vi.advanceTimersByTimeAsync(1);
    expect(r.calls).toHaveLength(5);
    await vi.advanceTimersByTimeAsync(3000);
    expect(r.calls.map((t) => t - start)).toEqual([0, 1, 2, 3, 1003, 2003, 3003, 4003]);
    await poller.stop();
  });

  it("runs a round when woken, and waits a whole pollMs after it", async () => {
    const r = rounds();
    const poller = startPoller({ name: "t", pollMs: 1000, round: r.round, onError: () => undefined });
    const start = Date.now();
    await vi.advanceTimersByTimeAsync(400);
    poller.wake();
    await vi.advanceTimersByTimeAsync(0);
    expect(r.calls.map((t) => t - start)).toEqual([0, 400]);
    await vi.advanceTimersByTimeAsync(999);
    expect(r.calls).toHaveLength(2);
    await vi.advanceTimersByTimeAsync(1);
    expect(r.calls.map((t) => t - start)).toEqual([0, 400, 1400]);
    await poller.stop();
  });

  /** Rounds that end when the test says (`finish(n)` ends the one in progress, reporting n). */
  function heldRounds() {
    const calls: number[] = [];
    const pending: ((n: number) => void)[] = [];
    return {
      calls,
      round: () => {
        calls.push(Date.now());
        return new Promise<number>((resolve) => pending.push(resolve));
      },
      finish: (n = 0) => pending.shift()?.(n),
    };
  }

  it("drops the poll that was due when woken, even if the woken round outlasts it", async () => {
    const r = heldRounds();
    const poller = startPoller({ name: "t", pollMs: 1000, round: r.round, onError: () => undefined });
    const start = Date.now();
    await vi.advanceTimersByTimeAsync(0);
    r.finish();
    await vi.advanceTimersByTimeAsync(500);
    poller.wake();
    await vi.advanceTimersByTimeAsync(2000);
    r.finish();
    await vi.advanceTimersByTimeAsync(999);
    expect(r.calls.map((t) => t - start)).toEqual([0, 500]);
    await vi.advanceTimersByTimeAsync(1);
    expect(r.calls.map((t) => t - start)).toEqual([0, 500, 3500]);
    r.finish();
    await poller.stop();
  });

  it("runs one more round right after a round during which it was woken", async () => {
    const r = heldRounds();
    const poller = startPoller({ name: "t", pollMs: 1000, round: r.round, onError: () => undefined });
    const start = Date.now();
    await vi.advanceTimersByTimeAsync(100);
    poller.wake();
    poller.wake();
    await vi.advanceTimersByTimeAsync(100);
    expect(r.calls).toHaveLength(1);
    r.finish();
    await vi.advanceTimersByTimeAsync(0);
    expect(r.calls.map((t) => t - start)).toEqual([0, 200]);
    r.finish();
    await vi.advanceTimersByTimeAsync(999);
    expect(r.calls).toHaveLength(2);
    await vi.advanceTimersByTimeAsync(1);
    expect(r.calls.map((t) => t - start)).toEqual([0, 200, 1200]);
    r.finish();
    await poller.stop();
  });

  it("stop() waits for the round in progress and then runs none", async () => {
    let finish: (n: number) => void = () => undefined;
    let calls = 0;
    const round = () => {
      calls++;
      return new Promise<number>((resolve) => (finish = resolve));
    };
    const poller = startPoller({ name: "t", pollMs: 1000, round, onError: () => undefined });
    await vi.advanceTimersByTimeAsync(0);
    expect(calls).toBe(1);
    let stopped = false;
    const stopping = poller.stop().then(() => (stopped = true));
    await vi.advanceTimersByTimeAsync(5000);
    expect(stopped).toBe(false);
    finish(1);
    await stopping;
    poller.wake();
    await vi.advanceTimersByTimeAsync(5000);
    expect(calls).toBe(1);
  });

  it("reports a failed round and keeps polling", async () => {
    const errors: unknown[] = [];
    const results: (() => Promise<number>)[] = [
      () => Promise.reject(new Error("db down")),
      () => {
        throw new Error("thrown, not rejected");
      },
    ];
    let calls = 0;
    const round = () => {
      calls++;
      return (results.shift() ?? (() => Promise.resolve(0)))();
    };
    const poller = startPoller({
      name: "t",
      pollMs: 1000,
      round,
      onError: (err) => {
        errors.push(err);
        throw new Error("the logger itself failed");
      },
    });
    await vi.advanceTimersByTimeAsync(0);
    expect(errors.map((e) => (e as Error).message)).toEqual(["db down"]);
    await vi.advanceTimersByTimeAsync(999);
    expect(calls).toBe(1);
    await vi.advanceTimersByTimeAsync(1);
    expect(errors.map((e) => (e as Error).message)).toEqual(["db down", "thrown, not rejected"]);
    await vi.advanceTimersByTimeAsync(1000);
    expect(calls).toBe(3);
    await poller.stop();
  });
});
