// The test LMS's own RS256 keys (LTI core 1.3 section 6.1): a JWKS it serves, and a signer that writes the JWS by
// hand (RFC 7515 compact serialization) so that a test can sign any header it likes, the certification cases'
// odd headers (no kid, no alg) included.
import { createSign, generateKeyPairSync, randomUUID, type KeyObject } from "node:crypto";

export interface LmsKey {
  kid: string;
  privateKey: KeyObject;
  publicJwk: Record<string, unknown>;
}

export function makeKey(): LmsKey {
  const { privateKey, publicKey } = generateKeyPairSync("rsa", { modulusLength: 2048 });
  const kid = `lms-${randomUUID()}`;
  const jwk = publicKey.export({ format: "jwk" }) as Record<string, unknown>;
  return { kid, privateKey, publicJwk: { ...jwk, kid, alg: "RS256", use: "sig" } };
}

const b64 = (value: unknown) => Buffer.from(JSON.stringify(value)).toString("base64url");

/** A compact JWS over exactly `header` and `payload`, signed RS256 with `key` whatever the header says. */
export function signJws(payload: unknown, key: LmsKey, header?: Record<string, unknown>): string {
  const h = header ?? { alg: "RS256", typ: "JWT", kid: key.kid };
  const input = `${b64(h)}.${b64(payload)}`;
  const signature = createSign("RSA-SHA256").update(input).sign(key.privateKey).toString("base64url");
  return `${input}.${signature}`;
}
