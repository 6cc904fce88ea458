// The question bank: every quiz an instructor may copy questions from, grouped by course, with a line of each
// question to recognise it by. Which quizzes those are is readable.ts's rule; this file only lists the candidates
// (the shipped quizzes, and the quizzes of every course where the user is an instructor) and asks it of each.
import type { BankQuestion, QuestionBank } from "@volumevisual/quiz-schema";
import type { Auth } from "../../auth/session.ts";
import type { Db } from "../../db/client.ts";
import { readableQuizContent } from "../readable.ts";

const KINDS = new Set<BankQuestion["kind"]>(["single-choice", "multiple-choice", "text", "parameter-task"]);
const EXCERPT_MAX = 200;

/** The first non-empty line of a Markdown prompt, as plain text (images by their alt text, links by their text). */
export function promptExcerpt(prompt: string): string {
  const line = prompt.split("\n").find((l) => l.trim() !== "") ?? "";
  const text = line
    .replace(/!\[([^\]]*)\]\([^)]*\)/g, "$1")
    .replace(/\[([^\]]*)\]\([^)]*\)/g, "$1")
    .replace(/^\s{0,3}(#{1,6}\s+|>\s?|[-*+]\s+|\d+[.)]\s+)/, "")
    .replace(/(\*\*|__|\*|_|`)(.+?)\1/g, "$2")
    .replace(/\s+/g, " ")
    .trim();
  return text.length > EXCERPT_MAX ? `${text.slice(0, EXCERPT_MAX - 1)}…` : text;
}

/** A draft's questions as the bank lists them; entries that are not questions yet are skipped. */
export function bankQuestions(content: Record<string, unknown>): BankQuestion[] {
  const questions = content["questions"];
  if (!Array.isArray(questions)) return [];
  return questions.flatMap((q): BankQuestion[] => {
    if (typeof q !== "object" || q === null) return [];
    const { id, title, kind, prompt, points } = q as Record<string, unknown>;
    if (typeof id !== "string" || !KINDS.has(kind as BankQuestion["kind"])) return [];
    return [
      {
        id,
        title: typeof title === "string" ? title : null,
        kind: kind as BankQuestion["kind"],
        excerpt: typeof prompt === "string" ? promptExcerpt(prompt) : "",
        prompt: typeof prompt === "string" ? prompt : "",
        points: typeof points === "number" ? points : 0,
      },
    ];
  });
}

export async function questionBank(db: Db, auth: Pick<Auth, "userId" | "courseId">): Promise<QuestionBank> {
  const courses = await db.course.findMany({
    where: { enrollments: { some: { userId: auth.userId, role: "instructor" } } },
    select: { id: true, title: true, label: true },
  });
  // The session's course first, then the others by title.
  courses.sort((a, b) =>
    a.id === auth.courseId
      ? -1
      : b.id === auth.courseId
        ? 1
        : a.title.localeCompare(b.title) || a.id.localeCompare(b.id),
  );
  const candidates = await db.quiz.findMany({
    where: {
      archivedAt: null,
      OR: [{ courseId: null, currentHash: { not: "" } }, { courseId: { in: courses.map((c) => c.id) } }],
    },
    orderBy: [{ title: "asc" }, { id: "asc" }],
    select: { id: true, courseId: true },
  });
  const byCourse = new Map<string | null, QuestionBank["sources"][number]["quizzes"]>();
  for (const candidate of candidates) {
    const readable = await readableQuizContent(db, auth, candidate.id);
    if (!readable) continue;
    const list = byCourse.get(readable.courseId) ?? [];
    list.push({ id: readable.id, title: readable.title, questions: bankQuestions(readable.content) });
    byCourse.set(readable.courseId, list);
  }
  const sources: QuestionBank["sources"] = courses
    .filter((c) => byCourse.has(c.id))
    .map((c) => ({
      course: { id: c.id, title: c.title || c.label || "Untitled course" },
      quizzes: byCourse.get(c.id)!,
    }));
  const shipped = byCourse.get(null);
  if (shipped) sources.push({ course: null, quizzes: shipped });
  return { sources };
}
