// The migration that keys users and courses by registration (20261216210242_identities_by_registration) keeps every
// row: on a database as the migration before it left it, with two registrations of one issuer and a person enrolled
// through both, each course gets the registration it was launched through, and the person becomes one user per
// registration, each with the enrollments, sessions, attempts, accommodations and outbox rows of their own courses.
import { readdirSync, readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import pg from "pg";
import { describe, expect, inject, it } from "vitest";

const migrationsDir = fileURLToPath(new URL("./migrations/", import.meta.url));
const THIS = "20261216210242_identities_by_registration";

async function withDatabase(base: string, fn: (client: pg.Client) => Promise<void>): Promise<void> {
  const name = `vv_ident_${Date.now().toString(36)}_${Math.floor(Math.random() * 1e6)}`;
  const admin = new pg.Client({ connectionString: base });
  await admin.connect();
  await admin.query(`CREATE DATABASE ${name}`);
  const url = new URL(base);
  url.pathname = `/${name}`;
  const client = new pg.Client({ connectionString: url.toString() });
  await client.connect();
  try {
    await fn(client);
  } finally {
    await client.end();
    await admin.query(`DROP DATABASE IF EXISTS ${name} WITH (FORCE)`);
    await admin.end();
  }
}

const migration = (name: string) => readFileSync(`${migrationsDir}${name}/migration.sql`, "utf8");

const I = "https://canvas.instructure.com";
const ids = {
  p1: "00000000-0000-4000-8000-000000000001",
  p2: "00000000-0000-4000-8000-000000000002",
  p3: "00000000-0000-4000-8000-000000000003",
  d1: "00000000-0000-4000-8000-000000000011",
  d2: "00000000-0000-4000-8000-000000000012",
  c1: "00000000-0000-4000-8000-000000000021",
  c2: "00000000-0000-4000-8000-000000000022",
  c3: "00000000-0000-4000-8000-000000000023",
  demo: "00000000-0000-4000-8000-000000000024",
  u: "00000000-0000-4000-8000-000000000031",
  v: "00000000-0000-4000-8000-000000000032",
  dev: "00000000-0000-4000-8000-000000000033",
  r1: "00000000-0000-4000-8000-000000000041",
  r2: "00000000-0000-4000-8000-000000000042",
  qv: "00000000-0000-4000-8000-000000000051",
  a1: "00000000-0000-4000-8000-000000000061",
  a2: "00000000-0000-4000-8000-000000000062",
};

describe(`migration ${THIS}`, () => {
  it("gives courses and users the registration they came through, one user per registration", async () => {
    await withDatabase(inject("databaseUrl"), async (db) => {
      const all = readdirSync(migrationsDir, { withFileTypes: true })
        .filter((d) => d.isDirectory())
        .map((d) => d.name)
        .sort();
      for (const name of all.slice(0, all.indexOf(THIS))) await db.query(migration(name));

      const q = (text: string, values: unknown[] = []) => db.query(text, values);
      for (const [id, issuer, client] of [
        [ids.p1, I, "school-a"],
        [ids.p2, I, "school-b"],
        [ids.p3, "https://moodle.example.edu", "moodle-1"],
      ])
        await q(
          `INSERT INTO "LtiPlatform" (id, issuer, "clientId", "authUrl", "tokenUrl", "jwksUrl", source, "updatedAt")
           VALUES ($1, $2, $3, 'https://x/a', 'https://x/t', 'https://x/j', 'admin', now())`,
          [id, issuer, client],
        );
      await q(
        `INSERT INTO "LtiDeployment" (id, "platformId", "deploymentId") VALUES ($1, $2, 'dep'), ($3, $4, 'dep')`,
        [ids.d1, ids.p1, ids.d2, ids.p2],
      );
      for (const [id, issuer, context] of [
        [ids.c1, I, "ctx-a"],
        [ids.c2, I, "ctx-b"],
        [ids.c3, "https://moodle.example.edu", "ctx-m"],
        [ids.demo, "urn:volumevisual:dev", "demo"],
      ])
        await q(
          `INSERT INTO "Course" (id, issuer, "deploymentId", "contextId", "updatedAt") VALUES ($1, $2, 'dep', $3, now())`,
          [id, issuer, context],
        );
      await q(
        `INSERT INTO "LtiContext" ("courseId", "deploymentId", "updatedAt") VALUES ($1, $2, now()), ($3, $4, now())`,
        [ids.c1, ids.d1, ids.c2, ids.d2],
      );
      for (const [id, issuer, subject] of [
        [ids.u, I, "sub-1"],
        [ids.v, I, "sub-2"],
        [ids.dev, "urn:volumevisual:dev", "student:ada"],
      ])
        await q(
          `INSERT INTO "User" (id, issuer, subject, "displayName", "updatedAt") VALUES ($1, $2, $3, 'Name', now())`,
          [id, issuer, subject],
        );
      for (const [user, course, role] of [
        [ids.u, ids.c1, "instructor"],
        [ids.u, ids.c2, "student"],
        [ids.v, ids.c1, "student"],
        [ids.dev, ids.demo, "student"],
      ])
        await q(
          `INSERT INTO "Enrollment" ("userId", "courseId", role, "updatedAt") VALUES ($1, $2, $3::"CourseRole", now())`,
          [user, course, role],
        );
      await q(
        `INSERT INTO "Session" (id, "tokenHash", "userId", "courseId", role, "expiresAt")
         VALUES (gen_random_uuid(), 'h1', $1, $2, 'instructor', now() + interval '1 hour'),
                (gen_random_uuid(), 'h2', $1, $3, 'student', now() + interval '1 hour')`,
        [ids.u, ids.c1, ids.c2],
      );
      await q(
        `INSERT INTO "Quiz" (id, title, "sourcePath", "currentHash", "updatedAt") VALUES ('q', 'Q', 'q.yaml', 'h', now())`,
      );
      await q(
        `INSERT INTO "QuizVersion" (id, "quizId", "contentHash", "schemaVersion", content) VALUES ($1, 'q', 'h', 1, '{}')`,
        [ids.qv],
      );
      await q(
        `INSERT INTO "ResourceLink" (id, "courseId", "resourceLinkId", kind, "quizId", "updatedAt")
         VALUES ($1, $2, 'link', 'quiz', 'q', now()), ($3, $4, 'link', 'quiz', 'q', now())`,
        [ids.r1, ids.c1, ids.r2, ids.c2],
      );
      await q(
        `INSERT INTO "Attempt" (id, "resourceLinkId", "userId", "quizVersionId", number, seed, "maxScore", "updatedAt")
         VALUES ($1, $2, $3, $4, 1, 1, 10, now()), ($5, $6, $7, $4, 1, 1, 10, now())`,
        [ids.a1, ids.r1, ids.v, ids.qv, ids.a2, ids.r2, ids.u],
      );
      await q(
        `INSERT INTO "QuestionScore" ("attemptId", "questionId", status, points, "maxPoints", "gradedById")
         VALUES ($1, 'q1', 'graded', 1, 1, $2)`,
        [ids.a1, ids.u],
      );
      await q(`INSERT INTO "Accommodation" ("resourceLinkId", "userId", "updatedAt") VALUES ($1, $2, now())`, [
        ids.r2,
        ids.u,
      ]);
      await q(
        `INSERT INTO "GradeOutbox" (id, "resourceLinkId", "userId", "attemptId", "scoreMaximum", "activityProgress", "gradingProgress")
         VALUES (gen_random_uuid(), $1, $2, $3, 10, 'Submitted', 'Pending')`,
        [ids.r2, ids.u, ids.a2],
      );

      await db.query(migration(THIS));

      const courses = Object.fromEntries(
        (await q(`SELECT id, "clientId" FROM "Course"`)).rows.map((r: { id: string; clientId: string }) => [
          r.id,
          r.clientId,
        ]),
      );
      expect(courses).toEqual({ [ids.c1]: "school-a", [ids.c2]: "school-b", [ids.c3]: "moodle-1", [ids.demo]: "" });

      const users = (await q(`SELECT id, issuer, subject, "clientId" FROM "User" ORDER BY subject, "clientId"`))
        .rows as { id: string; subject: string; clientId: string }[];
      expect(users.map((u) => [u.subject, u.clientId])).toEqual([
        ["student:ada", ""],
        ["sub-1", "school-a"],
        ["sub-1", "school-b"],
        ["sub-2", "school-a"],
      ]);
      expect(users.find((u) => u.subject === "sub-1" && u.clientId === "school-a")?.id).toBe(ids.u);
      const split = users.find((u) => u.subject === "sub-1" && u.clientId === "school-b")!.id;
      expect(split).not.toBe(ids.u);

      const one = async (text: string, values: unknown[]) =>
        ((await q(text, values)).rows as { userId: string }[]).map((r) => r.userId);
      expect(
        await one(`SELECT "userId" FROM "Enrollment" WHERE "courseId" = $1 AND role = 'instructor'`, [ids.c1]),
      ).toEqual([ids.u]);
      expect(await one(`SELECT "userId" FROM "Enrollment" WHERE "courseId" = $1`, [ids.c2])).toEqual([split]);
      expect(await one(`SELECT "userId" FROM "Session" WHERE "courseId" = $1`, [ids.c1])).toEqual([ids.u]);
      expect(await one(`SELECT "userId" FROM "Session" WHERE "courseId" = $1`, [ids.c2])).toEqual([split]);
      expect(await one(`SELECT "userId" FROM "Attempt" WHERE id = $1`, [ids.a2])).toEqual([split]);
      expect(await one(`SELECT "userId" FROM "Accommodation" WHERE "resourceLinkId" = $1`, [ids.r2])).toEqual([split]);
      expect(await one(`SELECT "userId" FROM "GradeOutbox" WHERE "resourceLinkId" = $1`, [ids.r2])).toEqual([split]);
      expect(
        await one(`SELECT "gradedById" AS "userId" FROM "QuestionScore" WHERE "attemptId" = $1`, [ids.a1]),
      ).toEqual([ids.u]);
      expect(
        (
          (await q(`SELECT count(*)::int AS n FROM pg_tables WHERE tablename LIKE '\\_vv\\_%'`)).rows[0] as {
            n: number;
          }
        ).n,
      ).toBe(0);
      await expect(
        q(
          `INSERT INTO "User" (id, issuer, subject, "clientId", "updatedAt") VALUES (gen_random_uuid(), $1, 'sub-1', 'school-a', now())`,
          [I],
        ),
      ).rejects.toThrow(/User_issuer_clientId_subject_key/);
      await expect(
        q(`INSERT INTO "User" (id, issuer, subject, "updatedAt") VALUES (gen_random_uuid(), $1, 'sub-9', now())`, [I]),
      ).rejects.toThrow(/clientId/);
    });
  });
});
