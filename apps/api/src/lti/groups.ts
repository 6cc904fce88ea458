// The course's LMS groups from the LTI Course Groups Service 1.0: the group sets (context group set container,
// media type application/vnd.ims.lti-gs.v1.contextgroupsetcontainer+json) and the groups (context group
// container, application/vnd.ims.lti-gs.v1.contextgroupcontainer+json), both paged with Link rel="next" as NRPS
// is, and who is in which group from the membership service with groups ("Membership service with groups": the
// NRPS container asked with `groups=true`, each member listing its `group_enrollments`). Stored in CourseGroup and
// CourseGroupMember, replaced whole in one transaction, for the statistics' `lms:*` groupings
// (analytics/groupings.ts). It runs with the roster sync (lti/roster.ts startRosterSync), under the same refresh rule.
import { hasUnstorableCharacter, replaceUnstorable, truncateText } from "@volumevisual/quiz-schema";
import { z } from "zod";
import type { Db } from "../db/client.ts";
import type { GroupsClaim } from "./claims.ts";
import { nextLink, safeJson, serviceCall, ServiceError, SCOPES, type ServicePlatform } from "./services/token.ts";

const MEDIA = {
  groups: "application/vnd.ims.lti-gs.v1.contextgroupcontainer+json",
  sets: "application/vnd.ims.lti-gs.v1.contextgroupsetcontainer+json",
  members: "application/vnd.ims.lti-nrps.v2.membershipcontainer+json",
} as const;
const MAX_PAGES = 200;
const NAME_MAX = 200;

const id = z
  .string()
  .min(1)
  .max(255)
  .refine((s) => !hasUnstorableCharacter(s));
/** Names are shown, not parsed: characters Postgres cannot store become U+FFFD rather than dropping the group. */
const name = z.string().transform((s) => truncateText(replaceUnstorable(s).trim(), NAME_MAX));

/** A group of the context group container: `id` and `name` required, `set_ids` when it belongs to sets. */
export const ContextGroupSchema = z.looseObject({
  id,
  name: name.catch(""),
  set_ids: z.array(id).catch([]).default([]),
});
/** A group set of the context group set container. */
export const ContextGroupSetSchema = z.looseObject({ id, name: name.catch("") });
const GroupContainerSchema = z.looseObject({ groups: z.array(z.unknown()) });
const SetContainerSchema = z.looseObject({ sets: z.array(z.unknown()) });
/** An NRPS member with its group enrollments (absent when the platform does not report them). */
const MemberWithGroupsSchema = z.looseObject({
  user_id: id,
  status: z.enum(["Active", "Inactive", "Deleted"]).default("Active"),
  group_enrollments: z
    .array(z.looseObject({ group_id: id }))
    .catch([])
    .default([]),
});

export interface GroupsSync {
  groups: number;
  sets: number;
  /** Group memberships stored (a person in two groups counts twice). */
  memberships: number;
}

/**
 * Fetches the course's group sets, groups and memberships and replaces the stored ones. The membership comes from
 * the course's NRPS endpoint (LtiContext.membershipsUrl); without one, groups are stored without members.
 */
export async function syncGroups(db: Db, courseId: string, service: GroupsClaim): Promise<GroupsSync> {
  const ctx = await db.ltiContext.findUnique({
    where: { courseId },
    include: { deployment: { include: { platform: true } } },
  });
  if (!ctx) throw new ServiceError("this course was never launched from an LMS");
  const platform = ctx.deployment.platform;
  const scopes = [SCOPES.contextGroups, ...(ctx.membershipsUrl ? [SCOPES.memberships] : [])];

  const sets = new Map<string, string>();
  if (service.context_group_sets_url)
    for (const raw of await fetchAll(db, platform, scopes, service.context_group_sets_url, MEDIA.sets, "sets")) {
      const s = ContextGroupSetSchema.safeParse(raw);
      if (s.success) sets.set(s.data.id, s.data.name);
    }
  const groups = new Map<string, z.infer<typeof ContextGroupSchema>>();
  for (const raw of await fetchAll(db, platform, scopes, service.context_groups_url, MEDIA.groups, "groups")) {
    const g = ContextGroupSchema.safeParse(raw);
    if (g.success) groups.set(g.data.id, g.data);
  }
  const members = new Set<string>();
  const memberships: { groupId: string; subject: string }[] = [];
  if (ctx.membershipsUrl) {
    const url = new URL(ctx.membershipsUrl);
    url.searchParams.set("groups", "true");
    for (const raw of await fetchAll(db, platform, scopes, url.toString(), MEDIA.members, "members")) {
      const m = MemberWithGroupsSchema.safeParse(raw);
      // Someone who left the course (Inactive, Deleted) is in none of its groups now.
      if (!m.success || m.data.status !== "Active") continue;
      for (const e of m.data.group_enrollments) {
        const key = `${e.group_id}\n${m.data.user_id}`;
        if (!groups.has(e.group_id) || members.has(key)) continue;
        members.add(key);
        memberships.push({ groupId: e.group_id, subject: m.data.user_id });
      }
    }
  }

  const now = new Date();
  await db.$transaction(async (tx) => {
    await tx.courseGroup.deleteMany({ where: { courseId } });
    await tx.courseGroup.createMany({
      data: [...groups.values()].map((g) => {
        // CourseGroup keeps one set per group: the first the platform names that it also listed (a group in
        // several sets is shown under its first).
        const setId = g.set_ids.find((s) => sets.has(s)) ?? g.set_ids[0] ?? null;
        return {
          courseId,
          groupId: g.id,
          name: g.name,
          setId,
          setName: setId === null ? "" : (sets.get(setId) ?? ""),
          syncedAt: now,
        };
      }),
    });
    await tx.courseGroupMember.createMany({ data: memberships.map((m) => ({ courseId, ...m })) });
  });
  return { groups: groups.size, sets: sets.size, memberships: memberships.length };
}

/** Every page of a container's array (`key`), following Link rel="next". */
async function fetchAll(
  db: Db,
  platform: ServicePlatform,
  scopes: string[],
  first: string,
  accept: string,
  key: "groups" | "sets" | "members",
): Promise<unknown[]> {
  const out: unknown[] = [];
  const schema =
    key === "groups"
      ? GroupContainerSchema
      : key === "sets"
        ? SetContainerSchema
        : z.looseObject({ members: z.array(z.unknown()) });
  let page: string | null = first;
  for (let n = 0; page && n < MAX_PAGES; n++) {
    const res = await serviceCall(db, platform, scopes, page, { accept });
    const text = await res.text();
    if (!res.ok) throw new ServiceError(`the ${key} service answered ${res.status}: ${text.slice(0, 300)}`, res.status);
    const container = schema.safeParse(safeJson(text));
    if (!container.success) throw new ServiceError(`the ${key} service did not answer with a ${key} container`);
    out.push(...(container.data as Record<typeof key, unknown[]>)[key]);
    page = nextLink(res);
  }
  return out;
}
