// Staff tags through the API, and the `tags`, `lms:*` and `survey:*` groupings, on a real Postgres: only students of
// the course have tags and count in groups, tags are the course's, a student with two tags is in both groups, and
// LMS group members (by `sub`) fall into per-set and all-groups groupings with a "no group" for the rest.
import { GroupingOptionSchema, StudentTagsSchema } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { listGroupings, resolveGrouping } from "./groupings.ts";

let server: TestServer;
let course: TestCourse;
let other: TestCourse;
let ta: Client;
let ann: Client;
let ben: Client;
let cat: Client;
let otherStudent: Client;
const db = () => server.ctx.db();
const placement = () => ({ id: course.placementId, courseId: course.courseId });
const tagsPath = () => `/api/placements/${course.placementId}/student-tags`;
const subjectOf = async (c: Client) =>
  (await db().user.findUniqueOrThrow({ where: { id: c.userId }, select: { subject: true } })).subject;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "tags");
  other = await testCourse(server, "tags-other");
  ta = await course.member("Tara TA", "ta");
  ann = await course.member("Ann Archer", "student");
  ben = await course.member("Ben Baker", "student");
  cat = await course.member("Cat Cole", "student");
  otherStudent = await other.member("Olga Other", "student");
});
afterAll(async () => {
  await server?.close();
});

describe("staff tags", () => {
  it("lists the course's students only, by name, with no tags at first", async () => {
    const res = await ta.call("GET", tagsPath());
    expect(res.status).toBe(200);
    expect(StudentTagsSchema.parse(res.body)).toEqual({
      students: [
        { userId: ann.userId, name: "Ann Archer", tags: [] },
        { userId: ben.userId, name: "Ben Baker", tags: [] },
        { userId: cat.userId, name: "Cat Cole", tags: [] },
      ],
    });
  });

  it("replaces a student's tags, trimmed, each once, and answers with the student's row", async () => {
    const first = await ta.call("PUT", `${tagsPath()}/${ann.userId}`, { tags: [" repeating ", "lab 2", "repeating"] });
    expect(first).toMatchObject({
      status: 200,
      body: { userId: ann.userId, name: "Ann Archer", tags: ["lab 2", "repeating"] },
    });
    const second = await course.instructor.call("PUT", `${tagsPath()}/${ann.userId}`, { tags: ["lab 2", "Lab 2"] });
    // Tags compare case-sensitively; alphabetical order, with upper case first between equals otherwise.
    expect(second.body).toEqual({ userId: ann.userId, name: "Ann Archer", tags: ["Lab 2", "lab 2"] });
    expect(
      (await db().studentTag.findMany({ where: { userId: ann.userId }, orderBy: { tag: "asc" } })).map((t) => t.tag),
    ).toEqual(["Lab 2", "lab 2"]);
    const cleared = await ta.call("PUT", `${tagsPath()}/${ann.userId}`, { tags: [] });
    expect(cleared.body).toEqual({ userId: ann.userId, name: "Ann Archer", tags: [] });
    expect(await db().studentTag.count({ where: { userId: ann.userId } })).toBe(0);
  });

  it("refuses staff, students of other courses and tags that are not plain text, changing nothing", async () => {
    expect((await ta.call("PUT", `${tagsPath()}/${ta.userId}`, { tags: ["x"] })).status).toBe(404);
    expect((await ta.call("PUT", `${tagsPath()}/${otherStudent.userId}`, { tags: ["x"] })).status).toBe(404);
    const bad = await ta.call("PUT", `${tagsPath()}/${ben.userId}`, { tags: ["ok", "bell\u0007"] });
    expect(bad.status).toBe(400);
    expect((await ta.call("PUT", `${tagsPath()}/${ben.userId}`, { tags: ["x".repeat(41)] })).status).toBe(400);
    expect(
      await db().studentTag.count({ where: { userId: { in: [ta.userId, otherStudent.userId, ben.userId] } } }),
    ).toBe(0);
  });
});

