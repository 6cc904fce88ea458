// Quizzes for the exchange tests: the shipped paper quiz, and one that uses every question kind and every field an
// author may write (option feedback, shuffle, each partial-credit rule, text rubric items, parameter-task variants,
// figures, explanations and notes), with Markdown, math, an image link and characters XML must escape.
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { migrateQuiz, type Quiz } from "@volumevisual/quiz-schema";
import { parseQuizYaml } from "../../../quiz/load-yaml.ts";

const paperPath = fileURLToPath(new URL("../../../../../../quizzes/volumevisual-paper.yaml", import.meta.url));

export const paperQuiz = (): Quiz => parseQuizYaml(readFileSync(paperPath, "utf8"), "quizzes/volumevisual-paper.yaml");

export const IMAGE_LINK = "/api/course-images/00000000-0000-4000-8000-000000000001/" + "ab".repeat(32) + ".png";

export function everyKindQuiz(): Quiz {
  const paper = paperQuiz();
  const task = paper.questions.find((q) => q.id === "q6");
  if (task?.kind !== "parameter-task") throw new Error("the paper quiz's q6 is a parameter task");
  const withFigure = paper.questions.find((q) => q.figures.length > 0);
  if (!withFigure) throw new Error("the paper quiz has a question with figures");
  return migrateQuiz({
    schemaVersion: 1,
    id: "every-kind",
    title: 'Every kind & field: <all> of "them"',
    description: "Shown **before** the start.\n\nSecond paragraph with $x^2$.",
    settings: { attemptsAllowed: null, timeLimitMinutes: 30, dueAt: "2030-01-31T23:59:00.000Z", shuffleOptions: true },
    questions: [
      {
        id: "single",
        title: "S1",
        kind: "single-choice",
        points: 2,
        prompt: `Which is **right**? Inline math $a_1 < b_2$ and display:\n\n$$\\int_0^1 x\\,dx$$\n\n![the basin](${IMAGE_LINK})`,
        options: [
          { id: "a", text: "Right & proper", feedback: "Yes: *exactly*." },
          { id: "b", text: "Wrong <b>", feedback: "No ]]> never." },
          { id: "1c", text: "Also wrong" },
        ],
        correct: "a",
        shuffleOptions: false,
        explanation: "Because $a$ is.",
        authorNote: "For staff.",
        figures: withFigure.figures,
        scene: withFigure.scene,
      },
      ...(["right-minus-wrong", "all-or-nothing", "per-option"] as const).map((rule, i) => ({
        id: `multi-${i + 1}`,
        kind: "multiple-choice" as const,
        points: 3,
        prompt: `Pick the even numbers (${rule}).\n\n- first line\n- second line`,
        options: [
          { id: "two", text: "2", feedback: "Even." },
          { id: "three", text: "3" },
          { id: "four", text: "4" },
          { id: "five", text: "5", feedback: "Odd." },
          { id: "six", text: "6" },
        ],
        correct: ["two", "four", "six"],
        partialCredit: rule,
        ...(i === 0 ? { shuffleOptions: true } : {}),
      })),
      {
        id: "essay",
        kind: "text",
        points: 10,
        prompt: "Explain the difference.\n\n| a | b |\n|:-:|--:|\n| 1 | 2 |",
        maxLength: 800,
        graderNotes: "Look for `two` points.",
        rubricItems: [
          { points: 5, description: "Names DVR's cost", graderNote: "per frame" },
          { points: -2, description: "Confuses the two" },
        ],
        explanation: "DVR composites; IR extracts.",
      },
      {
        ...task,
        id: "task",
        variants: [
          { id: "low", label: "isovalue 0.3", reference: task.reference },
          { id: "high", label: "", prompt: "Another prompt.", reference: task.reference, rubric: task.rubric },
        ],
      },
    ],
  });
}
