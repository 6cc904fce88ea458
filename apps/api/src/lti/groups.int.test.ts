// LMS groups from the Course Groups Service 1.0 of the test LMS (real tokens, paged containers, the membership
// service with groups): a staff launch that offers the service syncs the sets, groups and members with the roster,
// a later sync replaces them whole, a launch without the service syncs none, and the statistics' `lms:*` groupings
// read what was stored.
import { randomUUID } from "node:crypto";
import { ROLE, type LmsCourse, type LmsUser } from "@volumevisual/test-lms";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { resolveGrouping } from "../analytics/groupings.ts";
import { sessionFor } from "../testing/clients.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import type { GroupsClaim } from "./claims.ts";
import { syncGroups } from "./groups.ts";
import { Browser, launchThroughLms, registeredLms, type Registered } from "./testing/harness.ts";

const GROUPS_SCOPE = "https://purl.imsglobal.org/spec/lti-gs/scope/contextgroup.readonly";
let server: TestServer;
let reg: Registered;
let teacher: LmsUser;
let ada: LmsUser;
let ben: LmsUser;
let cat: LmsUser;
const db = () => server.ctx.db();

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  reg = await registeredLms(server);
  teacher = reg.lms.model.addUser("Tess Teacher");
  ada = reg.lms.model.addUser("Ada Learner");
  ben = reg.lms.model.addUser("Ben Learner");
  cat = reg.lms.model.addUser("Cat Learner");
});
afterAll(async () => {
  await reg?.lms.close();
  await server?.close();
});

function lmsCourse(title: string): LmsCourse {
  const course = reg.lms.model.addCourse(title);
  reg.lms.model.enroll(course, teacher, [ROLE.instructor]);
  for (const u of [ada, ben, cat]) reg.lms.model.enroll(course, u, [ROLE.learner]);
  return course;
}

async function staffLaunch(course: LmsCourse): Promise<string> {
  const out = await launchThroughLms(
    new Browser(),
    reg.lms.launchUrl({ userId: teacher.id, courseId: course.id, deepLink: true, mode: "window" }),
  );
  expect(out.res.status).toBe(303);
  const row = await db().course.findFirstOrThrow({ where: { contextId: course.id }, select: { id: true } });
  return row.id;
}

async function until<T>(what: string, check: () => Promise<T | null | undefined | false>): Promise<T> {
  for (let i = 0; i < 150; i++) {
    const v = await check();
    if (v) return v;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`timed out waiting for ${what}`);
}

const stored = async (courseId: string) =>
  (
    await db().courseGroup.findMany({
      where: { courseId },
      include: { members: { select: { subject: true } } },
      orderBy: { name: "asc" },
    })
  ).map((g) => ({
    groupId: g.groupId,
    name: g.name,
    setId: g.setId,
    setName: g.setName,
    members: g.members.map((m) => m.subject).sort(),
  }));

