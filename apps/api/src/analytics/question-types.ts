// The question types of the paper's Table 5, and which questions are "data set related" (section 5 of the paper: 12
// of its 21 questions are, 9 are not). A question is data set related when a student works with a data set to
// answer it: a parameter task, a question with a rendering panel (`scene`), or a question whose figures show a data
// set (every figure is rendered from RenderParams, packages/quiz-schema/src/quiz/scene.ts). docs/statistics.md
// "Question types" states the rule; question-types.test.ts checks the shipped quiz gives the paper's 12 and 9.
import type { Question, TypeStatistics } from "@volumevisual/quiz-schema";

export const isDatasetRelated = (q: Question): boolean =>
  q.kind === "parameter-task" || q.scene !== undefined || q.figures.length > 0;

export const isChoice = (q: Pick<Question, "kind">): boolean =>
  q.kind === "single-choice" || q.kind === "multiple-choice";

export interface QuestionType {
  type: TypeStatistics["type"];
  label: string;
  includes: (q: Question) => boolean;
}

/** In the order of the paper's Table 5 (all, then the data set split, then the kind split). */
export const QUESTION_TYPES: readonly QuestionType[] = [
  { type: "all", label: "All questions", includes: () => true },
  { type: "data-set", label: "Data set related", includes: isDatasetRelated },
  { type: "non-data-set", label: "Data set unrelated", includes: (q) => !isDatasetRelated(q) },
  { type: "text", label: "Text", includes: (q) => q.kind === "text" },
  { type: "choice", label: "Choice (single and multiple)", includes: isChoice },
  { type: "parameter", label: "Parameter task", includes: (q) => q.kind === "parameter-task" },
];
