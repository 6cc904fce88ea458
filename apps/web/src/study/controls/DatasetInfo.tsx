// The data set's description and credit under the controls (paper Figure 1 (c); survey S17): our words for
// students, the grid, what each variable measures, how it relates to the paper's data, and where it came from.
import { useStudy } from "../store/context.tsx";
import { formatDataValue } from "../state/format.ts";

const RELATION: Record<string, string> = {
  same: "The paper's own data",
  "close-copy": "A close copy of the paper's data",
  "different-scan": "A different scan of the paper's subject",
  "stand-in": "A stand-in for the paper's data",
};

export function DatasetInfo() {
  const dataset = useStudy((s) => s.dataset);
  const variable = useStudy((s) => s.variable);
  if (!dataset || !variable) return null;
  const [sx, sy, sz] = dataset.spacing;
  const isotropic = sx === sy && sy === sz;
  const unit = dataset.spacingUnit === "voxel" ? "voxel" : dataset.spacingUnit;
  return (
    <section className="vv-info" aria-labelledby="vv-info-title" data-tour="description">
      <h2 id="vv-info-title" className="vv-info__title">
        {dataset.title}
      </h2>
      <p>{dataset.description}</p>
      <dl className="vv-info__facts">
        <dt>Grid</dt>
        <dd>
          {dataset.dims.join(" × ")} samples
          {isotropic ? (sx === 1 ? "" : `, ${sx} ${unit} apart`) : `, spacing ${sx} × ${sy} × ${sz} ${unit}`}
        </dd>
        <dt>{dataset.variables.length > 1 ? "Variable" : "Values"}</dt>
        <dd>
          {dataset.variables.length > 1 ? `${variable.name}: ` : ""}
          {formatDataValue(variable.range[0], variable.range, variable.unit)} to{" "}
          {formatDataValue(variable.range[1], variable.range, variable.unit)} ({variable.type})
        </dd>
        <dt>Domain</dt>
        <dd>
          {dataset.domain === "medical"
            ? "Medical (scanned anatomy)"
            : "Scientific (simulated, synthetic or an industrial scan)"}
        </dd>
      </dl>
      {dataset.paper && (
        <p className="vv-info__paper">
          <strong>{RELATION[dataset.paper.kind] ?? "Related to the paper's data"}</strong> (
          {dataset.paper.for.join(", ")}
          ). {dataset.paper.note}
        </p>
      )}
      {dataset.notes.map((n) => (
        <p key={n} className="vv-info__note">
          {n}
        </p>
      ))}
      <h3 className="vv-info__subtitle">Credit</h3>
      <p className="vv-info__credit">
        {dataset.credit.acknowledgement}. {dataset.credit.license}{" "}
        {dataset.credit.url ? (
          <a href={dataset.credit.url} target="_blank" rel="noreferrer">
            Source
          </a>
        ) : (
          <span>Source: {dataset.credit.source}</span>
        )}
      </p>
    </section>
  );
}
