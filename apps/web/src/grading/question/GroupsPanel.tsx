// Groups of identical answers (apps/api dashboard/groups.ts) with their size. Opening one lists its members, all
// included at first; taking one out (unticking it) splits it from the group, to be graded on its own. A parameter
// group is scored with the score on screen for every included answer at once; a text group through the rubric
// panel, given the included answers (`renderTextScoring`).
import type { AnswerGroup, QueueItem } from "@volumevisual/quiz-schema";
import { type ReactNode, useState } from "react";

export function GroupsPanel(props: {
  groups: AnswerGroup[];
  items: QueueItem[];
  kind: string;
  currentId: string | null;
  busy: boolean;
  /** Scores these answers with the score on screen (parameter tasks). */
  onScoreGroup: (attemptIds: string[]) => void;
  onOpen: (attemptId: string) => void;
  renderTextScoring?: (attemptIds: string[]) => ReactNode;
}) {
  const [openId, setOpenId] = useState<string | null>(null);
  const [outOf, setOutOf] = useState<Record<string, string[]>>({});
  const open = props.groups.find((g) => g.id === openId) ?? null;
  const label = new Map(props.items.map((i) => [i.attemptId, i.student.label]));
  if (props.groups.length === 0) return <p className="vv-muted">No identical answers among those still to review.</p>;
  const included = open ? open.attemptIds.filter((id) => !(outOf[open.id] ?? []).includes(id)) : [];
  return (
    <div className="vv-grade-groups">
      <ul className="vv-grade-groups__list">
        {props.groups.map((g) => (
          <li key={g.id} data-group={g.id}>
            <button
              type="button"
              className="vv-button vv-button--small"
              aria-expanded={openId === g.id}
              onClick={() => setOpenId(openId === g.id ? null : g.id)}
            >
              {g.attemptIds.length} identical answers
            </button>{" "}
            <span className="vv-grade-groups__summary">{g.summary || "(empty)"}</span>
          </li>
        ))}
      </ul>
      {open && (
        <section className="vv-grade-group" aria-label={`Group of ${open.attemptIds.length} answers`}>
          <p>Untick an answer to take it out of the group and grade it on its own.</p>
          <ul>
            {open.attemptIds.map((id) => (
              <li key={id}>
                <label>
                  <input
                    type="checkbox"
                    checked={included.includes(id)}
                    onChange={(e) =>
                      setOutOf({
                        ...outOf,
                        [open.id]: e.target.checked
                          ? (outOf[open.id] ?? []).filter((x) => x !== id)
                          : [...(outOf[open.id] ?? []), id],
                      })
                    }
                  />{" "}
                  {label.get(id) ?? id}
                </label>{" "}
                <button
                  type="button"
                  className="vv-button vv-button--small"
                  onClick={() => props.onOpen(id)}
                  aria-current={props.currentId === id || undefined}
                >
                  Open
                </button>
              </li>
            ))}
          </ul>
          {props.kind === "parameter-task" ? (
            <button
              type="button"
              className="vv-button vv-button--primary"
              disabled={props.busy || included.length === 0}
              onClick={() => props.onScoreGroup(included)}
            >
              Give the score on screen to these {included.length} answers
            </button>
          ) : (
            props.renderTextScoring?.(included)
          )}
        </section>
      )}
    </div>
  );
}
