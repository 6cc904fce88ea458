// The grader renders a volume shared to a course only for an attempt in that course: a question (or an answer)
// naming another course's volume, or one deleted since, fails as `dataset-missing` before anything is rendered,
// so no course's data ever reaches another course's grades or images.
import { isCourseVolumeId } from "@volumevisual/quiz-schema";
import { courseOwnsVolume } from "../course-volumes/service.ts";
import type { Db } from "../db/client.ts";
import { GradingFailure } from "./failures.ts";

export async function assertCourseDataset(db: Db, courseId: string, datasetIds: string[]): Promise<void> {
  for (const id of new Set(datasetIds)) {
    if (isCourseVolumeId(id) && !(await courseOwnsVolume(db, courseId, id)))
      throw new GradingFailure(
        "dataset-missing",
        `The data set "${id}" is not a volume of this attempt's course (it may have been deleted).`,
      );
  }
}
