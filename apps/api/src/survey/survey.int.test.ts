// The placement survey through the API on real Postgres: attaching, named responses (checked, editable), anonymous
// ones (stored with nothing that links them to a student), closing, "before" and "after", the required survey
// holding back the quiz, removal, and the report over stored responses.
import type { PlacementSurvey, SurveyCatalogue, SurveyView } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { NO_ANSWER, surveyOptionKey } from "../analytics/groupings.ts";
import { NO_ANSWER_KEY, surveyGroupingSources, surveyOptionGroupKey, surveyReport } from "./report.ts";

let server: TestServer;
beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
});
afterAll(async () => {
  await server?.close();
});

const db = () => server.ctx.db();
const attach = (course: TestCourse, body: Record<string, unknown>) =>
  course.instructor.call<PlacementSurvey>("PUT", `/api/placements/${course.placementId}/survey/settings`, {
    surveyId: "volumevisual-paper",
    position: "before",
    ...body,
  });
const view = (course: TestCourse, c: Client) =>
  c.call<SurveyView>("GET", `/api/placements/${course.placementId}/survey`);
const send = (course: TestCourse, c: Client, answers: Record<string, unknown>) =>
  c.call<SurveyView & { error: { code: string; message: string } }>(
    "PUT",
    `/api/placements/${course.placementId}/survey/response`,
    { answers },
  );
const submitAttempt = async (course: TestCourse, c: Client) => {
  const a = await c.call<{ attempt: { id: string } }>("POST", `/api/placements/${course.placementId}/attempts`);
  expect(a.status).toBe(201);
  expect((await c.call("POST", `/api/attempts/${a.body.attempt.id}/submit`)).status).toBe(200);
};

describe("attaching", () => {
  it("lists the installed surveys and refuses an unknown one by name", async () => {
    const course = await testCourse(server, "survey-attach");
    const catalogue = await course.instructor.call<SurveyCatalogue>("GET", "/api/surveys");
    expect(catalogue.body.surveys).toEqual([
      {
        id: "volumevisual-paper",
        title: "VolumeVisual survey",
        description: expect.stringContaining("Strongly disagree") as string,
        items: 22,
      },
    ]);
    const bad = await attach(course, { surveyId: "nope" });
    expect(bad.status).toBe(400);
    expect(bad.body).toEqual({
      error: {
        code: "unknown_survey",
        message: 'There is no installed survey "nope"; pick one of "volumevisual-paper".',
      },
    });
    const none = await course.instructor.call("GET", `/api/placements/${course.placementId}/survey/settings`);
    expect(none).toMatchObject({ status: 200, body: null });
  });
});

