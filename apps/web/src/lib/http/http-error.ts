// A failed API call as the server states it: `{ "error": { "code", "message", "details"? } }` with the matching
// status (apps/api http/errors.ts). Every fetch of the web app turns a reply that is not ok into one of these;
// `details` is the error's structured part where a route gives one (e.g. why a publish was refused), to be parsed
// with the shared schema the route documents before use.
export class HttpError extends Error {
  override name = "HttpError";
  constructor(
    readonly status: number,
    message: string,
    readonly code: string = "http_error",
    readonly details: unknown = undefined,
  ) {
    super(message);
  }
}

/** The HttpError a reply that is not ok stands for; a body that is not the API's error JSON still gives one. */
export async function errorOf(res: Response): Promise<HttpError> {
  try {
    const body = (await res.json()) as { error?: { code?: string; message?: string; details?: unknown } };
    return new HttpError(
      res.status,
      body.error?.message ?? `The server answered ${res.status}.`,
      body.error?.code,
      body.error?.details,
    );
  } catch {
    return new HttpError(res.status, `The server answered ${res.status} ${res.statusText}.`);
  }
}
