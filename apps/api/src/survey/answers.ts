// A student's survey answers checked against the survey they answer (the snapshot in PlacementSurvey.content):
// SurveyAnswersSchema only knows the shapes of values, so whether a value fits its item is decided here.
import type { Survey, SurveyAnswers } from "@volumevisual/quiz-schema";
import { badRequest } from "../http/errors.ts";

/**
 * The answers to store: each checked against its item (a Likert point 1-5, or "na" where the item offers it; one of
 * a choice item's option ids; text within the item's maxLength). Blank text is an item left blank and dropped.
 * Throws 400 naming every unknown item id, or the first items whose value does not fit.
 */
export function checkAnswers(survey: Survey, answers: SurveyAnswers): SurveyAnswers {
  const items = new Map(survey.items.map((i) => [i.id, i]));
  const unknown = Object.keys(answers).filter((id) => !items.has(id));
  if (unknown.length > 0)
    throw badRequest(
      `This survey has no item${unknown.length === 1 ? "" : "s"} ${unknown.map((id) => `"${id}"`).join(", ")}.`,
      "unknown_survey_item",
    );
  const problems: string[] = [];
  const out: SurveyAnswers = {};
  for (const [id, value] of Object.entries(answers)) {
    const item = items.get(id)!;
    const name = `${item.label} (${id})`;
    if (item.kind === "likert") {
      if (typeof value === "number") out[id] = value;
      else if (value === "na" && item.allowNotApplicable) out[id] = value;
      else
        problems.push(
          `${name} takes a rating from 1 to 5${item.allowNotApplicable ? ' or "na" (not applicable)' : ""}`,
        );
    } else if (item.kind === "choice") {
      if (typeof value === "string" && item.options.some((o) => o.id === value)) out[id] = value;
      else problems.push(`${name} takes one of ${item.options.map((o) => `"${o.id}"`).join(", ")}`);
    } else {
      if (typeof value !== "string") problems.push(`${name} takes text`);
      else if ([...value].length > item.maxLength)
        problems.push(`${name} takes at most ${item.maxLength} characters (${[...value].length} sent)`);
      else if (value.trim() !== "") out[id] = value;
    }
  }
  if (problems.length > 0) throw badRequest(`${problems.slice(0, 5).join("; ")}.`, "invalid_survey_answer");
  return out;
}
