// What the statistics page shows, as the address's query: which attempt counts and the grouping, so that a link
// reproduces the view. Unknown or malformed values fall back to the defaults (the server's: the last attempt, no
// grouping) rather than breaking the page.
import { AttemptChoiceSchema, GroupingIdSchema, type AttemptChoice } from "@volumevisual/quiz-schema";

export interface StatisticsView {
  attempts: AttemptChoice;
  /** A grouping id, or null for no grouping. */
  group: string | null;
}

export const DEFAULT_VIEW: StatisticsView = { attempts: "last", group: null };

export function parseView(search: string): StatisticsView {
  const params = new URLSearchParams(search);
  const attempts = AttemptChoiceSchema.safeParse(params.get("attempts"));
  const group = GroupingIdSchema.safeParse(params.get("group"));
  return {
    attempts: attempts.success ? attempts.data : DEFAULT_VIEW.attempts,
    group: group.success ? group.data : null,
  };
}

/** The query for `view`, defaults left out: "" for the default view, else e.g. "attempts=best&group=tags". */
export function viewQuery(view: StatisticsView): string {
  const params = new URLSearchParams();
  if (view.attempts !== DEFAULT_VIEW.attempts) params.set("attempts", view.attempts);
  if (view.group) params.set("group", view.group);
  return params.toString();
}

export const ATTEMPT_WORDS: Record<AttemptChoice, string> = {
  first: "First attempt",
  last: "Last attempt (as the gradebook)",
  best: "Best attempt (highest total)",
  all: "All attempts (each a row)",
};
