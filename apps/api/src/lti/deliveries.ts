// What instructors see of grade passback for one placement: per student, the newest grade in the outbox, whether
// the LMS has it, and every try at sending it. "Retry now" makes the waiting rows due at once.
import type { Db } from "../db/client.ts";
import type { GradeDeliveryList } from "./api-schemas.ts";

export async function placementDeliveries(db: Db, placementId: string): Promise<GradeDeliveryList> {
  const placement = await db.resourceLink.findUniqueOrThrow({
    where: { id: placementId },
    include: {
      ltiServices: true,
      course: { include: { ltiContext: { include: { deployment: { include: { platform: true } } } } } },
    },
  });
  const platform = placement.course.ltiContext?.deployment.platform ?? null;
  const rows = await db.gradeOutbox.findMany({
    where: { resourceLinkId: placementId },
    orderBy: [{ createdAt: "desc" }, { id: "desc" }],
    include: {
      attempt: { select: { user: { select: { id: true, displayName: true } } } },
      deliveries: { orderBy: { at: "desc" }, take: 10 },
    },
  });
  const byStudent = new Map<string, typeof rows>();
  for (const r of rows) {
    const list = byStudent.get(r.userId) ?? [];
    list.push(r);
    byStudent.set(r.userId, list);
  }
  const students: GradeDeliveryList["students"] = [];
  for (const list of byStudent.values()) {
    const latest = list[0]!;
    const history = list
      .flatMap((r) => r.deliveries)
      .sort((a, b) => b.at.getTime() - a.at.getTime())
      .slice(0, 10)
      .map((d) => ({ outcome: d.outcome, at: d.at.toISOString(), httpStatus: d.httpStatus, message: d.message }));
    students.push({
      student: { id: latest.attempt.user.id, displayName: latest.attempt.user.displayName },
      attemptId: latest.attemptId,
      scoreGiven: latest.scoreGiven,
      scoreMaximum: latest.scoreMaximum,
      activityProgress: latest.activityProgress,
      gradingProgress: latest.gradingProgress,
      // `tries` counts a try from its start (jobs/lease-queue.ts), so a first try under way is still "waiting".
      state: !platform
        ? "no_lms"
        : latest.deliveredAt
          ? "delivered"
          : latest.lastError !== null
            ? "retrying"
            : "waiting",
      tries: latest.tries,
      lastError: latest.lastError,
      nextAttemptAt: latest.deliveredAt || !platform ? null : latest.nextAttemptAt.toISOString(),
      deliveredAt: latest.deliveredAt?.toISOString() ?? null,
      history,
    });
  }
  students.sort((a, b) => a.student.displayName.localeCompare(b.student.displayName));
  return {
    lms: {
      connected: platform !== null,
      platform: platform ? platform.name || platform.issuer : null,
      lineItemUrl: placement.ltiServices?.lineItemUrl ?? null,
    },
    students,
  };
}

/** Makes every undelivered grade of the placement due now; returns how many. */
export async function retryNow(db: Db, placementId: string): Promise<number> {
  const { count } = await db.gradeOutbox.updateMany({
    where: { resourceLinkId: placementId, deliveredAt: null },
    data: { nextAttemptAt: new Date() },
  });
  return count;
}
