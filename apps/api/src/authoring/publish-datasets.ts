// A course's quiz may show only the volumes shared to that course (course-volumes/, docs/course-volumes.md):
// students of the course could not open another course's volume, and the grader refuses it as `dataset-missing`
// (grading/course-datasets.ts), so publishing such a quiz would give them questions nobody can answer or grade.
// Every data set reference counts, wherever it sits in a question: the scene, its starting parameters, the
// reference parameters and the figures.
import { isCourseVolumeId, type DraftIssue, type Quiz } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";

export interface DatasetUse {
  datasetId: string;
  /** Where the id sits in the quiz, as the editor's issue paths name it. */
  path: (string | number)[];
}

/** Every `dataset: { id }` in the quiz's questions that names a volume shared to a course. */
export function courseVolumeUses(quiz: Quiz): DatasetUse[] {
  const uses: DatasetUse[] = [];
  const walk = (value: unknown, path: (string | number)[]) => {
    if (Array.isArray(value)) value.forEach((v, i) => walk(v, [...path, i]));
    else if (value !== null && typeof value === "object") {
      for (const [key, v] of Object.entries(value)) {
        const id = key === "dataset" ? (v as { id?: unknown } | null)?.id : undefined;
        if (typeof id === "string" && isCourseVolumeId(id)) uses.push({ datasetId: id, path: [...path, key, "id"] });
        else walk(v, [...path, key]);
      }
    }
  };
  walk(quiz.questions, ["questions"]);
  return uses;
}

/** The places where the quiz names a volume `courseId` does not hold ready (another course's, or one deleted). */
export async function foreignVolumeIssues(db: Db, courseId: string, quiz: Quiz): Promise<DraftIssue[]> {
  const uses = courseVolumeUses(quiz);
  if (uses.length === 0) return [];
  const owned = await db.courseVolume.findMany({
    where: { id: { in: [...new Set(uses.map((u) => u.datasetId))] }, courseId, state: "ready" },
    select: { id: true },
  });
  const ours = new Set(owned.map((o) => o.id));
  return uses
    .filter((u) => !ours.has(u.datasetId))
    .map((u) => ({
      path: u.path,
      message: `"${u.datasetId}" is not a volume shared to this course (another course's, or one deleted since): choose one of this course's data sets`,
    }));
}