describe("a named survey", () => {
  let course: TestCourse;
  let ann: Client;
  beforeAll(async () => {
    course = await testCourse(server, "survey-named");
    ann = await course.member("Ann", "student");
    const attached = await attach(course, {});
    expect(attached.body).toEqual({
      surveyId: "volumevisual-paper",
      title: "VolumeVisual survey",
      position: "before",
      required: false,
      anonymous: false,
      closesAt: null,
      responses: 0,
    });
  });

  it("checks every answer against its item and says which is wrong", async () => {
    const before = await view(course, ann);
    expect(before.body).toMatchObject({ responded: false, open: true, myAnswers: null, position: "before" });
    expect(before.body.survey?.items).toHaveLength(22);

    const unknown = await send(course, ann, { s1: 4, nope: 3, gone: 1 });
    expect(unknown.status).toBe(400);
    expect(unknown.body.error.message).toBe('This survey has no items "nope", "gone".');
    const wrong = await send(course, ann, { s1: "yes", "visualization-course": "maybe", s21: "x".repeat(2001) });
    expect(wrong.status).toBe(400);
    expect(wrong.body.error.message).toBe(
      'S1 (s1) takes a rating from 1 to 5 or "na" (not applicable); Background (visualization-course) takes one of ' +
        '"yes", "no"; S21 (s21) takes at most 2000 characters (2001 sent).',
    );
    expect((await send(course, ann, { s1: 6 })).status).toBe(400);
    expect(await db().surveyResponse.count({ where: { resourceLinkId: course.placementId } })).toBe(0);
  });

  it("stores the answers with the student, shows them back, and lets them be edited", async () => {
    const sent = await send(course, ann, { s1: 4, s2: "na", "visualization-course": "yes", s21: "More data sets" });
    expect(sent.status).toBe(200);
    expect(sent.body).toMatchObject({
      responded: true,
      open: true,
      myAnswers: { s1: 4, s2: "na", "visualization-course": "yes", s21: "More data sets" },
    });
    const edited = await send(course, ann, { s1: 2, "visualization-course": "yes", s21: "   " });
    // Blank text is an item left blank.
    expect(edited.body.myAnswers).toEqual({ s1: 2, "visualization-course": "yes" });
    expect((await view(course, ann)).body.myAnswers).toEqual({ s1: 2, "visualization-course": "yes" });
    const rows = await db().surveyResponse.findMany({ where: { resourceLinkId: course.placementId } });
    expect(rows).toHaveLength(1);
    expect(rows[0]).toMatchObject({ userId: ann.userId, answers: { s1: 2, "visualization-course": "yes" } });
    expect(rows[0]!.updatedAt).toBeInstanceOf(Date);
    expect(await db().surveyCompletion.count({ where: { resourceLinkId: course.placementId } })).toBe(1);
    // Another student sees nothing of Ann's.
    const bob = await course.member("Bob", "student");
    expect((await view(course, bob)).body).toMatchObject({ responded: false, myAnswers: null });
  });

  it("keeps its anonymity setting and survey once someone responded, and needs a confirmation to remove", async () => {
    const settingsPath = `/api/placements/${course.placementId}/survey/settings`;
    const flip = await attach(course, { anonymous: true });
    expect(flip.status).toBe(409);
    expect(flip.body).toMatchObject({ error: { code: "survey_anonymity_locked" } });
    const moved = await attach(course, { position: "after", required: true });
    expect(moved.body).toMatchObject({ position: "after", required: true, anonymous: false, responses: 1 });
    const refused = await course.instructor.call("DELETE", settingsPath);
    expect(refused.status).toBe(409);
    expect(refused.body).toMatchObject({ error: { code: "survey_has_responses" } });
    expect(JSON.stringify(refused.body)).toContain("?confirm=1");
    expect((await course.instructor.call("DELETE", `${settingsPath}?confirm=1`)).status).toBe(204);
    const where = { resourceLinkId: course.placementId };
    expect(await db().surveyResponse.count({ where })).toBe(0);
    expect(await db().surveyCompletion.count({ where })).toBe(0);
    expect(await db().placementSurvey.count({ where })).toBe(0);
  });
});

