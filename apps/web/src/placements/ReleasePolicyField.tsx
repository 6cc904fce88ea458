// When scores go out (PlacementOverrides.releasePolicy, packages/quiz-schema/src/api/placement.ts): when staff
// release them, or as soon as an attempt is fully graded (the automatic grader's and choice scores then reach the
// student and the LMS without anyone pressing Release; an answer that needs a person still waits for one).
import type { ReleasePolicy } from "@volumevisual/quiz-schema";
import { ChoiceField } from "./ChoiceField.tsx";

const CHOICES: [ReleasePolicy, string][] = [
  ["hold", "When staff release them (default)"],
  ["auto", "Automatically once an attempt is fully graded"],
];

export function ReleasePolicyField(props: {
  value: ReleasePolicy;
  onChange: (v: ReleasePolicy) => void;
  disabled: boolean;
}) {
  return <ChoiceField legend="Release scores" choices={CHOICES} {...props} />;
}