describe("LMS groups (Course Groups Service 1.0)", () => {
  it("are not synced from a platform whose launch offers no groups service", async () => {
    const course = lmsCourse("No groups");
    reg.lms.model.addGroup(course, "Invisible", [], [ada]);
    const courseId = await staffLaunch(course);
    await until("the roster", async () => (await db().ltiContext.findUnique({ where: { courseId } }))?.rosterSyncedAt);
    await new Promise((r) => setTimeout(r, 500));
    expect(await db().courseGroup.count({ where: { courseId } })).toBe(0);
    expect(reg.lms.model.tokenRequests.filter((t) => t.scopes.includes(GROUPS_SCOPE))).toEqual([]);
    expect(await resolveGrouping(db(), { id: randomUUID(), courseId }, "lms:all")).toBeNull();
  });

  it("syncs every page of sets, groups and members with the roster after a staff launch, and replaces them later", async () => {
    reg.lms.model.tool!.scopes.push(GROUPS_SCOPE);
    const course = lmsCourse("With groups");
    const m = reg.lms.model;
    // Three of each and five members: more than one page (the test LMS serves two a page).
    const teams = m.addGroupSet(course, "Project teams");
    const labs = m.addGroupSet(course, "Labs");
    m.addGroupSet(course, "Empty set");
    const red = m.addGroup(course, "Team Red", [teams], [ada, ben]);
    const blue = m.addGroup(course, "Team Blue", [teams], [cat]);
    const monday = m.addGroup(course, "Lab Monday", [labs], [ada]);
    const loose = m.addGroup(course, "Helpers", [], [teacher]);
    const courseId = await staffLaunch(course);
    await until("the groups", async () => (await db().courseGroup.count({ where: { courseId } })) === 4);
    const members = async () => db().courseGroupMember.count({ where: { courseId } });
    await until("the members", async () => (await members()) === 5);
    expect(await stored(courseId)).toEqual([
      { groupId: loose.id, name: "Helpers", setId: null, setName: "", members: [teacher.id] },
      { groupId: monday.id, name: "Lab Monday", setId: labs.id, setName: "Labs", members: [ada.id] },
      { groupId: blue.id, name: "Team Blue", setId: teams.id, setName: "Project teams", members: [cat.id] },
      {
        groupId: red.id,
        name: "Team Red",
        setId: teams.id,
        setName: "Project teams",
        members: [ada.id, ben.id].sort(),
      },
    ]);
    expect(m.errors).toEqual([]);

    // The groupings read them, counting students who have used the tool (users of this registration).
    for (const [u, name] of [
      [ada, "Ada Learner"],
      [ben, "Ben Learner"],
      [cat, "Cat Learner"],
    ] as const)
      await sessionFor(server, {
        registration: { issuer: reg.lms.issuer, clientId: reg.clientId },
        user: { subject: u.id, displayName: name },
        course: { deploymentId: reg.deploymentId, contextId: course.id, title: "With groups" },
        role: "student",
      });
    const ref = { id: randomUUID(), courseId };
    const byTeam = await resolveGrouping(db(), ref, `lms:set:${encodeURIComponent(teams.id)}`);
    expect(byTeam?.option.groups).toEqual([
      { key: `group:${blue.id}`, label: "Team Blue", size: 1 },
      { key: `group:${red.id}`, label: "Team Red", size: 2 },
    ]);
    const byLab = await resolveGrouping(db(), ref, `lms:set:${encodeURIComponent(labs.id)}`);
    expect(byLab?.option.groups).toEqual([
      { key: `group:${monday.id}`, label: "Lab Monday", size: 1 },
      { key: "no-group", label: "No group", size: 2 },
    ]);

    // A later sync replaces the course's groups whole: Blue is gone with its members, Cat is in Red now.
    course.groups.splice(course.groups.indexOf(blue), 1);
    red.members.add(cat.id);
    red.name = "Team Red (merged)";
    const claim: GroupsClaim = {
      scope: [GROUPS_SCOPE],
      context_groups_url: `${reg.lms.url}/api/courses/${course.id}/groups`,
      context_group_sets_url: `${reg.lms.url}/api/courses/${course.id}/group-sets`,
      service_versions: ["1.0"],
    };
    expect(await syncGroups(db(), courseId, claim)).toEqual({ groups: 3, sets: 3, memberships: 5 });
    expect(await stored(courseId)).toEqual([
      { groupId: loose.id, name: "Helpers", setId: null, setName: "", members: [teacher.id] },
      { groupId: monday.id, name: "Lab Monday", setId: labs.id, setName: "Labs", members: [ada.id] },
      {
        groupId: red.id,
        name: "Team Red (merged)",
        setId: teams.id,
        setName: "Project teams",
        members: [ada.id, ben.id, cat.id].sort(),
      },
    ]);
    const again = await resolveGrouping(db(), ref, `lms:set:${encodeURIComponent(teams.id)}`);
    expect(again?.option.groups).toEqual([{ key: `group:${red.id}`, label: "Team Red (merged)", size: 3 }]);
  });

  it("keeps the stored groups when the platform's groups service fails", async () => {
    const course = lmsCourse("Failing groups");
    reg.lms.model.addGroup(course, "Kept", [], [ada]);
    const courseId = await staffLaunch(course);
    await until("the groups", async () => (await db().courseGroup.count({ where: { courseId } })) === 1);
    const claim: GroupsClaim = {
      scope: [GROUPS_SCOPE],
      context_groups_url: `${reg.lms.url}/api/courses/no-such-course/groups`,
      service_versions: ["1.0"],
    };
    await expect(syncGroups(db(), courseId, claim)).rejects.toThrow(/the groups service answered 404/);
    expect((await stored(courseId)).map((g) => g.name)).toEqual(["Kept"]);
  });
});
