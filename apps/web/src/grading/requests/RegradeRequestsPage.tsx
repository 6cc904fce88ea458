// Staff's queue of students' regrade requests for one placement, /placements/<placementId>/regrade-requests: the
// counts (open, escalated, resolved), and per request the question, the criterion, the student's message and the
// score now; a TA resolves (a reply, optionally a new score) or passes it to the instructor; an escalated request
// is resolved by an instructor only (the server says so too).
import type { Quiz, RegradeRequestQueue, SessionInfo, StaffRegradeRequest } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useId, useMemo, useState } from "react";
import { formatPoints } from "../../lib/format/numbers.ts";
import { questionTitles } from "../../placements/question-titles.ts";
import { StaffPageError } from "../../placements/StaffPageError.tsx";
import { fetchQuizForStaff, fetchSessionInfo } from "../../quiz/api/quiz-api.ts";
import { Link } from "../../router/router.tsx";
import { formatInstant } from "../../quiz/intro/format-settings.ts";
import { escalateRegradeRequest, fetchRegradeQueue, resolveRegradeRequest } from "./requests-api.ts";
import { outcomeWords, STATUS_WORDS } from "./request-words.ts";
import { EscalateForm, ResolveForm } from "./ResolveForm.tsx";
import { AnswerRevisionSlider, type SelectedRevision } from "../revisions/index.ts";
import "../../placements/placements.css";
import "./requests.css";

type Filter = "waiting" | "open" | "escalated" | "resolved";

type State =
  | { status: "loading" }
  | { status: "error"; message: string; httpStatus: number | null }
  | { status: "ready"; queue: RegradeRequestQueue; quiz: Quiz; session: SessionInfo };

const enc = encodeURIComponent;

async function loadAll(placementId: string): Promise<State> {
  try {
    const [queue, quiz, session] = await Promise.all([
      fetchRegradeQueue(placementId),
      fetchQuizForStaff(placementId),
      fetchSessionInfo(),
    ]);
    return { status: "ready", queue, quiz, session };
  } catch (err) {
    const httpStatus = (err as { status?: number }).status ?? null;
    return { status: "error", message: err instanceof Error ? err.message : String(err), httpStatus };
  }
}

export default function RegradeRequestsPage({ placementId }: { placementId: string }) {
  const [state, setState] = useState<State>({ status: "loading" });
  const [filter, setFilter] = useState<Filter>("waiting");
  const [notice, setNotice] = useState<string | null>(null);

  useEffect(() => {
    let live = true;
    void loadAll(placementId).then((next) => {
      if (live) setState(next);
    });
    return () => {
      live = false;
    };
  }, [placementId]);
  const load = useCallback(async () => setState(await loadAll(placementId)), [placementId]);

  const quiz = state.status === "ready" ? state.quiz : null;
  const titleOf = useMemo(() => questionTitles(quiz ?? { questions: [] }), [quiz]);

  if (state.status === "loading")
    return (
      <main id="main" className="vv-page vv-admin vv-requests">
        <p role="status">Loading the regrade requests…</p>
      </main>
    );
  if (state.status === "error")
    return (
      <StaffPageError
        title="The regrade requests could not be opened"
        message={state.message}
        httpStatus={state.httpStatus}
        className="vv-page vv-admin vv-requests"
        onRetry={() => void load()}
      />
    );

  const { queue, session } = state;
  const shown = queue.requests.filter((r) => (filter === "waiting" ? r.status !== "resolved" : r.status === filter));
  const filters: { key: Filter; label: string }[] = [
    { key: "waiting", label: `Waiting (${queue.counts.open + queue.counts.escalated})` },
    { key: "open", label: `Open (${queue.counts.open})` },
    { key: "escalated", label: `Escalated (${queue.counts.escalated})` },
    { key: "resolved", label: `Resolved (${queue.counts.resolved})` },
  ];
  const act = async (what: () => Promise<StaffRegradeRequest>, done: string) => {
    await what();
    setNotice(done);
    await load();
  };

  return (
    <main id="main" className="vv-page vv-admin vv-requests">
      <h1>Regrade requests</h1>
      <p className="vv-admin__lead">
        <Link href={`/placements/${enc(placementId)}/grading`}>Grading overview</Link> ·{" "}
        <Link href={`/placements/${enc(placementId)}/settings`}>Quiz settings</Link>
      </p>
      <p className="vv-requests__counts" data-testid="request-counts">
        {queue.counts.open} open · {queue.counts.escalated} escalated · {queue.counts.resolved} resolved
      </p>
      <div className="vv-requests__filters" role="group" aria-label="Show">
        {filters.map((f) => (
          <button
            key={f.key}
            type="button"
            className="vv-button vv-button--small"
            aria-pressed={filter === f.key}
            onClick={() => setFilter(f.key)}
          >
            {f.label}
          </button>
        ))}
      </div>
      {notice && (
        <p className="vv-notice vv-notice--info" role="status">
          {notice}
        </p>
      )}
      {shown.length === 0 ? (
        <p>{filter === "waiting" ? "No request waits for an answer." : "No requests here."}</p>
      ) : (
        <ul className="vv-requests__list">
          {shown.map((r) => (
            <RequestItem
              key={r.id}
              request={r}
              placementId={placementId}
              title={titleOf(r.questionId)}
              instructor={session.role === "instructor"}
              onResolve={(body) =>
                act(() => resolveRegradeRequest(r.id, body), `Resolved the request on ${titleOf(r.questionId)}.`)
              }
              onEscalate={(note) =>
                act(
                  () => escalateRegradeRequest(r.id, { note }),
                  `Passed the request on ${titleOf(r.questionId)} to the instructor.`,
                )
              }
            />
          ))}
        </ul>
      )}
    </main>
  );
}

