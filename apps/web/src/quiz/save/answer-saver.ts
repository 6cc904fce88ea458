// Saving every change of an answer, automatically: a crash or a closed tab loses at most 2 seconds of work, and there
// is no Save button (ARCHITECTURE.md, "Quiz player"). A change is saved after a short pause in editing (DEBOUNCE_MS),
// and at the latest MAX_WAIT_MS after the first unsaved change even while the student keeps editing; `flush` sends at
// once (on visibilitychange/pagehide, with keepalive so the request outlives the page, and before submit).
//
// Versions (apps/api quiz/save-answer.ts): each save carries the highest version this tab knows for the question
// plus one, so a tab that has not seen another tab's or device's newer save sends a lower version and the server
// refuses it (409 stale_version / version_conflict): the newer answer wins and the student is told. Saves of one
// question are sent one at a time (newest value when the previous one returns), except that `flush` with
// keepalive sends the newest value at once; a refusal of an older save that a newer one has overtaken is not a
// conflict. Network failures and server errors are retried with exponential backoff (1 s doubling to 30 s);
// each retry sends a fresh version, which the server accepts whether or not the lost request had landed.
import type { AnswerRecord, AnswerValue, SaveAnswerRequest } from "@volumevisual/quiz-schema";
import type { PutOutcome } from "../api/quiz-api.ts";
import type { AnswerBackup } from "./answer-backup.ts";

export const DEBOUNCE_MS = 700;
export const MAX_WAIT_MS = 2000;
export const MIN_BACKOFF_MS = 1000;
export const MAX_BACKOFF_MS = 30_000;

export type SaveStatus =
  | { kind: "saved"; at: number | null }
  | { kind: "saving" }
  /** The network is gone (or the server unreachable): kept here and retried. */
  | { kind: "offline"; retryAt: number }
  /** The server failed (5xx): retried. */
  | { kind: "retrying"; message: string; retryAt: number }
  /** The server refused a save for a reason a retry cannot fix (signed out, an invalid answer). */
  | { kind: "failed"; message: string }
  /** The attempt is submitted or its time is up: nothing more can be saved. */
  | { kind: "closed"; message: string };

export interface Clock {
  now(): number;
  setTimeout(fn: () => void, ms: number): unknown;
  clearTimeout(handle: unknown): void;
}

const realClock: Clock = {
  now: () => Date.now(),
  setTimeout: (fn, ms) => setTimeout(fn, ms),
  clearTimeout: (h) => clearTimeout(h as ReturnType<typeof setTimeout>),
};

export interface AnswerSaverOptions {
  put(questionId: string, request: SaveAnswerRequest, options: { keepalive: boolean }): Promise<PutOutcome>;
  clock?: Clock;
  backup?: AnswerBackup;
  onStatus?(status: SaveStatus): void;
  /** Another tab or device saved a newer answer for this question: reload it from the server and say so. */
  onStale?(questionId: string, message: string): void;
  /** The server closed the attempt (submitted elsewhere, or the deadline passed). */
  onClosed?(message: string): void;
  /** A save was acknowledged (the question's mark turns to "answered"). */
  onSaved?(questionId: string, version: number): void;
}

interface Entry {
  value: AnswerValue | null;
  /** Local change counter; `savedRev` is the change the server has. */
  rev: number;
  savedRev: number;
  /** The highest version the server has acknowledged or reported for this question. */
  serverVersion: number;
  /** The highest version this tab has sent. */
  sentVersion: number;
  inFlight: { version: number; rev: number } | null;
  timer: unknown;
  firstDirtyAt: number | null;
  /** A refused save waits for `retryNow` (signed out) instead of retrying by itself. */
  blocked: boolean;
}

export class AnswerSaver {
  private readonly entries = new Map<string, Entry>();
  private readonly clock: Clock;
  private failures = 0;
  private retryTimer: unknown = null;
  private retryAt = 0;
  private problem: { kind: "offline" | "retrying" | "failed"; message: string } | null = null;
  private closedMessage: string | null = null;
  private lastSavedAt: number | null = null;
  private lastStatus: string = "";
  private readonly idleWaiters: (() => void)[] = [];

  constructor(private readonly options: AnswerSaverOptions) {
    this.clock = options.clock ?? realClock;
  }

