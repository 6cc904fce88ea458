// The survey section of the placement settings page (placements/SettingsPage.tsx): which installed survey is
// attached, before or after the quiz, whether it is required, anonymous, and when it closes, with how many
// students responded. Instructors edit it; TAs read it. What the server refuses once responses exist (another
// survey, another anonymity, removal without confirming) is said here before it is tried.
import type { PlacementSurvey, SurveyCatalogue, SurveyPosition } from "@volumevisual/quiz-schema";
import { type FormEvent, useEffect, useState } from "react";
import { Link } from "../router/router.tsx";
import { surveyPath } from "../router/routes.ts";
import { formatInstant, fromLocalInput, timeZoneLabel, toLocalInput } from "../quiz/intro/format-settings.ts";
import { deleteSurveySettings, fetchSurveyCatalogue, fetchSurveySettings, putSurveySettings } from "./survey-api.ts";

type Loaded = { catalogue: SurveyCatalogue; attached: PlacementSurvey | null };

interface Draft {
  surveyId: string;
  position: SurveyPosition;
  required: boolean;
  anonymous: boolean;
  closesAt: string;
}

const draftOf = (a: PlacementSurvey | null, catalogue: SurveyCatalogue): Draft => ({
  surveyId: a?.surveyId ?? catalogue.surveys[0]?.id ?? "",
  position: a?.position ?? "after",
  required: a?.required ?? false,
  anonymous: a?.anonymous ?? false,
  closesAt: toLocalInput(a?.closesAt ?? null),
});

const message = (err: unknown) => (err instanceof Error ? err.message : String(err));

/** The catalogue and the attached survey, or the error's message. */
async function loadSettings(placementId: string, signal: AbortSignal): Promise<Loaded | string> {
  try {
    const [catalogue, attached] = await Promise.all([
      fetchSurveyCatalogue(signal),
      fetchSurveySettings(placementId, signal),
    ]);
    return { catalogue, attached };
  } catch (err) {
    return message(err);
  }
}

