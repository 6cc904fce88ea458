// One field per survey item: a Likert item as a radio group of the five points (and "Not applicable" where the
// item offers it), a choice item as a radio group of its options, an open item as a text box with the characters
// left. Native radio inputs of one name are one group for the keyboard: Tab enters it, the arrow keys move the
// choice, as WAI-ARIA's radio group pattern asks.
import { LIKERT_LABELS, type SurveyAnswerValue, type SurveyItem } from "@volumevisual/quiz-schema";

/** Characters as the server counts them (code points), so the count left agrees with what it accepts. */
export const lengthOf = (s: string) => [...s].length;

interface FieldProps {
  item: SurveyItem;
  value: SurveyAnswerValue | undefined;
  disabled: boolean;
  onChange: (value: SurveyAnswerValue | undefined) => void;
}

function Radio(props: {
  name: string;
  value: string;
  label: string;
  checked: boolean;
  disabled: boolean;
  onSelect: () => void;
}) {
  return (
    <label className="vv-survey__option">
      <input
        type="radio"
        name={props.name}
        value={props.value}
        checked={props.checked}
        disabled={props.disabled}
        onChange={props.onSelect}
      />
      <span>{props.label}</span>
    </label>
  );
}

export function SurveyField({ item, value, disabled, onChange }: FieldProps) {
  const name = `survey-${item.id}`;
  const legend = (
    <legend>
      <span className="vv-survey__label">{item.label}</span> {item.text}
    </legend>
  );
  if (item.kind === "likert")
    return (
      <fieldset className="vv-survey__item" data-item={item.id}>
        {legend}
        <div className="vv-survey__scale">
          {LIKERT_LABELS.map((label, i) => (
            <Radio
              key={label}
              name={name}
              value={String(i + 1)}
              label={`${i + 1} ${label}`}
              checked={value === i + 1}
              disabled={disabled}
              onSelect={() => onChange(i + 1)}
            />
          ))}
          {item.allowNotApplicable && (
            <Radio
              name={name}
              value="na"
              label="Not applicable"
              checked={value === "na"}
              disabled={disabled}
              onSelect={() => onChange("na")}
            />
          )}
        </div>
        {value !== undefined && !disabled && (
          <button
            type="button"
            className="vv-button vv-button--small vv-survey__clear"
            onClick={() => onChange(undefined)}
          >
            Clear<span className="vv-visually-hidden"> the answer to {item.label}</span>
          </button>
        )}
      </fieldset>
    );
  if (item.kind === "choice")
    return (
      <fieldset className="vv-survey__item" data-item={item.id}>
        {legend}
        <div className="vv-survey__scale">
          {item.options.map((o) => (
            <Radio
              key={o.id}
              name={name}
              value={o.id}
              label={o.text}
              checked={value === o.id}
              disabled={disabled}
              onSelect={() => onChange(o.id)}
            />
          ))}
        </div>
      </fieldset>
    );
  const text = typeof value === "string" ? value : "";
  const left = item.maxLength - lengthOf(text);
  return (
    <div className="vv-survey__item" data-item={item.id}>
      <label htmlFor={name} className="vv-survey__text-label">
        <span className="vv-survey__label">{item.label}</span> {item.text}
      </label>
      <textarea
        id={name}
        rows={4}
        value={text}
        disabled={disabled}
        aria-describedby={`${name}-left`}
        aria-invalid={left < 0 || undefined}
        onChange={(e) => onChange(e.target.value === "" ? undefined : e.target.value)}
      />
      <p id={`${name}-left`} className={left < 0 ? "vv-survey__left vv-admin__error" : "vv-survey__left vv-muted"}>
        {left >= 0 ? `${left} characters left` : `${-left} characters too many (at most ${item.maxLength})`}
      </p>
    </div>
  );
}
