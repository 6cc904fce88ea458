// A student's page for a placement's survey, /placements/<placementId>/survey: the items by category, what happens
// to the answers (named: saved with the student and editable until the survey closes; anonymous: sent once with
// nothing linking them to the student, never shown again), and sending them. A failed send keeps every answer
// on the page with the server's message. Staff see the survey as students do, without sending.
import type { SurveyAnswers, SurveyAnswerValue, SurveyView } from "@volumevisual/quiz-schema";
import { type FormEvent, useMemo, useState } from "react";
import { Link } from "../router/router.tsx";
import { quizPath } from "../router/routes.ts";
import { useSession } from "../lib/session/session.ts";
import { formatInstant } from "../quiz/intro/format-settings.ts";
import { Markdown } from "../quiz/text/Markdown.tsx";
import { SurveyField, lengthOf } from "./SurveyFields.tsx";
import { sendSurveyResponse } from "./survey-api.ts";
import { useSurveyView } from "./use-survey-view.ts";
import "../placements/placements.css";
import "./survey.css";

const same = (a: SurveyAnswers, b: SurveyAnswers) =>
  Object.keys(a).length === Object.keys(b).length && Object.entries(a).every(([k, v]) => b[k] === v);

export default function SurveyPage({ placementId }: { placementId: string }) {
  const { state, setView } = useSurveyView(placementId);
  if (state.status === "loading")
    return (
      <main id="main" className="vv-page vv-survey">
        <p role="status">Loading the survey…</p>
      </main>
    );
  if (state.status === "error")
    return (
      <main id="main" className="vv-page vv-survey">
        <h1>The survey could not be opened</h1>
        <p role="alert">{state.message}</p>
        <p>
          {state.httpStatus === 401 ? (
            <>
              Open the quiz from your course in the LMS, or <a href="/sign-in">sign in</a>, then come back.
            </>
          ) : (
            <button type="button" className="vv-button" onClick={() => window.location.reload()}>
              Try again
            </button>
          )}
        </p>
      </main>
    );
  return <SurveyForm placementId={placementId} view={state.view} onSaved={setView} />;
}