export function SurveySettingsSection({ placementId, canEdit }: { placementId: string; canEdit: boolean }) {
  const [loaded, setLoaded] = useState<Loaded | null>(null);
  const [loadError, setLoadError] = useState<string | null>(null);
  const [draft, setDraft] = useState<Draft | null>(null);
  const [busy, setBusy] = useState(false);
  const [confirming, setConfirming] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);
  // Bumped by "Try again" to load once more.
  const [attempt, setAttempt] = useState(0);

  useEffect(() => {
    const abort = new AbortController();
    void loadSettings(placementId, abort.signal).then((next) => {
      if (abort.signal.aborted) return;
      if (typeof next === "string") return setLoadError(next);
      setLoaded(next);
      setDraft(draftOf(next.attached, next.catalogue));
    });
    return () => abort.abort();
  }, [placementId, attempt]);

  const heading = <h2 id="survey-settings-heading">Survey</h2>;
  if (loadError)
    return (
      <section className="vv-admin__section" aria-labelledby="survey-settings-heading">
        {heading}
        <p className="vv-notice vv-notice--error" role="alert">
          The survey settings could not be loaded: {loadError}{" "}
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => {
              setLoadError(null);
              setAttempt((n) => n + 1);
            }}
          >
            Try again
          </button>
        </p>
      </section>
    );
  if (!loaded || !draft)
    return (
      <section className="vv-admin__section" aria-labelledby="survey-settings-heading">
        {heading}
        <p role="status">Loading the survey settings…</p>
      </section>
    );

  const { attached, catalogue } = loaded;
  const responses = attached?.responses ?? 0;
  const locked = responses > 0;
  const disabled = !canEdit || busy;
  const set = (patch: Partial<Draft>) => {
    setDraft({ ...draft, ...patch });
    setResult(null);
  };

  async function save(e: FormEvent) {
    e.preventDefault();
    if (!draft) return;
    const closesAt = draft.closesAt ? fromLocalInput(draft.closesAt) : null;
    if (draft.closesAt && closesAt === null)
      return setResult({ ok: false, text: "The closing time is not a valid date and time." });
    if (!draft.surveyId) return setResult({ ok: false, text: "Choose a survey." });
    setBusy(true);
    setResult(null);
    try {
      const saved = await putSurveySettings(placementId, {
        surveyId: draft.surveyId,
        position: draft.position,
        required: draft.required,
        anonymous: draft.anonymous,
        closesAt,
      });
      setLoaded({ catalogue, attached: saved });
      setDraft(draftOf(saved, catalogue));
      setResult({ ok: true, text: attached ? "Survey settings saved." : `Attached “${saved.title}”.` });
    } catch (err) {
      setResult({ ok: false, text: `Not saved: ${message(err)}` });
    } finally {
      setBusy(false);
    }
  }

  async function remove() {
    setBusy(true);
    setResult(null);
    try {
      await deleteSurveySettings(placementId, locked);
      setLoaded({ catalogue, attached: null });
      setDraft(draftOf(null, catalogue));
      setConfirming(false);
      setResult({
        ok: true,
        text: locked ? `Removed the survey and its ${responses} responses.` : "Removed the survey.",
      });
    } catch (err) {
      setResult({ ok: false, text: `Not removed: ${message(err)}` });
    } finally {
      setBusy(false);
    }
  }

  return (
    <section className="vv-admin__section" aria-labelledby="survey-settings-heading">
      {heading}
      <p className="vv-muted">
        {attached ? (
          <>
            “{attached.title}” is attached, {attached.position} the quiz
            {attached.anonymous ? ", anonymous" : ", with names"}: <strong>{responses}</strong>{" "}
            {responses === 1 ? "student has" : "students have"} responded
            {attached.closesAt ? `; it closes ${formatInstant(attached.closesAt)}` : ""}.{" "}
            <Link href={surveyPath(placementId)}>See it as students do</Link>
          </>
        ) : (
          "No survey is attached. Students see one on the quiz's page once you attach it."
        )}
      </p>
      {catalogue.surveys.length === 0 ? (
        <p className="vv-notice">No survey is installed (surveys/ has no valid file), so none can be attached.</p>
      ) : (
        <form className="vv-admin__form" onSubmit={(e) => void save(e)} noValidate>
          <p>
            <label>
              Survey{" "}
              <select
                value={draft.surveyId}
                onChange={(e) => set({ surveyId: e.target.value })}
                disabled={disabled || locked}
                aria-describedby={locked ? "survey-locked" : undefined}
              >
                {catalogue.surveys.map((s) => (
                  <option key={s.id} value={s.id}>
                    {s.title} ({s.items} items)
                  </option>
                ))}
              </select>
            </label>
          </p>
          <fieldset className="vv-admin__field">
            <legend>When students answer it</legend>
            {(["before", "after"] as const).map((p) => (
              <label key={p} className="vv-admin__choice">
                <input
                  type="radio"
                  name="survey-position"
                  value={p}
                  checked={draft.position === p}
                  onChange={() => set({ position: p })}
                  disabled={disabled}
                />
                {p === "before" ? "Before the quiz" : "After submitting the quiz"}
              </label>
            ))}
          </fieldset>
          <p>
            <label className="vv-admin__choice">
              <input
                type="checkbox"
                checked={draft.required}
                onChange={(e) => set({ required: e.target.checked })}
                disabled={disabled}
              />
              Required
            </label>
            <span className="vv-muted">
              {draft.position === "before"
                ? "No attempt starts until the student has responded (unless the survey has closed)."
                : "The quiz's page keeps asking after the student submitted, until they respond."}
            </span>
          </p>
          <p>
            <label className="vv-admin__choice">
              <input
                type="checkbox"
                checked={draft.anonymous}
                onChange={(e) => set({ anonymous: e.target.checked })}
                disabled={disabled || locked}
                aria-describedby="survey-anonymous-help"
              />
              Anonymous
            </label>
            <span id="survey-anonymous-help" className="vv-muted">
              Answers are stored without any link to the student: they cannot be edited, nor split by LMS groups or
              tags. Reports show groups of five or more only.
            </span>
          </p>
          {locked && (
            <p id="survey-locked" className="vv-muted">
              Students have responded, so the survey and its anonymity can no longer change.
            </p>
          )}
          <p>
            <label>
              Closes at ({timeZoneLabel()}){" "}
              <input
                type="datetime-local"
                value={draft.closesAt}
                onChange={(e) => set({ closesAt: e.target.value })}
                disabled={disabled}
              />
            </label>{" "}
            <span className="vv-muted">Empty: open while the quiz is.</span>
          </p>
          <p>
            <button type="submit" className="vv-button vv-button--primary" disabled={disabled}>
              {attached ? "Save survey settings" : "Attach the survey"}
            </button>{" "}
            {attached && !confirming && (
              <button
                type="button"
                className="vv-button"
                disabled={disabled}
                onClick={() => (locked ? setConfirming(true) : void remove())}
              >
                Remove the survey
              </button>
            )}
          </p>
          {confirming && (
            <p className="vv-notice" role="alert">
              Removing the survey deletes its {responses} {responses === 1 ? "response" : "responses"} for good.{" "}
              <button
                type="button"
                className="vv-button vv-button--small"
                disabled={busy}
                onClick={() => void remove()}
              >
                Remove it with the responses
              </button>{" "}
              <button type="button" className="vv-button vv-button--small" onClick={() => setConfirming(false)}>
                Keep it
              </button>
            </p>
          )}
          <p role="status" className={result && !result.ok ? "vv-admin__error" : ""}>
            {result?.text}
          </p>
        </form>
      )}
    </section>
  );
}
