// The groupings a placement's statistics can be split by (GroupingOptionSchema in
// packages/quiz-schema/src/api/statistics.ts): a choice item of the placement's named survey (survey/report.ts
// surveyGroupingSources), an LMS group set or all LMS groups (CourseGroup, synced by lti/groups.ts), and the staff
// tags (analytics/tags.ts). Only students of the course count: staff are in no group, and a group's size is its
// students.
//
// Group keys are never user text: a real group's key is a prefix and the URL-encoded id ("option:yes",
// "group:g%201", "tag:lab%202"), which never contains a second ":" and so never equals the plain words of the
// catch-all groups ("no-answer", "no-group", "untagged") nor "all", the key statistics give everyone.
import { createHash } from "node:crypto";
import type { GroupingOption } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { surveyGroupingSources } from "../survey/report.ts";
import { compareTags, tagsByStudent } from "./tags.ts";

export interface PlacementRef {
  id: string;
  courseId: string;
}

export interface ResolvedGrouping {
  option: GroupingOption;
  /** The keys (of option.groups) of the groups a user is in; [] for a user who is not a student of the course. */
  groupsOf: (userId: string) => string[];
}

export const NO_ANSWER = "no-answer";
export const NO_GROUP = "no-group";
export const UNTAGGED = "untagged";
export const LMS_ALL = "lms:all";

/** The key of a survey option's group; a survey report split by the same item should name its groups alike. */
export const surveyOptionKey = (optionId: string) => `option:${encodeURIComponent(optionId)}`;
const GROUPING_ID_MAX = 200;

/** Every grouping the placement offers now, each with its groups, their sizes and who is in which. */
export async function resolveGroupings(db: Db, placement: PlacementRef): Promise<ResolvedGrouping[]> {
  const students = await studentsOf(db, placement.courseId);
  return [
    ...(await surveyGroupings(db, placement, students)),
    ...(await lmsGroupings(db, placement.courseId, students)),
    ...(await tagGroupings(db, placement.courseId, students)),
  ];
}

/** Every grouping the placement offers now, with its groups and their sizes. */
export async function listGroupings(db: Db, placement: PlacementRef): Promise<GroupingOption[]> {
  return (await resolveGroupings(db, placement)).map((g) => g.option);
}

/** One grouping by id; null for an id the placement does not offer. */
export async function resolveGrouping(
  db: Db,
  placement: PlacementRef,
  groupingId: string,
): Promise<ResolvedGrouping | null> {
  const students = await studentsOf(db, placement.courseId);
  const candidates = groupingId.startsWith("survey:")
    ? await surveyGroupings(db, placement, students)
    : groupingId.startsWith("lms:")
      ? await lmsGroupings(db, placement.courseId, students)
      : groupingId === "tags"
        ? await tagGroupings(db, placement.courseId, students)
        : [];
  return candidates.find((g) => g.option.id === groupingId) ?? null;
}

interface Student {
  id: string;
  subject: string;
}

/** The course's students (Enrollment role student) with their LTI `sub`. */
async function studentsOf(db: Db, courseId: string): Promise<Student[]> {
  const course = await db.course.findUniqueOrThrow({
    where: { id: courseId },
    select: { issuer: true, clientId: true },
  });
  const rows = await db.enrollment.findMany({
    where: { courseId, role: "student" },
    select: { user: { select: { id: true, subject: true, issuer: true, clientId: true } } },
  });
  // A `sub` names a person only within the registration that issued it (readRoster in lti/roster.ts does the same).
  return rows.map(({ user }) => ({
    id: user.id,
    subject: user.issuer === course.issuer && user.clientId === course.clientId ? user.subject : "",
  }));
}

/**
 * A grouping from each student's group keys: sizes counted over students, groups in the order given, the catch-all
 * group (students in none) last and only when someone is in it.
 */
