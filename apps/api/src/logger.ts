// Structured JSON logs. Every line written while a request is being handled carries its request id, taken from
// the AsyncLocalStorage context that the request-id middleware opens (http/request-context.ts).
import { pino, type Logger } from "pino";
import { currentRequestId } from "./http/request-context.ts";

export type { Logger };

export function createLogger(level: string, destination?: pino.DestinationStream): Logger {
  return pino(
    {
      level,
      base: { service: "volumevisual-api" },
      timestamp: pino.stdTimeFunctions.isoTime,
      mixin() {
        const reqId = currentRequestId();
        return reqId ? { reqId } : {};
      },
    },
    destination,
  );
}

/**
 * Query parameters that carry secrets: the admin's one-time sign-in link (`token`), registration invites and the
 * LMS's registration token, the deep-linking and link set-up pickers' signed tokens (`t`), and what a platform sends
 * at login and launch. Any parameter whose name speaks of a token, key, secret or password counts too.
 */
const SECRET_PARAMS = new Set(["t", "token", "invite", "registration_token", "id_token", "state", "nonce", "code"]);
const SECRET_NAME = /token|secret|password|passwd|key|hint|invite|session|assertion|signature/i;

/** A request URL fit for the logs: the path and query with every secret parameter's value replaced. */
export function redactUrl(url: string): string {
  const q = url.indexOf("?");
  if (q < 0) return url;
  const params = url
    .slice(q + 1)
    .split("&")
    .map((pair) => {
      const eq = pair.indexOf("=");
      const raw = eq < 0 ? pair : pair.slice(0, eq);
      let name = raw;
      try {
        name = decodeURIComponent(raw.replace(/\+/g, " "));
      } catch {
        // A malformed name is logged as sent.
      }
      return eq >= 0 && (SECRET_PARAMS.has(name) || SECRET_NAME.test(name)) ? `${raw}=[redacted]` : pair;
    });
  return `${url.slice(0, q)}?${params.join("&")}`;
}
