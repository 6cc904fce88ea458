// "Test this question" and "Score past answers" for a drafted parameter task. The first sends the question as it
// is in the editor through the real grader's validity set (the reference, each criterion broken alone, small
// slips, doing nothing, random settings) and shows the table with a warning wherever the rubric is unfair; the
// second runs the drafted rubric on the course's submitted answers as a what-if, new points beside current ones,
// and links to each placement's regrade preview to apply it for real after publishing. Both poll the test while
// the grader runs it, with its progress.
import type { DraftIssue, QuestionTest, QuestionTestKind } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useState } from "react";
import { useLatest } from "../../lib/dom/use-latest.ts";
import { deepEqual } from "../../lib/equal/deep-equal.ts";
import { usePolling } from "../../lib/poll/use-polling.ts";
import { Link } from "../../router/router.tsx";
import type { DraftQuestion } from "../question-props.ts";
import { PercentPlot } from "./PercentPlot.tsx";
import {
  fetchQuestionTest,
  fetchQuestionTests,
  fetchQuizPlacements,
  invalidQuestionIssues,
  startQuestionTest,
} from "./question-test-api.ts";
import { criterionColumns, differenceText, groupRows, percentText, pointsText } from "./test-table.ts";
import "./question-test.css";

export interface QuestionTestPanelProps {
  /** The course quiz the question belongs to. */
  quizId: string;
  /** The parameter task exactly as drafted in the editor now (it need not be saved). */
  question: DraftQuestion<"parameter-task">;
}

const POLL_MS = 1000;
const running = (t: QuestionTest | null) => t !== null && (t.status === "queued" || t.status === "running");

interface KindState {
  test: QuestionTest | null;
  /** The question as sent, for tests started here: compared with the editor's to tell whether it changed since. */
  sent: unknown;
  starting: boolean;
  error: string | null;
  issues: DraftIssue[];
}
const EMPTY: KindState = { test: null, sent: undefined, starting: false, error: null, issues: [] };

function useQuestionTest(quizId: string, question: DraftQuestion<"parameter-task">, kind: QuestionTestKind) {
  const [state, setState] = useState<KindState>(EMPTY);
  const questionId = question.id;
  const latest = useLatest(question);

  // The newest test of this kind, as the server kept it from an earlier visit.
  useEffect(() => {
    const abort = new AbortController();
    setState(EMPTY);
    fetchQuestionTests(quizId, questionId, abort.signal).then(
      (tests) => {
        const newest = tests.find((t) => t.kind === kind) ?? null;
        setState((s) => (s.test || s.starting ? s : { ...s, test: newest }));
      },
      (err: unknown) => {
        if (!abort.signal.aborted)
          setState((s) => ({ ...s, error: `Earlier tests could not be loaded: ${String((err as Error).message)}` }));
      },
    );
    return () => abort.abort();
  }, [quizId, questionId, kind]);

  const refresh = useCallback(async () => {
    const id = state.test?.id;
    if (!id) return;
    try {
      const next = await fetchQuestionTest(quizId, id);
      setState((s) => (s.test?.id === id ? { ...s, test: next, error: null } : s));
    } catch (err) {
      setState((s) => ({
        ...s,
        error: `Could not ask how the test is going: ${(err as Error).message} (trying again).`,
      }));
      throw err;
    }
  }, [quizId, state.test?.id]);
  usePolling(running(state.test), POLL_MS, refresh);

  const start = useCallback(async () => {
    const sent = structuredClone(latest.current);
    setState((s) => ({ ...s, starting: true, error: null, issues: [] }));
    try {
      const test = await startQuestionTest(quizId, { kind, questionId: sent.id, question: sent });
      setState({ test, sent, starting: false, error: null, issues: [] });
    } catch (err) {
      const issues = invalidQuestionIssues(err);
      setState((s) => ({ ...s, starting: false, error: (err as Error).message, issues: issues ?? [] }));
    }
  }, [quizId, kind, latest]);

  // Started here: changed since when the editor's question differs from the one sent; otherwise the server says
  // whether the stored draft still holds the tested question.
  const stale = state.test ? (state.sent !== undefined ? !deepEqual(state.sent, question) : state.test.stale) : false;
  return { ...state, stale, start };
}

