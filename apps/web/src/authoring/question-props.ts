// The contract between the quiz editor and the editor of one question: the question as drafted (a QuestionInput
// of one kind, possibly not valid yet), a change handler that replaces it, and the draft's issues under it.
import type { DraftIssue, QuestionInput } from "@volumevisual/quiz-schema";

export type DraftQuestion<K extends QuestionInput["kind"] = QuestionInput["kind"]> = Extract<
  QuestionInput,
  { kind: K }
>;

export interface QuestionEditorProps<K extends QuestionInput["kind"]> {
  quizId: string;
  question: DraftQuestion<K>;
  onChange: (next: DraftQuestion<K>) => void;
  /** The draft's issues under this question, with paths relative to the question. */
  issues: readonly DraftIssue[];
}
