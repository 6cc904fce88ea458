// A quiz file imported as a new quiz of the session's course: parsed as the shipped files are (quiz-yaml.ts), then
// stored as the new quiz's draft under a fresh id (the file's own id names nothing here), unpublished.
import type { ImportYaml } from "@volumevisual/quiz-schema";
import type { Auth } from "../../auth/session.ts";
import type { Db } from "../../db/client.ts";
import { retryOnUniqueViolation } from "../../db/retry.ts";
import type { Prisma } from "../../generated/prisma/client.ts";
import { newCourseQuizId } from "../course-quizzes.ts";
import { ownedDraft } from "../draft.ts";
import { importQuizYaml } from "./quiz-yaml.ts";

export type ImportOutcome =
  { created: { id: string } } | { issues: { line: number | null; path: string; message: string }[] };

export async function importQuiz(db: Db, auth: Auth, input: ImportYaml): Promise<ImportOutcome> {
  const result = importQuizYaml(input.yaml, input.fileName);
  if ("issues" in result) return { issues: result.issues };
  const quiz = result.quiz;
  return retryOnUniqueViolation(async () => {
    const id = newCourseQuizId();
    await db.quiz.create({
      data: {
        id,
        title: quiz.title,
        courseId: auth.courseId,
        draft: ownedDraft(quiz as unknown as Record<string, unknown>, id) as Prisma.InputJsonObject,
        draftUpdatedAt: new Date(),
        createdById: auth.userId,
      },
    });
    return { created: { id } };
  });
}
