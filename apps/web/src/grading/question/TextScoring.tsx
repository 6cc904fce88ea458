// Text answers are scored with rubric items (grading/rubric: the rubric items panel), for one answer or a group of
// identical ones at once; the panel takes the digit keys for its items while it is the active one. Feedback can
// take a comment from the course's comment library.
import type { QuestionScore } from "@volumevisual/quiz-schema";
import { CommentLibrary, RubricItemsPanel } from "../rubric/index.ts";

export function TextScoring(props: {
  placementId: string;
  questionId: string;
  attemptIds: string[];
  score: QuestionScore | null;
  maxPoints: number;
  onScored: (scores: QuestionScore[]) => void;
  onInsert?: (text: string) => void;
  /** A group's panel beside the answer's own: the answer's panel keeps the digit keys. */
  group?: boolean;
}) {
  return (
    <div className="vv-grade-text" data-group={props.group || undefined}>
      <RubricItemsPanel
        placementId={props.placementId}
        questionId={props.questionId}
        attemptIds={props.attemptIds}
        score={props.score}
        maxPoints={props.maxPoints}
        active={!props.group}
        onScored={props.onScored}
      />
      {props.onInsert && (
        <CommentLibrary placementId={props.placementId} questionId={props.questionId} onInsert={props.onInsert} />
      )}
    </div>
  );
}
