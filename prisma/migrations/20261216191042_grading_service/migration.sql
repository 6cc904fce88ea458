-- CreateEnum
CREATE TYPE "RegradeStatus" AS ENUM ('preparing', 'ready', 'applied', 'cancelled');

-- CreateEnum
CREATE TYPE "RegradeItemStatus" AS ENUM ('pending', 'ready', 'failed');

-- AlterEnum
ALTER TYPE "ScoreStatus" ADD VALUE 'needs_review';

-- DropIndex
DROP INDEX "GradingJob_attemptId_questionId_answerVersion_key";

-- AlterTable
ALTER TABLE "QuestionScore" ADD COLUMN     "images" JSONB;

-- AlterTable
ALTER TABLE "GradingJob" ADD COLUMN     "finishedAt" TIMESTAMPTZ(3),
ADD COLUMN     "groupKey" TEXT NOT NULL DEFAULT '',
ADD COLUMN     "leaseUntil" TIMESTAMPTZ(3),
ADD COLUMN     "maxTries" INTEGER NOT NULL DEFAULT 3,
ADD COLUMN     "priority" INTEGER NOT NULL DEFAULT 0,
ADD COLUMN     "quizVersionId" UUID,
ADD COLUMN     "regradeId" UUID,
ADD COLUMN     "timings" JSONB;

-- Jobs written before this migration grade with their attempt's quiz version, and a running one keeps the lease it had.
UPDATE "GradingJob" j SET "quizVersionId" = a."quizVersionId" FROM "Attempt" a WHERE a.id = j."attemptId";
UPDATE "GradingJob" SET "leaseUntil" = "lockedAt" + interval '10 minutes' WHERE status = 'running';
ALTER TABLE "GradingJob" ALTER COLUMN "quizVersionId" SET NOT NULL;

-- AlterTable
ALTER TABLE "GradeOutbox" ADD COLUMN     "leaseUntil" TIMESTAMPTZ(3),
ADD COLUMN     "lockedBy" TEXT;

-- AlterTable
ALTER TABLE "LtiDeliveredScore" ADD COLUMN     "timestamp" TIMESTAMPTZ(3);

-- CreateTable
CREATE TABLE "GradingImage" (
    "hash" TEXT NOT NULL,
    "png" BYTEA NOT NULL,
    "width" INTEGER NOT NULL,
    "height" INTEGER NOT NULL,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "GradingImage_pkey" PRIMARY KEY ("hash")
);

-- CreateTable
CREATE TABLE "ScoreChange" (
    "id" UUID NOT NULL,
    "attemptId" UUID NOT NULL,
    "questionId" TEXT NOT NULL,
    "source" "ScoreSource" NOT NULL,
    "byUserId" UUID,
    "regradeId" UUID,
    "oldStatus" "ScoreStatus",
    "newStatus" "ScoreStatus" NOT NULL,
    "oldPoints" DOUBLE PRECISION,
    "newPoints" DOUBLE PRECISION,
    "reason" TEXT NOT NULL DEFAULT '',
    "at" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "ScoreChange_pkey" PRIMARY KEY ("id")
);

-- CreateTable
CREATE TABLE "Regrade" (
    "id" UUID NOT NULL,
    "resourceLinkId" UUID NOT NULL,
    "questionId" TEXT,
    "quizVersionId" UUID NOT NULL,
    "reason" TEXT NOT NULL DEFAULT '',
    "status" "RegradeStatus" NOT NULL DEFAULT 'preparing',
    "requestedById" UUID,
    "appliedById" UUID,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "appliedAt" TIMESTAMPTZ(3),

    CONSTRAINT "Regrade_pkey" PRIMARY KEY ("id")
);

-- CreateTable
CREATE TABLE "RegradeItem" (
    "regradeId" UUID NOT NULL,
    "attemptId" UUID NOT NULL,
    "questionId" TEXT NOT NULL,
    "status" "RegradeItemStatus" NOT NULL DEFAULT 'pending',
    "oldPoints" DOUBLE PRECISION,
    "oldSource" "ScoreSource",
    "newPoints" DOUBLE PRECISION,
    "result" JSONB,
    "reason" TEXT,

    CONSTRAINT "RegradeItem_pkey" PRIMARY KEY ("regradeId","attemptId","questionId")
);

-- CreateTable
CREATE TABLE "GradingWorker" (
    "id" TEXT NOT NULL,
    "host" TEXT NOT NULL,
    "pid" INTEGER NOT NULL,
    "startedAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "lastSeenAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "stoppedAt" TIMESTAMPTZ(3),
    "jobsDone" INTEGER NOT NULL DEFAULT 0,
    "jobsFailed" INTEGER NOT NULL DEFAULT 0,

    CONSTRAINT "GradingWorker_pkey" PRIMARY KEY ("id")
);

-- CreateIndex
CREATE INDEX "ScoreChange_attemptId_questionId_at_idx" ON "ScoreChange"("attemptId", "questionId", "at");

-- CreateIndex
CREATE INDEX "Regrade_resourceLinkId_createdAt_idx" ON "Regrade"("resourceLinkId", "createdAt");

-- CreateIndex
CREATE INDEX "GradingJob_attemptId_questionId_idx" ON "GradingJob"("attemptId", "questionId");

-- CreateIndex
CREATE INDEX "GradingJob_regradeId_idx" ON "GradingJob"("regradeId");

-- AddForeignKey
ALTER TABLE "GradingJob" ADD CONSTRAINT "GradingJob_regradeId_fkey" FOREIGN KEY ("regradeId") REFERENCES "Regrade"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "ScoreChange" ADD CONSTRAINT "ScoreChange_attemptId_fkey" FOREIGN KEY ("attemptId") REFERENCES "Attempt"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "Regrade" ADD CONSTRAINT "Regrade_resourceLinkId_fkey" FOREIGN KEY ("resourceLinkId") REFERENCES "ResourceLink"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "RegradeItem" ADD CONSTRAINT "RegradeItem_regradeId_fkey" FOREIGN KEY ("regradeId") REFERENCES "Regrade"("id") ON DELETE CASCADE ON UPDATE CASCADE;
