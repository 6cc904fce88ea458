// Import a quiz file (the shipped YAML format) as a new quiz of the course: pick a .yaml/.yml file or drop one here.
// The server checks it as it checks the shipped files and answers with the new quiz, or with every problem and its
// line, listed here so the instructor can fix the file and try again. The new quiz gets a fresh id.
import { useId, useRef, useState, type DragEvent } from "react";
import { importQuizFile, type ImportOutcome } from "./exchange-api.ts";
import "./exchange.css";

/** The request body's limit (apps/api app.ts express.json), less room for the JSON around the text. */
const MAX_BYTES = 900 * 1024;

type State =
  | { kind: "idle" }
  | { kind: "reading"; name: string }
  | { kind: "issues"; name: string; issues: Extract<ImportOutcome, { issues: unknown }>["issues"] }
  | { kind: "error"; message: string };

export function ImportQuizButton(props: { onImported: (quizId: string) => void }) {
  const inputId = useId();
  const hintId = useId();
  const input = useRef<HTMLInputElement>(null);
  const [state, setState] = useState<State>({ kind: "idle" });
  const [over, setOver] = useState(false);

  const take = async (file: File | undefined) => {
    if (!file) return;
    if (!/\.ya?ml$/i.test(file.name)) {
      setState({ kind: "error", message: `“${file.name}” is not a .yaml or .yml file. Choose a quiz file.` });
      return;
    }
    if (file.size > MAX_BYTES) {
      setState({
        kind: "error",
        message: `“${file.name}” is larger than 900 KB; a quiz file that large cannot be imported.`,
      });
      return;
    }
    setState({ kind: "reading", name: file.name });
    try {
      const outcome = await importQuizFile(await file.text(), file.name);
      if ("id" in outcome) {
        setState({ kind: "idle" });
        props.onImported(outcome.id);
      } else setState({ kind: "issues", name: file.name, issues: outcome.issues });
    } catch (err) {
      setState({ kind: "error", message: `The import failed: ${err instanceof Error ? err.message : String(err)}` });
    } finally {
      if (input.current) input.current.value = "";
    }
  };

  const onDrop = (e: DragEvent) => {
    e.preventDefault();
    setOver(false);
    void take(e.dataTransfer.files[0]);
  };

  return (
    <span className="vv-exchange-import">
      <span
        className="vv-exchange-drop"
        data-over={over}
        onDragOver={(e) => {
          e.preventDefault();
          setOver(true);
        }}
        onDragLeave={() => setOver(false)}
        onDrop={onDrop}
      >
        <label htmlFor={inputId} className="vv-button vv-button--small">
          Import a quiz file…
        </label>
        <input
          ref={input}
          id={inputId}
          className="vv-exchange-file"
          type="file"
          accept=".yaml,.yml,application/yaml,text/yaml"
          aria-describedby={hintId}
          disabled={state.kind === "reading"}
          onChange={(e) => void take(e.target.files?.[0])}
        />
        <span id={hintId} className="vv-muted">
          {" "}
          or drop a .yaml file here. It becomes a new, unpublished quiz with an id of its own (the file&apos;s id is not
          kept).
        </span>
      </span>
      {state.kind === "reading" && <span role="status"> Importing {state.name}…</span>}
      {state.kind === "error" && (
        <span className="vv-notice vv-notice--error" role="alert">
          {state.message}
        </span>
      )}
      {state.kind === "issues" && (
        <span className="vv-notice vv-notice--error vv-exchange-issues" role="alert">
          {state.name} was not imported: fix{" "}
          {state.issues.length === 1 ? "this problem" : `these ${state.issues.length} problems`} in the file, then
          import it again.
          <ul aria-label={`Problems in ${state.name}`}>
            {state.issues.map((i, n) => (
              <li key={n}>
                {i.line === null ? "" : `Line ${i.line}: `}
                {i.path ? <code>{i.path}</code> : null}
                {i.path ? ": " : ""}
                {i.message}
              </li>
            ))}
          </ul>
        </span>
      )}
    </span>
  );
}
