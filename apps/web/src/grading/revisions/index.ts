// The answer revisions slider, mounted by the question-by-question grading page.
export { AnswerRevisionSlider, type SelectedRevision } from "./AnswerRevisionSlider.tsx";
