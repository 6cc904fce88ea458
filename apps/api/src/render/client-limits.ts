// Per-client limits on work that is expensive to do: how many requests one client may have running or waiting at
// once. Signed-in users are counted by session, everyone else by address (the `trust proxy` setting in app.ts
// decides which address that is behind a proxy), so a class behind one school router is not one client.
import type { Request } from "express";
import type { Auth } from "../auth/session.ts";

export const clientKey = (req: Request, auth: Auth | null): string =>
  auth ? `session:${auth.sessionId}` : `address:${req.ip ?? "unknown"}`;

export class ClientLimiter {
  private readonly inFlight = new Map<string, number>();

  constructor(readonly perClient: number) {}

  /** A slot for `client`, released by calling what it returns; null when the client has `perClient` already. */
  take(client: string): (() => void) | null {
    const n = this.inFlight.get(client) ?? 0;
    if (n >= this.perClient) return null;
    this.inFlight.set(client, n + 1);
    let released = false;
    return () => {
      if (released) return;
      released = true;
      const left = (this.inFlight.get(client) ?? 1) - 1;
      if (left > 0) this.inFlight.set(client, left);
      else this.inFlight.delete(client);
    };
  }
}