describe("an anonymous survey", () => {
  let course: TestCourse;
  let students: Client[];
  beforeAll(async () => {
    course = await testCourse(server, "survey-anon");
    students = [
      await course.member("Ann", "student"),
      await course.member("Bob", "student"),
      await course.member("Cy", "student"),
    ];
    expect((await attach(course, { anonymous: true })).status).toBe(200);
  });

  it("takes one response per student and never shows it back", async () => {
    const [ann] = students;
    const sent = await send(course, ann!, { s1: 5, "visualization-course": "no" });
    expect(sent.status).toBe(200);
    expect(sent.body).toMatchObject({ anonymous: true, responded: true, open: false, myAnswers: null });
    const again = await send(course, ann!, { s1: 1 });
    expect(again.status).toBe(409);
    expect(again.body.error.code).toBe("already_responded");
    expect((await view(course, ann!)).body).toMatchObject({ responded: true, open: false, myAnswers: null });
  });

  it("stores nothing that equals, references or dates a student, whatever it is joined with", async () => {
    await send(course, students[1]!, { s1: 3, "visualization-course": "yes" });
    await send(course, students[2]!, { s1: 4, "visualization-course": "yes" });
    const ids = students.map((s) => s.userId);
    const rows = await db().$queryRaw<Record<string, unknown>[]>`
      SELECT *, xmin::text AS xmin, ctid::text AS ctid FROM "SurveyResponse" WHERE "resourceLinkId" = ${course.placementId}::uuid`;
    expect(rows).toHaveLength(3);
    for (const row of rows) {
      expect(row["userId"]).toBeNull();
      expect(row["updatedAt"]).toBeNull();
      for (const [column, value] of Object.entries(row))
        for (const id of ids) expect(JSON.stringify(value), column).not.toContain(id);
    }
    // Every response was written by the last response's transaction: none keeps its own transaction id.
    expect(new Set(rows.map((r) => r["xmin"])).size).toBe(1);
    // No foreign key of SurveyResponse leads to a person: only its placement.
    const fks = await db().$queryRaw<{ column: string; target: string }[]>`
      SELECT kcu.column_name AS column, ccu.table_name AS target
      FROM information_schema.table_constraints tc
      JOIN information_schema.key_column_usage kcu ON tc.constraint_name = kcu.constraint_name
      JOIN information_schema.constraint_column_usage ccu ON tc.constraint_name = ccu.constraint_name
      WHERE tc.table_name = 'SurveyResponse' AND tc.constraint_type = 'FOREIGN KEY'`;
    expect(fks).toEqual([{ column: "resourceLinkId", target: "ResourceLink" }]);
    // Join every table holding a user id with SurveyResponse on each column they share (and on the transaction
    // id): for each student, the responses it matches are none or all of them, never one that singles them out.
    const tables = await db().$queryRaw<{ table: string }[]>`
      SELECT DISTINCT table_name AS table FROM information_schema.columns
      WHERE table_schema = current_schema() AND column_name = 'userId' AND table_name <> 'SurveyResponse'`;
    expect(tables.map((t) => t.table)).toEqual(expect.arrayContaining(["SurveyCompletion", "Session", "Attempt"]));
    const responseColumns = new Set(Object.keys(rows[0]!).filter((c) => c !== "xmin" && c !== "ctid"));
    let joins = 0;
    for (const { table } of tables) {
      const columns = await db().$queryRaw<{ column: string }[]>`
        SELECT column_name AS column FROM information_schema.columns
        WHERE table_schema = current_schema() AND table_name = ${table}`;
      const shared = [...columns.map((c) => c.column).filter((c) => responseColumns.has(c)), "xmin"];
      for (const column of shared)
        for (const id of ids) {
          const [{ n }] = await db().$queryRawUnsafe<[{ n: number }]>(
            `SELECT count(DISTINCT r.id)::int AS n FROM "SurveyResponse" r JOIN "${table}" t
             ON r."${column}"::text = t."${column}"::text
             WHERE t."userId" = $1::uuid AND r."resourceLinkId" = $2::uuid`,
            id,
            course.placementId,
          );
          joins++;
          expect([0, 3], `${table}.${column} for a student`).toContain(n);
        }
    }
    expect(joins).toBeGreaterThan(10);
    // Completion is recorded for each, as the required survey and the counts need.
    expect(await db().surveyCompletion.count({ where: { resourceLinkId: course.placementId } })).toBe(3);
  });

  it("splits only by its own choice items, and offers none as a grouping of people", async () => {
    const byUsers = await surveyReport(db(), course.placementId, {
      kind: "users",
      groups: [{ key: "g", label: "G" }],
      groupsOf: () => ["g"],
    });
    expect(byUsers?.groups.map((g) => g.key)).toEqual(["all"]);
    const byItem = await surveyReport(db(), course.placementId, { kind: "item", itemId: "visualization-course" });
    expect(byItem?.groups.map((g) => [g.key, g.respondents, g.suppressed])).toEqual([
      ["all", 3, true],
      ["option:yes", 2, true],
      ["option:no", 1, true],
    ]);
    expect(await surveyGroupingSources(db(), course.placementId)).toEqual([]);
  });
});

describe("when a survey may be answered", () => {
  it("refuses answers after it closed", async () => {
    const course = await testCourse(server, "survey-closed");
    await attach(course, { closesAt: new Date(Date.now() - 60_000).toISOString() });
    const ann = await course.member("Ann", "student");
    expect((await view(course, ann)).body).toMatchObject({ open: false, responded: false });
    const late = await send(course, ann, { s1: 3 });
    expect(late.status).toBe(409);
    expect(late.body.error.code).toBe("survey_closed");
  });

  it("takes an after survey only once the student submitted an attempt", async () => {
    const course = await testCourse(server, "survey-after");
    await attach(course, { position: "after", required: true });
    const ann = await course.member("Ann", "student");
    expect((await view(course, ann)).body).toMatchObject({ needsSubmittedAttempt: true, open: true });
    const early = await send(course, ann, { s1: 3 });
    expect(early.status).toBe(409);
    expect(early.body.error.code).toBe("survey_after_quiz");
    await submitAttempt(course, ann);
    expect((await view(course, ann)).body.needsSubmittedAttempt).toBe(false);
    expect((await send(course, ann, { s1: 3 })).status).toBe(200);
  });

  it("holds back the quiz while a required before survey is unanswered", async () => {
    const course = await testCourse(server, "survey-required");
    await attach(course, { required: true });
    const ann = await course.member("Ann", "student");
    const start = () => ann.call<{ error: { code: string } }>("POST", `/api/placements/${course.placementId}/attempts`);
    const held = await start();
    expect(held.status).toBe(409);
    expect(held.body.error.code).toBe("survey_required");
    expect(await db().attempt.count({ where: { resourceLinkId: course.placementId } })).toBe(0);
    await send(course, ann, { s1: 3 });
    expect((await start()).status).toBe(201);
    // Not required: nobody is held back.
    const other = await testCourse(server, "survey-optional");
    await attach(other, { required: false });
    const bob = await other.member("Bob", "student");
    expect((await bob.call("POST", `/api/placements/${other.placementId}/attempts`)).status).toBe(201);
  });
});

