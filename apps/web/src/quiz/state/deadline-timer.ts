// The timer that submits a running attempt at its deadline, on the server's clock (timer/clock.ts). The server
// closes an overdue attempt by itself too; this makes the page do it at zero, with every answer saved by then.

export interface DeadlineTimerOptions {
  /** The time left on the server's clock in ms; null without a deadline. */
  remaining(): number | null;
  /** Whether an attempt is being taken (only then is the timer armed). */
  active(): boolean;
  onDeadline(): void;
}

export class DeadlineTimer {
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly options: DeadlineTimerOptions) {}

  /** (Re)arms for the current deadline: at start, and whenever the deadline changes. */
  arm(): void {
    this.stop();
    const left = this.options.remaining();
    if (left === null || !this.options.active()) return;
    // setTimeout holds at most 2^31 - 1 ms (about 24 days); a longer limit is re-armed by the polls.
    this.timer = setTimeout(
      () => {
        const now = this.options.remaining();
        if (now !== null && now <= 0) this.options.onDeadline();
        else this.arm();
      },
      Math.min(Math.max(0, left), 2 ** 31 - 1),
    );
  }

  stop(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
  }
}
