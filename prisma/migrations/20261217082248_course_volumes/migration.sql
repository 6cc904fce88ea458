-- CreateEnum
CREATE TYPE "CourseVolumeState" AS ENUM ('uploading', 'ready');

-- CreateTable
CREATE TABLE "CourseVolume" (
    "id" TEXT NOT NULL,
    "courseId" UUID NOT NULL,
    "title" TEXT NOT NULL,
    "description" TEXT NOT NULL DEFAULT '',
    "fileName" TEXT NOT NULL,
    "bytes" BIGINT NOT NULL,
    "state" "CourseVolumeState" NOT NULL DEFAULT 'uploading',
    "dims" INTEGER[],
    "voxelType" TEXT,
    "storedBytes" BIGINT,
    "createdById" UUID,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "updatedAt" TIMESTAMPTZ(3) NOT NULL,
    "readyAt" TIMESTAMPTZ(3),

    CONSTRAINT "CourseVolume_pkey" PRIMARY KEY ("id")
);

-- CreateIndex
CREATE INDEX "CourseVolume_courseId_state_idx" ON "CourseVolume"("courseId", "state");

-- CreateIndex
CREATE INDEX "CourseVolume_state_createdAt_idx" ON "CourseVolume"("state", "createdAt");

-- AddForeignKey
ALTER TABLE "CourseVolume" ADD CONSTRAINT "CourseVolume_courseId_fkey" FOREIGN KEY ("courseId") REFERENCES "Course"("id") ON DELETE CASCADE ON UPDATE CASCADE;
