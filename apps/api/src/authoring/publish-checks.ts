// Before students get a parameter task, its rubric must have been tested against the real grader ("Test this
// question", apps/api/src/authoring/question-tests/): a finished validity test of exactly the drafted question,
// whose latest run found the rubric fair. A question that fails is a blocker; the instructor may still publish
// after confirming (PublishRequest.acceptUntestedOrUnfair).
import {
  ParameterTaskSchema,
  QuestionTestResultSchema,
  type PublishBlockers,
  type Quiz,
} from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { canonicalJson } from "../quiz/load-yaml.ts";

type Blocker = PublishBlockers["questions"][number];

/** Canonical JSON of a tested question as the schema reads it, or null for one that no longer parses. */
function testedQuestion(raw: unknown): string | null {
  const parsed = ParameterTaskSchema.safeParse(raw);
  return parsed.success ? canonicalJson(parsed.data) : null;
}

export async function publishBlockers(db: Db, quizId: string, quiz: Quiz): Promise<Blocker[]> {
  const tasks = quiz.questions.filter((q) => q.kind === "parameter-task");
  if (tasks.length === 0) return [];
  const tests = await db.questionTest.findMany({
    where: { quizId, kind: "validity", status: "done", questionId: { in: tasks.map((t) => t.id) } },
    orderBy: [{ finishedAt: "desc" }, { createdAt: "desc" }],
    select: { questionId: true, question: true, result: true },
  });
  const blockers: Blocker[] = [];
  for (const task of tasks) {
    const label = task.title ?? task.id;
    const drafted = canonicalJson(task);
    const ofTask = tests.filter((t) => t.questionId === task.id);
    // Newest first: the latest finished test of exactly this content decides.
    const latest = ofTask.find((t) => testedQuestion(t.question) === drafted);
    if (!latest) {
      blockers.push(
        ofTask.length === 0
          ? {
              questionId: task.id,
              reason: "untested",
              message: `${label} has never been tested: run "Test this question" to check its rubric against the grader.`,
            }
          : {
              questionId: task.id,
              reason: "stale",
              message: `${label} changed since its last test: run "Test this question" again.`,
            },
      );
      continue;
    }
    const result = QuestionTestResultSchema.safeParse(latest.result);
    if (!result.success) {
      blockers.push({
        questionId: task.id,
        reason: "untested",
        message: `${label}'s last test left no readable result: run "Test this question" again.`,
      });
    } else if (!result.data.fair) {
      const why = result.data.warnings.length > 0 ? `: ${result.data.warnings.join("; ")}` : "";
      blockers.push({ questionId: task.id, reason: "unfair", message: `${label}'s rubric is unfair${why}.` });
    }
  }
  return blockers;
}
