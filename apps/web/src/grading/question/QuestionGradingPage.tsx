// /placements/<id>/grading/<questionId>: one question across students (apps/api routes/dashboard-questions.ts).
// "Next" visits each student's latest submitted attempt in the placement's stable random order; skipping is
// allowed, `p` goes back, and the address keeps ?attempt= (and ?filter=) so a reload or Back returns to the same
// answer. A parameter task shows the answer rendered live beside the grader's images, each criterion with the
// submitted values it checked, an override per criterion and a free adjustment; `a` accepts the grader's score and
// goes on, so a TA who agrees spends one key press per student. Groups of identical answers are scored at once.
import {
  ParameterAnswerSchema,
  type GradingAnswer,
  type ParameterTask,
  type QuestionQueue,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useLayoutEffect, useRef, useState } from "react";
import { navigate, useLocation } from "../../router/router.tsx";
import { GradedImagesView } from "../../quiz/results/GradedImagesView.tsx";
import { QuizText } from "../../quiz/text/QuizText.tsx";
import { AnswerRevisionSlider } from "../revisions/index.ts";
import { scoredBy } from "../../placements/attempt/grader-state.ts";
import { acceptAnswer, fetchAnswer, fetchQueue, scoreAnswer, scoreGroup } from "./grading-api.ts";
import { gradingKey, shortcutList } from "./grading-keys.ts";
import { GroupsPanel } from "./GroupsPanel.tsx";
import { LiveRendering } from "./LiveRendering.tsx";
import { neighbour, progressText, startingAnswer, type QueueFilter } from "./queue-navigation.ts";
import { draftFrom, draftTotal, scoreInput, toggleCriterion, type ScoreDraft } from "./score-draft.ts";
import { ScorePanel } from "./ScorePanel.tsx";
import { TextScoring } from "./TextScoring.tsx";
import "../../placements/placements.css";
import "./question-grading.css";

const message = (err: unknown) => (err instanceof Error ? err.message : String(err));

function draftOf(a: GradingAnswer): ScoreDraft {
  const rubric = a.question.kind === "parameter-task" ? a.question.rubric.criteria : [];
  return draftFrom(rubric, a.score?.criteria ?? [], a.score?.points ?? null, a.adjustment, a.score?.feedback ?? "");
}

/** The parameters a saved revision holds, when it is a parameter answer (older or odd values show the submitted one). */
function revisionParams(value: unknown): RenderParams | null {
  const parsed = ParameterAnswerSchema.safeParse(value);
  return parsed.success ? parsed.data.params : null;
}

function ParameterAnswer({ answer, q }: { answer: GradingAnswer; q: ParameterTask }) {
  const value = answer.answer?.value ?? null;
  const submitted = value?.kind === "parameter-task" ? value.params : null;
  // A revision picked on the slider, for the answer it was picked on.
  const [picked, setPicked] = useState<{ attemptId: string; params: RenderParams; version: number } | null>(null);
  const revision = picked?.attemptId === answer.attemptId ? picked : null;
  const params = revision?.params ?? submitted;
  return (
    <div className="vv-grade-answer__render">
      {params ? (
        <>
          <LiveRendering params={params} panel={q.scene.panel} mode={answer.mode} />
          <p className="vv-muted" data-revision={revision?.version ?? "submitted"}>
            {revision
              ? `Showing saved version ${revision.version}, not the submitted answer.`
              : "Showing the submitted answer."}
          </p>
        </>
      ) : (
        <p className="vv-muted">No settings were saved for this task.</p>
      )}
      <AnswerRevisionSlider
        attemptId={answer.attemptId}
        questionId={q.id}
        onChange={(r) => {
          const p = r ? revisionParams(r.value) : null;
          setPicked(r && p ? { attemptId: answer.attemptId, params: p, version: r.version } : null);
        }}
      />
      {answer.score?.images ? (
        <GradedImagesView images={answer.score.images} />
      ) : (
        <p className="vv-muted">The grader has no images of this answer yet.</p>
      )}
    </div>
  );
}

function AnswerBody({ answer }: { answer: GradingAnswer }) {
  const q = answer.question;
  const value = answer.answer?.value ?? null;
  if (q.kind === "parameter-task") return <ParameterAnswer answer={answer} q={q} />;
  if (value?.kind === "text")
    return value.text.trim() ? (
      <p className="vv-review__text vv-grade-answer__text">{value.text}</p>
    ) : (
      <p className="vv-muted">Empty.</p>
    );
  if (value?.kind === "single-choice" || value?.kind === "multiple-choice") {
    const chosen = value.kind === "single-choice" ? (value.optionId ? [value.optionId] : []) : value.optionIds;
    const options = q.kind === "single-choice" || q.kind === "multiple-choice" ? q.options : [];
    return (
      <ul className="vv-review__options">
        {options.map((o) => (
          <li key={o.id}>
            <span aria-hidden="true">{chosen.includes(o.id) ? "☑" : "☐"}</span> <QuizText source={o.text} inline />
          </li>
        ))}
      </ul>
    );
  }
  return <p className="vv-muted">No answer was saved.</p>;
}

