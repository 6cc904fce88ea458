// A number input that keeps what is typed ("-", "0.", "") while it is not a number yet, so a minus or a decimal
// point can be typed, and reports only numbers within its range; an outside change (a digit key, another answer)
// replaces the text.
import { type InputHTMLAttributes, useState } from "react";

export function NumberField(
  props: Omit<InputHTMLAttributes<HTMLInputElement>, "value" | "onChange" | "type"> & {
    value: number;
    min: number;
    max: number;
    onValue: (n: number) => void;
  },
) {
  const { value, onValue, ...rest } = props;
  const [text, setText] = useState(String(value));
  const [shown, setShown] = useState(value);
  if (value !== shown) {
    setShown(value);
    if (!(Number(text) === value && text.trim() !== "")) setText(String(value));
  }
  const n = Number(text);
  const invalid = text.trim() === "" || !Number.isFinite(n) || n < props.min || n > props.max;
  return (
    <input
      {...rest}
      type="number"
      step="any"
      value={text}
      aria-invalid={invalid || undefined}
      onChange={(e) => {
        setText(e.target.value);
        const v = Number(e.target.value);
        if (e.target.value.trim() !== "" && Number.isFinite(v) && v >= props.min && v <= props.max) onValue(v);
      }}
    />
  );
}
