// The tool's own RS256 keys (LTI core 1.3 section 6.1, Security Framework 6.3): generated on first start, stored in
// Postgres, published with their `kid` at /lti/jwks. Rotation makes a new signing key and retires the old one,
// which stays published for KEY_GRACE_MS so anything signed just before the rotation (a deep-linking response in
// flight, a client assertion, a platform's cached key set) still verifies.
import { randomBytes } from "node:crypto";
import {
  calculateJwkThumbprint,
  createLocalJWKSet,
  exportJWK,
  generateKeyPair,
  importJWK,
  jwtVerify,
  SignJWT,
  type CryptoKey,
  type JWK,
  type JWTPayload,
} from "jose";
import { ConfigError } from "../config.ts";
import { sql, type Db } from "../db/client.ts";
import { isSealed, KeyEncryptionError, openJwk, sealJwk } from "./key-encryption.ts";

/** How long a retired key stays in the published set: longer than any platform caches a tool's JWKS. */
export const KEY_GRACE_MS = 7 * 24 * 60 * 60 * 1000;
/** How long a process keeps using the signing key it read (another process may have rotated meanwhile). */
const SIGNING_CACHE_MS = 30_000;

export interface ToolKeyInfo {
  kid: string;
  createdAt: Date;
  retiredAt: Date | null;
}

interface Signing {
  kid: string;
  key: CryptoKey;
  until: number;
}
const signingCache = new WeakMap<Db, Signing>();
/** The key that seals private keys at rest (LTI_KEY_ENCRYPTION_KEY), per database; none: stored plain, as before. */
const sealingKeys = new WeakMap<Db, Buffer>();

/** From now on, private keys written through `db` are sealed with `key`, and sealed ones are opened with it. */
export function useKeyEncryption(db: Db, key: Buffer | null): void {
  if (key) sealingKeys.set(db, key);
  else sealingKeys.delete(db);
  signingCache.delete(db);
}

async function newKeyRow(db: Db): Promise<{ kid: string; publicJwk: JWK; privateJwk: object }> {
  const { publicKey, privateKey } = await generateKeyPair("RS256", { modulusLength: 2048, extractable: true });
  const publicJwk = await exportJWK(publicKey);
  const privateJwk = await exportJWK(privateKey);
  const kid = await calculateJwkThumbprint(publicJwk);
  const meta = { kid, alg: "RS256", use: "sig" };
  const key = sealingKeys.get(db);
  const stored = { ...privateJwk, ...meta };
  return { kid, publicJwk: { ...publicJwk, ...meta }, privateJwk: key ? sealJwk(stored, key, kid) : stored };
}

/**
 * At start: checks that every stored private key opens (a ConfigError otherwise: a wrong or missing
 * LTI_KEY_ENCRYPTION_KEY must stop the server at once, not the first launch), and seals the ones stored plain when
 * a key is set. Returns how many it sealed.
 */
export async function sealToolKeys(db: Db): Promise<number> {
  const key = sealingKeys.get(db) ?? null;
  const rows = await db.ltiToolKey.findMany({ select: { kid: true, privateJwk: true } });
  let sealed = 0;
  for (const row of rows) {
    let jwk: JWK;
    try {
      jwk = openJwk(row.privateJwk, key, row.kid);
    } catch (err) {
      if (err instanceof KeyEncryptionError) throw new ConfigError(err.message);
      throw err;
    }
    if (key && !isSealed(row.privateJwk)) {
      await db.ltiToolKey.update({ where: { kid: row.kid }, data: { privateJwk: sealJwk(jwk, key, row.kid) } });
      sealed++;
    }
  }
  return sealed;
}

