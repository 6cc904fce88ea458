// The instructor's switch that lets the course's teaching assistants release scores (Course.taCanRelease). Saved
// at once; a failure puts the switch back and says why.
import { useState } from "react";
import { setTaCanRelease } from "./overview-api.ts";

export function TaReleaseSwitch(props: { value: boolean; onChanged: () => void }) {
  const [value, setValue] = useState(props.value);
  const [state, setState] = useState<{ busy: boolean; error: string | null }>({ busy: false, error: null });
  async function change(next: boolean) {
    setValue(next);
    setState({ busy: true, error: null });
    try {
      setValue((await setTaCanRelease(next)).taCanRelease);
      setState({ busy: false, error: null });
      props.onChanged();
    } catch (err) {
      setValue(!next);
      setState({ busy: false, error: `Not saved: ${err instanceof Error ? err.message : String(err)}` });
    }
  }
  return (
    <p className="vv-overview__switch">
      <label>
        <input type="checkbox" checked={value} disabled={state.busy} onChange={(e) => void change(e.target.checked)} />{" "}
        Teaching assistants of this course may release scores
      </label>{" "}
      <span role="status" className={state.error ? "vv-admin__error" : "vv-muted"}>
        {state.busy ? "Saving…" : state.error}
      </span>
    </p>
  );
}
