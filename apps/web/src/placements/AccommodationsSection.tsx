// Extra time and extra attempts for individual students (accommodations; PUT/DELETE
// /api/placements/:id/accommodations/:userId). Extra time is added to the time limit of the student's attempts,
// the running one included (the due date still caps it), so a student who is mid-quiz sees the clock move.
// Students come from the attempts so far and, in an LMS course, from its roster.
import type { Accommodation, StaffAttempt } from "@volumevisual/quiz-schema";
import { type FormEvent, useEffect, useMemo, useState } from "react";
import { deleteAccommodation, fetchRosterStudents, putAccommodation } from "../quiz/api/quiz-api.ts";
import { formatInstant, formatMinutes } from "../quiz/intro/format-settings.ts";
import { TableHead } from "../lib/dom/TableHead.tsx";

interface Student {
  userId: string;
  displayName: string;
}

export function AccommodationsSection(props: {
  placementId: string;
  attempts: StaffAttempt[];
  accommodations: Accommodation[];
  canEdit: boolean;
  onChanged: () => void;
}) {
  const [roster, setRoster] = useState<Student[]>([]);
  const [userId, setUserId] = useState("");
  const [extraTime, setExtraTime] = useState("0");
  const [extraAttempts, setExtraAttempts] = useState("0");
  const [note, setNote] = useState("");
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);

  useEffect(() => {
    void fetchRosterStudents().then((r) => setRoster(r ?? []));
  }, []);

  const students = useMemo(() => {
    const byId = new Map<string, Student>();
    for (const s of roster) byId.set(s.userId, s);
    for (const a of props.attempts)
      byId.set(a.student.id, { userId: a.student.id, displayName: a.student.displayName });
    for (const a of props.accommodations) byId.set(a.userId, { userId: a.userId, displayName: a.displayName });
    return [...byId.values()].sort((a, b) => a.displayName.localeCompare(b.displayName));
  }, [roster, props.attempts, props.accommodations]);

  const running = (id: string) => props.attempts.find((a) => a.student.id === id && a.status === "in_progress");

  function edit(a: Accommodation) {
    setUserId(a.userId);
    setExtraTime(String(a.extraTimeMinutes));
    setExtraAttempts(String(a.extraAttempts));
    setNote(a.note);
    setResult(null);
  }

  function choose(id: string) {
    setUserId(id);
    const existing = props.accommodations.find((a) => a.userId === id);
    setExtraTime(String(existing?.extraTimeMinutes ?? 0));
    setExtraAttempts(String(existing?.extraAttempts ?? 0));
    setNote(existing?.note ?? "");
  }

  async function save(e: FormEvent) {
    e.preventDefault();
    const minutes = Number(extraTime);
    const attempts = Number(extraAttempts);
    if (!userId) return setResult({ ok: false, text: "Choose a student." });
    if (!Number.isInteger(minutes) || minutes < 0 || minutes > 10_080)
      return setResult({ ok: false, text: "Extra time must be a whole number of minutes from 0 to 10080." });
    if (!Number.isInteger(attempts) || attempts < 0 || attempts > 100)
      return setResult({ ok: false, text: "Extra attempts must be a whole number from 0 to 100." });
    setBusy(true);
    setResult(null);
    try {
      const saved = await putAccommodation(props.placementId, userId, {
        extraTimeMinutes: minutes,
        extraAttempts: attempts,
        note,
      });
      const r = running(userId);
      setResult({
        ok: true,
        text: `Saved for ${saved.displayName}.${r ? " Their running attempt's deadline has been moved." : ""}`,
      });
      props.onChanged();
    } catch (err) {
      setResult({ ok: false, text: `Not saved: ${err instanceof Error ? err.message : String(err)}` });
    } finally {
      setBusy(false);
    }
  }

  async function remove(a: Accommodation) {
    setBusy(true);
    try {
      await deleteAccommodation(props.placementId, a.userId);
      setResult({ ok: true, text: `Removed the accommodation of ${a.displayName}.` });
      props.onChanged();
    } catch (err) {
      setResult({ ok: false, text: `Not removed: ${err instanceof Error ? err.message : String(err)}` });
    } finally {
      setBusy(false);
    }
  }

  const disabled = !props.canEdit || busy;
  return (
    <section className="vv-admin__section" aria-labelledby="accommodations-heading">
      <h2 id="accommodations-heading">Extra time and attempts for individual students</h2>
      {props.accommodations.length === 0 ? (
        <p className="vv-muted">No student has an accommodation.</p>
      ) : (
        <table className="vv-admin__table">
          <TableHead columns={["Student", "Extra time", "Extra attempts", "Note", "Running attempt ends"]} actions />
          <tbody>
            {props.accommodations.map((a) => {
              const r = running(a.userId);
              return (
                <tr key={a.userId}>
                  <th scope="row">{a.displayName}</th>
                  <td>{formatMinutes(a.extraTimeMinutes)}</td>
                  <td>{a.extraAttempts}</td>
                  <td>{a.note}</td>
                  <td>{r ? (r.deadlineAt ? formatInstant(r.deadlineAt) : "no deadline") : "—"}</td>
                  <td>
                    <button
                      type="button"
                      className="vv-button vv-button--small"
                      disabled={disabled}
                      onClick={() => edit(a)}
                    >
                      Edit
                    </button>{" "}
                    <button
                      type="button"
                      className="vv-button vv-button--small"
                      disabled={disabled}
                      onClick={() => void remove(a)}
                      aria-label={`Remove the accommodation of ${a.displayName}`}
                    >
                      Remove
                    </button>
                  </td>
                </tr>
              );
            })}
          </tbody>
        </table>
      )}
      <form className="vv-admin__form vv-admin__inline" onSubmit={(e) => void save(e)} noValidate>
        <label>
          Student{" "}
          <select value={userId} onChange={(e) => choose(e.target.value)} disabled={disabled}>
            <option value="">Choose…</option>
            {students.map((s) => (
              <option key={s.userId} value={s.userId}>
                {s.displayName}
                {running(s.userId) ? " (attempt running)" : ""}
              </option>
            ))}
          </select>
        </label>
        <label>
          Extra time (minutes){" "}
          <input
            type="number"
            min={0}
            max={10_080}
            step={1}
            value={extraTime}
            onChange={(e) => setExtraTime(e.target.value)}
            disabled={disabled}
          />
        </label>
        <label>
          Extra attempts{" "}
          <input
            type="number"
            min={0}
            max={100}
            step={1}
            value={extraAttempts}
            onChange={(e) => setExtraAttempts(e.target.value)}
            disabled={disabled}
          />
        </label>
        <label>
          Note (for staff){" "}
          <input
            type="text"
            maxLength={500}
            value={note}
            onChange={(e) => setNote(e.target.value)}
            disabled={disabled}
          />
        </label>
        <button type="submit" className="vv-button vv-button--primary" disabled={disabled}>
          Save accommodation
        </button>
        <span role="status" className={result && !result.ok ? "vv-admin__error" : ""}>
          {result?.text}
        </span>
      </form>
      {students.length === 0 && (
        <p className="vv-muted">
          Students appear here once they have opened the quiz (or, in an LMS course, once its roster is known).
        </p>
      )}
    </section>
  );
}
