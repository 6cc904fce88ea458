// The quiz editor, /authoring/quizzes/<quizId>[?question=<id>]: the course quiz's draft (draft/draft-store.ts,
// saved by itself as the author types), its questions on the left, the open question's fields in the middle, and
// on the right the question as the student will see it (preview/) and every issue that keeps the draft from being
// published. Publish makes the draft a numbered version (publish/PublishDialog.tsx). Only instructors edit; the
// server refuses everyone else too.
import { useDeferredValue, useEffect, useMemo, useState } from "react";
import { Link, navigate } from "../router/router.tsx";
import { authoringPath, authoringQuizPath, authoringVersionsPath } from "../router/routes.ts";
import { fetchDraft, isStaleDraft, saveDraft } from "./authoring-api.ts";
import { sessionDraftBackup } from "./draft/draft-backup.ts";
import { createDraftStore, hasUnsaved, type DraftStore } from "./draft/draft-store.ts";
import { clientIssues, mergeIssues } from "./draft/issues.ts";
import { DraftProvider, useDraft, useDraftStore } from "./editor/draft-context.tsx";
import { IssueSummary } from "./editor/IssueSummary.tsx";
import { QuestionEditor } from "./editor/QuestionEditor.tsx";
import { QuestionList } from "./editor/QuestionList.tsx";
import { QuizFields } from "./editor/QuizFields.tsx";
import { SaveStatusView } from "./editor/SaveStatusView.tsx";
import { ForInstructors } from "./OnlyInstructors.tsx";
import { QuestionPreview } from "./preview/QuestionPreview.tsx";
import { PublishDialog } from "./publish/PublishDialog.tsx";
import "./authoring.css";

function makeStore(quizId: string): DraftStore {
  return createDraftStore({
    quizId,
    api: { fetchDraft: (id) => fetchDraft(id), saveDraft, isStale: isStaleDraft },
    backup: sessionDraftBackup(quizId),
  });
}

export default function QuizEditorPage({ quizId }: { quizId: string }) {
  return (
    <ForInstructors>
      {(s) => <Editor quizId={quizId} imageBase={`/api/course-images/${s.course.id}/`} />}
    </ForInstructors>
  );
}

function Editor({ quizId, imageBase }: { quizId: string; imageBase: string }) {
  const [store] = useState(() => makeStore(quizId));

  useEffect(() => {
    const wanted = new URLSearchParams(window.location.search).get("question");
    void store
      .getState()
      .load()
      .then(() => {
        const i = store.getState().draft.questions.findIndex((q) => q.id === wanted);
        if (i >= 0) store.getState().select(i);
      });
    // Edits not saved yet go with the page (keepalive); the backup keeps them if even that fails.
    const leave = () => void store.getState().flush({ keepalive: true });
    const hidden = () => document.visibilityState === "hidden" && leave();
    const warn = (e: BeforeUnloadEvent) => {
      if (hasUnsaved(store.getState())) e.preventDefault();
    };
    window.addEventListener("pagehide", leave);
    document.addEventListener("visibilitychange", hidden);
    window.addEventListener("beforeunload", warn);
    return () => {
      window.removeEventListener("pagehide", leave);
      document.removeEventListener("visibilitychange", hidden);
      window.removeEventListener("beforeunload", warn);
      leave();
      store.getState().dispose();
    };
  }, [store]);

  return (
    <DraftProvider store={store}>
      <EditorBody quizId={quizId} imageBase={imageBase} />
    </DraftProvider>
  );
}

function EditorBody({ quizId, imageBase }: { quizId: string; imageBase: string }) {
  const status = useDraft((s) => s.status);
  const loadError = useDraft((s) => s.loadError);
  const load = useDraft((s) => s.load);
  if (status === "error")
    return (
      <main id="main" className="vv-page vv-author">
        <h1>The quiz could not be opened</h1>
        <p role="alert">{loadError}</p>
        <p>
          <button type="button" className="vv-button" onClick={() => void load()}>
            Try again
          </button>{" "}
          <Link href={authoringPath()}>Back to your quizzes</Link>
        </p>
      </main>
    );
  if (status === "loading")
    return (
      <main id="main" className="vv-page vv-author">
        <p role="status">Loading the quiz…</p>
      </main>
    );
  return <Workspace quizId={quizId} imageBase={imageBase} />;
}

