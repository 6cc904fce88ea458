// Placeholder until the parameter task editor lands.
import type { QuestionEditorProps } from "../question-props.ts";

export function ParameterTaskEditor(_: QuestionEditorProps<"parameter-task">) {
  return null;
}
