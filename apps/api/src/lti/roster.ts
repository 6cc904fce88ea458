// The course roster from Names and Role Provisioning Services 2.0: the membership container (section 2.2, media type
// application/vnd.ims.lti-nrps.v2.membershipcontainer+json), paged with Link rel="next" (section 2.4.2), stored in
// RosterMember for the placement settings page (accommodations). Members the platform no longer lists are marked
// deleted, never removed (their grades stay meaningful). A staff launch refreshes it in the background, at most every
// ROSTER_REFRESH_MS, and with it the course's LMS groups when the launch offers the Course Groups Service
// (lti/groups.ts); staff can ask for a roster refresh at any time.
import {
  DISPLAY_NAME_MAX,
  hasUnstorableCharacter,
  replaceUnstorable,
  truncateText,
  type CourseRole,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import type { Db } from "../db/client.ts";
import type { GroupsClaim } from "./claims.ts";
import { syncGroups } from "./groups.ts";
import { mapRoles } from "./roles.ts";
import { nextLink, safeJson, serviceCall, ServiceError, SCOPES } from "./services/token.ts";

export const ROSTER_REFRESH_MS = 10 * 60 * 1000;
const MEDIA = "application/vnd.ims.lti-nrps.v2.membershipcontainer+json";
const MAX_PAGES = 200;

/**
 * A name from the roster, as the launch's names (lti/claims.ts displayNameOf): at most DISPLAY_NAME_MAX characters.
 * Characters Postgres cannot store become U+FFFD: a roster has no person to tell, and one odd name must not stop
 * the whole course's sync.
 */
const rosterName = z.string().transform((s) => truncateText(replaceUnstorable(s), DISPLAY_NAME_MAX));

/** NRPS 2.0 section 2.2 (membership container) and 2.3 (member). */
export const MemberSchema = z.looseObject({
  user_id: z
    .string()
    .min(1)
    .max(255)
    .refine((s) => !hasUnstorableCharacter(s)),
  status: z.enum(["Active", "Inactive", "Deleted"]).default("Active"),
  name: rosterName.optional(),
  given_name: rosterName.optional(),
  family_name: rosterName.optional(),
  email: z
    .string()
    .max(254)
    .refine((s) => !hasUnstorableCharacter(s))
    .optional()
    .catch(undefined),
  roles: z.array(z.string().refine((s) => !hasUnstorableCharacter(s))).default([]),
});
export const MembershipContainerSchema = z.looseObject({
  id: z.string().optional(),
  context: z.looseObject({ id: z.string() }).optional(),
  members: z.array(z.unknown()),
});

export interface RosterEntry {
  subject: string;
  userId: string | null;
  displayName: string;
  email: string | null;
  role: CourseRole;
  ltiRoles: string[];
  status: "active" | "inactive" | "deleted";
}

export interface Roster {
  syncedAt: Date | null;
  error: string | null;
  members: RosterEntry[];
}

/** Fetches every page of the course's membership and stores it; returns how many members came. */
export async function syncRoster(db: Db, courseId: string): Promise<number> {
  const ctx = await db.ltiContext.findUnique({
    where: { courseId },
    include: { deployment: { include: { platform: true } } },
  });
  if (!ctx?.membershipsUrl) throw new ServiceError("the LMS offers no roster service for this course");
  const platform = ctx.deployment.platform;
  try {
    const members = new Map<string, z.infer<typeof MemberSchema>>();
    let page: string | null = ctx.membershipsUrl;
    for (let n = 0; page && n < MAX_PAGES; n++) {
      const res = await serviceCall(db, platform, [SCOPES.memberships], page, { accept: MEDIA });
      const text = await res.text();
      if (!res.ok)
        throw new ServiceError(`the roster service answered ${res.status}: ${text.slice(0, 300)}`, res.status);
      const container = MembershipContainerSchema.safeParse(safeJson(text));
      if (!container.success) throw new ServiceError("the roster service did not answer with a membership container");
      for (const raw of container.data.members) {
        const m = MemberSchema.safeParse(raw);
        if (m.success) members.set(m.data.user_id, m.data);
      }
      page = nextLink(res);
    }
    const now = new Date();
    await db.$transaction(async (tx) => {
      for (const m of members.values()) {
        const displayName = truncateText(
          m.name?.trim() || [m.given_name, m.family_name].filter((s) => s?.trim()).join(" ") || m.email || m.user_id,
          DISPLAY_NAME_MAX,
        );
        const data = {
          displayName,
          givenName: m.given_name ?? "",
          familyName: m.family_name ?? "",
          email: m.email ?? null,
          ltiRoles: m.roles,
          role: mapRoles(m.roles),
          status:
            m.status === "Active"
              ? ("active" as const)
              : m.status === "Inactive"
                ? ("inactive" as const)
                : ("deleted" as const),
          syncedAt: now,
        };
        await tx.rosterMember.upsert({
          where: { courseId_subject: { courseId, subject: m.user_id } },
          create: { courseId, subject: m.user_id, ...data },
          update: data,
        });
      }
      await tx.rosterMember.updateMany({
        where: { courseId, syncedAt: { lt: now } },
        data: { status: "deleted" },
      });
      await tx.ltiContext.update({ where: { courseId }, data: { rosterSyncedAt: now, rosterError: null } });
    });
    return members.size;
  } catch (err) {
    const message = err instanceof Error ? err.message : String(err);
    await db.ltiContext.update({ where: { courseId }, data: { rosterError: message.slice(0, 500) } });
    throw err;
  }
}

export async function readRoster(db: Db, courseId: string): Promise<Roster> {
  const [ctx, rows, course] = await Promise.all([
    db.ltiContext.findUnique({ where: { courseId }, select: { rosterSyncedAt: true, rosterError: true } }),
    db.rosterMember.findMany({ where: { courseId }, orderBy: [{ familyName: "asc" }, { displayName: "asc" }] }),
    db.course.findUniqueOrThrow({ where: { id: courseId }, select: { issuer: true, clientId: true } }),
  ]);
  // A member's user id is the `sub` of their launches through this course's registration, and no other's.
  const users = await db.user.findMany({
    where: { issuer: course.issuer, clientId: course.clientId, subject: { in: rows.map((r) => r.subject) } },
    select: { id: true, subject: true },
  });
  const idOf = new Map(users.map((u) => [u.subject, u.id]));
  return {
    syncedAt: ctx?.rosterSyncedAt ?? null,
    error: ctx?.rosterError ?? null,
    members: rows.map((r) => ({
      subject: r.subject,
      userId: idOf.get(r.subject) ?? null,
      displayName: r.displayName,
      email: r.email,
      role: r.role,
      ltiRoles: r.ltiRoles,
      status: r.status,
    })),
  };
}

const syncing = new Set<string>();

/** After a staff launch of a course with a roster service: refresh it in the background if it is stale. */
export function startRosterSync(
  ctx: Pick<AppContext, "db" | "log">,
  launch: { courseId: string; role: CourseRole; launch: { nrps: unknown; groups?: GroupsClaim | null } },
): void {
  if (!launch.launch.nrps || launch.role === "student" || syncing.has(launch.courseId)) return;
  const db = ctx.db();
  syncing.add(launch.courseId);
  void (async () => {
    const c = await db.ltiContext.findUnique({
      where: { courseId: launch.courseId },
      select: { rosterSyncedAt: true },
    });
    if (c?.rosterSyncedAt && Date.now() - c.rosterSyncedAt.getTime() < ROSTER_REFRESH_MS) return;
    const n = await syncRoster(db, launch.courseId);
    ctx.log.info({ courseId: launch.courseId, members: n }, "roster synced from the LMS");
    // The groups service's URLs come with each launch and are not stored, so only a launch can refresh groups.
    const groups = launch.launch.groups;
    if (groups)
      await syncGroups(db, launch.courseId, groups).then(
        (g) => ctx.log.info({ courseId: launch.courseId, ...g }, "groups synced from the LMS"),
        (err: unknown) => ctx.log.warn({ err, courseId: launch.courseId }, "groups sync failed"),
      );
  })()
    .catch((err: unknown) => ctx.log.warn({ err, courseId: launch.courseId }, "roster sync failed"))
    .finally(() => syncing.delete(launch.courseId));
}
