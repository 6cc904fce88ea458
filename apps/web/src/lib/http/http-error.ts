// A failed API call as the server states it: `{ "error": { "code", "message" } }` with the matching status
// (apps/api http/errors.ts). Every fetch of the web app turns a reply that is not ok into one of these.
export class HttpError extends Error {
  override name = "HttpError";
  constructor(
    readonly status: number,
    message: string,
    readonly code: string = "http_error",
  ) {
    super(message);
  }
}

/** The HttpError a reply that is not ok stands for; a body that is not the API's error JSON still gives one. */
export async function errorOf(res: Response): Promise<HttpError> {
  try {
    const body = (await res.json()) as { error?: { code?: string; message?: string } };
    return new HttpError(res.status, body.error?.message ?? `The server answered ${res.status}.`, body.error?.code);
  } catch {
    return new HttpError(res.status, `The server answered ${res.status} ${res.statusText}.`);
  }
}