function RequestItem({
  request: r,
  placementId,
  title,
  instructor,
  onResolve,
  onEscalate,
}: {
  request: StaffRegradeRequest;
  placementId: string;
  title: string;
  instructor: boolean;
  onResolve: Parameters<typeof ResolveForm>[0]["onSubmit"];
  onEscalate: (note: string) => Promise<void>;
}) {
  const headingId = `request-${r.id}`;
  const gradingHref = `/placements/${enc(placementId)}/grading/${enc(r.questionId)}?attempt=${enc(r.attemptId)}`;
  const label = `${title}, ${r.student.displayName}`;
  return (
    <li className="vv-requests__item" data-status={r.status} aria-labelledby={headingId}>
      <h2 id={headingId}>
        {title}
        {r.criterionLabel && <> · “{r.criterionLabel}”</>} · {r.student.displayName}, attempt {r.attemptNumber}
      </h2>
      <p className="vv-requests__meta">
        <span className="vv-requests__status">{STATUS_WORDS[r.status].staff}</span> · asked {formatInstant(r.createdAt)}{" "}
        · score now{" "}
        <strong>
          {r.score.points === null ? "not scored" : formatPoints(r.score.points)} of {formatPoints(r.score.maxPoints)}
        </strong>
        {r.criterionScore && (
          <>
            {" "}
            (“{r.criterionLabel}”: {formatPoints(r.criterionScore.points)} of {formatPoints(r.criterionScore.maxPoints)}
            )
          </>
        )}{" "}
        · <Link href={gradingHref}>Open the answer</Link>
      </p>
      <blockquote className="vv-requests__message">{r.message}</blockquote>
      <SavedVersions attemptId={r.attemptId} questionId={r.questionId} />
      {r.status === "escalated" && (
        <p className="vv-requests__note">
          Escalated by {r.escalatedBy?.displayName ?? "a TA"}
          {r.escalatedAt && ` on ${formatInstant(r.escalatedAt)}`}: {r.escalationNote}
        </p>
      )}
      {r.status === "resolved" ? (
        <div className="vv-requests__reply">
          <p>
            Resolved by {r.resolvedBy?.displayName ?? "staff"}
            {r.resolvedAt && ` on ${formatInstant(r.resolvedAt)}`}. {outcomeWords(r)}
          </p>
          <blockquote>{r.reply}</blockquote>
        </div>
      ) : r.status === "escalated" && !instructor ? (
        <p>Passed to the instructor: only an instructor can resolve it.</p>
      ) : (
        <div className="vv-requests__actions">
          <ResolveForm request={r} label={label} onSubmit={onResolve} />
          {r.status === "open" && <EscalateForm label={label} onSubmit={onEscalate} />}
        </div>
      )}
    </li>
  );
}

/**
 * How the student got to the answer the request is about: the saved versions (AnswerRevisionSlider), shown on
 * demand, and for a text answer the text of the chosen save (the grading page shows parameters in its renderer).
 */
function SavedVersions({ attemptId, questionId }: { attemptId: string; questionId: string }) {
  const [open, setOpen] = useState(false);
  const [chosen, setChosen] = useState<SelectedRevision | null>(null);
  const panelId = useId();
  const value = chosen?.value as { kind?: string; text?: string } | undefined;
  return (
    <div className="vv-requests__versions">
      <button
        type="button"
        className="vv-button vv-button--small vv-button--ghost"
        aria-expanded={open}
        aria-controls={panelId}
        onClick={() => setOpen((o) => !o)}
      >
        {open ? "Hide the saved versions" : "Show the saved versions"}
      </button>
      <div id={panelId} hidden={!open}>
        {open && <AnswerRevisionSlider attemptId={attemptId} questionId={questionId} onChange={setChosen} />}
        {open && value?.kind === "text" && (
          <blockquote className="vv-requests__message" data-testid="chosen-text">
            {value.text}
          </blockquote>
        )}
      </div>
    </div>
  );
}