function Workspace({ quizId, imageBase }: { quizId: string; imageBase: string }) {
  const draft = useDraft((s) => s.draft);
  const selected = useDraft((s) => s.selected);
  const serverIssues = useDraft((s) => (s.serverIssuesRevision === s.revision ? s.serverIssues : null));
  const published = useDraft((s) => s.published);
  const unpublishedChanges = useDraft((s) => s.unpublishedChanges || s.revision !== s.savedRevision);
  const restored = useDraft((s) => s.restored);
  const { select, setQuestion, flush, dismissRestored } = useDraft((s) => s);
  const store = useDraftStore();
  const [publishing, setPublishing] = useState(false);

  // Checking the whole draft takes about 10 ms for the paper's 21 questions: typing goes first, the issues and the
  // preview follow as soon as the browser is idle.
  const checked = useDeferredValue(draft);
  const local = useMemo(() => clientIssues(checked), [checked]);
  const issues = useMemo(() => mergeIssues(local, serverIssues ?? []), [local, serverIssues]);
  const question = draft.questions[selected];

  // The open question is in the address, so a reload (or a link from elsewhere) comes back to it.
  useEffect(() => {
    if (!question?.id) return;
    const want = authoringQuizPath(quizId, question.id);
    if (window.location.pathname + window.location.search !== want) navigate(want, { replace: true, keepScroll: true });
  }, [quizId, question?.id]);

  const titleOf = (id: string) => {
    const q = draft.questions.find((x) => x.id === id);
    return q?.title || id;
  };

  return (
    <main id="main" className="vv-page vv-author vv-author--editor">
      <header className="vv-author-head">
        <div>
          <p className="vv-author-head__crumbs">
            <Link href={authoringPath()}>Your quizzes</Link> ·{" "}
            <Link href={authoringVersionsPath(quizId)}>Versions</Link>
          </p>
          <h1>{draft.title || "Untitled quiz"}</h1>
          <p className="vv-muted">
            {published
              ? `Version ${published.number} published ${new Date(published.publishedAt).toLocaleString()}`
              : "Not published yet"}
            {unpublishedChanges && published ? " · changes since then are not published" : ""}
          </p>
        </div>
        <div className="vv-author-head__actions">
          <SaveStatusView />
          <button type="button" className="vv-button vv-button--primary" onClick={() => setPublishing(true)}>
            Publish…
          </button>
        </div>
      </header>
      {restored && (
        <p className="vv-notice vv-notice--info" role="status">
          Changes this tab had not saved before were put back and are being saved.{" "}
          <button type="button" className="vv-button vv-button--small" onClick={dismissRestored}>
            OK
          </button>
        </p>
      )}
      <div className="vv-author-grid">
        <QuestionList quizId={quizId} issues={issues} />
        <div className="vv-author-main">
          <QuizFields issues={issues} />
          {question ? (
            <QuestionEditor
              key={selected}
              quizId={quizId}
              index={selected}
              question={question}
              issues={issues}
              onChange={(q) => setQuestion(selected, q)}
            />
          ) : (
            <p className="vv-notice">This quiz has no questions yet: add one from the list.</p>
          )}
        </div>
        <aside className="vv-author-side" aria-label="Preview and issues">
          <IssueSummary issues={issues} questions={draft.questions} onOpenQuestion={select} />
          {question && (
            <QuestionPreview
              questions={checked.questions}
              index={selected}
              revealAnswers={draft.settings?.revealAnswersAfterRelease ?? true}
              onStep={(d) => select(selected + d)}
              imageBase={imageBase}
            />
          )}
        </aside>
      </div>
      {publishing && (
        <PublishDialog
          quizId={quizId}
          titleOf={titleOf}
          saveFirst={async () => {
            await flush();
            const s = store.getState();
            return !hasUnsaved(s) && s.save.kind === "saved";
          }}
          onPublished={(version) => store.setState({ published: version, unpublishedChanges: false })}
          onClose={() => setPublishing(false)}
        />
      )}
    </main>
  );
}
