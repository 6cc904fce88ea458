// One of the paper's tables in its shape (tables/paper-tables.ts): the columns across, per group an average row
// and a standard deviation row, which SD it uses said in the caption, and the CSV of the same view.
import type { PaperTable } from "./paper-tables.ts";

export function PaperTableView(props: {
  id: string;
  caption: string;
  table: PaperTable;
  csvHref: string;
  /** What a block without rows says (the survey's groups under 5 respondents). */
  hiddenWords?: string;
  unit: string;
}) {
  const { table } = props;
  return (
    <div className="vv-stats__paper" data-table={props.id}>
      <div className="vv-admin__scroll">
        <table className="vv-admin__table vv-stats__table">
          <caption>
            {props.caption} <span className="vv-muted">({props.unit}; population SD, as the paper)</span>
          </caption>
          <thead>
            <tr>
              <td />
              {table.columns.map((c) => (
                <th key={c} scope="col">
                  {c}
                </th>
              ))}
            </tr>
          </thead>
          {table.blocks.map((b) => (
            <tbody key={b.key} data-group={b.key}>
              <tr>
                <th scope="rowgroup" colSpan={table.columns.length + 1} className="vv-stats__group">
                  {b.label} <span className="vv-muted">(n = {b.n})</span>
                </th>
              </tr>
              {b.rows ? (
                b.rows.map((r) => (
                  <tr key={r.name}>
                    <th scope="row">{r.name}</th>
                    {r.cells.map((c, i) => (
                      <td key={table.columns[i] ?? i} className="vv-stats__num">
                        {c}
                      </td>
                    ))}
                  </tr>
                ))
              ) : (
                <tr>
                  <td colSpan={table.columns.length + 1} className="vv-muted">
                    {props.hiddenWords ?? "Not shown."}
                  </td>
                </tr>
              )}
            </tbody>
          ))}
        </table>
      </div>
      <p>
        <a href={props.csvHref} download>
          Download CSV<span className="vv-visually-hidden"> of {props.caption}</span>
        </a>
      </p>
    </div>
  );
}
