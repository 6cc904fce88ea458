// Attempts allowed, time limit, due date, release policy, when the correct answers show and anonymous grading, of a
// placement (PUT /api/placements/:id/settings).
// The first three are each the quiz's own value, "none", or this placement's value; a change applies to attempts
// already running (their deadlines are recomputed on the server). The due date is entered and shown in the
// browser's time zone, named beside it. Only instructors save; TAs see the form read-only.
import type { Placement, PlacementOverrides, QuizSettings } from "@volumevisual/quiz-schema";
import { type FormEvent, type InputHTMLAttributes, type ReactNode, useId, useState } from "react";
import { putPlacementSettings } from "../quiz/api/quiz-api.ts";
import {
  formatInstant,
  formatMinutes,
  fromLocalInput,
  revealAnswersText,
  timeZoneLabel,
  toLocalInput,
} from "../quiz/intro/format-settings.ts";
import { ReleasePolicyField } from "./ReleasePolicyField.tsx";
import { RevealAnswersField } from "./RevealAnswersField.tsx";

type Mode = "quiz" | "none" | "set";

interface FieldState {
  mode: Mode;
  text: string;
}

/** The whole numbers a placement may set, for the inputs and the check before saving alike. */
const ATTEMPTS = { min: 1, max: 100 };
const TIME_LIMIT_MINUTES = { min: 1, max: 10_080 };

function initial(value: number | string | null | undefined, toText: (v: number | string) => string): FieldState {
  if (value === undefined) return { mode: "quiz", text: "" };
  if (value === null) return { mode: "none", text: "" };
  return { mode: "set", text: toText(value) };
}

function OverrideField(props: {
  legend: string;
  quizValue: string;
  noneLabel: string;
  setLabel: string;
  state: FieldState;
  onChange: (s: FieldState) => void;
  /** The value's input (type, limits); its name is the field's legend and the option's words. */
  input: InputHTMLAttributes<HTMLInputElement>;
  disabled: boolean;
  error: string | null;
}) {
  const name = useId();
  const inputId = useId();
  const errorId = useId();
  const radio = (mode: Mode, label: ReactNode) => (
    <label className="vv-admin__choice">
      <input
        type="radio"
        name={name}
        checked={props.state.mode === mode}
        onChange={() => props.onChange({ ...props.state, mode })}
      />
      {label}
    </label>
  );
  return (
    <fieldset
      className="vv-admin__field"
      disabled={props.disabled}
      aria-describedby={props.error ? errorId : undefined}
    >
      <legend>{props.legend}</legend>
      {radio("quiz", <>As the quiz says ({props.quizValue})</>)}
      {radio("none", props.noneLabel)}
      <div className="vv-admin__set">
        {radio("set", props.setLabel)}
        <input
          {...props.input}
          id={inputId}
          aria-label={`${props.legend}: ${props.setLabel.replace(/:$/, "")}`}
          value={props.state.text}
          onChange={(e) => props.onChange({ mode: "set", text: e.target.value })}
        />
      </div>
      {props.error && (
        <p id={errorId} className="vv-admin__error" role="alert">
          {props.error}
        </p>
      )}
    </fieldset>
  );
}

