// The statistics page's view: which attempt counts and the grouping (each with its groups' sizes), written into
// the address so that a link reproduces the view (statistics-view.ts).
import type { GroupingOption } from "@volumevisual/quiz-schema";
import { AttemptChoiceSchema } from "@volumevisual/quiz-schema";
import { ATTEMPT_WORDS, type StatisticsView } from "./statistics-view.ts";

export function groupingWords(g: GroupingOption): string {
  const sizes = g.groups.map((x) => `${x.label}: ${x.size}`).join(", ");
  return sizes ? `${g.label} (${sizes})` : `${g.label} (no groups)`;
}

export function StatisticsControls(props: {
  view: StatisticsView;
  groupings: readonly GroupingOption[];
  onChange: (view: StatisticsView) => void;
}) {
  const { view, groupings } = props;
  const known = view.group === null || groupings.some((g) => g.id === view.group);
  return (
    <form className="vv-stats__controls" aria-label="What the statistics count" onSubmit={(e) => e.preventDefault()}>
      <label>
        Attempts counted{" "}
        <select
          name="attempts"
          value={view.attempts}
          onChange={(e) => props.onChange({ ...view, attempts: AttemptChoiceSchema.parse(e.target.value) })}
        >
          {AttemptChoiceSchema.options.map((a) => (
            <option key={a} value={a}>
              {ATTEMPT_WORDS[a]}
            </option>
          ))}
        </select>
      </label>
      <label>
        Split by{" "}
        <select
          name="group"
          value={view.group ?? ""}
          onChange={(e) => props.onChange({ ...view, group: e.target.value || null })}
        >
          <option value="">No grouping (the whole class)</option>
          {!known && <option value={view.group!}>{view.group} (not available)</option>}
          {groupings.map((g) => (
            <option key={g.id} value={g.id}>
              {groupingWords(g)}
            </option>
          ))}
        </select>
      </label>
    </form>
  );
}
