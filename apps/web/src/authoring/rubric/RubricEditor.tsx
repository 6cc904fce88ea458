// The rubric editor of a parameter task: the list of criteria (add one of each kind, remove, reorder; id, label,
// points), each kind's form with pickers that take values from the reference or the study workspace, the points'
// sum against the question's with a one-click fix, and beside every criterion what the reference and the starting
// state earn, live, by the grader's own criterion code (use-live-points.ts). The parameter task editor mounts it
// with the question, its change handler, the workspace's settings and the draft's issues under the question.
import { RenderParamsSchema, type DraftIssue, type RenderParams } from "@volumevisual/quiz-schema";
import { useRef, useState } from "react";
import { LiveRegion, useAnnouncer } from "../../lib/dom/live-region.tsx";
import type { DraftQuestion } from "../question-props.ts";
import { CriterionCard } from "./CriterionCard.tsx";
import {
  CRITERION_KINDS,
  type CriterionKind,
  type DraftCriterion,
  freeCriterionId,
  kindInfo,
  newCriterion,
  scalePoints,
  sumPoints,
} from "./criterion-kinds.ts";
import { Issues, SelectEntry } from "./fields.tsx";
import { SETTING_NAMES, type SettingName, useLivePoints } from "./use-live-points.ts";
import "./rubric-editor.css";

export interface RubricEditorProps {
  /** The parameter task as drafted; the editor changes its `rubric` (and, with "make points match", `points`). */
  question: DraftQuestion<"parameter-task">;
  onChange: (next: DraftQuestion<"parameter-task">) => void;
  /** The study workspace's current settings, for the "take from the workspace" pickers; null while none is open. */
  current: RenderParams | null;
  /** The draft's issues under this question, with paths relative to the question (["rubric", "criteria", 0, ...]). */
  issues: readonly DraftIssue[];
}

const CRITERIA = ["rubric", "criteria"] as const;
const key = (i: DraftIssue) => `${i.path.join("\u0000")}\u0001${i.message}`;
const under = (issues: readonly DraftIssue[], prefix: readonly (string | number)[]) =>
  issues
    .filter((i) => prefix.every((p, n) => i.path[n] === p))
    .map((i) => ({ ...i, path: i.path.slice(prefix.length) }));

function parsed(params: unknown): RenderParams | null {
  const r = RenderParamsSchema.safeParse(params);
  return r.success ? r.data : null;
}

