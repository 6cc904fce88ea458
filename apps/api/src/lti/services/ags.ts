// Assignment and Grade Services 2.0: line items (section 3.2, the line item service) found or created per
// placement, and scores (section 3.4, the score publish service) posted to `<line item>/scores`.
import { z } from "zod";
import type { Db } from "../../db/client.ts";
import { nextLink, safeJson, serviceCall, ServiceError, SCOPES, type ServicePlatform } from "./token.ts";

export const MEDIA = {
  lineItem: "application/vnd.ims.lis.v2.lineitem+json",
  lineItemContainer: "application/vnd.ims.lis.v2.lineitemcontainer+json",
  score: "application/vnd.ims.lis.v1.score+json",
} as const;

/** AGS 2.0 section 3.2.x (line item media type). */
export const LineItemSchema = z.looseObject({
  id: z.string().min(1),
  scoreMaximum: z.number().optional(),
  label: z.string().optional(),
  resourceId: z.string().optional(),
  resourceLinkId: z.string().optional(),
  tag: z.string().optional(),
});

/** AGS 2.0 section 3.4 (score publish service media type). */
export const ScoreSchema = z.object({
  userId: z.string().min(1),
  scoreGiven: z.number().min(0).optional(),
  scoreMaximum: z.number().positive().optional(),
  comment: z.string().optional(),
  timestamp: z.iso.datetime({ offset: true }),
  activityProgress: z.enum(["Initialized", "Started", "InProgress", "Submitted", "Completed"]),
  gradingProgress: z.enum(["FullyGraded", "Pending", "PendingManual", "Failed", "NotReady"]),
});
export type Score = z.infer<typeof ScoreSchema>;

export interface PlacementServices {
  placementId: string;
  resourceLinkId: string;
  title: string;
  quizId: string;
  scoreMaximum: number;
  lineItemsUrl: string | null;
  lineItemUrl: string | null;
  scopes: readonly string[];
}

/** `url` with extra query parameters, keeping the ones it has (AGS 2.0 section 3.2: filters on the container). */
function withQuery(url: string, params: Record<string, string>): string {
  const u = new URL(url);
  for (const [k, v] of Object.entries(params)) u.searchParams.set(k, v);
  return u.toString();
}

/** AGS 2.0 section 3.4: the score endpoint is the line item URL with /scores appended to its path. */
export function scoresUrl(lineItemUrl: string): string {
  const u = new URL(lineItemUrl);
  u.pathname = `${u.pathname.replace(/\/+$/, "")}/scores`;
  return u.toString();
}

/**
 * The placement's line item: the one the platform named in the launch (made from the deep-linking lineItem), else
 * one found in the container by resource link, else a new one. The URL is remembered for the next scores.
 */
export async function ensureLineItem(db: Db, platform: ServicePlatform, p: PlacementServices): Promise<string> {
  if (p.lineItemUrl) return p.lineItemUrl;
  if (!p.lineItemsUrl)
    throw new ServiceError("the LMS offers no grade service for this link (no line item in its launches)");
  const canWrite = p.scopes.includes(SCOPES.lineItem);
  const readScope = canWrite ? SCOPES.lineItem : SCOPES.lineItemReadonly;
  if (!canWrite && !p.scopes.includes(SCOPES.lineItemReadonly))
    throw new ServiceError("the LMS does not let VolumeVisual read or create gradebook columns for this link");

  // One line item per placement even when several workers (or API processes) send its first grades at once.
  return db.$transaction(
    async (tx) => {
      await tx.$queryRaw`SELECT 1 AS locked FROM pg_advisory_xact_lock(hashtextextended(${`volumevisual:line-item:${p.placementId}`}, 7))`;
      const fresh = await tx.ltiResourceLinkServices.findUnique({ where: { resourceLinkId: p.placementId } });
      if (fresh?.lineItemUrl) return fresh.lineItemUrl;
      const found =
        (await findLineItem(db, platform, p, readScope)) ?? (await createLineItem(db, platform, p, canWrite));
      await tx.ltiResourceLinkServices.update({
        where: { resourceLinkId: p.placementId },
        data: { lineItemUrl: found },
      });
      return found;
    },
    { maxWait: 60_000, timeout: 120_000 },
  );
}

async function findLineItem(
  db: Db,
  platform: ServicePlatform,
  p: PlacementServices,
  readScope: string,
): Promise<string | null> {
  let page: string | null = withQuery(p.lineItemsUrl!, { resource_link_id: p.resourceLinkId });
  for (let n = 0; page && n < 20; n++) {
    const res = await serviceCall(db, platform, [readScope], page, { accept: MEDIA.lineItemContainer });
    const text = await res.text();
    if (!res.ok) throw new ServiceError(`listing line items answered ${res.status}: ${text.slice(0, 300)}`, res.status);
    const items = z.array(LineItemSchema).safeParse(safeJson(text));
    if (!items.success) throw new ServiceError("the line item container is not a list of line items", res.status);
    const found = items.data.find((i) => i.resourceLinkId === p.resourceLinkId);
    if (found) return found.id;
    page = nextLink(res);
  }
  return null;
}

async function createLineItem(
  db: Db,
  platform: ServicePlatform,
  p: PlacementServices,
  canWrite: boolean,
): Promise<string> {
  if (!canWrite)
    throw new ServiceError("this link has no gradebook column and the LMS does not let VolumeVisual make one");
  const res = await serviceCall(db, platform, [SCOPES.lineItem], p.lineItemsUrl!, {
    method: "POST",
    accept: MEDIA.lineItem,
    contentType: MEDIA.lineItem,
    body: {
      scoreMaximum: p.scoreMaximum,
      label: p.title,
      resourceId: `quiz:${p.quizId}`,
      resourceLinkId: p.resourceLinkId,
      tag: "volumevisual-quiz",
    },
  });
  const text = await res.text();
  if (!res.ok)
    throw new ServiceError(`creating the line item answered ${res.status}: ${text.slice(0, 300)}`, res.status);
  const item = LineItemSchema.safeParse(safeJson(text));
  if (!item.success) throw new ServiceError("the LMS made a line item but did not say where", res.status);
  return item.data.id;
}

/** Posts one score (AGS 2.0 section 3.4); any 2xx is success. */
export async function postScore(db: Db, platform: ServicePlatform, lineItemUrl: string, score: Score): Promise<number> {
  const body = ScoreSchema.parse(score);
  const res = await serviceCall(db, platform, [SCOPES.score], scoresUrl(lineItemUrl), {
    method: "POST",
    contentType: MEDIA.score,
    body,
  });
  const text = await res.text();
  if (!res.ok) throw new ServiceError(`the LMS answered ${res.status}: ${text.slice(0, 300)}`, res.status);
  return res.status;
}