  /**
   * What the server holds (the attempt as loaded). Questions without unsaved changes take the server's version;
   * unsaved changes stay, so that a stale one still meets the server's refusal instead of quietly winning.
   * `replace` names questions whose local value is dropped for the server's (after a refusal).
   */
  load(records: readonly AnswerRecord[], replace: ReadonlySet<string> = new Set()): void {
    for (const r of records) {
      const e = this.entry(r.questionId);
      if (this.isDirty(e) && !replace.has(r.questionId)) continue;
      this.settle(e, r.value);
      e.serverVersion = Math.max(e.serverVersion, r.version);
    }
    for (const id of replace) {
      const e = this.entries.get(id);
      if (e && !records.some((r) => r.questionId === id)) this.settle(e, null);
    }
    this.emit();
  }

  /** Puts back changes a crash or a closed tab left unsaved on this device, where nobody has saved since. */
  restoreBackup(): string[] {
    const backup = this.options.backup;
    if (!backup) return [];
    const restored: string[] = [];
    for (const [questionId, saved] of Object.entries(backup.read())) {
      const e = this.entry(questionId);
      // The server holds nothing newer than what this device based its change on or sent itself.
      if (e.serverVersion <= Math.max(saved.baseVersion, saved.sentVersion)) {
        e.sentVersion = Math.max(e.sentVersion, saved.sentVersion);
        this.change(questionId, saved.value);
        restored.push(questionId);
      } else backup.remove(questionId);
    }
    return restored;
  }

  /** The value this tab shows for a question: its own unsaved change, or what the server has. */
  value(questionId: string): AnswerValue | null {
    return this.entries.get(questionId)?.value ?? null;
  }

  change(questionId: string, value: AnswerValue): void {
    if (this.closedMessage !== null) return;
    const e = this.entry(questionId);
    e.value = value;
    e.rev++;
    e.blocked = false;
    e.firstDirtyAt ??= this.clock.now();
    this.options.backup?.write(questionId, {
      value,
      baseVersion: e.serverVersion,
      sentVersion: e.sentVersion,
    });
    this.arm(questionId, e);
    this.emit();
  }

  /** Sends every unsaved change now; resolves when nothing is in flight or waiting (or it cannot be saved). */
  flush(options: { keepalive?: boolean } = {}): Promise<void> {
    const keepalive = options.keepalive ?? false;
    for (const [id, e] of this.entries) {
      if (!this.isDirty(e) || e.blocked) continue;
      this.disarm(e);
      // On the way out of the page the newest value cannot wait for the one in flight.
      if (e.inFlight && !(keepalive && e.inFlight.rev < e.rev)) continue;
      void this.send(id, e, keepalive);
    }
    return this.idle();
  }