export function RubricEditor({ question, onChange, current, issues }: RubricEditorProps) {
  const criteria: DraftCriterion[] = question.rubric?.criteria ?? [];
  const reference = parsed(question.reference);
  const { points: live, retry } = useLivePoints(question);
  const { message, announce } = useAnnouncer();
  const [kind, setKind] = useState<CriterionKind>("parameter-range");
  const headings = useRef<(HTMLHeadingElement | null)[]>([]);
  const focusAt = useRef<number | null>(null);

  const result = live.state === "done" ? live.result : "last" in live ? live.last : null;
  const updating = live.state === "loading" || live.state === "waiting";
  // The draft's issues (the editor's own check) and the server's, once each.
  const seen = new Set(issues.map(key));
  const allIssues = [...issues, ...(result?.issues ?? []).filter((i) => !seen.has(key(i)))];
  const rubricIssues = allIssues.filter(
    (i) => i.path[0] === "rubric" && (i.path.length === 1 || (i.path[1] === "criteria" && i.path.length === 2)),
  );

  const setCriteria = (next: DraftCriterion[], extra: Partial<DraftQuestion<"parameter-task">> = {}) =>
    onChange({ ...question, ...extra, rubric: { ...question.rubric, criteria: next } });

  const sum = sumPoints(criteria);
  const matches = Math.abs(sum - question.points) < 1e-9;

  const add = () => {
    const left = Math.round((question.points - sum) * 100) / 100;
    const id = freeCriterionId(
      criteria.map((c) => c.id),
      kindInfo(kind).stem,
    );
    focusAt.current = criteria.length;
    setCriteria([...criteria, newCriterion(kind, id, left > 0 ? left : 10, reference)]);
    announce(`Added criterion ${id}, ${kindInfo(kind).name}.`);
  };
  const move = (i: number, delta: -1 | 1) => {
    const next = [...criteria];
    const [c] = next.splice(i, 1);
    next.splice(i + delta, 0, c!);
    focusAt.current = i + delta;
    setCriteria(next);
    announce(`Moved criterion ${c!.id} to place ${i + delta + 1} of ${next.length}.`);
  };
  const remove = (i: number) => {
    const c = criteria[i]!;
    focusAt.current = Math.max(0, i - 1);
    setCriteria(criteria.filter((_, n) => n !== i));
    announce(`Removed criterion ${c.id}.`);
  };

  const totals = (name: SettingName) => {
    const rows = result?.scores[name];
    if (!rows || rows.length === 0) return null;
    const scored = rows.filter((r) => r.points !== null);
    const got = Math.round(scored.reduce((n, r) => n + r.points!, 0) * 1000) / 1000;
    const of = Math.round(scored.reduce((n, r) => n + r.maxPoints, 0) * 1000) / 1000;
    return `${SETTING_NAMES[name]}: ${got} of the ${of} points scored here`;
  };

  return (
    <section className="vv-rubric-editor" aria-labelledby="rubric-editor-title">
      <h3 id="rubric-editor-title">Rubric</h3>
      <p className="vv-rubric-editor__hint">
        Each criterion is checked on the student&apos;s settings. Beside each one: what the reference and the starting
        state earn, by the grader&apos;s own code. Image similarity needs a rendering: run Test this question.
      </p>

      <div className="vv-rubric-editor__sum" aria-live="polite">
        <span>
          The criteria add up to <strong>{sum}</strong> points; the question is worth <strong>{question.points}</strong>
          .
        </span>
        {!matches && criteria.length > 0 && (
          <span className="vv-rubric-editor__actions">
            <button
              type="button"
              className="vv-button vv-button--small"
              onClick={() => {
                onChange({ ...question, points: sum });
                announce(`The question is now worth ${sum} points.`);
              }}
            >
              Make the question worth {sum}
            </button>
            <button
              type="button"
              className="vv-button vv-button--small"
              disabled={question.points <= 0}
              onClick={() => {
                const scaled = scalePoints(
                  criteria.map((c) => c.points),
                  question.points,
                );
                setCriteria(criteria.map((c, i) => ({ ...c, points: scaled[i]! })));
                announce(`Scaled the criteria to ${question.points} points.`);
              }}
            >
              Scale the criteria to {question.points}
            </button>
          </span>
        )}
      </div>
      <Issues issues={rubricIssues} />

      <div className="vv-rubric-editor__status">
        {live.state === "failed" ? (
          <span className="vv-notice vv-notice--error" role="alert">
            The live points could not be computed: {live.message} Your edits are kept.{" "}
            <button type="button" className="vv-button vv-button--small" onClick={retry}>
              Try again
            </button>
          </span>
        ) : (
          <span className="vv-rubric-editor__hint">
            {updating
              ? "Updating the points…"
              : [totals("reference"), totals("start")].filter(Boolean).join(" · ") || "No settings to score yet."}
          </span>
        )}
      </div>

      <ol className="vv-rubric-editor__list">
        {criteria.map((c, i) => {
          const earned: Partial<Record<SettingName, NonNullable<typeof result>["scores"][string][number]>> = {};
          for (const name of Object.keys(SETTING_NAMES) as SettingName[]) {
            const row = result?.scores[name]?.[i];
            if (row && row.criterionId === c.id) earned[name] = row;
          }
          return (
            <CriterionCard
              key={`${i}:${c.kind}`}
              ref={(el) => {
                headings.current[i] = el;
                if (el && focusAt.current === i) {
                  focusAt.current = null;
                  el.focus();
                }
              }}
              criterion={c}
              index={i}
              count={criteria.length}
              issues={under(allIssues, [...CRITERIA, i])}
              earned={earned}
              updating={updating}
              reference={reference}
              current={current}
              onChange={(next) => setCriteria(criteria.map((old, n) => (n === i ? next : old)))}
              onMove={(delta) => move(i, delta)}
              onRemove={() => remove(i)}
            />
          );
        })}
      </ol>

      <div className="vv-rubric-editor__add">
        <SelectEntry
          label="Kind of criterion"
          value={kind}
          options={CRITERION_KINDS.map((k) => ({ value: k.kind, label: k.name }))}
          onChange={setKind}
        />
        <button type="button" className="vv-button" disabled={criteria.length >= 30} onClick={add}>
          Add criterion
        </button>
        <span className="vv-rubric-editor__hint">{kindInfo(kind).explanation}</span>
      </div>
      <LiveRegion message={message} />
    </section>
  );
}