export function QuestionTestPanel({ quizId, question }: QuestionTestPanelProps) {
  const validity = useQuestionTest(quizId, question, "validity");
  const past = useQuestionTest(quizId, question, "past_answers");
  return (
    <div className="vv-qt">
      <h3>Test this question</h3>
      <p className="vv-qt__hint">
        The grader scores the reference, each criterion broken alone, small slips, doing nothing and random settings
        with this rubric, exactly as it will score students. A fair rubric gives the reference at least 90% and doing
        nothing at most 70% of the automatic points. It runs when no student&apos;s answer is waiting, so it may take a
        minute.
      </p>
      <TestControls label="Test this question" kind="validity" state={validity} />
      {validity.test?.result && validity.test.status === "done" && <ValidityResult test={validity.test} />}

      <h3>Score past answers</h3>
      <p className="vv-qt__hint">
        Grades the answers students submitted to this question in this course with the rubric as drafted, as a what-if:
        nothing is written to their scores.
      </p>
      <TestControls label="Score past answers" kind="past_answers" state={past} />
      {past.test?.result && past.test.status === "done" && <PastResult quizId={quizId} test={past.test} />}
    </div>
  );
}

function TestControls({
  label,
  kind,
  state,
}: {
  label: string;
  kind: QuestionTestKind;
  state: ReturnType<typeof useQuestionTest>;
}) {
  const t = state.test;
  const busy = state.starting || running(t);
  return (
    <div className="vv-qt__controls" data-kind={kind}>
      <button type="button" className="vv-button vv-button--primary" disabled={busy} onClick={() => void state.start()}>
        {busy ? `${label}…` : t ? `${label} again` : label}
      </button>
      {running(t) && <Progress test={t!} />}
      {t && !running(t) && (
        <span className="vv-qt__when">
          {t.status === "done" ? "Ran" : "Failed"} {new Date(t.finishedAt ?? t.createdAt).toLocaleString()}
          {state.stale && (
            <strong className="vv-qt__stale" role="status">
              {" "}
              · Stale: the question changed since; run it again.
            </strong>
          )}
        </span>
      )}
      {t?.status === "failed" && (
        <p className="vv-notice vv-notice--error" role="alert">
          The test could not finish: {t.detail ?? "the grader gave no reason"}. Try again; if it fails again, the
          grading workers may be down (ask your administrator).
        </p>
      )}
      {state.error && (
        <div className="vv-notice vv-notice--error" role="alert">
          <p>{state.error}</p>
          {state.issues.length > 0 && (
            <ul>
              {state.issues.map((i, k) => (
                <li key={k}>
                  <code>{i.path.join(".") || "question"}</code>: {i.message}
                </li>
              ))}
            </ul>
          )}
        </div>
      )}
    </div>
  );
}

function Progress({ test }: { test: QuestionTest }) {
  const queued = test.status === "queued";
  const text = queued
    ? "Waiting for the grader (students' answers go first)…"
    : test.total > 0
      ? `Graded ${test.done} of ${test.total} answers…`
      : "Collecting the answers…";
  return (
    <div className="vv-qt__progress">
      <div
        className={`vv-progress${queued || test.total === 0 ? " vv-progress--indeterminate" : ""}`}
        role="progressbar"
        aria-label="Test progress"
        aria-valuemin={0}
        aria-valuemax={test.total}
        aria-valuenow={test.done}
        aria-valuetext={text}
      >
        <div
          className="vv-progress__bar"
          style={{ width: `${test.total > 0 ? Math.round((100 * test.done) / test.total) : 0}%` }}
        />
      </div>
      <span role="status">{text}</span>
    </div>
  );
}

