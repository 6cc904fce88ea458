// Grade passback end to end: students launched from the test LMS take the quiz through the API, staff grade and
// release, the outbox worker sends each grade to the LMS's score endpoint with a token from a signed client
// assertion. A gradebook that fails for a while, or is unreachable, loses nothing; an unchanged grade is not sent
// again; several workers at once send each grade once; a link without a platform line item gets one made. Each
// score of a student is newer than the last (the test LMS refuses others with 409, as Moodle does), a slow LMS does
// not let a second worker take a stream being sent, and a score whose acknowledgement was lost is sent again.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ROLE, type LmsCourse, type LmsUser } from "@volumevisual/test-lms";
import { closeDb, createDb } from "../db/client.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { waitFor } from "../testing/wait.ts";
import { deliverDueGrades, type DeliveryOptions } from "./grade-delivery.ts";
import { postScore } from "./services/ags.ts";
import { wakeGradeDelivery } from "./start.ts";
import { Browser, launchThroughLms, registeredLms, toolBaseOf, type Registered } from "./testing/harness.ts";

let server: TestServer;
let reg: Registered;
let base: string;
let course: LmsCourse;
let teacher: LmsUser;
let linkId: string;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), LTI_RETRY_MS: "20" });
  base = toolBaseOf(server);
  reg = await registeredLms(server);
  course = reg.lms.model.addCourse("Grades course", "GRADES");
  teacher = reg.lms.model.addUser("Greta Grader");
  reg.lms.model.enroll(course, teacher, [ROLE.instructor]);
  // A link as deep linking makes it: the quiz in its custom parameters, and a platform line item.
  const link = reg.lms.model.addLink(course.id, {
    title: "Paper quiz",
    url: `${base}/lti/launch?quiz=volumevisual-paper`,
    custom: { volumevisual_quiz: "volumevisual-paper" },
    lineItemId: null,
  });
  const li = reg.lms.model.addLineItem({
    courseId: course.id,
    scoreMaximum: 100,
    label: "Paper quiz",
    resourceLinkId: link.id,
  });
  link.lineItemId = li.id;
  linkId = link.id;
});
afterAll(async () => {
  await reg?.lms.close();
  await server?.close();
});

interface Person {
  user: LmsUser;
  browser: Browser;
  placementId: string;
  call<T = unknown>(method: string, path: string, body?: unknown): Promise<{ status: number; body: T }>;
}

async function launch(user: LmsUser, link = linkId): Promise<Person> {
  const browser = new Browser({ origin: base });
  const out = await launchThroughLms(
    browser,
    reg.lms.launchUrl({ userId: user.id, courseId: course.id, linkId: link, mode: "window" }),
  );
  expect(out.res.status, out.html.slice(0, 400)).toBe(303);
  const placementId = /\/(?:quiz|placements)\/([0-9a-f-]{36})/.exec(out.location!)![1]!;
  return {
    user,
    browser,
    placementId,
    async call<T>(method: string, path: string, body?: unknown) {
      const res = await browser.fetch(`${base}${path}`, {
        method,
        ...(body !== undefined && { headers: { "content-type": "application/json" }, body: JSON.stringify(body) }),
      });
      const text = await res.text();
      return { status: res.status, body: (text ? JSON.parse(text) : undefined) as T };
    },
  };
}

async function student(name: string): Promise<Person> {
  const u = reg.lms.model.addUser(name);
  reg.lms.model.enroll(course, u, [ROLE.learner]);
  return launch(u);
}

/** Starts and submits an attempt: q2 right, q1 (text) answered, so it waits for a grader. */
async function takeQuiz(p: Person): Promise<string> {
  const started = await p.call<{ attempt: { id: string } }>("POST", `/api/placements/${p.placementId}/attempts`);
  expect(started.status).toBe(201);
  const id = started.body.attempt.id;
  expect(
    (
      await p.call("PUT", `/api/attempts/${id}/answers/q2`, {
        version: 1,
        value: { kind: "single-choice", optionId: "c" },
      })
    ).status,
  ).toBe(200);
  expect(
    (
      await p.call("PUT", `/api/attempts/${id}/answers/q1`, {
        version: 1,
        value: { kind: "text", text: "Opacity hides it." },
      })
    ).status,
  ).toBe(200);
  expect((await p.call("POST", `/api/attempts/${id}/submit`)).status).toBe(200);
  return id;
}

const until = <T>(what: string, check: () => T | Promise<T>, ms = 20_000) => waitFor(what, check, ms, 50);

const scoresOf = (u: LmsUser) => reg.lms.model.scores.filter((s) => s.userId === u.id);
const undelivered = (attemptId: string) =>
  server.ctx.db().gradeOutbox.count({ where: { attemptId, deliveredAt: null } });

