// When students see the answer key with their released results (PlacementOverrides.revealAnswers,
// packages/quiz-schema/src/api/placement.ts): never, once they have no attempt left, or after the due date (the
// default; with no due date, after their last attempt). Never while an attempt of theirs is running, so releasing
// attempt 1 does not hand over the key to attempt 2. A quiz file that says it never reveals its answers keeps them.
import type { RevealAnswers } from "@volumevisual/quiz-schema";
import { ChoiceField } from "./ChoiceField.tsx";

const CHOICES: [RevealAnswers, string][] = [
  ["after_due_date", "After the due date (default; with no due date, after the student's last attempt)"],
  ["after_last_attempt", "After the student's last attempt (or the due date, if that comes first)"],
  ["never", "Never"],
];

export function RevealAnswersField(props: {
  value: RevealAnswers;
  onChange: (v: RevealAnswers) => void;
  disabled: boolean;
  /** The quiz file says its answers are never shown (`revealAnswersAfterRelease: false`). */
  quizNeverReveals: boolean;
}) {
  return (
    <ChoiceField
      legend="Show correct answers with released scores"
      choices={CHOICES}
      value={props.quizNeverReveals ? "never" : props.value}
      onChange={props.onChange}
      disabled={props.disabled || props.quizNeverReveals}
      note={props.quizNeverReveals ? "This quiz never shows its correct answers (its file says so)." : undefined}
    />
  );
}
