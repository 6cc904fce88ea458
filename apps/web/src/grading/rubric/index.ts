// Rubric items of text questions and the comment library, mounted by the question-by-question grading page.
// CommentLibrary inserts a picked comment into the feedback of the RubricItemsPanel of the same question when one is
// mounted, and always calls `onInsert` too (for the page's own feedback field on other questions).
export { CommentLibrary } from "./CommentLibrary.tsx";
export { RubricItemsPanel, type RubricItemsPanelProps } from "./RubricItemsPanel.tsx";
