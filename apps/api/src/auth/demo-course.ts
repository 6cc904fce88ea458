// The development sign-in's world: one demo course on the issuer "urn:volumevisual:dev" with a placement of every
// installed quiz, and users named by whoever signs in. The same tables and the same createSession as LTI.
import type { CourseRole } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { retryOnUniqueViolation } from "../db/retry.ts";
import { createSession, type CreatedSession } from "./session.ts";

export const DEV_ISSUER = "urn:volumevisual:dev";
/** The tool vouches for these identities itself: no LTI registration, so no client id (LtiPlatform needs one). */
export const DEV_REGISTRATION = { issuer: DEV_ISSUER, clientId: "" } as const;
export const DEMO_COURSE = {
  deploymentId: "dev",
  contextId: "demo",
  title: "Demo course: Volume Visualization",
  label: "DEMO",
} as const;

/** One demo user per (name, role): "Ada" the student and "Ada" the instructor are two people, as in an LMS. */
export function devSubject(name: string, role: CourseRole): string {
  return `${role}:${name.normalize("NFKC").trim().replace(/\s+/g, " ").toLowerCase()}`;
}

/**
 * Places every shipped quiz and each of the demo course's own published ones in the demo course (resource link id
 * "quiz-<quiz id>"), once; other courses' quizzes never.
 */
export async function ensureDemoPlacements(db: Db, courseId: string): Promise<void> {
  const quizzes = await db.quiz.findMany({
    where: { archivedAt: null, OR: [{ courseId: null }, { courseId, currentHash: { not: "" } }] },
    select: { id: true, title: true },
  });
  for (const q of quizzes) {
    await retryOnUniqueViolation(() =>
      db.resourceLink.upsert({
        where: { courseId_resourceLinkId: { courseId, resourceLinkId: `quiz-${q.id}` } },
        create: { courseId, resourceLinkId: `quiz-${q.id}`, kind: "quiz", title: q.title, quizId: q.id },
        update: {},
      }),
    );
  }
}

export async function devSignIn(db: Db, name: string, role: CourseRole): Promise<CreatedSession> {
  const session = await createSession(db, {
    registration: DEV_REGISTRATION,
    user: { subject: devSubject(name, role), displayName: name.trim() },
    course: { ...DEMO_COURSE },
    role,
  });
  await ensureDemoPlacements(db, session.courseId);
  return session;
}
