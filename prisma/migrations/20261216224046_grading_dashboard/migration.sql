-- CreateEnum
CREATE TYPE "RegradeRequestStatus" AS ENUM ('open', 'escalated', 'resolved');

-- AlterTable
ALTER TABLE "Course" ADD COLUMN     "taCanRelease" BOOLEAN NOT NULL DEFAULT false;

-- AlterTable
ALTER TABLE "ResourceLink" ADD COLUMN     "gradingSalt" TEXT NOT NULL DEFAULT (gen_random_uuid())::text;

-- AlterTable
ALTER TABLE "QuestionScore" ADD COLUMN     "adjustment" DOUBLE PRECISION NOT NULL DEFAULT 0,
ADD COLUMN     "reviewedById" UUID,
ADD COLUMN     "reviewedAt" TIMESTAMPTZ(3),
ADD COLUMN     "releasedAt" TIMESTAMPTZ(3);

-- AlterTable
ALTER TABLE "ScoreChange" ADD COLUMN     "regradeRequestId" UUID;

-- CreateTable
CREATE TABLE "AnswerRevision" (
    "attemptId" UUID NOT NULL,
    "questionId" TEXT NOT NULL,
    "version" INTEGER NOT NULL,
    "schemaVersion" INTEGER NOT NULL,
    "value" JSONB NOT NULL,
    "savedAt" TIMESTAMPTZ(3) NOT NULL,

    CONSTRAINT "AnswerRevision_pkey" PRIMARY KEY ("attemptId","questionId","version")
);

-- CreateTable
CREATE TABLE "RubricItem" (
    "id" UUID NOT NULL,
    "resourceLinkId" UUID NOT NULL,
    "questionId" TEXT NOT NULL,
    "position" INTEGER NOT NULL,
    "points" DOUBLE PRECISION NOT NULL,
    "description" TEXT NOT NULL,
    "graderNote" TEXT NOT NULL DEFAULT '',
    "version" INTEGER NOT NULL DEFAULT 1,
    "createdById" UUID,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "updatedAt" TIMESTAMPTZ(3) NOT NULL,
    "deletedAt" TIMESTAMPTZ(3),

    CONSTRAINT "RubricItem_pkey" PRIMARY KEY ("id")
);

-- CreateTable
CREATE TABLE "RubricItemVersion" (
    "itemId" UUID NOT NULL,
    "version" INTEGER NOT NULL,
    "points" DOUBLE PRECISION NOT NULL,
    "description" TEXT NOT NULL,
    "graderNote" TEXT NOT NULL,
    "changedById" UUID,
    "reason" TEXT NOT NULL DEFAULT '',
    "at" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "RubricItemVersion_pkey" PRIMARY KEY ("itemId","version")
);

-- CreateTable
CREATE TABLE "RubricItemGrade" (
    "attemptId" UUID NOT NULL,
    "questionId" TEXT NOT NULL,
    "itemId" UUID NOT NULL,
    "appliedById" UUID,
    "appliedAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "RubricItemGrade_pkey" PRIMARY KEY ("attemptId","questionId","itemId")
);

-- CreateTable
CREATE TABLE "GradingComment" (
    "id" UUID NOT NULL,
    "resourceLinkId" UUID NOT NULL,
    "questionId" TEXT NOT NULL,
    "text" TEXT NOT NULL,
    "uses" INTEGER NOT NULL DEFAULT 0,
    "createdById" UUID,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "GradingComment_pkey" PRIMARY KEY ("id")
);

-- CreateTable
CREATE TABLE "RegradeRequest" (
    "id" UUID NOT NULL,
    "resourceLinkId" UUID NOT NULL,
    "attemptId" UUID NOT NULL,
    "questionId" TEXT NOT NULL,
    "criterionId" TEXT,
    "message" TEXT NOT NULL,
    "status" "RegradeRequestStatus" NOT NULL DEFAULT 'open',
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "escalatedById" UUID,
    "escalatedAt" TIMESTAMPTZ(3),
    "escalationNote" TEXT NOT NULL DEFAULT '',
    "reply" TEXT NOT NULL DEFAULT '',
    "resolvedById" UUID,
    "resolvedAt" TIMESTAMPTZ(3),
    "oldPoints" DOUBLE PRECISION,
    "newPoints" DOUBLE PRECISION,

    CONSTRAINT "RegradeRequest_pkey" PRIMARY KEY ("id")
);

-- CreateIndex
CREATE INDEX "RubricItem_resourceLinkId_questionId_idx" ON "RubricItem"("resourceLinkId", "questionId");

-- CreateIndex
CREATE INDEX "RubricItemGrade_itemId_idx" ON "RubricItemGrade"("itemId");

-- CreateIndex
CREATE INDEX "GradingComment_resourceLinkId_questionId_idx" ON "GradingComment"("resourceLinkId", "questionId");

-- CreateIndex
CREATE INDEX "RegradeRequest_resourceLinkId_status_idx" ON "RegradeRequest"("resourceLinkId", "status");

-- CreateIndex
CREATE INDEX "RegradeRequest_attemptId_questionId_idx" ON "RegradeRequest"("attemptId", "questionId");

-- AddForeignKey
ALTER TABLE "AnswerRevision" ADD CONSTRAINT "AnswerRevision_attemptId_fkey" FOREIGN KEY ("attemptId") REFERENCES "Attempt"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "RubricItem" ADD CONSTRAINT "RubricItem_resourceLinkId_fkey" FOREIGN KEY ("resourceLinkId") REFERENCES "ResourceLink"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "RubricItemVersion" ADD CONSTRAINT "RubricItemVersion_itemId_fkey" FOREIGN KEY ("itemId") REFERENCES "RubricItem"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "RubricItemGrade" ADD CONSTRAINT "RubricItemGrade_attemptId_fkey" FOREIGN KEY ("attemptId") REFERENCES "Attempt"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "RubricItemGrade" ADD CONSTRAINT "RubricItemGrade_itemId_fkey" FOREIGN KEY ("itemId") REFERENCES "RubricItem"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "GradingComment" ADD CONSTRAINT "GradingComment_resourceLinkId_fkey" FOREIGN KEY ("resourceLinkId") REFERENCES "ResourceLink"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "RegradeRequest" ADD CONSTRAINT "RegradeRequest_resourceLinkId_fkey" FOREIGN KEY ("resourceLinkId") REFERENCES "ResourceLink"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "RegradeRequest" ADD CONSTRAINT "RegradeRequest_attemptId_fkey" FOREIGN KEY ("attemptId") REFERENCES "Attempt"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- Existing answers start their history with the version saved today.
INSERT INTO "AnswerRevision" ("attemptId", "questionId", "version", "schemaVersion", "value", "savedAt")
SELECT "attemptId", "questionId", "version", "schemaVersion", "value", "savedAt" FROM "Answer";