  /** Resolves when nothing is waiting to be saved, or what is waiting cannot be saved now. */
  idle(): Promise<void> {
    if (this.settled()) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  /** Retry at once (the browser is back online, or the student asked). */
  retryNow(): void {
    if (this.retryTimer !== null) this.clock.clearTimeout(this.retryTimer);
    this.retryTimer = null;
    this.failures = 0;
    if (this.problem?.kind === "failed") this.problem = null;
    for (const e of this.entries.values()) e.blocked = false;
    void this.flush();
  }

  hasUnsaved(): boolean {
    return [...this.entries.values()].some((e) => this.isDirty(e));
  }

  unsavedQuestions(): string[] {
    return [...this.entries].filter(([, e]) => this.isDirty(e)).map(([id]) => id);
  }

  /** Stops saving for good (submitted); changes after this are ignored. */
  close(message: string): void {
    this.closedMessage = message;
    for (const e of this.entries.values()) this.disarm(e);
    if (this.retryTimer !== null) this.clock.clearTimeout(this.retryTimer);
    this.retryTimer = null;
    this.options.backup?.clear();
    this.emit();
  }

  status(): SaveStatus {
    if (this.closedMessage !== null) return { kind: "closed", message: this.closedMessage };
    if (this.problem?.kind === "failed") return { kind: "failed", message: this.problem.message };
    if (this.problem?.kind === "offline") return { kind: "offline", retryAt: this.retryAt };
    if (this.problem?.kind === "retrying")
      return { kind: "retrying", message: this.problem.message, retryAt: this.retryAt };
    if ([...this.entries.values()].some((e) => this.isDirty(e) || e.inFlight)) return { kind: "saving" };
    return { kind: "saved", at: this.lastSavedAt };
  }

  private entry(questionId: string): Entry {
    let e = this.entries.get(questionId);
    if (!e) {
      e = {
        value: null,
        rev: 0,
        savedRev: 0,
        serverVersion: 0,
        sentVersion: 0,
        inFlight: null,
        timer: null,
        firstDirtyAt: null,
        blocked: false,
      };
      this.entries.set(questionId, e);
    }
    return e;
  }

  private isDirty(e: Entry): boolean {
    return e.rev > e.savedRev;
  }

  private settle(e: Entry, value: AnswerValue | null): void {
    this.disarm(e);
    e.value = value;
    e.savedRev = e.rev;
    e.firstDirtyAt = null;
    e.blocked = false;
  }

  private arm(id: string, e: Entry): void {
    this.disarm(e);
    if (e.blocked || this.problem?.kind === "offline" || this.problem?.kind === "retrying") return;
    const sinceFirst = this.clock.now() - (e.firstDirtyAt ?? this.clock.now());
    const wait = Math.max(0, Math.min(DEBOUNCE_MS, MAX_WAIT_MS - sinceFirst));
    e.timer = this.clock.setTimeout(() => {
      e.timer = null;
      if (!e.inFlight) void this.send(id, e, false);
    }, wait);
  }

  private disarm(e: Entry): void {
    if (e.timer !== null) this.clock.clearTimeout(e.timer);
    e.timer = null;
  }

  private async send(id: string, e: Entry, keepalive: boolean): Promise<void> {
    if (e.value === null || this.closedMessage !== null) return;
    const version = Math.max(e.serverVersion, e.sentVersion) + 1;
    const rev = e.rev;
    e.sentVersion = version;
    if (!e.inFlight || e.inFlight.version < version) e.inFlight = { version, rev };
    this.options.backup?.write(id, { value: e.value, baseVersion: e.serverVersion, sentVersion: version });
    this.emit();
    const outcome = await this.options.put(id, { version, value: e.value }, { keepalive });
    if (e.inFlight?.version === version) e.inFlight = null;
    this.handle(id, e, version, rev, outcome);
    this.emit();
  }

  private handle(id: string, e: Entry, version: number, rev: number, outcome: PutOutcome): void {
    if (this.closedMessage !== null) return;
    const overtaken = e.sentVersion > version;
    switch (outcome.kind) {
      case "saved": {
        e.serverVersion = Math.max(e.serverVersion, outcome.version);
        if (rev > e.savedRev) e.savedRev = rev;
        this.lastSavedAt = this.clock.now();
        this.failures = 0;
        if (this.problem?.kind !== "failed") this.problem = null;
        if (!this.isDirty(e)) {
          e.firstDirtyAt = null;
          this.options.backup?.remove(id);
        } else if (!e.inFlight) {
          // Changed while this save was out: the newer value goes next, within the same deadline.
          e.firstDirtyAt ??= this.clock.now();
          this.arm(id, e);
        }
        this.options.onSaved?.(id, outcome.version);
        return;
      }
      case "stale": {
        if (overtaken) return;
        this.settle(e, e.value);
        this.options.backup?.remove(id);
        this.options.onStale?.(id, outcome.message);
        return;
      }
      case "closed":
        this.close(outcome.message);
        this.options.onClosed?.(outcome.message);
        return;
      case "offline":
      case "retry": {
        if (overtaken) return;
        this.failures++;
        const delay = Math.min(MAX_BACKOFF_MS, MIN_BACKOFF_MS * 2 ** (this.failures - 1));
        this.problem =
          outcome.kind === "offline"
            ? { kind: "offline", message: "offline" }
            : { kind: "retrying", message: outcome.message };
        this.scheduleRetry(delay);
        return;
      }
      case "rejected": {
        e.blocked = true;
        this.problem = { kind: "failed", message: outcome.message };
        return;
      }
    }
  }

  private scheduleRetry(delay: number): void {
    if (this.retryTimer !== null) this.clock.clearTimeout(this.retryTimer);
    this.retryAt = this.clock.now() + delay;
    this.retryTimer = this.clock.setTimeout(() => {
      this.retryTimer = null;
      for (const [id, e] of this.entries)
        if (this.isDirty(e) && !e.inFlight && !e.blocked) {
          this.disarm(e);
          void this.send(id, e, false);
        }
    }, delay);
  }

  /** Nothing in flight, and nothing waiting that could be sent now. */
  private settled(): boolean {
    if (this.closedMessage !== null) return true;
    return [...this.entries.values()].every(
      (e) => e.inFlight === null && (!this.isDirty(e) || e.blocked || this.problem !== null),
    );
  }

  private emit(): void {
    const status = this.status();
    const key = JSON.stringify(status);
    if (key !== this.lastStatus) {
      this.lastStatus = key;
      this.options.onStatus?.(status);
    }
    if (this.settled()) for (const resolve of this.idleWaiters.splice(0)) resolve();
  }
}