/** Makes the first key if there is none. Safe when several API processes start at once (advisory lock). */
export async function ensureToolKey(db: Db): Promise<void> {
  const client = await sql(db).connect();
  try {
    await client.query("BEGIN");
    await client.query("SELECT pg_advisory_xact_lock(hashtext('volumevisual:lti-tool-keys'))");
    const { rows } = await client.query(`SELECT kid FROM "LtiToolKey" WHERE "retiredAt" IS NULL LIMIT 1`);
    if (rows.length === 0) {
      const k = await newKeyRow(db);
      await client.query(`INSERT INTO "LtiToolKey" (kid, "publicJwk", "privateJwk") VALUES ($1, $2, $3)`, [
        k.kid,
        JSON.stringify(k.publicJwk),
        JSON.stringify(k.privateJwk),
      ]);
    }
    await client.query("COMMIT");
  } catch (err) {
    await client.query("ROLLBACK").catch(() => undefined);
    throw err;
  } finally {
    client.release();
  }
}

/** A new signing key; the previous ones are retired (still published for KEY_GRACE_MS, then removed). */
export async function rotateToolKey(db: Db): Promise<ToolKeyInfo> {
  const k = await newKeyRow(db);
  const row = await db.$transaction(async (tx) => {
    await tx.$queryRaw`SELECT 1 AS locked FROM pg_advisory_xact_lock(hashtext('volumevisual:lti-tool-keys'))`;
    await tx.ltiToolKey.updateMany({ where: { retiredAt: null }, data: { retiredAt: new Date() } });
    await tx.ltiToolKey.deleteMany({ where: { retiredAt: { lt: new Date(Date.now() - KEY_GRACE_MS) } } });
    return tx.ltiToolKey.create({
      data: { kid: k.kid, publicJwk: k.publicJwk, privateJwk: k.privateJwk },
    });
  });
  signingCache.delete(db);
  return { kid: row.kid, createdAt: row.createdAt, retiredAt: null };
}

export async function listToolKeys(db: Db): Promise<ToolKeyInfo[]> {
  return db.ltiToolKey.findMany({
    where: publishedWhere(),
    orderBy: { createdAt: "desc" },
    select: { kid: true, createdAt: true, retiredAt: true },
  });
}

const publishedWhere = () => ({
  OR: [{ retiredAt: null }, { retiredAt: { gt: new Date(Date.now() - KEY_GRACE_MS) } }],
});

/** The public key set: the signing key and every key retired within the grace period. */
export async function publicJwks(db: Db): Promise<{ keys: JWK[] }> {
  const rows = await db.ltiToolKey.findMany({ where: publishedWhere(), orderBy: { createdAt: "desc" } });
  return { keys: rows.map((r) => r.publicJwk as JWK) };
}

async function signing(db: Db): Promise<Signing> {
  const cached = signingCache.get(db);
  if (cached && cached.until > Date.now()) return cached;
  let row = await db.ltiToolKey.findFirst({ where: { retiredAt: null }, orderBy: { createdAt: "desc" } });
  if (!row) {
    await ensureToolKey(db);
    row = await db.ltiToolKey.findFirstOrThrow({ where: { retiredAt: null }, orderBy: { createdAt: "desc" } });
  }
  const key = (await importJWK(openJwk(row.privateJwk, sealingKeys.get(db) ?? null, row.kid), "RS256")) as CryptoKey;
  const s = { kid: row.kid, key, until: Date.now() + SIGNING_CACHE_MS };
  signingCache.set(db, s);
  return s;
}

/** Signs a JWT with the tool's current key (RS256, `kid` in the header, a fresh `jti`). */
export async function signToolJwt(
  db: Db,
  payload: JWTPayload,
  options: { expiresInSeconds: number; typ?: string },
): Promise<string> {
  const { kid, key } = await signing(db);
  return new SignJWT(payload)
    .setProtectedHeader({ alg: "RS256", kid, typ: options.typ ?? "JWT" })
    .setIssuedAt()
    .setExpirationTime(Math.floor(Date.now() / 1000) + options.expiresInSeconds)
    .setJti(randomBytes(16).toString("base64url"))
    .sign(key);
}

/** Verifies a JWT this tool signed for itself (deep-linking picks, link set-up), by any published key. */
export async function verifyToolJwt(db: Db, token: string, audience: string): Promise<JWTPayload> {
  const jwks = createLocalJWKSet(await publicJwks(db));
  const { payload } = await jwtVerify(token, jwks, { audience, algorithms: ["RS256"] });
  return payload;
}
