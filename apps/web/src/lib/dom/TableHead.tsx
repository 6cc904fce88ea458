// The header row of the staff tables: one column header per name, scoped as column headers for screen readers,
// and, where rows end in buttons, a last column whose name only screen readers read.
export function TableHead(props: { columns: readonly string[]; actions?: boolean }) {
  return (
    <thead>
      <tr>
        {props.columns.map((c) => (
          <th key={c} scope="col">
            {c}
          </th>
        ))}
        {props.actions && (
          <th scope="col">
            <span className="vv-visually-hidden">Actions</span>
          </th>
        )}
      </tr>
    </thead>
  );
}
