-- Users and courses belong to the LTI registration (issuer + client id) they came through, not to the issuer
-- alone: two registrations of one issuer must never share a person or a course (prisma/schema.prisma, User).
-- Existing rows get the registration they were made through where it can be derived:
--   a course, the registration of the deployment its latest launch came through (LtiContext), else the only
--   registration of its issuer, else none ("", as the development sign-in's demo course)
--   a user, the registration of the courses they are enrolled in. A user enrolled through several registrations of
--   one issuer (the very case this closes) becomes one user per registration: the rows of each registration's
--   courses (enrollments, sessions, attempts, accommodations, grades for the LMS, scores given as staff) move to
--   that registration's user. A user of no registration keeps "" (the development sign-in's users).

-- DropIndex
DROP INDEX "User_issuer_subject_key";

-- DropIndex
DROP INDEX "Course_issuer_deploymentId_contextId_key";

-- AlterTable
ALTER TABLE "User" ADD COLUMN     "clientId" TEXT NOT NULL DEFAULT '';

-- AlterTable
ALTER TABLE "Course" ADD COLUMN     "clientId" TEXT NOT NULL DEFAULT '';

-- Courses: the registration of their latest launch
UPDATE "Course" c SET "clientId" = p."clientId"
FROM "LtiContext" x
JOIN "LtiDeployment" d ON d.id = x."deploymentId"
JOIN "LtiPlatform" p ON p.id = d."platformId"
WHERE x."courseId" = c.id AND p.issuer = c.issuer;

-- Courses without one (their deployment was removed): the only registration of their issuer, if it has one
UPDATE "Course" c SET "clientId" = p."clientId"
FROM "LtiPlatform" p
WHERE c."clientId" = '' AND p.issuer = c.issuer
  AND (SELECT count(*) FROM "LtiPlatform" q WHERE q.issuer = c.issuer) = 1;

-- Each user's registrations, from the courses they are enrolled in or made attempts in
CREATE TABLE "_vv_user_registration" AS
SELECT DISTINCT u.id AS "userId", c."clientId"
FROM "User" u
JOIN "Enrollment" e ON e."userId" = u.id
JOIN "Course" c ON c.id = e."courseId"
WHERE c."clientId" <> '' AND c.issuer = u.issuer
UNION
SELECT DISTINCT u.id, c."clientId"
FROM "User" u
JOIN "Attempt" a ON a."userId" = u.id
JOIN "ResourceLink" r ON r.id = a."resourceLinkId"
JOIN "Course" c ON c.id = r."courseId"
WHERE c."clientId" <> '' AND c.issuer = u.issuer;

-- The user row keeps the first registration (by client id)
UPDATE "User" u SET "clientId" = f.first
FROM (SELECT "userId", min("clientId") AS first FROM "_vv_user_registration" GROUP BY "userId") f
WHERE f."userId" = u.id;

-- A new user row for each further registration
CREATE TABLE "_vv_user_split" AS
SELECT r."userId" AS "oldId", r."clientId", gen_random_uuid() AS "newId"
FROM "_vv_user_registration" r
JOIN "User" u ON u.id = r."userId"
WHERE r."clientId" <> u."clientId";

INSERT INTO "User" (id, issuer, subject, "displayName", email, "createdAt", "updatedAt", "clientId")
SELECT s."newId", u.issuer, u.subject, u."displayName", u.email, u."createdAt", u."updatedAt", s."clientId"
FROM "_vv_user_split" s
JOIN "User" u ON u.id = s."oldId";

-- The rows of each further registration's courses move to its user
UPDATE "Enrollment" e SET "userId" = s."newId"
FROM "_vv_user_split" s, "Course" c
WHERE e."userId" = s."oldId" AND c.id = e."courseId" AND c."clientId" = s."clientId";

UPDATE "Session" t SET "userId" = s."newId"
FROM "_vv_user_split" s, "Course" c
WHERE t."userId" = s."oldId" AND c.id = t."courseId" AND c."clientId" = s."clientId";

UPDATE "Attempt" a SET "userId" = s."newId"
FROM "_vv_user_split" s, "ResourceLink" r, "Course" c
WHERE a."userId" = s."oldId" AND r.id = a."resourceLinkId" AND c.id = r."courseId" AND c."clientId" = s."clientId";

UPDATE "Accommodation" a SET "userId" = s."newId"
FROM "_vv_user_split" s, "ResourceLink" r, "Course" c
WHERE a."userId" = s."oldId" AND r.id = a."resourceLinkId" AND c.id = r."courseId" AND c."clientId" = s."clientId";

UPDATE "GradeOutbox" o SET "userId" = s."newId"
FROM "_vv_user_split" s, "ResourceLink" r, "Course" c
WHERE o."userId" = s."oldId" AND r.id = o."resourceLinkId" AND c.id = r."courseId" AND c."clientId" = s."clientId";

UPDATE "LtiDeliveredScore" d SET "userId" = s."newId"
FROM "_vv_user_split" s, "ResourceLink" r, "Course" c
WHERE d."userId" = s."oldId" AND r.id = d."resourceLinkId" AND c.id = r."courseId" AND c."clientId" = s."clientId";

UPDATE "QuestionScore" q SET "gradedById" = s."newId"
FROM "_vv_user_split" s, "Attempt" a, "ResourceLink" r, "Course" c
WHERE q."gradedById" = s."oldId" AND a.id = q."attemptId" AND r.id = a."resourceLinkId" AND c.id = r."courseId"
  AND c."clientId" = s."clientId";

UPDATE "ScoreChange" q SET "byUserId" = s."newId"
FROM "_vv_user_split" s, "Attempt" a, "ResourceLink" r, "Course" c
WHERE q."byUserId" = s."oldId" AND a.id = q."attemptId" AND r.id = a."resourceLinkId" AND c.id = r."courseId"
  AND c."clientId" = s."clientId";

UPDATE "Regrade" g SET "requestedById" = s."newId"
FROM "_vv_user_split" s, "ResourceLink" r, "Course" c
WHERE g."requestedById" = s."oldId" AND r.id = g."resourceLinkId" AND c.id = r."courseId"
  AND c."clientId" = s."clientId";

UPDATE "Regrade" g SET "appliedById" = s."newId"
FROM "_vv_user_split" s, "ResourceLink" r, "Course" c
WHERE g."appliedById" = s."oldId" AND r.id = g."resourceLinkId" AND c.id = r."courseId"
  AND c."clientId" = s."clientId";

DROP TABLE "_vv_user_split";

DROP TABLE "_vv_user_registration";

-- Every new row names its registration
ALTER TABLE "User" ALTER COLUMN "clientId" DROP DEFAULT;

ALTER TABLE "Course" ALTER COLUMN "clientId" DROP DEFAULT;

-- CreateIndex
CREATE UNIQUE INDEX "User_issuer_clientId_subject_key" ON "User"("issuer", "clientId", "subject");

-- CreateIndex
CREATE UNIQUE INDEX "Course_issuer_clientId_deploymentId_contextId_key" ON "Course"("issuer", "clientId", "deploymentId", "contextId");