function SurveyForm({
  placementId,
  view,
  onSaved,
}: {
  placementId: string;
  view: SurveyView;
  onSaved: (view: SurveyView) => void;
}) {
  const session = useSession();
  // Only students respond; staff see the page as a student would, to check it.
  const staff = session.status === "ready" && session.session !== null && session.session.role !== "student";
  const saved = useMemo(() => view.myAnswers ?? {}, [view.myAnswers]);
  const [draft, setDraft] = useState<SurveyAnswers>(saved);
  const [sending, setSending] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);
  const survey = view.survey;
  const back = (
    <p>
      <Link href={quizPath(placementId)}>Back to the quiz</Link>
    </p>
  );
  if (!survey)
    return (
      <main id="main" className="vv-page vv-survey">
        <h1>No survey</h1>
        <p>This quiz has no survey.</p>
        {back}
      </main>
    );

  if (view.anonymous && view.responded)
    return (
      <main id="main" className="vv-page vv-survey">
        <h1>{survey.title}</h1>
        <p className="vv-notice vv-notice--info" role="status">
          Your anonymous response was recorded. It is stored without your name, so nobody, you included, can see or
          change it.
        </p>
        {back}
      </main>
    );

  const canSend = view.open && !view.needsSubmittedAttempt && !staff;
  const disabled = !canSend || sending;
  const dirty = !same(draft, saved);
  const tooLong = survey.items.some(
    (i) => i.kind === "text" && typeof draft[i.id] === "string" && lengthOf(draft[i.id] as string) > i.maxLength,
  );
  const set = (id: string, value: SurveyAnswerValue | undefined) => {
    setDraft((d) => {
      const next = { ...d };
      if (value === undefined) delete next[id];
      else next[id] = value;
      return next;
    });
    setResult(null);
  };

  async function send(e: FormEvent) {
    e.preventDefault();
    if (tooLong) return setResult({ ok: false, text: "An answer is too long; shorten it where the count is red." });
    setSending(true);
    setResult(null);
    try {
      const next = await sendSurveyResponse(placementId, draft);
      onSaved(next);
      // What the server kept (blank text is dropped), so that "not saved yet" compares with it.
      setDraft(next.myAnswers ?? {});
      setResult({
        ok: true,
        text: next.anonymous ? "Your anonymous response was recorded." : "Your answers are saved.",
      });
    } catch (err) {
      // The answers stay as they are on the page: nothing typed is lost.
      setResult({ ok: false, text: `Not sent: ${err instanceof Error ? err.message : String(err)}` });
    } finally {
      setSending(false);
    }
  }

  const answered = Object.keys(draft).length;
  return (
    <main id="main" className="vv-page vv-survey">
      <h1>{survey.title}</h1>
      {survey.description && <Markdown source={survey.description} className="vv-prose" />}
      <div className="vv-survey__notes">
        {view.anonymous ? (
          <p className="vv-notice vv-notice--info">
            <strong>This survey is anonymous.</strong> Your answers are stored without your name or any link to you;
            only that you responded is recorded. Because nothing links them to you, you can send them once and cannot
            see or change them afterwards.
          </p>
        ) : (
          <p className="vv-notice vv-notice--info">
            Your answers are saved with your name, so you can come back and change them
            {view.closesAt ? ` until ${formatInstant(view.closesAt)}` : " while the survey is open"}. Your instructors
            see the answers as figures over groups of at least five students, and open answers as a list in no
            particular order.
          </p>
        )}
        {view.anonymous && view.closesAt && <p>Open until {formatInstant(view.closesAt)}.</p>}
        {!view.open && (
          <p className="vv-notice" role="status">
            This survey has closed; answers can no longer be sent.
          </p>
        )}
        {view.needsSubmittedAttempt && (
          <p className="vv-notice" role="status">
            This survey is for after the quiz: <Link href={quizPath(placementId)}>submit an attempt</Link> first, then
            come back to answer it.
          </p>
        )}
        {staff && (
          <p className="vv-notice" role="status">
            You are signed in as course staff: this is the survey as students see it; only students can respond.
          </p>
        )}
        {view.responded && !view.anonymous && !dirty && result === null && (
          <p role="status">You have answered this survey; these are your saved answers.</p>
        )}
      </div>
      <form onSubmit={(e) => void send(e)} noValidate aria-describedby="survey-progress">
        {survey.categories.map((c) => {
          const items = survey.items.filter((i) => i.category === c.id);
          if (items.length === 0) return null;
          return (
            <section key={c.id} className="vv-survey__category" aria-labelledby={`survey-category-${c.id}`}>
              <h2 id={`survey-category-${c.id}`}>{c.label}</h2>
              {items.map((item) => (
                <SurveyField
                  key={item.id}
                  item={item}
                  value={draft[item.id]}
                  disabled={disabled}
                  onChange={(v) => set(item.id, v)}
                />
              ))}
            </section>
          );
        })}
        <div className="vv-survey__send">
          <p id="survey-progress" className="vv-muted">
            {answered} of {survey.items.length} answered; you may leave any item blank.
            {view.anonymous && " Once sent, an anonymous response cannot be changed."}
          </p>
          <button type="submit" className="vv-button vv-button--primary" disabled={disabled}>
            {sending
              ? "Sending…"
              : view.anonymous
                ? "Send my anonymous response"
                : view.responded
                  ? "Save my changes"
                  : "Send my answers"}
          </button>{" "}
          {dirty && !sending && view.responded && !view.anonymous && (
            <span className="vv-muted">You have changes that are not saved yet.</span>
          )}
          <p role={result && !result.ok ? "alert" : "status"} className={result && !result.ok ? "vv-admin__error" : ""}>
            {result?.text}
          </p>
        </div>
      </form>
      {back}
    </main>
  );
}
