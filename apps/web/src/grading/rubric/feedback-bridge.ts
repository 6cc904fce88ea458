// The rubric panel's feedback draft, shared with the comment library of the same question (both are mounted by the
// grading page with fixed props, neither inside the other): the library saves the current feedback as a comment
// and inserts a picked comment into it. Only the active panel (the one that has the digit keys) registers. Where no
// panel of the question is registered (a parameter task), the library only calls its `onInsert`.
import { create } from "zustand";

interface FeedbackTarget {
  /** The panel that registered it (a page may show a group's panel beside the answer's; the active one owns it). */
  owner: string;
  feedback: string;
  insert: (text: string) => void;
}

interface Bridge {
  targets: Record<string, FeedbackTarget>;
  set: (key: string, target: FeedbackTarget) => void;
  /** Removes the target if `owner` still holds it. */
  clear: (key: string, owner: string) => void;
}

export const bridgeKey = (placementId: string, questionId: string) => `${placementId}/${questionId}`;

export const useFeedbackBridge = create<Bridge>((set) => ({
  targets: {},
  set: (key, target) => set((s) => ({ targets: { ...s.targets, [key]: target } })),
  clear: (key, owner) =>
    set((s) => {
      if (s.targets[key]?.owner !== owner) return s;
      const targets = { ...s.targets };
      delete targets[key];
      return { targets };
    }),
}));

/** The feedback with a comment added: on a new paragraph when there is text already. */
export function withComment(feedback: string, comment: string): string {
  const trimmed = feedback.replace(/\s+$/, "");
  return trimmed === "" ? comment : `${trimmed}\n\n${comment}`;
}