export function SettingsForm(props: {
  placement: Placement;
  quizSettings: QuizSettings;
  canEdit: boolean;
  onSaved: (placement: Placement) => void;
}) {
  const o = props.placement.overrides ?? {};
  const [attempts, setAttempts] = useState(() => initial(o.attemptsAllowed, String));
  const [limit, setLimit] = useState(() => initial(o.timeLimitMinutes, String));
  const [due, setDue] = useState(() => initial(o.dueAt, (v) => toLocalInput(String(v))));
  const [release, setRelease] = useState(props.placement.settings.releasePolicy);
  const quizNeverReveals = !props.quizSettings.revealAnswersAfterRelease;
  const [reveal, setReveal] = useState(o.revealAnswers ?? props.placement.settings.revealAnswers);
  const [anonymous, setAnonymous] = useState(props.placement.settings.anonymousGrading);
  const [errors, setErrors] = useState<Record<string, string>>({});
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);
  const q = props.quizSettings;
  const effective = props.placement.settings;
  const zone = timeZoneLabel();

  function overrides(): PlacementOverrides | null {
    const next: PlacementOverrides = {
      releasePolicy: release,
      ...(!quizNeverReveals && { revealAnswers: reveal }),
      ...(anonymous && { anonymousGrading: true }),
    };
    const errs: Record<string, string> = {};
    const int = (
      s: FieldState,
      { min, max }: { min: number; max: number },
      key: "attemptsAllowed" | "timeLimitMinutes",
      what: string,
    ) => {
      if (s.mode === "quiz") return;
      if (s.mode === "none") {
        next[key] = null;
        return;
      }
      const n = Number(s.text);
      if (!Number.isInteger(n) || n < min || n > max)
        errs[key] = `${what} must be a whole number from ${min} to ${max}.`;
      else next[key] = n;
    };
    int(attempts, ATTEMPTS, "attemptsAllowed", "Attempts");
    int(limit, TIME_LIMIT_MINUTES, "timeLimitMinutes", "The time limit");
    if (due.mode === "none") next.dueAt = null;
    else if (due.mode === "set") {
      const iso = fromLocalInput(due.text);
      if (!iso) errs["dueAt"] = "Pick a date and a time.";
      else next.dueAt = iso;
    }
    setErrors(errs);
    return Object.keys(errs).length ? null : next;
  }

  async function save(e: FormEvent) {
    e.preventDefault();
    const next = overrides();
    if (!next) return;
    setBusy(true);
    setResult(null);
    try {
      const placement = await putPlacementSettings(props.placement.id, next);
      props.onSaved(placement);
      setResult({ ok: true, text: "Saved. Attempts already running now end at their new deadlines." });
    } catch (err) {
      setResult({ ok: false, text: `Not saved: ${err instanceof Error ? err.message : String(err)}` });
    } finally {
      setBusy(false);
    }
  }

  const disabled = !props.canEdit || busy;
  return (
    <section className="vv-admin__section" aria-labelledby="settings-heading">
      <h2 id="settings-heading">Attempts, time limit and due date</h2>
      <p className="vv-muted">
        Now in effect:{" "}
        {effective.attemptsAllowed === null ? "unlimited attempts" : `${effective.attemptsAllowed} attempt(s)`};{" "}
        {effective.timeLimitMinutes === null
          ? "no time limit"
          : `a time limit of ${formatMinutes(effective.timeLimitMinutes)}`}
        ; {effective.dueAt === null ? "no due date" : `due ${formatInstant(effective.dueAt)}`};{" "}
        {effective.releasePolicy === "auto"
          ? "scores are released once an attempt is fully graded"
          : "scores wait for staff to release them"}
        ; correct answers: {revealAnswersText(effective, "student").toLowerCase()}
        {effective.anonymousGrading ? "; TAs grade anonymously" : ""}.
      </p>
      <form onSubmit={(e) => void save(e)} className="vv-admin__form" noValidate>
        <OverrideField
          legend="Attempts allowed per student"
          quizValue={q.attemptsAllowed === null ? "unlimited" : String(q.attemptsAllowed)}
          noneLabel="Unlimited"
          setLabel="This many:"
          state={attempts}
          onChange={setAttempts}
          disabled={disabled}
          error={errors["attemptsAllowed"] ?? null}
          input={{ type: "number", ...ATTEMPTS, step: 1, inputMode: "numeric" }}
        />
        <OverrideField
          legend="Time limit per attempt"
          quizValue={q.timeLimitMinutes === null ? "none" : formatMinutes(q.timeLimitMinutes)}
          noneLabel="No time limit"
          setLabel="Minutes:"
          state={limit}
          onChange={setLimit}
          disabled={disabled}
          error={errors["timeLimitMinutes"] ?? null}
          input={{ type: "number", ...TIME_LIMIT_MINUTES, step: 1, inputMode: "numeric" }}
        />
        <OverrideField
          legend="Due date"
          quizValue={q.dueAt === null ? "none" : formatInstant(q.dueAt)}
          noneLabel="No due date"
          setLabel={`Due at (${zone}):`}
          state={due}
          onChange={setDue}
          disabled={disabled}
          error={errors["dueAt"] ?? null}
          input={{ type: "datetime-local" }}
        />
        <ReleasePolicyField value={release} onChange={setRelease} disabled={disabled} />
        <RevealAnswersField
          value={reveal}
          onChange={setReveal}
          disabled={disabled}
          quizNeverReveals={quizNeverReveals}
        />
        <fieldset className="vv-admin__field" disabled={disabled}>
          <legend>Anonymous grading</legend>
          <label className="vv-admin__choice">
            <input type="checkbox" checked={anonymous} onChange={(e) => setAnonymous(e.target.checked)} />
            TAs grade without seeing names: the grading pages show each student as an alias (&quot;Student 7K3QX&quot;);
            instructors still see names
          </label>
        </fieldset>
        <p className="vv-muted">
          At the due date no attempt can start, and running attempts are submitted. Times are in your time zone, {zone};
          students see the due date in theirs.
        </p>
        <p>
          <button type="submit" className="vv-button vv-button--primary" disabled={disabled}>
            {busy ? "Saving…" : "Save settings"}
          </button>{" "}
          <span role="status" className={result && !result.ok ? "vv-admin__error" : ""}>
            {result?.text}
          </span>
        </p>
      </form>
    </section>
  );
}
