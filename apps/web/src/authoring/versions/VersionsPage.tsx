// /authoring/quizzes/<quizId>/versions[?from=N&to=M|draft]: the published versions of a course quiz (number, date,
// who, note, questions, points) and, when the address names two, the difference between them, or between a
// version and the draft. Instructors only (the API answers 403 to others).
import { diffQuizzes, QuizSchema, type PublishedVersion, type Quiz, type QuizDiff } from "@volumevisual/quiz-schema";
import { useEffect, useId, useState, type FormEvent } from "react";
import { HttpError } from "../../lib/http/http-error.ts";
import { formatPoints } from "../../lib/format/numbers.ts";
import { StaffPageError } from "../../placements/StaffPageError.tsx";
import { Link, navigate, useLocation } from "../../router/router.tsx";
import { authoringQuizPath, authoringVersionsPath } from "../../router/routes.ts";
import { comparisonQuery, parseComparison, type Comparison } from "./compare-query.ts";
import { VersionDiff } from "./VersionDiff.tsx";
import { fetchDraft, fetchVersion, fetchVersions } from "./versions-api.ts";
import "../../placements/placements.css";
import "./versions.css";

interface Failure {
  message: string;
  httpStatus: number | null;
}
const failureOf = (err: unknown): Failure =>
  err instanceof HttpError
    ? { message: err.message, httpStatus: err.status }
    : { message: err instanceof Error ? err.message : String(err), httpStatus: null };

type Loaded<T> = { key: string; data: T | null; error: Failure | null };

