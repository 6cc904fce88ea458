// One criterion in the rubric editor: its id, label and points, the one sentence that explains its kind, its own
// form, the draft's issues beside the field they concern, and, live, what the reference and the starting state earn
// on it by the grader's code.
import { CriterionIdSchema, type CriterionScores, type DraftIssue, type RenderParams } from "@volumevisual/quiz-schema";
import { forwardRef } from "react";
import { type DraftCriterion, kindInfo } from "./criterion-kinds.ts";
import { Issues, NumberEntry, TextEntry } from "./fields.tsx";
import { CriterionForm } from "./forms/CriterionForm.tsx";
import { SETTING_NAMES, type SettingName } from "./use-live-points.ts";

type ScoreRow = CriterionScores["scores"][string][number];

export interface CriterionCardProps {
  criterion: DraftCriterion;
  index: number;
  count: number;
  /** The issues under this criterion, with paths relative to it (["label"], ["box", "x"], ...). */
  issues: readonly DraftIssue[];
  /** What each setting earns on it; missing while none is known. */
  earned: Partial<Record<SettingName, ScoreRow>>;
  updating: boolean;
  reference: RenderParams | null;
  current: RenderParams | null;
  onChange: (next: DraftCriterion) => void;
  onMove: (delta: -1 | 1) => void;
  onRemove: () => void;
}

const at = (issues: readonly DraftIssue[], field: string) =>
  issues.filter((i) => i.path[0] === field && i.path.length === 1);
const OWN = new Set(["id", "label", "points"]);

function Earned({ name, row, updating }: { name: SettingName; row: ScoreRow | undefined; updating: boolean }) {
  return (
    <div className="vv-rubric-editor__earned">
      <dt>{SETTING_NAMES[name]}</dt>
      <dd aria-busy={updating || undefined}>
        {row === undefined ? (
          <span className="vv-rubric-editor__hint">{updating ? "scoring…" : "not scored"}</span>
        ) : row.points === null ? (
          <span className="vv-rubric-editor__hint">— ({row.detail})</span>
        ) : (
          <>
            <strong>
              {row.points} of {row.maxPoints}
            </strong>{" "}
            <span className="vv-rubric-editor__detail">{row.detail}</span>
          </>
        )}
      </dd>
    </div>
  );
}

export const CriterionCard = forwardRef<HTMLHeadingElement, CriterionCardProps>(function CriterionCard(props, ref) {
  const { criterion: c, index, count, issues } = props;
  const info = kindInfo(c.kind);
  const others = issues.filter((i) => !(i.path.length === 1 && OWN.has(String(i.path[0]))));
  return (
    <li className="vv-rubric-editor__criterion" aria-labelledby={`rubric-criterion-${index}`}>
      <div className="vv-rubric-editor__head">
        <h4 id={`rubric-criterion-${index}`} ref={ref} tabIndex={-1}>
          {index + 1}. {info.name}: {c.label}
        </h4>
        <div className="vv-rubric-editor__actions">
          <button
            type="button"
            className="vv-button vv-button--small vv-button--ghost"
            disabled={index === 0}
            aria-label={`Move criterion ${c.id} up`}
            onClick={() => props.onMove(-1)}
          >
            ↑
          </button>
          <button
            type="button"
            className="vv-button vv-button--small vv-button--ghost"
            disabled={index === count - 1}
            aria-label={`Move criterion ${c.id} down`}
            onClick={() => props.onMove(1)}
          >
            ↓
          </button>
          <button
            type="button"
            className="vv-button vv-button--small vv-button--ghost"
            disabled={count === 1}
            title={count === 1 ? "A rubric needs at least one criterion" : undefined}
            aria-label={`Remove criterion ${c.id}`}
            onClick={props.onRemove}
          >
            Remove
          </button>
        </div>
      </div>
      <p className="vv-rubric-editor__explanation">{info.explanation}</p>
      <div className="vv-rubric-editor__row">
        <div>
          <TextEntry
            label="Id"
            value={c.id}
            maxLength={64}
            parse={(text) => {
              const r = CriterionIdSchema.safeParse(text.trim());
              return r.success ? { value: r.data, text: r.data } : { error: r.error.issues[0]!.message };
            }}
            onChange={(id) => props.onChange({ ...c, id })}
          />
          <Issues issues={at(issues, "id")} />
        </div>
        <div className="vv-rubric-editor__grow">
          <TextEntry
            label="Label (students read it before submitting)"
            value={c.label}
            maxLength={200}
            onChange={(label) => props.onChange({ ...c, label })}
          />
          <Issues issues={at(issues, "label")} />
        </div>
        <div>
          <NumberEntry
            label="Points"
            value={c.points}
            min={0}
            aboveMin
            max={1000}
            onChange={(points) => props.onChange({ ...c, points: points ?? c.points })}
          />
          <Issues issues={at(issues, "points")} />
        </div>
      </div>
      <CriterionForm criterion={c} onChange={props.onChange} reference={props.reference} current={props.current} />
      <Issues issues={others} />
      <dl className="vv-rubric-editor__points" aria-label={`What criterion ${c.id} gives`}>
        {(Object.keys(SETTING_NAMES) as SettingName[]).map((name) => (
          <Earned key={name} name={name} row={props.earned[name]} updating={props.updating} />
        ))}
      </dl>
    </li>
  );
});
