// Staff tags of a course's students (StudentTag): free labels a TA or instructor sets by hand ("repeating the
// course", "lab group 2"), one grouping of the statistics (analytics/groupings.ts). Tags belong to the course, not
// to a placement, so every quiz of the course splits the same way. Only students (Enrollment role student) have
// tags: staff are not in the statistics.
import type { StudentTagInput, StudentTags } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { notFound } from "../http/errors.ts";

type StudentTagRow = StudentTags["students"][number];

/** The course's students, by name, each with their tags in alphabetical order. */
export async function listStudentTags(db: Db, courseId: string): Promise<StudentTags> {
  const rows = await db.enrollment.findMany({
    where: { courseId, role: "student" },
    select: {
      user: {
        select: {
          id: true,
          displayName: true,
          studentTags: { where: { courseId }, select: { tag: true } },
        },
      },
    },
  });
  const students = rows
    .map(({ user }) => rowOf(user.id, user.displayName, user.studentTags))
    .sort((a, b) => a.name.localeCompare(b.name) || a.userId.localeCompare(b.userId));
  return { students };
}

/** Replaces a student's tags; a user who is not a student of the course is "not found". */
export async function setStudentTags(
  db: Db,
  courseId: string,
  userId: string,
  input: StudentTagInput,
): Promise<StudentTagRow> {
  const tags = [...new Set(input.tags)];
  return db.$transaction(async (tx) => {
    const e = await tx.enrollment.findUnique({
      where: { userId_courseId: { userId, courseId } },
      select: { role: true, user: { select: { displayName: true } } },
    });
    if (!e || e.role !== "student") throw notFound("No such student in this course.");
    await tx.studentTag.deleteMany({ where: { courseId, userId, tag: { notIn: tags } } });
    await tx.studentTag.createMany({ data: tags.map((tag) => ({ courseId, userId, tag })), skipDuplicates: true });
    return rowOf(
      userId,
      e.user.displayName,
      tags.map((tag) => ({ tag })),
    );
  });
}

/** Each student's tags (students without a tag are absent), for the `tags` grouping. */
export async function tagsByStudent(db: Db, courseId: string, studentIds: string[]): Promise<Map<string, string[]>> {
  const rows = await db.studentTag.findMany({
    where: { courseId, userId: { in: studentIds } },
    select: { userId: true, tag: true },
  });
  const out = new Map<string, string[]>();
  for (const r of rows) out.set(r.userId, [...(out.get(r.userId) ?? []), r.tag]);
  return out;
}

const rowOf = (userId: string, name: string, tags: { tag: string }[]): StudentTagRow => ({
  userId,
  name,
  tags: tags.map((t) => t.tag).sort(compareTags),
});

/** Alphabetical, case-insensitive first, then by code point so that "a" and "A" keep a stable order. */
export const compareTags = (a: string, b: string) =>
  a.localeCompare(b, "en", { sensitivity: "base" }) || (a < b ? -1 : a > b ? 1 : 0);
