// Staff tags by hand: the course's students with their tags (GET student-tags), a tag added or removed is saved at
// once (PUT student-tags/{userId}), so the "Staff tags" grouping of the statistics follows. The list opens on
// demand and can be filtered by name, since a course may have hundreds of students.
import { useCallback, useId, useMemo, useState } from "react";
import { useAnnouncer, LiveRegion } from "../../lib/dom/live-region.tsx";
import { fetchStudentTags, saveStudentTags, type StudentTagRow } from "../statistics-api.ts";
import { useRemote } from "../../lib/poll/use-remote.ts";
import { addTags, removeTag, tagCounts, type TagEdit } from "./tag-edit.ts";

function StudentRow({
  student,
  save,
  suggestions,
}: {
  student: StudentTagRow;
  save: (student: StudentTagRow, edit: TagEdit) => Promise<string | null>;
  suggestions: string;
}) {
  const [text, setText] = useState("");
  const [error, setError] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);
  const inputId = useId();
  const errorId = useId();
  const run = async (edit: TagEdit, clear: boolean) => {
    setBusy(true);
    const failure = await save(student, edit);
    setBusy(false);
    setError(failure);
    if (!failure && clear) setText("");
  };
  return (
    <tr data-student={student.userId} aria-busy={busy}>
      <th scope="row">{student.name}</th>
      <td>
        {student.tags.length === 0 ? (
          <span className="vv-muted">no tags</span>
        ) : (
          <ul className="vv-stats__tags">
            {student.tags.map((t) => (
              <li key={t} className="vv-stats__tag">
                {t}{" "}
                <button
                  type="button"
                  className="vv-button vv-button--small vv-button--ghost"
                  aria-label={`Remove tag ${t} from ${student.name}`}
                  disabled={busy}
                  onClick={() => void run(removeTag(student.tags, t), false)}
                >
                  ×
                </button>
              </li>
            ))}
          </ul>
        )}
      </td>
      <td>
        <form
          className="vv-admin__inline"
          onSubmit={(e) => {
            e.preventDefault();
            void run(addTags(student.tags, text), true);
          }}
        >
          <label htmlFor={inputId} className="vv-visually-hidden">
            New tags for {student.name} (separate with commas)
          </label>
          <input
            id={inputId}
            type="text"
            list={suggestions}
            value={text}
            maxLength={200}
            aria-invalid={error !== null}
            aria-describedby={error ? errorId : undefined}
            onChange={(e) => setText(e.target.value)}
          />
          <button type="submit" className="vv-button vv-button--small" disabled={busy}>
            {busy ? "Saving…" : "Add"}
          </button>
        </form>
        {error && (
          <p id={errorId} className="vv-admin__error" role="alert">
            {error}
          </p>
        )}
      </td>
    </tr>
  );
}

function TagList({ placementId, onChanged }: { placementId: string; onChanged: () => void }) {
  const remote = useRemote(useCallback((signal: AbortSignal) => fetchStudentTags(placementId, signal), [placementId]));
  const [filter, setFilter] = useState("");
  const { message, announce } = useAnnouncer();
  const suggestionsId = useId();
  const students = remote.data?.students;
  const counts = useMemo(() => tagCounts(students ?? []), [students]);
  const shown = useMemo(() => {
    const f = filter.trim().toLowerCase();
    return (students ?? []).filter(
      (s) => !f || s.name.toLowerCase().includes(f) || s.tags.some((t) => t.toLowerCase().includes(f)),
    );
  }, [students, filter]);

  const save = useCallback(
    async (student: StudentTagRow, edit: TagEdit): Promise<string | null> => {
      if (!edit.ok) return edit.message;
      try {
        const row = await saveStudentTags(placementId, student.userId, { tags: edit.tags });
        if (remote.data)
          remote.show({ students: remote.data.students.map((s) => (s.userId === row.userId ? row : s)) });
        announce(`Saved: ${row.name} has ${row.tags.length ? row.tags.join(", ") : "no tags"}.`);
        onChanged();
        return null;
      } catch (err) {
        return `Not saved: ${err instanceof Error ? err.message : String(err)} Try again.`;
      }
    },
    [placementId, remote, announce, onChanged],
  );

  if (!students)
    return remote.error ? (
      <p role="alert" className="vv-notice vv-notice--error">
        The students could not be loaded: {remote.error}{" "}
        <button type="button" className="vv-button vv-button--small" onClick={() => void remote.reload()}>
          Try again
        </button>
      </p>
    ) : (
      <p role="status">Loading the students…</p>
    );
  return (
    <>
      <LiveRegion message={message} />
      <p className="vv-muted">
        {counts.length === 0
          ? "No tags yet."
          : `Tags in use: ${counts.map((c) => `${c.tag} (${c.count})`).join(", ")}.`}{" "}
        Choose &ldquo;Staff tags&rdquo; as the grouping above to split the statistics by them; students with no tag form
        the group &ldquo;untagged&rdquo;.
      </p>
      <datalist id={suggestionsId}>
        {counts.map((c) => (
          <option key={c.tag} value={c.tag} />
        ))}
      </datalist>
      <p>
        <label>
          Find a student or tag <input type="search" value={filter} onChange={(e) => setFilter(e.target.value)} />
        </label>{" "}
        <span role="status" className="vv-muted">
          {shown.length} of {students.length} students shown
        </span>
      </p>
      <div className="vv-admin__scroll vv-stats__tag-scroll">
        <table className="vv-admin__table" data-table="student-tags">
          <caption className="vv-visually-hidden">Students and their staff tags</caption>
          <thead>
            <tr>
              <th scope="col">Student</th>
              <th scope="col">Tags</th>
              <th scope="col">Add tags</th>
            </tr>
          </thead>
          <tbody>
            {shown.map((s) => (
              <StudentRow key={s.userId} student={s} save={save} suggestions={suggestionsId} />
            ))}
          </tbody>
        </table>
      </div>
    </>
  );
}

export function StudentTagsSection({ placementId, onChanged }: { placementId: string; onChanged: () => void }) {
  const [open, setOpen] = useState(false);
  return (
    <section className="vv-admin__section" aria-labelledby="tags-heading">
      <h2 id="tags-heading">Staff tags</h2>
      <p className="vv-muted">
        Tag students by hand (for example &ldquo;VolVis-familiar&rdquo;) to compare groups the LMS and the survey do not
        know about. Tags belong to the course and only staff see them.
      </p>
      <button type="button" className="vv-button" aria-expanded={open} onClick={() => setOpen((o) => !o)}>
        {open ? "Hide the students" : "Tag students"}
      </button>
      {open && <TagList placementId={placementId} onChanged={onChanged} />}
    </section>
  );
}
