/** A file as the browser hands it over: its name (a path inside a dropped folder or zip) and its bytes. */
export interface NamedBytes {
  name: string;
  bytes: Uint8Array;
}
