// One plot of the statistics page: a titled figure whose SVG is an image with a one-sentence description for
// screen readers, and a "Show table" button beside it that opens the same numbers as a table (made only when
// opened, so a long page of plots stays light).
import { type ReactNode, useId, useState } from "react";

export function PlotFigure(props: {
  title: string;
  /** The plot in words: what a screen reader says for the image. */
  summary: string;
  children: ReactNode;
  table: () => ReactNode;
  /** Said under the plot for everyone (a legend, the SD used). */
  note?: ReactNode;
}) {
  const [open, setOpen] = useState(false);
  const tableId = useId();
  return (
    <figure className="vv-stats__figure" data-plot={props.title}>
      <figcaption className="vv-stats__figure-title">{props.title}</figcaption>
      <div role="img" aria-label={`${props.title}. ${props.summary}`} className="vv-stats__plot">
        {props.children}
      </div>
      {props.note && <p className="vv-stats__note">{props.note}</p>}
      <button
        type="button"
        className="vv-button vv-button--small"
        aria-expanded={open}
        aria-controls={tableId}
        onClick={() => setOpen((o) => !o)}
      >
        {open ? "Hide table" : "Show table"}
      </button>
      <div id={tableId} hidden={!open} className="vv-admin__scroll">
        {open && props.table()}
      </div>
    </figure>
  );
}