describe("grade passback", () => {
  let teacherP: Person;
  let ann: Person;
  let annAttempt: string;

  it("sends Submitted/PendingManual at submit, and the score with FullyGraded at release", async () => {
    teacherP = await launch(teacher);
    ann = await student("Ann Able");
    annAttempt = await takeQuiz(ann);
    await until("the submission at the LMS", () => scoresOf(ann.user).length === 1);
    expect(scoresOf(ann.user)[0]).toMatchObject({ activityProgress: "Submitted", gradingProgress: "PendingManual" });
    expect(scoresOf(ann.user)[0]!.scoreGiven).toBeUndefined();

    expect((await teacherP.call("PUT", `/api/attempts/${annAttempt}/scores/q1`, { points: 5 })).status).toBe(200);
    const released = await teacherP.call<{ released: string[] }>("POST", `/api/placements/${ann.placementId}/release`, {
      attemptIds: [annAttempt],
    });
    expect(released.body.released).toEqual([annAttempt]);
    const final = await until("the released grade", () =>
      scoresOf(ann.user).find((s) => s.gradingProgress === "FullyGraded"),
    );
    expect(final).toMatchObject({ activityProgress: "Completed", scoreMaximum: expect.any(Number) as number });
    expect(final.scoreGiven).toBeGreaterThan(5);
    expect(reg.lms.model.errors).toEqual([]);
    // One token for scores, reused (cached until it expires).
    expect(
      reg.lms.model.tokenRequests.filter(
        (t) => t.ok && t.scopes.join() === "https://purl.imsglobal.org/spec/lti-ags/scope/score",
      ),
    ).toHaveLength(1);
  });

  it("never sends an unchanged grade again", async () => {
    const before = reg.lms.model.scoreRequests.length;
    // Same points again: the released attempt's total is unchanged, but the outbox gets a row.
    expect((await teacherP.call("PUT", `/api/attempts/${annAttempt}/scores/q1`, { points: 5 })).status).toBe(200);
    await until("the outbox to settle", async () => (await undelivered(annAttempt)) === 0);
    expect(reg.lms.model.scoreRequests.length).toBe(before);
    const view = await teacherP.call<{
      students: { student: { displayName: string }; state: string; history: { outcome: string }[] }[];
    }>("GET", `/api/placements/${ann.placementId}/grade-deliveries`);
    const mine = view.body.students.find((s) => s.student.displayName === ann.user.name && s.state === "delivered");
    expect(mine?.history[0]?.outcome).toBe("unchanged");
  });

  it("keeps a grade through a failing gradebook and delivers it once it answers", async () => {
    reg.lms.failScores(3, 503);
    const before = scoresOf(ann.user).length;
    expect((await teacherP.call("PUT", `/api/attempts/${annAttempt}/scores/q1`, { points: 7 })).status).toBe(200);
    await until("the grade after three failures", async () => (await undelivered(annAttempt)) === 0);
    expect(scoresOf(ann.user)).toHaveLength(before + 1);
    expect(scoresOf(ann.user).at(-1)!.scoreGiven).toBe(scoresOf(ann.user).at(-2)!.scoreGiven! + 2);
    const row = await server.ctx.db().gradeOutbox.findFirstOrThrow({
      where: { attemptId: annAttempt },
      orderBy: { createdAt: "desc" },
      include: { deliveries: { orderBy: { at: "asc" } } },
    });
    expect(row.deliveredAt).not.toBeNull();
    // Three failed tries and the one that sent it (a try counts from its claim: jobs/lease-queue.ts).
    expect(row.tries).toBe(4);
    expect(row.lastError).toBeNull();
    expect(row.deliveries.map((d) => [d.outcome, d.httpStatus])).toEqual([
      ["failed", 503],
      ["failed", 503],
      ["failed", 503],
      ["sent", 200],
    ]);
  });

  it("keeps grades while the LMS is unreachable, shows why, and sends the newest when it is back", async () => {
    const b = await student("Bob Busy");
    reg.lms.setDown(true);
    const bobAttempt = await takeQuiz(b);
    const failing = await until("a failed try", async () => {
      const r = await server.ctx.db().gradeOutbox.findFirst({ where: { attemptId: bobAttempt, tries: { gt: 1 } } });
      return r;
    });
    expect(failing.deliveredAt).toBeNull();
    expect(failing.lastError).toMatch(/could not be reached/);
    const view = await teacherP.call<{
      students: { student: { displayName: string }; state: string; lastError: string }[];
    }>("GET", `/api/placements/${b.placementId}/grade-deliveries`);
    expect(view.body.students.find((s) => s.student.displayName === b.user.name)).toMatchObject({ state: "retrying" });
    // The teacher grades and releases while the LMS is still down: a second row joins the stream.
    await teacherP.call("PUT", `/api/attempts/${bobAttempt}/scores/q1`, { points: 1 });
    await teacherP.call("POST", `/api/placements/${b.placementId}/release`, { attemptIds: [bobAttempt] });
    reg.lms.setDown(false);
    expect(
      (await teacherP.call<{ queued: number }>("POST", `/api/placements/${b.placementId}/grade-deliveries/retry`)).body
        .queued,
    ).toBe(2);
    await until("Bob's grade", async () => (await undelivered(bobAttempt)) === 0);
    // Only the newest grade went out; the submission it replaced was superseded, not sent late.
    expect(scoresOf(b.user).map((s) => s.gradingProgress)).toEqual(["FullyGraded"]);
  });

  it("makes a line item where the platform has none, and several workers send each grade once", async () => {
    const plain = reg.lms.model.addLink(course.id, {
      title: "Quiz without a column",
      url: `${base}/lti/launch?quiz=volumevisual-paper`,
      custom: { volumevisual_quiz: "volumevisual-paper" },
      lineItemId: null,
    });
    const people: Person[] = [];
    for (const name of ["Cy", "Di", "Ed", "Flo"]) {
      const u = reg.lms.model.addUser(`${name} Many`);
      reg.lms.model.enroll(course, u, [ROLE.learner]);
      people.push(await launch(u, plain.id));
    }
    reg.lms.setDown(true);
    const attempts: string[] = [];
    for (const p of people) attempts.push(await takeQuiz(p));
    reg.lms.setDown(false);
    await server.ctx
      .db()
      .gradeOutbox.updateMany({ where: { attemptId: { in: attempts } }, data: { nextAttemptAt: new Date() } });
    const workers = [createDb(inject("databaseUrl")), createDb(inject("databaseUrl")), createDb(inject("databaseUrl"))];
    try {
      const options = { retryBaseMs: 20, retryMaxMs: 20 };
      await Promise.all(workers.map((w) => deliverDueGrades(w, server.ctx.log, options)));
      await until(
        "every grade",
        async () =>
          (await server.ctx.db().gradeOutbox.count({ where: { attemptId: { in: attempts }, deliveredAt: null } })) ===
          0,
      );
    } finally {
      await Promise.all(workers.map((w) => closeDb(w)));
    }
    for (const p of people) expect(scoresOf(p.user)).toHaveLength(1);
    const made = [...reg.lms.model.lineItems.values()].filter((li) => li.resourceLinkId === plain.id);
    expect(made).toHaveLength(1);
    expect(made[0]).toMatchObject({ resourceId: "quiz:volumevisual-paper", tag: "volumevisual-quiz" });
    expect(new Set(people.map((p) => scoresOf(p.user)[0]!.lineItemId))).toEqual(new Set([made[0]!.id]));
  });

  describe("AGS timestamps", () => {
    let tim: Person;
    let timAttempt: string;
    let first: { resourceLinkId: string; userId: string; createdAt: Date; scoreMaximum: number };
    const db = () => server.ctx.db();
    /** A released grade with the first row's createdAt, as rows written in one transaction or millisecond have. */
    const write = (points: number) =>
      db().gradeOutbox.create({
        data: {
          resourceLinkId: first.resourceLinkId,
          userId: first.userId,
          attemptId: timAttempt,
          scoreGiven: points,
          scoreMaximum: first.scoreMaximum,
          activityProgress: "Completed",
          gradingProgress: "FullyGraded",
          createdAt: first.createdAt,
        },
      });
    const delivered = async (id: string) => {
      wakeGradeDelivery(db());
      await until("the grade at the LMS", async () => {
        const row = await db().gradeOutbox.findUniqueOrThrow({ where: { id } });
        return row.deliveredAt !== null;
      });
    };
    const times = () => scoresOf(tim.user).map((s) => Date.parse(s.timestamp));

    it("sends each score of a student later than the last, even rows with one createdAt", async () => {
      tim = await student("Tim Stamp");
      timAttempt = await takeQuiz(tim);
      await until("the submission", async () => (await undelivered(timAttempt)) === 0);
      first = await db().gradeOutbox.findFirstOrThrow({ where: { attemptId: timAttempt } });
      await delivered((await write(10)).id);
      await delivered((await write(20)).id);

      expect(scoresOf(tim.user).map((s) => s.scoreGiven)).toEqual([undefined, 10, 20]);
      const [t0, t1, t2] = times();
      expect(t0).toBe(first.createdAt.getTime());
      expect(t1).toBeGreaterThan(t0!);
      expect(t2).toBeGreaterThan(t1!);
      const last = await db().ltiDeliveredScore.findUniqueOrThrow({
        where: { resourceLinkId_userId: { resourceLinkId: first.resourceLinkId, userId: first.userId } },
      });
      expect(last.timestamp?.getTime()).toBe(t2);

      // The control: the test LMS, like Moodle, refuses a score that is not newer than the one it has, so a second
      // row sent with its own createdAt would have failed above.
      const platform = await db().ltiPlatform.findUniqueOrThrow({ where: { id: reg.platformId } });
      const services = await db().ltiResourceLinkServices.findUniqueOrThrow({
        where: { resourceLinkId: first.resourceLinkId },
      });
      await expect(
        postScore(db(), platform, services.lineItemUrl!, {
          userId: tim.user.id,
          timestamp: new Date(t2!).toISOString(),
          scoreGiven: 30,
          scoreMaximum: 100,
          activityProgress: "Completed",
          gradingProgress: "FullyGraded",
        }),
      ).rejects.toMatchObject({ status: 409 });
      expect(scoresOf(tim.user)).toHaveLength(3);
    });

    it("sends a score again, newer, when the worker that sent it died before writing it down", async () => {
      const key = { resourceLinkId: first.resourceLinkId, userId: first.userId };
      const before = await db().ltiDeliveredScore.findUniqueOrThrow({ where: { resourceLinkId_userId: key } });
      const row = await write(30);
      await delivered(row.id);
      expect(scoresOf(tim.user).at(-1)!.scoreGiven).toBe(30);
      // Undo what the worker wrote after the LMS accepted the score: as if it had been killed right then, its
      // lease left to run out.
      await db().ltiGradeDelivery.deleteMany({ where: { outboxId: row.id } });
      await db().ltiDeliveredScore.update({ where: { resourceLinkId_userId: key }, data: before });
      await db().gradeOutbox.update({
        where: { id: row.id },
        data: { deliveredAt: null, lockedBy: "a worker that died", leaseUntil: new Date(Date.now() - 1000) },
      });
      await delivered(row.id);

      expect(scoresOf(tim.user).map((s) => s.scoreGiven)).toEqual([undefined, 10, 20, 30, 30]);
      const [, , , lost, again] = times();
      expect(again).toBeGreaterThan(lost!);
      const deliveries = await db().ltiGradeDelivery.findMany({ where: { outboxId: row.id } });
      expect(deliveries.map((d) => d.outcome)).toEqual(["sent"]);
    });
  });

  it("keeps a stream away from other workers while a slow LMS answers", async () => {
    const decoy = await student("Dee Coy");
    const slow = await student("Sol Slow");
    const w = createDb(inject("databaseUrl"));
    reg.lms.delayScores(2000);
    try {
      // The server's own worker sends one stream at a time: busy with the decoy's, it leaves the next to `w`.
      const decoyAttempt = await takeQuiz(decoy);
      const busy = () =>
        server.ctx
          .db()
          .gradeOutbox.findFirst({ where: { attemptId: decoyAttempt, deliveredAt: null, lockedBy: { not: null } } });
      await until("the server's worker on the decoy's stream", busy);
      const slowAttempt = await takeQuiz(slow);
      expect(await busy()).not.toBeNull();
      const short: DeliveryOptions = { retryBaseMs: 20, retryMaxMs: 20, leaseMs: 300 };
      let sending = true;
      const first = deliverDueGrades(w, server.ctx.log, short, { maxStreams: 1 }).finally(() => (sending = false));
      await until("the stream leased", () =>
        server.ctx.db().gradeOutbox.findFirst({ where: { attemptId: slowAttempt, lockedBy: { not: null } } }),
      );
      // Another worker keeps trying for the two seconds the LMS takes, well past the first lease.
      const others: number[] = [];
      while (sending) {
        const t = await deliverDueGrades(w, server.ctx.log, short, { maxStreams: 1 });
        others.push(t.sent + t.unchanged + t.failed);
        await new Promise((r) => setTimeout(r, 50));
      }
      expect(await first).toEqual({ sent: 1, unchanged: 0, failed: 0 });
      expect(others.length).toBeGreaterThan(10);
      expect(others.every((n) => n === 0)).toBe(true);
      expect(scoresOf(slow.user)).toHaveLength(1);
      const row = await server.ctx.db().gradeOutbox.findFirstOrThrow({
        where: { attemptId: slowAttempt },
        include: { deliveries: true },
      });
      expect(row.deliveries.map((d) => d.outcome)).toEqual(["sent"]);
    } finally {
      reg.lms.delayScores(0);
      await closeDb(w);
    }
  });
});
