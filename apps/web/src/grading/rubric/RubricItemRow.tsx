// One rubric item in the panel: a toggle (its key, points and the description the student sees), the grader note,
// its version history, and for instructors edit, move and remove. A removed item an answer still has is listed
// (it can be taken off, not put back on).
import type { RubricItem } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { signedPoints, versionWords } from "./rubric-selection.ts";

export function RubricItemRow(props: {
  item: RubricItem;
  keyLabel: string | null;
  applied: boolean;
  /** How many answers of a group have it, when only some do. */
  partial: number | null;
  groupSize: number;
  canEdit: boolean;
  first: boolean;
  last: boolean;
  busy: boolean;
  onToggle: () => void;
  onEdit: () => void;
  onMove: (delta: -1 | 1) => void;
  onRemove: () => void;
}) {
  const { item } = props;
  const [confirming, setConfirming] = useState(false);
  const removed = item.deletedAt !== null;
  return (
    <li className="vv-rubric__item" data-item={item.id} data-applied={props.applied} data-removed={removed}>
      <button
        type="button"
        className="vv-rubric__toggle"
        aria-pressed={props.applied}
        disabled={removed && !props.applied}
        onClick={props.onToggle}
      >
        <span className="vv-rubric__check" aria-hidden="true">
          {props.applied ? "✓" : ""}
        </span>
        {props.keyLabel !== null && (
          <kbd className="vv-rubric__key" aria-label={`key ${props.keyLabel}`}>
            {props.keyLabel}
          </kbd>
        )}
        <span className="vv-rubric__points" data-negative={item.points < 0}>
          {signedPoints(item.points)}
        </span>
        <span className="vv-rubric__description">{item.description}</span>
        {removed && <span className="vv-rubric__tag">removed</span>}
        {props.partial !== null && (
          <span className="vv-rubric__tag">
            on {props.partial} of {props.groupSize}
          </span>
        )}
      </button>
      {item.graderNote && (
        <p className="vv-rubric__note">
          <span className="vv-visually-hidden">Note for graders: </span>
          {item.graderNote}
        </p>
      )}
      <details className="vv-rubric__history">
        <summary>
          v{item.version}
          <span className="vv-visually-hidden"> history of {item.description}</span>
        </summary>
        <ol>
          {item.versions.map((v, i) => (
            <li key={v.version}>
              <time dateTime={v.at}>{new Date(v.at).toLocaleString()}</time>: {versionWords(v, item.versions[i - 1])}
            </li>
          ))}
        </ol>
      </details>
      {props.canEdit && !removed && (
        <div className="vv-rubric__manage">
          <button type="button" className="vv-button vv-button--small" onClick={props.onEdit} disabled={props.busy}>
            Edit<span className="vv-visually-hidden"> {item.description}</span>
          </button>
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => props.onMove(-1)}
            disabled={props.busy || props.first}
            aria-label={`Move "${item.description}" up`}
          >
            ↑
          </button>
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => props.onMove(1)}
            disabled={props.busy || props.last}
            aria-label={`Move "${item.description}" down`}
          >
            ↓
          </button>
          {confirming ? (
            <span role="group" aria-label="Confirm removal">
              Remove it? Answers that have it keep it and its points.{" "}
              <button
                type="button"
                className="vv-button vv-button--small"
                onClick={() => {
                  setConfirming(false);
                  props.onRemove();
                }}
              >
                Remove
              </button>{" "}
              <button type="button" className="vv-button vv-button--small" onClick={() => setConfirming(false)}>
                Keep
              </button>
            </span>
          ) : (
            <button
              type="button"
              className="vv-button vv-button--small"
              onClick={() => setConfirming(true)}
              disabled={props.busy}
            >
              Remove<span className="vv-visually-hidden"> {item.description}</span>
            </button>
          )}
        </div>
      )}
    </li>
  );
}
