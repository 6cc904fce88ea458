// The course's own quizzes, /authoring, for instructors: each with its questions, newest published version,
// whether the draft has unpublished changes or issues, and its placements; open, rename, duplicate, export and
// delete one; make a new one, import a quiz file, or duplicate a shipped quiz (quizzes/*.yaml) to edit it.
import type { CourseQuizList, CourseQuizSummary } from "@volumevisual/quiz-schema";
import { useCallback, useId, useState, type FormEvent } from "react";
import { useRemote } from "../lib/poll/use-remote.ts";
import { Link, navigate } from "../router/router.tsx";
import { authoringQuizPath, authoringVersionsPath } from "../router/routes.ts";
import { createCourseQuiz, deleteCourseQuiz, listCourseQuizzes, renameCourseQuiz } from "./authoring-api.ts";
import { ExportMenu } from "./exchange/ExportMenu.tsx";
import { ImportQuizButton } from "./exchange/ImportQuizButton.tsx";
import { ForInstructors } from "./OnlyInstructors.tsx";
import "./authoring.css";

const message = (err: unknown) => (err instanceof Error ? err.message : String(err));
const when = (iso: string) => new Date(iso).toLocaleString(undefined, { dateStyle: "medium", timeStyle: "short" });

export default function AuthoringListPage() {
  return <ForInstructors>{(s) => <QuizList courseTitle={s.course.title} />}</ForInstructors>;
}

function QuizList({ courseTitle }: { courseTitle: string }) {
  const fetcher = useCallback((signal: AbortSignal) => listCourseQuizzes(signal), []);
  const list = useRemote<CourseQuizList>(fetcher);
  const [notice, setNotice] = useState<{ tone: "info" | "error"; text: string } | null>(null);

  const act = async (what: () => Promise<unknown>, done: string) => {
    try {
      await what();
      setNotice({ tone: "info", text: done });
    } catch (err) {
      setNotice({ tone: "error", text: message(err) });
    }
    await list.reload();
  };
  const duplicate = (id: string, title: string) =>
    act(async () => {
      const copy = await createCourseQuiz({ title: `${title} (copy)`.slice(0, 200), copyOf: id });
      navigate(authoringQuizPath(copy));
    }, `Duplicated “${title}”.`);

  return (
    <main id="main" className="vv-page vv-author">
      <h1>Your quizzes in {courseTitle}</h1>
      <p className="vv-muted">
        Write a quiz here, publish it, then place it in the LMS like any other. Students only ever get a published
        version.
      </p>
      <NewQuizForm onCreated={(id) => navigate(authoringQuizPath(id))} />
      <p className="vv-author-list-actions">
        <ImportQuizButton onImported={(id) => navigate(authoringQuizPath(id))} />
      </p>
      {notice && (
        <p className={`vv-notice vv-notice--${notice.tone}`} role={notice.tone === "error" ? "alert" : "status"}>
          {notice.text}
        </p>
      )}
      {list.error && (
        <p className="vv-notice vv-notice--error" role="alert">
          The quizzes could not be listed: {list.error}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => void list.reload()}>
            Try again
          </button>
        </p>
      )}
      {!list.data && !list.error && <p role="status">Loading the course&apos;s quizzes…</p>}
      {list.data && (
        <>
          <section className="vv-author-card" aria-labelledby="course-quizzes">
            <h2 id="course-quizzes">The course&apos;s quizzes</h2>
            {list.data.quizzes.length === 0 ? (
              <p>No quizzes of the course yet: make a new one, import a file, or duplicate a shipped quiz below.</p>
            ) : (
              <div className="vv-author-scroll">
                <table className="vv-author-table">
                  <thead>
                    <tr>
                      <th scope="col">Quiz</th>
                      <th scope="col">Questions</th>
                      <th scope="col">Published</th>
                      <th scope="col">Draft</th>
                      <th scope="col">Placements</th>
                      <th scope="col">Actions</th>
                    </tr>
                  </thead>
                  <tbody>
                    {list.data.quizzes.map((q) => (
                      <QuizRow
                        key={q.id}
                        quiz={q}
                        onRename={(title) => act(() => renameCourseQuiz(q.id, title), `Renamed to “${title}”.`)}
                        onDuplicate={() => duplicate(q.id, q.title)}
                        onDelete={() =>
                          act(
                            () => deleteCourseQuiz(q.id),
                            q.placements > 0 ? `Archived “${q.title}”.` : `Deleted “${q.title}”.`,
                          )
                        }
                      />
                    ))}
                  </tbody>
                </table>
              </div>
            )}
          </section>
          <section className="vv-author-card" aria-labelledby="shipped-quizzes">
            <h2 id="shipped-quizzes">Shipped quizzes</h2>
            <p className="vv-muted">These can be placed as they are; duplicate one into the course to edit it.</p>
            <ul className="vv-author-shipped">
              {list.data.shipped.map((s) => (
                <li key={s.id}>
                  <span>
                    <strong>{s.title}</strong>{" "}
                    <span className="vv-muted">
                      · {s.questionCount} questions · {s.maxScore} points
                    </span>
                  </span>
                  <button
                    type="button"
                    className="vv-button vv-button--small"
                    onClick={() => void duplicate(s.id, s.title)}
                  >
                    Duplicate to edit
                  </button>
                </li>
              ))}
            </ul>
          </section>
        </>
      )}
    </main>
  );
}