export default function QuestionGradingPage({ placementId, questionId }: { placementId: string; questionId: string }) {
  const location = useLocation();
  const search = new URLSearchParams(location.search);
  const currentId = search.get("attempt");
  const filter: QueueFilter = search.get("filter") === "all" ? "all" : "needs-review";
  const [queue, setQueue] = useState<QuestionQueue | null>(null);
  const [queueError, setQueueError] = useState<string | null>(null);
  const [answer, setAnswer] = useState<GradingAnswer | null>(null);
  const [answerError, setAnswerError] = useState<string | null>(null);
  const [draft, setDraft] = useState<ScoreDraft | null>(null);
  const [busy, setBusy] = useState(false);
  const [status, setStatus] = useState<{ ok: boolean; text: string } | null>(null);

  const address = useCallback(
    (attemptId: string | null, nextFilter: QueueFilter = filter) => {
      const p = new URLSearchParams();
      if (attemptId) p.set("attempt", attemptId);
      if (nextFilter === "all") p.set("filter", "all");
      const q = p.toString();
      return `${location.pathname}${q ? `?${q}` : ""}`;
    },
    [location.pathname, filter],
  );

  const loadQueue = useCallback(async () => {
    try {
      const q = await fetchQueue(placementId, questionId);
      setQueue(q);
      setQueueError(null);
      return q;
    } catch (err) {
      setQueueError(message(err));
      return null;
    }
  }, [placementId, questionId]);

  useEffect(() => {
    let live = true;
    fetchQueue(placementId, questionId).then(
      (q) => live && setQueue(q),
      (err: unknown) => live && setQueueError(message(err)),
    );
    return () => {
      live = false;
    };
  }, [placementId, questionId]);

  // Without an answer in the address (or with one not in the queue), start at the first the filter shows.
  useEffect(() => {
    if (!queue) return;
    const start = startingAnswer(queue.items, currentId, filter);
    if (start !== currentId) navigate(address(start), { replace: true, keepScroll: true });
  }, [queue, currentId, filter, address]);

  useEffect(() => {
    if (!currentId) return;
    let live = true;
    fetchAnswer(placementId, questionId, currentId).then(
      (a) => {
        if (!live) return;
        setAnswerError(null);
        setAnswer(a);
        setDraft(draftOf(a));
      },
      (err: unknown) => live && setAnswerError(`${message(err)} (${currentId})`),
    );
    return () => {
      live = false;
    };
  }, [placementId, questionId, currentId]);

  const go = useCallback(
    (direction: 1 | -1, items = queue?.items ?? []) => {
      const next = neighbour(items, currentId, filter, direction);
      if (next) {
        setStatus(null);
        navigate(address(next), { keepScroll: true });
      } else
        setStatus({
          ok: true,
          text: direction === 1 ? "No other answer to review: every answer is reviewed." : "This is the first answer.",
        });
    },
    [queue, currentId, filter, address],
  );

  const accept = useCallback(async () => {
    if (!answer || busy || answer.attemptId !== currentId) return;
    if (answer.score?.status !== "graded") {
      setStatus({
        ok: false,
        text:
          answer.score?.status === "needs_review"
            ? "A criterion waits for a person: give its points, then save."
            : "The grader has not scored this answer yet: wait, or score it by hand.",
      });
      return;
    }
    setBusy(true);
    setStatus(null);
    try {
      await acceptAnswer(placementId, questionId, answer.attemptId);
      const q = await loadQueue();
      setStatus({ ok: true, text: `Accepted ${answer.score.points} of ${answer.score.maxPoints} points.` });
      go(1, q?.items);
    } catch (err) {
      setStatus({ ok: false, text: `Not accepted: ${message(err)}` });
    } finally {
      setBusy(false);
    }
  }, [answer, busy, currentId, placementId, questionId, loadQueue, go]);

  async function save() {
    if (!answer || !draft || answer.attemptId !== currentId) return;
    setBusy(true);
    setStatus(null);
    try {
      const s = await scoreAnswer(answer.attemptId, questionId, scoreInput(draft));
      const [a] = await Promise.all([fetchAnswer(placementId, questionId, answer.attemptId), loadQueue()]);
      setAnswer(a);
      setDraft(draftOf(a));
      setStatus({ ok: true, text: `Saved: ${s.points} of ${s.maxPoints} points.` });
    } catch (err) {
      setStatus({ ok: false, text: `Not saved: ${message(err)} Your changes are still here.` });
    } finally {
      setBusy(false);
    }
  }

  async function scoreTheGroup(attemptIds: string[]) {
    if (!draft) return;
    setBusy(true);
    setStatus(null);
    try {
      const r = await scoreGroup(placementId, questionId, attemptIds, scoreInput(draft));
      await loadQueue();
      if (answer) setAnswer(await fetchAnswer(placementId, questionId, answer.attemptId));
      setStatus({ ok: true, text: `Scored ${r.scores.length} answers: ${r.scores[0]?.points ?? 0} points each.` });
    } catch (err) {
      setStatus({ ok: false, text: `The group was not scored: ${message(err)}` });
    } finally {
      setBusy(false);
    }
  }

  // The keys, read through a ref so that the listener is added once and always sees the page as it is now.
  const keyState = useRef({ answer, draft, go, accept });
  useLayoutEffect(() => {
    keyState.current = { answer, draft, go, accept };
  });
  useEffect(() => {
    function onKey(e: KeyboardEvent) {
      const target = e.target instanceof HTMLElement ? e.target : null;
      // The 3D view has keys of its own (arrows rotate, 0 resets the view).
      if (target?.closest(".vv-panel__view")) return;
      const s = keyState.current;
      const kind = s.answer?.question.kind ?? "";
      const action = gradingKey(
        {
          key: e.key,
          ctrlKey: e.ctrlKey,
          metaKey: e.metaKey,
          altKey: e.altKey,
          target: target && {
            tagName: target.tagName,
            isContentEditable: target.isContentEditable,
            type: target instanceof HTMLInputElement ? target.type : "",
          },
        },
        { kind, criteria: s.draft?.criteria.length ?? 0 },
      );
      if (!action) return;
      e.preventDefault();
      if (action.kind === "next") s.go(1);
      else if (action.kind === "previous") s.go(-1);
      else if (action.kind === "accept") void s.accept();
      else if (s.draft) setDraft(toggleCriterion(s.draft, action.index));
    }
    window.addEventListener("keydown", onKey);
    return () => window.removeEventListener("keydown", onKey);
  }, []);

  if (queueError)
    return (
      <main id="main" className="vv-page vv-grade">
        <h1>Grading could not be opened</h1>
        <p role="alert">{queueError}</p>
        <p>
          <button type="button" className="vv-button" onClick={() => void loadQueue()}>
            Try again
          </button>
        </p>
      </main>
    );
  if (!queue)
    return (
      <main id="main" className="vv-page vv-grade">
        <p role="status">Loading the answers…</p>
      </main>
    );

  const index = queue.items.findIndex((i) => i.attemptId === currentId);
  const item = index >= 0 ? queue.items[index] : null;
  // The answer before stays on screen while the next one loads, so the live view keeps its volume and context.
  const shownAnswer = currentId ? answer : null;
  const loading = shownAnswer !== null && shownAnswer.attemptId !== currentId;
  const title = queue.question.title;
  const total = shownAnswer && draft ? draftTotal(draft, shownAnswer.question.points).clamped : null;
  return (
    <main id="main" className="vv-page vv-grade" data-question-kind={queue.question.kind}>
      <header className="vv-grade__head">
        <h1>
          Grading {title} <span className="vv-muted">({queue.question.points} points)</span>
        </h1>
        <p>
          <a href={`/placements/${encodeURIComponent(placementId)}/grading`}>All questions</a>
        </p>
        <p className="vv-grade__progress" role="status" aria-live="polite" data-reviewed={queue.progress.reviewed}>
          {progressText(queue.progress)}
        </p>
        <p className="vv-muted">
          Each student&apos;s latest submitted attempt, in a fixed random order
          {queue.anonymous ? "; students are shown by alias (anonymous grading)" : ""}.
        </p>
        <label className="vv-grade__filter">
          <input
            type="checkbox"
            checked={filter === "needs-review"}
            onChange={(e) =>
              navigate(address(currentId, e.target.checked ? "needs-review" : "all"), {
                replace: true,
                keepScroll: true,
              })
            }
          />{" "}
          Needs review only
        </label>
      </header>

      <div className="vv-grade__layout">
        <section className="vv-grade__answer" aria-label="Answer" data-attempt={currentId ?? undefined}>
          {!currentId ? (
            <p role="status">Every answer is reviewed. Untick “Needs review only” to look at them again.</p>
          ) : answerError && !loading ? (
            <p role="alert" className="vv-admin__error">
              This answer could not be loaded: {answerError}
            </p>
          ) : !shownAnswer || !draft ? (
            <p role="status">Loading the answer…</p>
          ) : (
            <>
              <header
                className="vv-grade-answer__head"
                data-loaded={loading ? undefined : shownAnswer.attemptId}
                aria-busy={loading || undefined}
              >
                <h2 data-student={shownAnswer.student.label}>
                  {shownAnswer.student.label}{" "}
                  <span className="vv-muted">
                    attempt {shownAnswer.attemptNumber}
                    {index >= 0 ? ` · ${index + 1} of ${queue.items.length}` : ""}
                  </span>
                </h2>
                <p data-score-status={shownAnswer.score?.status ?? "none"} data-reviewed={shownAnswer.reviewed}>
                  {shownAnswer.score === null
                    ? "No score yet."
                    : shownAnswer.score.status === "pending"
                      ? "Waiting for the grader."
                      : shownAnswer.score.status === "needs_review"
                        ? "A criterion waits for a person."
                        : `${shownAnswer.score.points} of ${shownAnswer.score.maxPoints} points (${scoredBy(shownAnswer.score)})`}
                  {shownAnswer.reviewed ? "; reviewed" : "; not reviewed yet"}
                  {item?.groupId ? "; in a group of identical answers" : ""}
                </p>
                {loading && <p role="status">Loading the next answer…</p>}
                <nav aria-label="Answers" className="vv-grade__nav">
                  <button type="button" className="vv-button vv-button--small" onClick={() => go(-1)}>
                    Previous (p)
                  </button>{" "}
                  <button type="button" className="vv-button vv-button--small" onClick={() => go(1)}>
                    Next (n)
                  </button>
                </nav>
              </header>
              {shownAnswer.variantId !== null && (
                <p className="vv-grade-answer__variant" data-variant={shownAnswer.variantId}>
                  Variant <strong>{shownAnswer.variantId}</strong>: this student&rsquo;s prompt, reference and rubric.
                </p>
              )}
              <details>
                <summary>The question</summary>
                <QuizText source={shownAnswer.question.prompt} className="vv-prose" />
              </details>
              <AnswerBody answer={shownAnswer} />
              {shownAnswer.question.kind === "text" && (
                <TextScoring
                  placementId={placementId}
                  questionId={questionId}
                  attemptIds={[shownAnswer.attemptId]}
                  score={shownAnswer.score}
                  maxPoints={shownAnswer.question.points}
                  onScored={() => {
                    void loadQueue();
                    void fetchAnswer(placementId, questionId, shownAnswer.attemptId).then(setAnswer);
                  }}
                  onInsert={(text) =>
                    setDraft({ ...draft, feedback: draft.feedback ? `${draft.feedback}\n${text}` : text })
                  }
                />
              )}
              <ScorePanel
                answer={shownAnswer}
                draft={draft}
                busy={busy}
                criteriaByRubricPanel={shownAnswer.question.kind === "text"}
                onChange={setDraft}
                onSave={() => void save()}
                onAccept={() => void accept()}
              />
              {total !== null && <span hidden data-draft-total={total} />}
            </>
          )}
          <p role="status" className={status && !status.ok ? "vv-admin__error" : "vv-grade__status"}>
            {status?.text}
          </p>
        </section>

        <aside className="vv-grade__side" aria-label="Groups and shortcuts">
          <section aria-labelledby="grade-groups">
            <h2 id="grade-groups">Identical answers</h2>
            <GroupsPanel
              groups={queue.groups}
              items={queue.items}
              kind={queue.question.kind}
              currentId={currentId}
              busy={busy || !draft}
              onScoreGroup={(ids) => void scoreTheGroup(ids)}
              onOpen={(id) => navigate(address(id), { keepScroll: true })}
              renderTextScoring={(ids) => (
                <TextScoring
                  placementId={placementId}
                  questionId={questionId}
                  attemptIds={ids}
                  score={null}
                  maxPoints={queue.question.points}
                  onScored={() => void loadQueue()}
                  group
                />
              )}
            />
          </section>
          <section aria-labelledby="grade-keys">
            <h2 id="grade-keys">Keyboard shortcuts</h2>
            <dl className="vv-grade-keys">
              {shortcutList(queue.question.kind).map((s) => (
                <div key={s.keys}>
                  <dt>
                    <kbd>{s.keys}</kbd>
                  </dt>
                  <dd>{s.what}</dd>
                </div>
              ))}
            </dl>
            <p className="vv-muted">Keys do nothing while you type in a field or while the 3D view has focus.</p>
          </section>
        </aside>
      </div>
    </main>
  );
}
