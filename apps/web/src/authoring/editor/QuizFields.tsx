// The quiz's own fields: title, description (Markdown, shown before a student starts) and the settings every
// placement starts with (QuizSettingsSchema, packages/quiz-schema quiz/quiz.ts; a placement may override each).
import type { DraftIssue, QuizInput } from "@volumevisual/quiz-schema";
import { fieldId } from "../draft/issues.ts";
import { useDraft } from "./draft-context.tsx";
import { CheckField, MarkdownField, NumberField, TextField } from "./fields.tsx";

type Settings = NonNullable<QuizInput["settings"]>;

/** An instant as a datetime-local value in this browser's time zone. */
function toLocalInput(iso: string | null | undefined): string {
  if (!iso) return "";
  const d = new Date(iso);
  if (Number.isNaN(d.getTime())) return "";
  const local = new Date(d.getTime() - d.getTimezoneOffset() * 60_000);
  return local.toISOString().slice(0, 16);
}

export function QuizFields({ issues }: { issues: readonly DraftIssue[] }) {
  const draft = useDraft((s) => s.draft);
  const setQuiz = useDraft((s) => s.setQuiz);
  const settings: Settings = draft.settings ?? {};
  const set = (patch: Partial<Settings>) => setQuiz({ settings: { ...settings, ...patch } });
  const attempts = settings.attemptsAllowed === undefined ? 1 : settings.attemptsAllowed;
  const limit = settings.timeLimitMinutes ?? null;
  const due = settings.dueAt ?? null;

  return (
    <section className="vv-author-card" aria-labelledby="quiz-fields">
      <h2 id="quiz-fields">The quiz</h2>
      <TextField
        label="Title"
        path={["title"]}
        issues={issues}
        value={draft.title}
        maxLength={200}
        onChange={(title) => setQuiz({ title })}
      />
      <MarkdownField
        label="Description (shown before a student starts)"
        path={["description"]}
        issues={issues}
        value={draft.description}
        maxLength={10_000}
        rows={3}
        onChange={(description) => setQuiz({ description })}
      />
      <fieldset className="vv-author-settings">
        <legend>Settings (each placement may change them)</legend>
        <div className="vv-author-row">
          <div>
            <CheckField
              id={fieldId(["settings", "attemptsAllowed", "unlimited"])}
              label="Unlimited attempts"
              checked={attempts === null}
              onChange={(on) => set({ attemptsAllowed: on ? null : 1 })}
            />
            {attempts !== null && (
              <NumberField
                label="Attempts allowed"
                path={["settings", "attemptsAllowed"]}
                issues={issues}
                value={attempts}
                min={1}
                max={100}
                step={1}
                onChange={(n) => set({ attemptsAllowed: n })}
              />
            )}
          </div>
          <div>
            <CheckField
              id={fieldId(["settings", "timeLimitMinutes", "on"])}
              label="Time limit"
              checked={limit !== null}
              onChange={(on) => set({ timeLimitMinutes: on ? 60 : null })}
            />
            {limit !== null && (
              <NumberField
                label="Minutes"
                path={["settings", "timeLimitMinutes"]}
                issues={issues}
                value={limit}
                min={1}
                max={10_080}
                step={1}
                onChange={(n) => set({ timeLimitMinutes: n })}
              />
            )}
          </div>
          <div className="vv-author-field">
            <label htmlFor={fieldId(["settings", "dueAt"])}>Due (your time zone; empty for none)</label>
            <input
              id={fieldId(["settings", "dueAt"])}
              type="datetime-local"
              value={toLocalInput(due)}
              onChange={(e) => set({ dueAt: e.target.value ? new Date(e.target.value).toISOString() : null })}
            />
          </div>
        </div>
        <CheckField
          id={fieldId(["settings", "shuffleQuestions"])}
          label="Shuffle questions (each attempt gets its own order)"
          checked={settings.shuffleQuestions ?? false}
          onChange={(shuffleQuestions) => set({ shuffleQuestions })}
        />
        <CheckField
          id={fieldId(["settings", "shuffleOptions"])}
          label="Shuffle options of choice questions (unless a question says otherwise)"
          checked={settings.shuffleOptions ?? false}
          onChange={(shuffleOptions) => set({ shuffleOptions })}
        />
        <CheckField
          id={fieldId(["settings", "revealAnswersAfterRelease"])}
          label="After release, show students the correct options and each question's explanation"
          checked={settings.revealAnswersAfterRelease ?? true}
          onChange={(revealAnswersAfterRelease) => set({ revealAnswersAfterRelease })}
        />
      </fieldset>
    </section>
  );
}
