// Platforms (LMS registrations) and their deployments, any number of them: the one store behind the admin page,
// `npm run lti -- platform ...` and dynamic registration. Every input is validated here, once.
import { storableText } from "@volumevisual/quiz-schema";
import { z } from "zod";
import type { Db } from "../db/client.ts";
import { retryOnUniqueViolation } from "../db/retry.ts";
import { forgetFrameAncestors } from "./frame-ancestors.ts";

const httpUrl = z
  .string()
  .trim()
  .refine((s) => URL.canParse(s) && /^https?:$/.test(new URL(s).protocol), "must be an http(s) URL");

export const PlatformInputSchema = z.object({
  issuer: httpUrl,
  clientId: storableText(z.string().trim().min(1, "is required").max(255)),
  name: storableText(z.string().trim().max(120)).default(""),
  authUrl: httpUrl,
  tokenUrl: httpUrl,
  jwksUrl: httpUrl,
  tokenAudience: httpUrl.optional(),
  deploymentIds: z.array(storableText(z.string().trim().min(1).max(255))).default([]),
  source: z.enum(["cli", "admin", "dynamic"]),
  productFamily: z.string().max(60).default(""),
});
export type PlatformInput = z.input<typeof PlatformInputSchema>;

export interface PlatformView {
  id: string;
  issuer: string;
  clientId: string;
  name: string;
  authUrl: string;
  tokenUrl: string;
  jwksUrl: string;
  tokenAudience: string | null;
  source: string;
  productFamily: string;
  createdAt: Date;
  deployments: { id: string; deploymentId: string; label: string }[];
}

const include = { deployments: { orderBy: { createdAt: "asc" as const } } };

function view(p: Omit<PlatformView, "deployments"> & { deployments: PlatformView["deployments"] }): PlatformView {
  return {
    id: p.id,
    issuer: p.issuer,
    clientId: p.clientId,
    name: p.name,
    authUrl: p.authUrl,
    tokenUrl: p.tokenUrl,
    jwksUrl: p.jwksUrl,
    tokenAudience: p.tokenAudience,
    source: p.source,
    productFamily: p.productFamily,
    createdAt: p.createdAt,
    deployments: p.deployments.map((d) => ({ id: d.id, deploymentId: d.deploymentId, label: d.label })),
  };
}

export class PlatformError extends Error {
  override name = "PlatformError";
}

/**
 * Adds a platform and the deployments given. The administrator (admin page, `npm run lti`) may update the one with
 * the same issuer and client id; dynamic registration never does: an issuer + client id pair names one
 * registration, and whoever registers again with one that exists could otherwise swap its keys and speak for its
 * users.
 */
export async function savePlatform(db: Db, input: PlatformInput): Promise<PlatformView> {
  const parsed = PlatformInputSchema.safeParse(input);
  if (!parsed.success) {
    const issue = parsed.error.issues[0];
    throw new PlatformError(`${issue?.path.join(".") ?? "input"} ${issue?.message ?? "is invalid"}`);
  }
  const p = parsed.data;
  const data = {
    name: p.name,
    authUrl: p.authUrl,
    tokenUrl: p.tokenUrl,
    jwksUrl: p.jwksUrl,
    tokenAudience: p.tokenAudience ?? null,
    source: p.source,
    productFamily: p.productFamily,
  };
  const row =
    p.source === "dynamic"
      ? await db.ltiPlatform
          .create({ data: { issuer: p.issuer, clientId: p.clientId, ...data } })
          .catch((err: unknown) => {
            if ((err as { code?: string }).code === "P2002")
              throw new PlatformError(
                `${p.issuer} with client id ${p.clientId} is registered already; an administrator can change or remove it on the admin page`,
              );
            throw err;
          })
      : await retryOnUniqueViolation(() =>
          db.ltiPlatform.upsert({
            where: { issuer_clientId: { issuer: p.issuer, clientId: p.clientId } },
            create: { issuer: p.issuer, clientId: p.clientId, ...data },
            update: data,
          }),
        );
  for (const deploymentId of p.deploymentIds) await addDeployment(db, row.id, deploymentId);
  forgetFrameAncestors(db);
  return getPlatform(db, row.id);
}

export async function getPlatform(db: Db, id: string): Promise<PlatformView> {
  const row = await db.ltiPlatform.findUnique({ where: { id }, include });
  if (!row) throw new PlatformError("No such platform.");
  return view(row);
}

export async function listPlatforms(db: Db): Promise<PlatformView[]> {
  const rows = await db.ltiPlatform.findMany({ orderBy: [{ issuer: "asc" }, { clientId: "asc" }], include });
  return rows.map(view);
}

export async function addDeployment(db: Db, platformId: string, deploymentId: string, label = ""): Promise<void> {
  const parsed = storableText(z.string().trim().min(1).max(255)).safeParse(deploymentId);
  if (!parsed.success) throw new PlatformError(`deployment id ${parsed.error.issues[0]?.message ?? "is invalid"}`);
  const id = parsed.data;
  await retryOnUniqueViolation(() =>
    db.ltiDeployment.upsert({
      where: { platformId_deploymentId: { platformId, deploymentId: id } },
      create: { platformId, deploymentId: id, label },
      update: label ? { label } : {},
    }),
  );
}

export async function removeDeployment(db: Db, platformId: string, deploymentId: string): Promise<boolean> {
  const { count } = await db.ltiDeployment.deleteMany({ where: { platformId, deploymentId } });
  return count > 0;
}

/** Removes a platform and its deployments. Its courses, users and grades stay (they are the school's records). */
export async function removePlatform(db: Db, id: string): Promise<boolean> {
  const { count } = await db.ltiPlatform.deleteMany({ where: { id } });
  forgetFrameAncestors(db);
  return count > 0;
}

/** The platform registrations for an issuer, optionally one client id (login initiation, Security 5.1.1.1). */
export async function platformsFor(db: Db, issuer: string, clientId?: string) {
  return db.ltiPlatform.findMany({
    where: { issuer, ...(clientId ? { clientId } : {}) },
    orderBy: { createdAt: "asc" },
  });
}