function ValidityResult({ test }: { test: QuestionTest }) {
  const result = test.result!;
  const columns = criterionColumns(result.rows);
  return (
    <div className="vv-qt__result" data-fair={result.fair}>
      {result.fair ? (
        <p className="vv-notice vv-notice--info">
          Fair: the reference and doing nothing earn what they should
          {result.warnings.length > 0 ? `, with ${result.warnings.length} warning(s) below` : ""}.
        </p>
      ) : (
        <p className="vv-notice vv-notice--error">
          Unfair: fix the rubric (or publish with a confirmation). The reference must earn at least 90% and doing
          nothing at most 70% of the automatic points.
        </p>
      )}
      {result.warnings.length > 0 && (
        <ul className="vv-qt__warnings" aria-label="Warnings">
          {result.warnings.map((w, i) => (
            <li key={i}>⚠ {w}</li>
          ))}
        </ul>
      )}
      <PercentPlot rows={result.rows} />
      <div className="vv-admin__scroll">
        <table className="vv-admin__table vv-qt__table">
          <caption>What each answer earns with this rubric</caption>
          <thead>
            <tr>
              <th scope="col">Answer</th>
              <th scope="col">Points</th>
              <th scope="col">Automatic %</th>
              {columns.map((c) => (
                <th key={c.id} scope="col">
                  {c.id} <span className="vv-qt__max">/ {pointsText(c.maxPoints)}</span>
                </th>
              ))}
            </tr>
          </thead>
          {groupRows(result.rows).map((g) => (
            <tbody key={g.group}>
              <tr className="vv-qt__group">
                <th scope="rowgroup" colSpan={columns.length + 3}>
                  {g.label}
                </th>
              </tr>
              {g.rows.map((r, i) => (
                <tr key={i} className={r.warning ? "vv-qt__row--warn" : undefined}>
                  <th scope="row">
                    {r.label}
                    {r.warning && <span className="vv-qt__warning">⚠ {r.warning}</span>}
                  </th>
                  <td className="vv-qt__num">
                    {pointsText(r.points)} / {pointsText(r.maxPoints)}
                  </td>
                  <td className="vv-qt__num">{percentText(r.percent)}</td>
                  {columns.map((c) => {
                    const got = r.criteria.find((x) => x.criterionId === c.id);
                    return (
                      <td key={c.id} className="vv-qt__num">
                        {got ? pointsText(got.points) : "–"}
                      </td>
                    );
                  })}
                </tr>
              ))}
            </tbody>
          ))}
        </table>
      </div>
    </div>
  );
}

function PastResult({ quizId, test }: { quizId: string; test: QuestionTest }) {
  const rows = test.result!.rows;
  const [placements, setPlacements] = useState<{ id: string; title: string }[] | null>(null);
  useEffect(() => {
    const abort = new AbortController();
    fetchQuizPlacements(quizId, abort.signal).then(setPlacements, () => setPlacements([]));
    return () => abort.abort();
  }, [quizId]);
  if (rows.length === 0)
    return (
      <p className="vv-notice vv-notice--info" role="status">
        There are no answers yet: no student has submitted an answer to this question in this course.
      </p>
    );
  const changed = rows.filter((r) => r.currentPoints !== r.points).length;
  return (
    <div className="vv-qt__result">
      <p>
        {rows.length} answer(s); {changed} would get a different score with this rubric.
      </p>
      {test.result!.warnings.length > 0 && (
        <ul className="vv-qt__warnings" aria-label="Warnings">
          {test.result!.warnings.map((w, i) => (
            <li key={i}>⚠ {w}</li>
          ))}
        </ul>
      )}
      <div className="vv-admin__scroll">
        <table className="vv-admin__table vv-qt__table">
          <caption>Students&apos; answers: their score now and with the drafted rubric</caption>
          <thead>
            <tr>
              <th scope="col">Student</th>
              <th scope="col">Now</th>
              <th scope="col">With this rubric</th>
              <th scope="col">Difference</th>
            </tr>
          </thead>
          <tbody>
            {rows.map((r, i) => (
              <tr key={i} className={r.warning ? "vv-qt__row--warn" : undefined}>
                <th scope="row">
                  {r.label}
                  {r.warning && <span className="vv-qt__warning">⚠ {r.warning}</span>}
                </th>
                <td className="vv-qt__num">
                  {r.currentPoints === null || r.currentPoints === undefined
                    ? "not scored"
                    : pointsText(r.currentPoints)}
                </td>
                <td className="vv-qt__num">{pointsText(r.points)}</td>
                <td className="vv-qt__num">{differenceText(r.points, r.currentPoints)}</td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
      <p className="vv-qt__hint">
        To change students&apos; scores, publish the quiz, then open a placement&apos;s regrade preview and apply it
        there (the grader regrades with the published version, and you see every change before it is written).
      </p>
      {placements && placements.length > 0 && (
        <ul className="vv-qt__links">
          {placements.map((p) => (
            <li key={p.id}>
              <Link href={`/placements/${encodeURIComponent(p.id)}/settings#regrade-heading`}>
                Regrade preview of {p.title}
              </Link>
            </li>
          ))}
        </ul>
      )}
    </div>
  );
}
