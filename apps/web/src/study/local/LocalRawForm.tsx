// The layout of a headerless raw file, prefilled with the best guess (packages/volume guessRawLayouts); the other
// guesses are one click away. Checks the size before it runs anything, so a wrong guess is said at once.
import { useId, useState } from "react";
import { BYTES_PER_VOXEL, VOXEL_TYPES, type RawGuess, type VoxelType } from "@volumevisual/volume";
import type { RawLayout } from "./open-files.ts";

export interface LocalRawFormProps {
  name: string;
  bytes: number;
  guesses: RawGuess[];
  onSubmit: (layout: RawLayout) => void;
  onCancel: () => void;
}

const num = (s: string) => Number(s.trim());

export function LocalRawForm({ name, bytes, guesses, onSubmit, onCancel }: LocalRawFormProps) {
  const id = useId();
  const first = guesses[0];
  const [dims, setDims] = useState<string[]>((first?.dims ?? [1, 1, 1]).map(String));
  const [spacing, setSpacing] = useState<string[]>((first?.spacing ?? [1, 1, 1]).map(String));
  const [type, setType] = useState<VoxelType>(first?.type ?? "uint8");
  const [endian, setEndian] = useState<"little" | "big">(first?.endian ?? "little");
  const [headerBytes, setHeaderBytes] = useState(first?.headerBytes ?? 0);
  const [reason, setReason] = useState(first?.reason ?? null);
  const use = (g: RawGuess) => {
    setHeaderBytes(g.headerBytes);
    setReason(g.reason);
    setDims(g.dims.map(String));
    setSpacing(g.spacing.map(String));
    setType(g.type);
    setEndian(g.endian);
  };
  const d = dims.map(num);
  const s = spacing.map(num);
  const need = d.reduce((a, b) => a * b, 1) * BYTES_PER_VOXEL[type] + headerBytes;
  const problem = d.some((n) => !Number.isInteger(n) || n < 1)
    ? "Dimensions must be whole numbers of at least 1."
    : s.some((n) => !(n > 0))
      ? "Spacing must be positive numbers."
      : need > bytes
        ? `${d.join("×")} of ${type}${headerBytes ? ` after ${headerBytes} header bytes` : ""} needs ${need} bytes; the file has ${bytes}.`
        : need < bytes
          ? `${d.join("×")} of ${type}${headerBytes ? ` after ${headerBytes} header bytes` : ""} needs ${need} bytes; the file has ${bytes} (${bytes - need} too many).`
          : null;
  const axes = ["x", "y", "z"] as const;
  return (
    <form
      className="vv-local__raw"
      aria-labelledby={`${id}-title`}
      onSubmit={(e) => {
        e.preventDefault();
        if (problem) return;
        onSubmit({ dims: [d[0]!, d[1]!, d[2]!], type, endian, spacing: [s[0]!, s[1]!, s[2]!], headerBytes });
      }}
    >
      <p id={`${id}-title`} className="vv-local__raw-title">
        {name} has no header ({bytes} bytes). How are its voxels laid out?
      </p>
      {reason && <p className="vv-local__hint">Prefilled: {reason}.</p>}
      {guesses.length > 1 && (
        <p className="vv-local__guesses">
          Guesses:{" "}
          {guesses.slice(0, 4).map((g) => (
            <button key={`${g.dims.join("x")}-${g.type}`} type="button" className="vv-linklike" onClick={() => use(g)}>
              {g.dims.join("×")} {g.type}
            </button>
          ))}
        </p>
      )}
      <fieldset className="vv-local__triple">
        <legend>Dimensions</legend>
        {axes.map((a, i) => (
          <label key={a}>
            {a}
            <input
              inputMode="numeric"
              value={dims[i]}
              aria-label={`Dimension ${a}`}
              onChange={(e) => setDims(dims.map((v, k) => (k === i ? e.currentTarget.value : v)))}
            />
          </label>
        ))}
      </fieldset>
      <label>
        Voxel type{" "}
        <select value={type} onChange={(e) => setType(e.currentTarget.value as VoxelType)}>
          {VOXEL_TYPES.map((t) => (
            <option key={t} value={t}>
              {t}
            </option>
          ))}
        </select>
      </label>
      <label>
        Byte order{" "}
        <select value={endian} onChange={(e) => setEndian(e.currentTarget.value as "little" | "big")}>
          <option value="little">little-endian</option>
          <option value="big">big-endian</option>
        </select>
      </label>
      <fieldset className="vv-local__triple">
        <legend>Spacing</legend>
        {axes.map((a, i) => (
          <label key={a}>
            {a}
            <input
              inputMode="decimal"
              value={spacing[i]}
              aria-label={`Spacing ${a}`}
              onChange={(e) => setSpacing(spacing.map((v, k) => (k === i ? e.currentTarget.value : v)))}
            />
          </label>
        ))}
      </fieldset>
      {problem && (
        <p className="vv-local__error" role="alert">
          {problem}
        </p>
      )}
      <div className="vv-local__actions">
        <button type="submit" className="vv-button vv-button--primary vv-button--small" disabled={problem !== null}>
          Open
        </button>
        <button type="button" className="vv-button vv-button--small" onClick={onCancel}>
          Cancel
        </button>
      </div>
    </form>
  );
}