describe("the tags grouping", () => {
  it("is absent while no student has a tag", async () => {
    await db().studentTag.deleteMany({ where: { courseId: course.courseId } });
    expect(await resolveGrouping(db(), placement(), "tags")).toBeNull();
  });

  it("makes a group per tag, a student with two tags in both, the untagged last, staff in none", async () => {
    await ta.call("PUT", `${tagsPath()}/${ann.userId}`, { tags: ["repeating", "lab 2"] });
    await ta.call("PUT", `${tagsPath()}/${ben.userId}`, { tags: ["lab 2"] });
    // A tag in another course is not this course's.
    await other.instructor.call("PUT", `/api/placements/${other.placementId}/student-tags/${otherStudent.userId}`, {
      tags: ["elsewhere"],
    });
    const g = await resolveGrouping(db(), placement(), "tags");
    expect(g?.option).toEqual({
      id: "tags",
      kind: "tags",
      label: "Staff tags",
      groups: [
        { key: "tag:lab%202", label: "lab 2", size: 2 },
        { key: "tag:repeating", label: "repeating", size: 1 },
        { key: "untagged", label: "Untagged", size: 1 },
      ],
    });
    expect(g!.groupsOf(ann.userId).sort()).toEqual(["tag:lab%202", "tag:repeating"]);
    expect(g!.groupsOf(ben.userId)).toEqual(["tag:lab%202"]);
    expect(g!.groupsOf(cat.userId)).toEqual(["untagged"]);
    expect(g!.groupsOf(ta.userId)).toEqual([]);
    expect(g!.groupsOf(otherStudent.userId)).toEqual([]);
  });

  it("gives a tag that reads like a catch-all group a key of its own", async () => {
    await ta.call("PUT", `${tagsPath()}/${cat.userId}`, { tags: ["untagged", "all"] });
    const g = await resolveGrouping(db(), placement(), "tags");
    expect(g!.option.groups.map((x) => x.key)).toEqual(["tag:all", "tag:lab%202", "tag:repeating", "tag:untagged"]);
    await ta.call("PUT", `${tagsPath()}/${cat.userId}`, { tags: [] });
  });
});

describe("the LMS groupings", () => {
  it("are absent while the course has no LMS groups", async () => {
    expect(await resolveGrouping(db(), placement(), "lms:all")).toBeNull();
  });

  it("split students by group set and over all groups, by the members' sub", async () => {
    const now = new Date();
    const [annSub, benSub, taSub] = await Promise.all([subjectOf(ann), subjectOf(ben), subjectOf(ta)]);
    const catSub = await subjectOf(cat);
    const group = (groupId: string, name: string, setId: string | null, setName = "") =>
      db().courseGroup.create({ data: { courseId: course.courseId, groupId, name, setId, setName, syncedAt: now } });
    await group("g 1", "Team Red", "set-a", "Project teams");
    await group("g2", "Team Blue", "set-a", "Project teams");
    await group("g3", "Lab Monday", "all", "Labs");
    await group("g4", "Helpers", null);
    await db().courseGroupMember.createMany({
      data: [
        { courseId: course.courseId, groupId: "g 1", subject: annSub },
        { courseId: course.courseId, groupId: "g2", subject: benSub },
        { courseId: course.courseId, groupId: "g3", subject: annSub },
        { courseId: course.courseId, groupId: "g3", subject: catSub },
        { courseId: course.courseId, groupId: "g4", subject: taSub },
      ],
    });
    const all = await resolveGrouping(db(), placement(), "lms:all");
    expect(all?.option).toEqual({
      id: "lms:all",
      kind: "lms",
      label: "LMS groups (all)",
      groups: [
        { key: "group:g4", label: "Helpers", size: 0 },
        { key: "group:g3", label: "Lab Monday", size: 2 },
        { key: "group:g2", label: "Team Blue", size: 1 },
        { key: "group:g%201", label: "Team Red", size: 1 },
      ],
    });
    expect(all!.groupsOf(ann.userId).sort()).toEqual(["group:g%201", "group:g3"]);
    expect(all!.groupsOf(ta.userId)).toEqual([]);

    const labs = await resolveGrouping(db(), placement(), "lms:set:all");
    expect(labs?.option).toEqual({
      id: "lms:set:all",
      kind: "lms",
      label: "LMS group set: Labs",
      groups: [
        { key: "group:g3", label: "Lab Monday", size: 2 },
        { key: "no-group", label: "No group", size: 1 },
      ],
    });
    expect(labs!.groupsOf(ben.userId)).toEqual(["no-group"]);
    const teams = await resolveGrouping(db(), placement(), "lms:set:set-a");
    expect(teams!.option.groups).toEqual([
      { key: "group:g2", label: "Team Blue", size: 1 },
      { key: "group:g%201", label: "Team Red", size: 1 },
      { key: "no-group", label: "No group", size: 1 },
    ]);
    expect(teams!.groupsOf(cat.userId)).toEqual(["no-group"]);
  });

  it("answers null for an id the placement does not offer", async () => {
    for (const id of ["lms:set:nope", "lms:g2", "lms:set:set-a ", "tag", "everyone"])
      expect(await resolveGrouping(db(), placement(), id)).toBeNull();
  });
});

