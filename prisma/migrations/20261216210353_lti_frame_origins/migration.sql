-- AlterTable
ALTER TABLE "LtiPlatform" ADD COLUMN     "frameOrigins" TEXT[] DEFAULT ARRAY[]::TEXT[];