function build(
  head: Omit<GroupingOption, "groups">,
  groups: { key: string; label: string }[],
  students: Student[],
  keysOf: (s: Student) => string[],
  rest: { key: string; label: string },
): ResolvedGrouping {
  const known = new Set(groups.map((g) => g.key));
  const byUser = new Map<string, string[]>();
  const size = new Map<string, number>();
  for (const s of students) {
    const mine = [...new Set(keysOf(s).filter((k) => known.has(k)))];
    const keys = mine.length > 0 ? mine : [rest.key];
    byUser.set(s.id, keys);
    for (const k of keys) size.set(k, (size.get(k) ?? 0) + 1);
  }
  const restSize = size.get(rest.key) ?? 0;
  return {
    option: {
      ...head,
      groups: [
        ...groups.map((g) => ({ ...g, size: size.get(g.key) ?? 0 })),
        ...(restSize > 0 ? [{ ...rest, size: restSize }] : []),
      ],
    },
    groupsOf: (userId) => byUser.get(userId) ?? [],
  };
}

async function surveyGroupings(db: Db, placement: PlacementRef, students: Student[]): Promise<ResolvedGrouping[]> {
  const sources = await surveyGroupingSources(db, placement.id);
  return sources.map((source) =>
    build(
      { id: `survey:${source.itemId}`, kind: "survey", label: source.label },
      source.options.map((o) => ({ key: surveyOptionKey(o.id), label: o.text })),
      students,
      (s) => {
        const answer = source.answerOf.get(s.id);
        return answer === undefined ? [] : [surveyOptionKey(answer)];
      },
      { key: NO_ANSWER, label: "No answer" },
    ),
  );
}

async function lmsGroupings(db: Db, courseId: string, students: Student[]): Promise<ResolvedGrouping[]> {
  const groups = await db.courseGroup.findMany({
    where: { courseId },
    select: { groupId: true, name: true, setId: true, setName: true, members: { select: { subject: true } } },
    orderBy: [{ name: "asc" }, { groupId: "asc" }],
  });
  if (groups.length === 0) return [];
  const groupsOfSubject = new Map<string, string[]>();
  for (const g of groups)
    for (const m of g.members) groupsOfSubject.set(m.subject, [...(groupsOfSubject.get(m.subject) ?? []), g.groupId]);
  const keyOf = (groupId: string) => `group:${encodeURIComponent(groupId)}`;
  const keysOf = (s: Student) => (s.subject === "" ? [] : (groupsOfSubject.get(s.subject) ?? []).map(keyOf));
  const groupList = (gs: typeof groups) => gs.map((g) => ({ key: keyOf(g.groupId), label: g.name || g.groupId }));
  const rest = { key: NO_GROUP, label: "No group" };

  const sets = new Map<string, { name: string; groups: typeof groups }>();
  for (const g of groups) {
    if (g.setId === null) continue;
    const set = sets.get(g.setId) ?? { name: g.setName, groups: [] };
    set.groups.push(g);
    sets.set(g.setId, set);
  }
  const bySet = [...sets.entries()]
    .sort(([a, x], [b, y]) => x.name.localeCompare(y.name) || a.localeCompare(b))
    .map(([setId, set]) =>
      build(
        { id: lmsSetGroupingId(setId), kind: "lms", label: `LMS group set: ${set.name || setId}` },
        groupList(set.groups),
        students,
        keysOf,
        rest,
      ),
    );
  return [
    build({ id: LMS_ALL, kind: "lms", label: "LMS groups (all)" }, groupList(groups), students, keysOf, rest),
    ...bySet,
  ];
}

/**
 * `lms:set:<URL-encoded set id>`; a set id too long for a grouping id is named by its SHA-256 instead, after "%h",
 * which URL encoding never writes (it writes "%" only before two hex digits in upper case).
 */
export function lmsSetGroupingId(setId: string): string {
  const id = `lms:set:${encodeURIComponent(setId)}`;
  if (id.length <= GROUPING_ID_MAX) return id;
  return `lms:set:%h${createHash("sha256").update(setId).digest("hex")}`;
}

async function tagGroupings(db: Db, courseId: string, students: Student[]): Promise<ResolvedGrouping[]> {
  const tags = await tagsByStudent(
    db,
    courseId,
    students.map((s) => s.id),
  );
  const distinct = [...new Set([...tags.values()].flat())].sort(compareTags);
  if (distinct.length === 0) return [];
  const keyOf = (tag: string) => `tag:${encodeURIComponent(tag)}`;
  return [
    build(
      { id: "tags", kind: "tags", label: "Staff tags" },
      distinct.map((tag) => ({ key: keyOf(tag), label: tag })),
      students,
      (s) => (tags.get(s.id) ?? []).map(keyOf),
      { key: UNTAGGED, label: "Untagged" },
    ),
  ];
}