/** The reply for `key`, fetched again when the key changes; a late reply of an older key is dropped. */
function useLoaded<T>(key: string | null, load: (signal: AbortSignal) => Promise<T>): Loaded<T> | null {
  const [result, setResult] = useState<Loaded<T> | null>(null);
  useEffect(() => {
    if (key === null) return;
    const abort = new AbortController();
    load(abort.signal).then(
      (data) => {
        if (!abort.signal.aborted) setResult({ key, data, error: null });
      },
      (err: unknown) => {
        if (!abort.signal.aborted) setResult({ key, data: null, error: failureOf(err) });
      },
    );
    return () => abort.abort();
    // `load` is derived from the key: the key alone decides when to fetch.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [key]);
  return result && result.key === key ? result : null;
}

const dateTime = (iso: string) => new Date(iso).toLocaleString(undefined, { dateStyle: "medium", timeStyle: "short" });

interface Side {
  label: string;
  quiz: Quiz | null;
  /** Why this side cannot be compared (an invalid draft). */
  problem: string | null;
}

async function sideOf(quizId: string, to: number | "draft", signal: AbortSignal): Promise<Side> {
  if (to !== "draft") {
    const v = await fetchVersion(quizId, to, signal);
    return { label: `version ${to}`, quiz: v.content, problem: null };
  }
  const draft = await fetchDraft(quizId, signal);
  const parsed = QuizSchema.safeParse(draft.draft);
  return parsed.success
    ? { label: "the draft", quiz: parsed.data, problem: null }
    : {
        label: "the draft",
        quiz: null,
        problem: `The draft has ${draft.issues.length || parsed.error.issues.length} problem(s) to fix in the editor before it can be compared.`,
      };
}

function CompareSection({ quizId, comparison }: { quizId: string; comparison: Comparison }) {
  const loaded = useLoaded(`${quizId} ${comparisonQuery(comparison)}`, async (signal) => {
    const [from, to] = await Promise.all([
      sideOf(quizId, comparison.from, signal),
      sideOf(quizId, comparison.to, signal),
    ]);
    const diff: QuizDiff | null = from.quiz && to.quiz ? diffQuizzes(from.quiz, to.quiz) : null;
    return { from, to, diff };
  });
  const heading = `Changes from version ${comparison.from} to ${comparison.to === "draft" ? "the draft" : `version ${comparison.to}`}`;
  return (
    <section className="vv-admin__section" aria-labelledby="diff-heading" aria-busy={loaded === null}>
      <h2 id="diff-heading">{heading}</h2>
      {loaded === null && <p role="status">Loading both versions…</p>}
      {loaded?.error && (
        <p role="alert" className="vv-admin__error">
          {loaded.error.message}
        </p>
      )}
      {loaded?.data && (loaded.data.from.problem ?? loaded.data.to.problem) && (
        <p role="alert" className="vv-admin__error">
          {loaded.data.from.problem ?? loaded.data.to.problem}{" "}
          <Link href={authoringQuizPath(quizId)}>Open the editor</Link>
        </p>
      )}
      {loaded?.data?.diff && (
        <VersionDiff diff={loaded.data.diff} fromLabel={loaded.data.from.label} toLabel={loaded.data.to.label} />
      )}
    </section>
  );
}

function ComparePicker({
  quizId,
  versions,
  current,
}: {
  quizId: string;
  versions: readonly PublishedVersion[];
  current: Comparison | null;
}) {
  const newest = versions[0]?.number ?? 1;
  const [from, setFrom] = useState(String(current?.from ?? Math.max(1, newest - 1)));
  const [to, setTo] = useState(String(current?.to ?? newest));
  const [error, setError] = useState<string | null>(null);
  const id = useId();
  const submit = (e: FormEvent) => {
    e.preventDefault();
    const c = parseComparison(`?from=${from}&to=${to}`);
    if (!c) {
      setError("Choose two different versions.");
      return;
    }
    setError(null);
    navigate(`${authoringVersionsPath(quizId)}?${comparisonQuery(c)}`, { keepScroll: true });
  };
  return (
    <form className="vv-admin__inline vv-versions__picker" onSubmit={submit} aria-label="Compare two versions">
      <label htmlFor={`${id}-from`}>Compare</label>
      <select id={`${id}-from`} value={from} onChange={(e) => setFrom(e.target.value)}>
        {versions.map((v) => (
          <option key={v.number} value={v.number}>
            version {v.number}
          </option>
        ))}
      </select>
      <label htmlFor={`${id}-to`}>with</label>
      <select id={`${id}-to`} value={to} onChange={(e) => setTo(e.target.value)}>
        <option value="draft">the draft</option>
        {versions.map((v) => (
          <option key={v.number} value={v.number}>
            version {v.number}
          </option>
        ))}
      </select>
      <button type="submit" className="vv-button">
        Show the changes
      </button>
      {error && (
        <span role="alert" className="vv-admin__error">
          {error}
        </span>
      )}
    </form>
  );
}

export default function VersionsPage({ quizId }: { quizId: string }) {
  const location = useLocation();
  const comparison = parseComparison(location.search);
  const [tick, setTick] = useState(0);
  const list = useLoaded(`${quizId} ${tick}`, async (signal) => {
    const [versions, draft] = await Promise.all([fetchVersions(quizId, signal), fetchDraft(quizId, signal)]);
    return { versions: versions.versions, draft };
  });
  if (list?.error)
    return (
      <StaffPageError
        title="Quiz versions"
        message={
          list.error.httpStatus === 403 ? "Only the course's instructors see a quiz's versions." : list.error.message
        }
        httpStatus={list.error.httpStatus === 403 ? null : list.error.httpStatus}
        onRetry={() => setTick((t) => t + 1)}
      />
    );
  const data = list?.data ?? null;
  const versions = data?.versions ?? [];
  const newest = versions[0];
  return (
    <main id="main" className="vv-page vv-admin vv-versions" aria-busy={data === null}>
      <p>
        <Link href={authoringQuizPath(quizId)}>← Back to the editor</Link>
      </p>
      <h1>Versions{data ? ` of “${data.draft.title}”` : ""}</h1>
      {data === null && <p role="status">Loading the versions…</p>}
      {data && versions.length === 0 && (
        <p>
          Nothing is published yet: students get a quiz once you publish it from the editor, and each publish adds a
          version here.
        </p>
      )}
      {data && versions.length > 0 && (
        <section className="vv-admin__section" aria-labelledby="versions-heading">
          <h2 id="versions-heading">Published versions</h2>
          <p className="vv-muted">
            New attempts get the current version; an attempt already started keeps the version it began with.
            {data.draft.unpublishedChanges && newest && (
              <>
                {" "}
                The draft has changes not yet published:{" "}
                <Link
                  href={`${authoringVersionsPath(quizId)}?${comparisonQuery({ from: newest.number, to: "draft" })}`}
                >
                  see what changed since version {newest.number}
                </Link>
                .
              </>
            )}
          </p>
          <div className="vv-admin__scroll">
            <table className="vv-admin__table" data-testid="versions-table">
              <caption className="vv-visually-hidden">Published versions, newest first</caption>
              <thead>
                <tr>
                  <th scope="col">Version</th>
                  <th scope="col">Published</th>
                  <th scope="col">By</th>
                  <th scope="col">Note</th>
                  <th scope="col">Questions</th>
                  <th scope="col">Points</th>
                  <th scope="col">Changes</th>
                </tr>
              </thead>
              <tbody>
                {versions.map((v) => (
                  <tr key={v.id} aria-current={data.draft.published?.id === v.id ? "true" : undefined}>
                    <th scope="row">
                      {v.number}
                      {data.draft.published?.id === v.id && <span className="vv-versions__badge">current</span>}
                    </th>
                    <td>
                      <time dateTime={v.publishedAt}>{dateTime(v.publishedAt)}</time>
                    </td>
                    <td>{v.publishedBy ?? "—"}</td>
                    <td className="vv-versions__note">{v.note || <span className="vv-muted">no note</span>}</td>
                    <td>{v.questionCount}</td>
                    <td>{formatPoints(v.maxScore)}</td>
                    <td>
                      {v.number > 1 ? (
                        <Link
                          href={`${authoringVersionsPath(quizId, v.number - 1, v.number)}`}
                          aria-label={`Changes from version ${v.number - 1} to version ${v.number}`}
                        >
                          from {v.number - 1}
                        </Link>
                      ) : (
                        <span className="vv-muted">first</span>
                      )}
                    </td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
          <ComparePicker
            key={comparison ? comparisonQuery(comparison) : ""}
            quizId={quizId}
            versions={versions}
            current={comparison}
          />
        </section>
      )}
      {data && comparison && <CompareSection quizId={quizId} comparison={comparison} />}
    </main>
  );
}
