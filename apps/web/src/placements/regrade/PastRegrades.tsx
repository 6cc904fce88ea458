// This placement's regrades so far (RegradeListSchema's regrades, without their items), newest first, each one a
// way to its preview.
import type { RegradeList } from "@volumevisual/quiz-schema";
import { formatInstant } from "../../quiz/intro/format-settings.ts";
import { regradeCountsText, regradeStateWords } from "./regrade-words.ts";
import { TableHead } from "../../lib/dom/TableHead.tsx";

export function PastRegrades(props: {
  regrades: RegradeList["regrades"];
  openId: string | null;
  titleOf: (id: string) => string;
  onOpen: (id: string) => void;
}) {
  if (props.regrades.length === 0) return <p className="vv-muted">No regrade has been asked for yet.</p>;
  const newestFirst = [...props.regrades].sort((a, b) => b.createdAt.localeCompare(a.createdAt));
  return (
    <div className="vv-admin__scroll">
      <table className="vv-admin__table">
        <caption className="vv-visually-hidden">Regrades of this placement</caption>
        <TableHead columns={["Asked for", "Question", "Reason", "State", "Answers"]} actions />
        <tbody>
          {newestFirst.map((r) => (
            <tr key={r.id} data-regrade={r.id} aria-current={r.id === props.openId ? "true" : undefined}>
              <td>{formatInstant(r.createdAt)}</td>
              <td>{r.questionId ? props.titleOf(r.questionId) : "Every question"}</td>
              <td>{r.reason || "—"}</td>
              <td>
                {regradeStateWords(r.state)}
                {r.appliedAt && <> on {formatInstant(r.appliedAt)}</>}
              </td>
              <td>{regradeCountsText(r)}</td>
              <td className="vv-admin__actions">
                <button
                  type="button"
                  className="vv-button vv-button--small"
                  aria-pressed={r.id === props.openId}
                  onClick={() => props.onOpen(r.id)}
                >
                  Show preview
                </button>
              </td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}
