-- CreateEnum
CREATE TYPE "SurveyPosition" AS ENUM ('before', 'after');

-- CreateTable
CREATE TABLE "StudentTag" (
    "courseId" UUID NOT NULL,
    "userId" UUID NOT NULL,
    "tag" TEXT NOT NULL,
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "StudentTag_pkey" PRIMARY KEY ("courseId","userId","tag")
);

-- CreateTable
CREATE TABLE "CourseGroup" (
    "courseId" UUID NOT NULL,
    "groupId" TEXT NOT NULL,
    "name" TEXT NOT NULL DEFAULT '',
    "setId" TEXT,
    "setName" TEXT NOT NULL DEFAULT '',
    "syncedAt" TIMESTAMPTZ(3) NOT NULL,

    CONSTRAINT "CourseGroup_pkey" PRIMARY KEY ("courseId","groupId")
);

-- CreateTable
CREATE TABLE "CourseGroupMember" (
    "courseId" UUID NOT NULL,
    "groupId" TEXT NOT NULL,
    "subject" TEXT NOT NULL,

    CONSTRAINT "CourseGroupMember_pkey" PRIMARY KEY ("courseId","groupId","subject")
);

-- CreateTable
CREATE TABLE "PlacementSurvey" (
    "resourceLinkId" UUID NOT NULL,
    "surveyId" TEXT NOT NULL,
    "content" JSONB NOT NULL,
    "position" "SurveyPosition" NOT NULL,
    "required" BOOLEAN NOT NULL DEFAULT false,
    "anonymous" BOOLEAN NOT NULL DEFAULT false,
    "closesAt" TIMESTAMPTZ(3),
    "createdAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,
    "updatedAt" TIMESTAMPTZ(3) NOT NULL,

    CONSTRAINT "PlacementSurvey_pkey" PRIMARY KEY ("resourceLinkId")
);

-- CreateTable
CREATE TABLE "SurveyResponse" (
    "id" UUID NOT NULL,
    "resourceLinkId" UUID NOT NULL,
    "userId" UUID,
    "answers" JSONB NOT NULL,
    "updatedAt" TIMESTAMPTZ(3),

    CONSTRAINT "SurveyResponse_pkey" PRIMARY KEY ("id")
);

-- CreateTable
CREATE TABLE "SurveyCompletion" (
    "resourceLinkId" UUID NOT NULL,
    "userId" UUID NOT NULL,
    "completedAt" TIMESTAMPTZ(3) NOT NULL DEFAULT CURRENT_TIMESTAMP,

    CONSTRAINT "SurveyCompletion_pkey" PRIMARY KEY ("resourceLinkId","userId")
);

-- CreateIndex
CREATE UNIQUE INDEX "SurveyResponse_resourceLinkId_userId_key" ON "SurveyResponse"("resourceLinkId", "userId");

-- AddForeignKey
ALTER TABLE "StudentTag" ADD CONSTRAINT "StudentTag_courseId_fkey" FOREIGN KEY ("courseId") REFERENCES "Course"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "StudentTag" ADD CONSTRAINT "StudentTag_userId_fkey" FOREIGN KEY ("userId") REFERENCES "User"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "CourseGroup" ADD CONSTRAINT "CourseGroup_courseId_fkey" FOREIGN KEY ("courseId") REFERENCES "Course"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "CourseGroupMember" ADD CONSTRAINT "CourseGroupMember_courseId_groupId_fkey" FOREIGN KEY ("courseId", "groupId") REFERENCES "CourseGroup"("courseId", "groupId") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "PlacementSurvey" ADD CONSTRAINT "PlacementSurvey_resourceLinkId_fkey" FOREIGN KEY ("resourceLinkId") REFERENCES "ResourceLink"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "SurveyResponse" ADD CONSTRAINT "SurveyResponse_resourceLinkId_fkey" FOREIGN KEY ("resourceLinkId") REFERENCES "ResourceLink"("id") ON DELETE CASCADE ON UPDATE CASCADE;

-- AddForeignKey
ALTER TABLE "SurveyCompletion" ADD CONSTRAINT "SurveyCompletion_resourceLinkId_fkey" FOREIGN KEY ("resourceLinkId") REFERENCES "ResourceLink"("id") ON DELETE CASCADE ON UPDATE CASCADE;
