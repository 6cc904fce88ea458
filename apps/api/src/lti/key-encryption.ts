// The tool's private keys at rest (LtiToolKey.privateJwk): with LTI_KEY_ENCRYPTION_KEY set, each is stored sealed
// with AES-256-GCM under that key, bound to its kid (the additional authenticated data), so a copy of the database
// (a backup, a dump, DATA_DIR) alone cannot sign as the tool. Keys stored before the variable was set stay
// readable and are sealed at the next start (lti/keys.ts sealToolKeys).
import { createCipheriv, createDecipheriv, randomBytes } from "node:crypto";
import type { JWK } from "jose";
import { z } from "zod";

export const SealedJwkSchema = z.object({
  sealed: z.literal("A256GCM"),
  iv: z.string(),
  tag: z.string(),
  data: z.string(),
});
export type SealedJwk = z.infer<typeof SealedJwkSchema>;

export class KeyEncryptionError extends Error {
  override name = "KeyEncryptionError";
}

export const isSealed = (stored: unknown): stored is SealedJwk => SealedJwkSchema.safeParse(stored).success;

export function sealJwk(jwk: JWK, key: Buffer, kid: string): SealedJwk {
  const iv = randomBytes(12);
  const cipher = createCipheriv("aes-256-gcm", key, iv);
  cipher.setAAD(Buffer.from(kid, "utf8"));
  const data = Buffer.concat([cipher.update(JSON.stringify(jwk), "utf8"), cipher.final()]);
  return {
    sealed: "A256GCM",
    iv: iv.toString("base64"),
    tag: cipher.getAuthTag().toString("base64"),
    data: data.toString("base64"),
  };
}

/** The private JWK as stored: sealed (needs the key it was sealed with) or, from before encryption, plain. */
export function openJwk(stored: unknown, key: Buffer | null, kid: string): JWK {
  if (!isSealed(stored)) return stored as JWK;
  if (!key)
    throw new KeyEncryptionError(
      "The tool's private keys are encrypted, and LTI_KEY_ENCRYPTION_KEY is not set; set it to the key they were encrypted with.",
    );
  try {
    const decipher = createDecipheriv("aes-256-gcm", key, Buffer.from(stored.iv, "base64"));
    decipher.setAAD(Buffer.from(kid, "utf8"));
    decipher.setAuthTag(Buffer.from(stored.tag, "base64"));
    const plain = Buffer.concat([decipher.update(Buffer.from(stored.data, "base64")), decipher.final()]);
    return JSON.parse(plain.toString("utf8")) as JWK;
  } catch {
    throw new KeyEncryptionError(
      `LTI_KEY_ENCRYPTION_KEY does not open the tool's stored key ${kid}; set it to the key the keys were encrypted with.`,
    );
  }
}