describe("the report over stored responses", () => {
  it("computes the named survey's figures, split by item and by users, and offers its choice items", async () => {
    const course = await testCourse(server, "survey-report");
    await attach(course, { position: "before" });
    const ratings = [5, 4, 4, 2, 5, 3];
    const students: Client[] = [];
    for (const [i, s1] of ratings.entries()) {
      const c = await course.member(`Student ${i}`, "student");
      students.push(c);
      await send(course, c, { s1, s19: 4, "visualization-course": i < 5 ? "yes" : "no", s21: `idea ${5 - i}` });
    }
    const report = (await surveyReport(db(), course.placementId, { kind: "item", itemId: "visualization-course" }))!;
    expect(report).toMatchObject({ surveyId: "volumevisual-paper", anonymous: false, respondents: 6 });
    expect(report.groups.map((g) => [g.key, g.label, g.respondents, g.suppressed])).toEqual([
      ["all", "All respondents", 6, false],
      ["option:yes", "Yes", 5, false],
      ["option:no", "No", 1, true],
    ]);
    const all = report.groups[0]!;
    // S1: 5,4,4,2,5,3 -> mean 23/6; S19: all 4.
    expect(all.items.find((i) => i.itemId === "s1")?.mean).toBeCloseTo(23 / 6, 12);
    const ui = all.categories.find((c) => c.category === "user-interface")!;
    expect(ui).toMatchObject({ items: 14, n: 6 });
    expect(ui.mean).toBeCloseTo(23 / 6, 12);
    // General: each respondent's mean of S19 (4) and nothing else rated (S20 blank, S21 is text).
    expect(all.categories.find((c) => c.category === "general")).toMatchObject({ n: 6, mean: 4, sdPopulation: 0 });
    expect(all.openAnswers).toEqual([
      { itemId: "s21", texts: ["idea 0", "idea 1", "idea 2", "idea 3", "idea 4", "idea 5"] },
    ]);
    // "yes" are the first five: S1 5,4,4,2,5 -> 4.
    expect(report.groups[1]!.items.find((i) => i.itemId === "s1")?.mean).toBe(4);

    const firstFive = new Set(students.slice(0, 5).map((s) => s.userId));
    const byUsers = (await surveyReport(db(), course.placementId, {
      kind: "users",
      groups: [
        { key: "five", label: "Five" },
        { key: "everyone", label: "Everyone" },
      ],
      groupsOf: (u) => (firstFive.has(u) ? ["five", "everyone"] : ["everyone"]),
    }))!;
    expect(byUsers.groups.map((g) => [g.key, g.respondents])).toEqual([
      ["all", 6],
      ["five", 5],
      ["everyone", 6],
    ]);

    const sources = await surveyGroupingSources(db(), course.placementId);
    expect(sources.map((s) => [s.itemId, s.label, s.options.map((o) => o.id)])).toEqual([
      ["visualization-course", "Have you taken a course on visualization?", ["yes", "no"]],
    ]);
    expect([...sources[0]!.answerOf.entries()].sort()).toEqual(
      students.map((s, i) => [s.userId, i < 5 ? "yes" : "no"]).sort(),
    );
  });

  it("keys an item split's groups as the quiz statistics' survey groupings do", () => {
    expect(surveyOptionGroupKey("a b")).toBe(surveyOptionKey("a b"));
    expect(NO_ANSWER_KEY).toBe(NO_ANSWER);
  });

  it("is null for a placement without a survey", async () => {
    const course = await testCourse(server, "survey-none");
    expect(await surveyReport(db(), course.placementId, null)).toBeNull();
    expect(await surveyGroupingSources(db(), course.placementId)).toEqual([]);
  });
});
