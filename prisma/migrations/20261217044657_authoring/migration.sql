-- CreateEnum
CREATE TYPE "QuestionTestKind" AS ENUM ('validity', 'past_answers');

-- AlterTable
ALTER TABLE "Quiz" ADD COLUMN     "courseId" UUID,
ADD COLUMN     "draft" JSONB,
ADD COLUMN     "draftUpdatedAt" TIMESTAMPTZ(3),
ADD COLUMN     "createdById" UUID,
ALTER COLUMN "sourcePath" SET DEFAULT '',
ALTER COLUMN "currentHash" SET DEFAULT '';

-- AlterTable
ALTER TABLE "QuizVersion" ADD COLUMN     "number" INTEGER,
ADD COLUMN     "publishedById" UUID,
ADD COLUMN     "note" TEXT NOT NULL DEFAULT '';

-- CreateTable
CREATE TABLE "CourseImage" (
    "id" UUID NOT NULL,
    "courseId" UUID NOT NULL,
    "sha256" TEXT NOT NULL,
    "originalName" TEXT NOT NULL,
    "contentType" TEXT NOT NULL,
    "bytes" INTEGER NOT NULL,
    "width" INTEGER NOT NULL,
    "height" INTEGER NOT NULL,
    "uploadedById" UUID,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "CourseImage_pkey" PRIMARY KEY ("id")
);

-- CreateTable
CREATE TABLE "QuestionTest" (
    "id" UUID NOT NULL,
    "courseId" UUID NOT NULL,
    "quizId" TEXT NOT NULL,
    "questionId" TEXT NOT NULL,
    "kind" "QuestionTestKind" NOT NULL,
    "question" JSONB NOT NULL,
    "status" "GradingJobStatus" NOT NULL DEFAULT 'queued',
    "runAfter" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "tries" INTEGER NOT NULL DEFAULT 0,
    "maxTries" INTEGER NOT NULL DEFAULT 2,
    "lockedBy" TEXT,
    "lockedAt" TIMESTAMPTZ(3),
    "leaseUntil" TIMESTAMPTZ(3),
    "groupKey" TEXT NOT NULL DEFAULT '',
    "done" INTEGER NOT NULL DEFAULT 0,
    "total" INTEGER NOT NULL DEFAULT 0,
    "result" JSONB,
    "detail" TEXT,
    "createdById" UUID,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "updatedAt" TIMESTAMPTZ(3) NOT NULL,
    "finishedAt" TIMESTAMPTZ(3),

    CONSTRAINT "QuestionTest_pkey" PRIMARY KEY ("id")
);

-- CreateIndex
CREATE UNIQUE INDEX "CourseImage_courseId_sha256_key" ON "CourseImage"("courseId", "sha256");

-- CreateIndex
CREATE INDEX "QuestionTest_status_runAfter_idx" ON "QuestionTest"("status", "runAfter");

-- CreateIndex
CREATE INDEX "QuestionTest_quizId_questionId_idx" ON "QuestionTest"("quizId", "questionId");

-- CreateIndex
CREATE INDEX "Quiz_courseId_idx" ON "Quiz"("courseId");

-- AddForeignKey
ALTER TABLE "Quiz" ADD CONSTRAINT "Quiz_courseId_fkey" FOREIGN KEY ("courseId") REFERENCES "Course"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "CourseImage" ADD CONSTRAINT "CourseImage_courseId_fkey" FOREIGN KEY ("courseId") REFERENCES "Course"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "QuestionTest" ADD CONSTRAINT "QuestionTest_courseId_fkey" FOREIGN KEY ("courseId") REFERENCES "Course"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "QuestionTest" ADD CONSTRAINT "QuestionTest_quizId_fkey" FOREIGN KEY ("quizId") REFERENCES "Quiz"("id") ON DELETE CASCADE ON UPDATE CASCADE;
