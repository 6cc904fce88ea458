// The projection from the authoring form to what a student may see while an attempt is open, in that attempt's
// own order. Every field is copied by name, never spread, so that a field added to the authoring form later stays
// hidden until someone decides to show it here.
import { z } from "zod";
import type { Option, Question, StudentQuestion } from "./question.ts";
import { StudentQuestionSchema } from "./question.ts";
import type { Quiz } from "./quiz.ts";
import type { Figure, StudentFigure } from "./scene.ts";

export const StudentQuizSchema = z.object({
  id: z.string(),
  title: z.string(),
  description: z.string(),
  questions: z.array(StudentQuestionSchema),
});
export type StudentQuiz = z.output<typeof StudentQuizSchema>;

const studentFigure = (f: Figure): StudentFigure => ({ id: f.id, caption: f.caption });

export function toStudentQuestion(q: Question, optionOrder?: readonly string[]): StudentQuestion {
  const common = {
    id: q.id,
    prompt: q.prompt,
    points: q.points,
    figures: q.figures.map(studentFigure),
    ...(q.title !== undefined && { title: q.title }),
    ...(q.scene !== undefined && { scene: q.scene }),
  };
  switch (q.kind) {
    case "single-choice":
      return { ...common, kind: q.kind, options: ordered(q.options, optionOrder) };
    case "multiple-choice":
      return { ...common, kind: q.kind, options: ordered(q.options, optionOrder), partialCredit: q.partialCredit };
    case "text":
      return { ...common, kind: q.kind, maxLength: q.maxLength };
    case "parameter-task":
      return {
        ...common,
        kind: q.kind,
        scene: q.scene,
        referenceImage: q.referenceImage,
        gradedAspects: q.rubric.criteria.map((c) => ({
          label: c.label,
          points: c.points,
          byPerson: c.kind === "manual",
        })),
      };
  }
}

/** Question order and per-question option order for one attempt; the same seed always gives the same order. */
export interface AttemptOrder {
  questionIds: string[];
  optionOrder: Record<string, string[]>;
}

export function attemptOrder(quiz: Quiz, seed: number): AttemptOrder {
  const random = mulberry32(seed);
  const questionIds = quiz.questions.map((q) => q.id);
  if (quiz.settings.shuffleQuestions) shuffle(questionIds, random);
  const optionOrder: Record<string, string[]> = {};
  for (const q of quiz.questions) {
    if (q.kind !== "single-choice" && q.kind !== "multiple-choice") continue;
    const ids = q.options.map((o) => o.id);
    if (q.shuffleOptions ?? quiz.settings.shuffleOptions) shuffle(ids, random);
    optionOrder[q.id] = ids;
  }
  return { questionIds, optionOrder };
}

export function toStudentQuiz(quiz: Quiz, order: AttemptOrder = attemptOrder(quiz, 0)): StudentQuiz {
  const byId = new Map(quiz.questions.map((q) => [q.id, q]));
  const questions = order.questionIds.flatMap((id) => {
    const q = byId.get(id);
    return q ? [toStudentQuestion(q, order.optionOrder[id])] : [];
  });
  return { id: quiz.id, title: quiz.title, description: quiz.description, questions };
}

function ordered(options: readonly Option[], order: readonly string[] | undefined): Option[] {
  const copies = options.map((o) => ({ id: o.id, text: o.text }));
  if (!order) return copies;
  const rank = new Map(order.map((id, i) => [id, i]));
  return copies.sort((a, b) => (rank.get(a.id) ?? Infinity) - (rank.get(b.id) ?? Infinity));
}

function shuffle<T>(items: T[], random: () => number): void {
  for (let i = items.length - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [items[i], items[j]] = [items[j] as T, items[i] as T];
  }
}

/** A small, well-distributed 32-bit PRNG (Tommy Ettinger's mulberry32), so that orders are reproducible. */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
