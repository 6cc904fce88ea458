// The data set menu at the top of the control panel (paper Figure 1: "a dropdown list enables data selection"):
// the study set grouped medical / scientific, and the variable of a multivariate data set. Choosing navigates, so
// the address always names what is on screen and the back button goes to the previous data set.
import { useId } from "react";
import { courseDatasets, studyDatasets } from "../data/catalogue.ts";
import { useStudy } from "../store/context.tsx";
import { Segmented } from "./primitives.tsx";

export interface DatasetMenuProps {
  onChoose: (datasetId: string, variable: string | null) => void;
}

export function DatasetMenu({ onChoose }: DatasetMenuProps) {
  const id = useId();
  const catalogue = useStudy((s) => s.catalogue);
  const datasetId = useStudy((s) => s.load.datasetId);
  const dataset = useStudy((s) => s.dataset);
  const variable = useStudy((s) => s.variable);
  const note = useStudy((s) => s.noteControl);
  const groups = studyDatasets(catalogue.datasets);
  const shared = courseDatasets(catalogue.datasets);
  // A quiz-set data set opened by its address is shown too, under its own heading.
  const other = catalogue.datasets.filter((d) => d.set !== "study" && d.id === datasetId);
  return (
    <div className="vv-dataset-menu" data-tour="dataset">
      <label htmlFor={id} className="vv-dataset-menu__label">
        Data set
      </label>
      <select
        id={id}
        className="vv-select"
        value={datasetId ?? ""}
        disabled={catalogue.status !== "ready"}
        onFocus={() => note("dataset")}
        onChange={(e) => onChoose(e.currentTarget.value, null)}
      >
        {catalogue.status !== "ready" && <option value={datasetId ?? ""}>Loading the data sets…</option>}
        {groups.medical.length > 0 && (
          <optgroup label="Medical">
            {groups.medical.map((d) => (
              <option key={d.id} value={d.id}>
                {d.title}
              </option>
            ))}
          </optgroup>
        )}
        {groups.scientific.length > 0 && (
          <optgroup label="Scientific">
            {groups.scientific.map((d) => (
              <option key={d.id} value={d.id}>
                {d.title}
              </option>
            ))}
          </optgroup>
        )}
        {shared.length > 0 && (
          <optgroup label="Shared to this course">
            {shared.map((d) => (
              <option key={d.id} value={d.id}>
                {d.title}
              </option>
            ))}
          </optgroup>
        )}
        {other.length > 0 && (
          <optgroup label="Quiz data sets">
            {other.map((d) => (
              <option key={d.id} value={d.id}>
                {d.title}
              </option>
            ))}
          </optgroup>
        )}
      </select>
      {dataset && variable && dataset.variables.length > 1 && (
        <Segmented
          legend="Variable"
          className="vv-dataset-menu__variables"
          options={dataset.variables.map((v) => ({ value: v.id, label: v.name }))}
          value={variable.id}
          onFocus={() => note("variable")}
          onChange={(v) => onChoose(dataset.id, v)}
        />
      )}
    </div>
  );
}