describe("the survey groupings and the whole list", () => {
  it("split students by their answer to a choice item of the named survey, the rest under no answer", async () => {
    await db().placementSurvey.create({
      data: {
        resourceLinkId: course.placementId,
        surveyId: "background",
        position: "before",
        anonymous: false,
        content: {
          schemaVersion: 1,
          id: "background",
          title: "Background",
          categories: [
            { id: "bg", label: "Background", rated: false },
            { id: "ui", label: "User interface" },
          ],
          items: [
            {
              id: "vis-course",
              label: "B1",
              text: "Have you taken a visualization course?",
              category: "bg",
              kind: "choice",
              options: [
                { id: "yes", text: "Yes" },
                { id: "all", text: "All of them" },
                { id: "no", text: "No" },
              ],
            },
            { id: "s1", label: "S1", text: "The interface is clear.", category: "ui", kind: "likert" },
          ],
        },
      },
    });
    await db().surveyResponse.createMany({
      data: [
        { resourceLinkId: course.placementId, userId: ann.userId, answers: { "vis-course": "yes", s1: 4 } },
        { resourceLinkId: course.placementId, userId: ben.userId, answers: { "vis-course": "all" } },
        // Staff answers and answers without a user count for nobody.
        { resourceLinkId: course.placementId, userId: ta.userId, answers: { "vis-course": "no" } },
        { resourceLinkId: course.placementId, userId: null, answers: { "vis-course": "no" } },
      ],
    });
    const g = await resolveGrouping(db(), placement(), "survey:vis-course");
    expect(g?.option).toEqual({
      id: "survey:vis-course",
      kind: "survey",
      label: "Have you taken a visualization course?",
      groups: [
        { key: "option:yes", label: "Yes", size: 1 },
        { key: "option:all", label: "All of them", size: 1 },
        { key: "option:no", label: "No", size: 0 },
        { key: "no-answer", label: "No answer", size: 1 },
      ],
    });
    expect(g!.groupsOf(ann.userId)).toEqual(["option:yes"]);
    expect(g!.groupsOf(cat.userId)).toEqual(["no-answer"]);
    expect(g!.groupsOf(ta.userId)).toEqual([]);
    expect(await resolveGrouping(db(), placement(), "survey:s1")).toBeNull();
  });

  it("lists every grouping the placement offers: survey items, LMS groups, tags", async () => {
    const list = await listGroupings(db(), placement());
    expect(list.map((o) => [o.id, o.groups.reduce((n, g) => n + g.size, 0)])).toEqual([
      ["survey:vis-course", 3],
      ["lms:all", 4],
      ["lms:set:all", 3],
      ["lms:set:set-a", 3],
      ["tags", 4],
    ]);
    for (const o of list) expect(GroupingOptionSchema.parse(o)).toEqual(o);
    // The other course offers only its own tags.
    expect((await listGroupings(db(), { id: other.placementId, courseId: other.courseId })).map((o) => o.id)).toEqual([
      "tags",
    ]);
  });
});