function NewQuizForm({ onCreated }: { onCreated: (id: string) => void }) {
  const id = useId();
  const [title, setTitle] = useState("");
  const [state, setState] = useState<{ kind: "idle" | "sending" } | { kind: "error"; message: string }>({
    kind: "idle",
  });
  const submit = async (e: FormEvent) => {
    e.preventDefault();
    if (!title.trim()) {
      setState({ kind: "error", message: "Give the quiz a title." });
      return;
    }
    setState({ kind: "sending" });
    try {
      onCreated(await createCourseQuiz({ title: title.trim() }));
    } catch (err) {
      setState({ kind: "error", message: message(err) });
    }
  };
  return (
    <form className="vv-author-new" onSubmit={(e) => void submit(e)}>
      <label htmlFor={id}>Title of a new quiz</label>
      <input id={id} type="text" maxLength={200} value={title} onChange={(e) => setTitle(e.target.value)} />
      <button type="submit" className="vv-button vv-button--primary" disabled={state.kind === "sending"}>
        {state.kind === "sending" ? "Creating…" : "New quiz"}
      </button>
      {state.kind === "error" && (
        <span className="vv-author-error" role="alert">
          {state.message}
        </span>
      )}
    </form>
  );
}

function QuizRow(props: {
  quiz: CourseQuizSummary;
  onRename: (title: string) => Promise<void>;
  onDuplicate: () => Promise<void>;
  onDelete: () => Promise<void>;
}) {
  const { quiz: q } = props;
  const [renaming, setRenaming] = useState<string | null>(null);
  const inputId = useId();
  const confirmDelete = () => {
    const text =
      q.placements > 0
        ? `“${q.title}” is placed in the LMS ${q.placements === 1 ? "once" : `${q.placements} times`}, so it is archived, not deleted: its attempts and grades stay, students keep their results, and it can no longer be placed again. Archive it?`
        : `Delete “${q.title}”? Its draft and published versions are removed.`;
    if (window.confirm(text)) void props.onDelete();
  };
  return (
    <tr data-quiz={q.id}>
      <th scope="row">
        {renaming === null ? (
          <Link href={authoringQuizPath(q.id)}>{q.title}</Link>
        ) : (
          <form
            className="vv-author-rename"
            onSubmit={(e) => {
              e.preventDefault();
              const title = renaming.trim();
              if (!title) return;
              void props.onRename(title).then(() => setRenaming(null));
            }}
          >
            <label htmlFor={inputId} className="vv-visually-hidden">
              New title of {q.title}
            </label>
            <input
              id={inputId}
              type="text"
              maxLength={200}
              value={renaming}
              autoFocus
              onChange={(e) => setRenaming(e.target.value)}
              onKeyDown={(e) => e.key === "Escape" && setRenaming(null)}
            />
            <button type="submit" className="vv-button vv-button--small">
              Save
            </button>
            <button type="button" className="vv-button vv-button--small" onClick={() => setRenaming(null)}>
              Cancel
            </button>
          </form>
        )}
      </th>
      <td>{q.questionCount}</td>
      <td>
        {q.published ? (
          <Link href={authoringVersionsPath(q.id)}>
            Version {q.published.number}, {when(q.published.publishedAt)}
          </Link>
        ) : (
          <span className="vv-muted">not yet</span>
        )}
      </td>
      <td>
        {q.unpublishedChanges ? "Unpublished changes" : "Same as published"}
        {q.issueCount > 0 && (
          <span className="vv-author-list__issues">
            {" "}
            · {q.issueCount} {q.issueCount === 1 ? "issue" : "issues"}
          </span>
        )}
      </td>
      <td>{q.placements}</td>
      <td className="vv-author-table__actions">
        <Link className="vv-button vv-button--small" href={authoringQuizPath(q.id)} aria-label={`Open ${q.title}`}>
          Open
        </Link>{" "}
        <button
          type="button"
          className="vv-button vv-button--small"
          aria-label={`Rename ${q.title}`}
          onClick={() => setRenaming(q.title)}
        >
          Rename
        </button>{" "}
        <button
          type="button"
          className="vv-button vv-button--small"
          aria-label={`Duplicate ${q.title}`}
          onClick={() => void props.onDuplicate()}
        >
          Duplicate
        </button>{" "}
        <ExportMenu quizId={q.id} />{" "}
        <button
          type="button"
          className="vv-button vv-button--small"
          aria-label={`Delete ${q.title}`}
          onClick={confirmDelete}
        >
          Delete
        </button>
      </td>
    </tr>
  );
}
