// Sessions: one signed-in browser, bound to one user in one course with one role, as an LTI launch gives them
// (LTI core 5.3.6 `sub`, 5.4.1 context, 5.3.7 roles). The development sign-in and the LTI launch both end in
// `createSession`, so the rest of the API cannot tell them apart. Only the sha256 of the token is stored.
import { createHash, randomBytes } from "node:crypto";
import type { CourseRole } from "@volumevisual/quiz-schema";
import { sql, type Db } from "../db/client.ts";
import { retryOnUniqueViolation } from "../db/retry.ts";

/** How long a session lasts; long enough for a day of classes and a timed quiz started late in it. */
export const SESSION_TTL_MS = 12 * 60 * 60 * 1000;

export interface SessionIdentity {
  /**
   * Who vouches for the person and the course: the LTI registration the launch came through (its issuer and client
   * id), or the tool itself (the development sign-in: its own issuer, client id ""). Two registrations never share
   * a user or a course, even with the same issuer: each platform's key can sign for its own launches only.
   */
  registration: { issuer: string; clientId: string };
  /** The person, as the registration knows them (`subject` is unique within it). */
  user: { subject: string; displayName: string; email?: string | null };
  /** The course: an LMS context within one deployment of the registration. */
  course: { deploymentId: string; contextId: string; title: string; label?: string };
  /** The role in that course, already mapped from LTI roles (least privilege for unknown ones). */
  role: CourseRole;
  ttlMs?: number;
}

export interface CreatedSession {
  /** The secret for the cookie (or an Authorization: Bearer header); it is not stored anywhere. */
  token: string;
  sessionId: string;
  userId: string;
  courseId: string;
  role: CourseRole;
  expiresAt: Date;
}

/** What every authenticated request knows about its caller. */
export interface Auth {
  sessionId: string;
  userId: string;
  courseId: string;
  role: CourseRole;
  displayName: string;
  courseTitle: string;
  expiresAt: Date;
}

export const hashToken = (token: string) => createHash("sha256").update(token).digest("hex");

/**
 * Signs a user in: upserts the user, the course and the enrollment (the role is updated to what the launch says)
 * and creates a session. LTI's launch handler calls this after validating the id_token.
 */
export async function createSession(db: Db, identity: SessionIdentity): Promise<CreatedSession> {
  const { registration: r, user: u, course: c, role } = identity;
  const token = randomBytes(32).toString("base64url");
  const expiresAt = new Date(Date.now() + (identity.ttlMs ?? SESSION_TTL_MS));
  const created = await retryOnUniqueViolation(() =>
    db.$transaction(async (tx) => {
      const user = await tx.user.upsert({
        where: { issuer_clientId_subject: { issuer: r.issuer, clientId: r.clientId, subject: u.subject } },
        create: {
          issuer: r.issuer,
          clientId: r.clientId,
          subject: u.subject,
          displayName: u.displayName,
          email: u.email ?? null,
        },
        update: { displayName: u.displayName, ...(u.email !== undefined && { email: u.email }) },
      });
      const course = await tx.course.upsert({
        where: {
          issuer_clientId_deploymentId_contextId: {
            issuer: r.issuer,
            clientId: r.clientId,
            deploymentId: c.deploymentId,
            contextId: c.contextId,
          },
        },
        create: { ...c, issuer: r.issuer, clientId: r.clientId, label: c.label ?? "" },
        update: { title: c.title, ...(c.label !== undefined && { label: c.label }) },
      });
      await tx.enrollment.upsert({
        where: { userId_courseId: { userId: user.id, courseId: course.id } },
        create: { userId: user.id, courseId: course.id, role },
        update: { role },
      });
      // The LMS's word on the role is its latest launch: the person's other sessions in this course (another
      // device, an older tab) take the new role at once, so a demoted instructor keeps no instructor session.
      await tx.session.updateMany({
        where: { userId: user.id, courseId: course.id, role: { not: role } },
        data: { role },
      });
      const session = await tx.session.create({
        data: { tokenHash: hashToken(token), userId: user.id, courseId: course.id, role, expiresAt },
      });
      return { token, sessionId: session.id, userId: user.id, courseId: course.id, role, expiresAt };
    }),
  );
  forgetCached(db, (a) => a.userId === created.userId && a.courseId === created.courseId && a.role !== created.role);
  return created;
}

/**
 * Found sessions are remembered for a few seconds, because every request looks its session up (a student's player
 * saves every couple of seconds). Signing out or a new launch with another role here forgets at once; a session
 * deleted or changed by another API process stays as it was here for at most this long.
 */
export const SESSION_CACHE_MS = 5_000;
const MAX_CACHED = 20_000;
const cache = new WeakMap<Db, Map<string, { auth: Auth; until: number }>>();

function cacheOf(db: Db): Map<string, { auth: Auth; until: number }> {
  let c = cache.get(db);
  if (!c) cache.set(db, (c = new Map<string, { auth: Auth; until: number }>()));
  return c;
}

/** The live session a token belongs to, or null (unknown, expired). One indexed query, or none when cached. */
export async function findSession(db: Db, token: string): Promise<Auth | null> {
  const hash = hashToken(token);
  const cached = cacheOf(db).get(hash);
  const now = Date.now();
  if (cached && cached.until > now) return cached.auth;
  const auth = await lookUpSession(db, hash);
  if (auth) {
    const c = cacheOf(db);
    if (c.size >= MAX_CACHED) c.clear();
    c.set(hash, { auth, until: Math.min(now + SESSION_CACHE_MS, auth.expiresAt.getTime()) });
  } else cacheOf(db).delete(hash);
  return auth;
}

async function lookUpSession(db: Db, tokenHash: string): Promise<Auth | null> {
  const { rows } = await sql(db).query<{
    id: string;
    userId: string;
    courseId: string;
    role: CourseRole;
    expiresAt: Date;
    displayName: string;
    title: string;
  }>(
    // Session.expiresAt is a UTC timestamp without time zone (the init migration); compare and read it as UTC.
    `SELECT s.id, s."userId", s."courseId", s.role::text AS role, s."expiresAt" AT TIME ZONE 'UTC' AS "expiresAt",
            u."displayName", c.title
     FROM "Session" s JOIN "User" u ON u.id = s."userId" JOIN "Course" c ON c.id = s."courseId"
     WHERE s."tokenHash" = $1 AND s."expiresAt" > now() AT TIME ZONE 'UTC'`,
    [tokenHash],
  );
  const row = rows[0];
  if (!row) return null;
  return {
    sessionId: row.id,
    userId: row.userId,
    courseId: row.courseId,
    role: row.role,
    displayName: row.displayName,
    courseTitle: row.title,
    expiresAt: row.expiresAt,
  };
}

function forgetCached(db: Db, which: (auth: Auth) => boolean): void {
  const c = cacheOf(db);
  for (const [hash, entry] of c) if (which(entry.auth)) c.delete(hash);
}

export async function deleteSession(db: Db, sessionId: string): Promise<void> {
  await db.session.deleteMany({ where: { id: sessionId } });
  forgetCached(db, (a) => a.sessionId === sessionId);
}

/** Removes expired sessions; the deadline sweeper calls it now and then. */
export async function deleteExpiredSessions(db: Db): Promise<number> {
  const { count } = await db.session.deleteMany({ where: { expiresAt: { lt: new Date() } } });
  return count;
}
