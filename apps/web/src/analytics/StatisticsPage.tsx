// Staff's statistics of one placement, /placements/<placementId>/statistics: which attempt counts and a grouping
// (both in the address), the whole test's figures and score distribution, the paper's Tables 2-5 live for the
// class, Moodle's item statistics, the plots (each with its table), which rubric criteria and parameter settings
// students miss, the survey's report, and staff tags. The numbers come from GET /api/placements/{id}/statistics
// (apps/api routes/statistics.ts); docs/statistics.md gives the formulas.
import type { GroupStatistics, PlacementStatistics, StatisticsTable } from "@volumevisual/quiz-schema";
import { useMemo, useState } from "react";
import { StaffPageError } from "../placements/StaffPageError.tsx";
import { Link, navigate, useLocation } from "../router/router.tsx";
import { gradingOverviewPath } from "../router/routes.ts";
import { count } from "./format.ts";
import { LazyMount } from "./LazyMount.tsx";
import { CriteriaPlot } from "./plots/CriteriaPlot.tsx";
import { HistogramPlots } from "./plots/HistogramPlots.tsx";
import { MeansPlot } from "./plots/MeansPlot.tsx";
import { OptionsPlot } from "./plots/OptionsPlot.tsx";
import { ParameterPlots } from "./plots/ParameterPlots.tsx";
import { ScatterPlot } from "./plots/ScatterPlot.tsx";
import { csvUrl } from "./statistics-api.ts";
import { StatisticsControls } from "./StatisticsControls.tsx";
import { ATTEMPT_WORDS, parseView, viewQuery, type StatisticsView } from "./statistics-view.ts";
import { SurveySection } from "./SurveySection.tsx";
import { ItemStatisticsTable } from "./tables/ItemStatisticsTable.tsx";
import { PaperTableView } from "./tables/PaperTableView.tsx";
import { questionLabel, questionTable, splitQuestions, typeTable } from "./tables/paper-tables.ts";
import { TestFigures } from "./tables/TestFigures.tsx";
import { StudentTagsSection } from "./tags/StudentTagsSection.tsx";
import { useStatistics } from "./use-statistics.ts";
import "../placements/placements.css";
import "./statistics.css";

const enc = encodeURIComponent;

function Tables({ groups, csv }: { groups: readonly GroupStatistics[]; csv: (t: StatisticsTable) => string }) {
  const count_ = groups[0]?.questions.length ?? 0;
  const [half, all] = splitQuestions(count_);
  const last = questionLabel(Math.max(0, count_ - 1));
  if (count_ === 0)
    return (
      <section className="vv-admin__section" aria-labelledby="paper-heading">
        <h2 id="paper-heading">The paper&apos;s tables, for this class</h2>
        <p className="vv-muted">This quiz has no questions.</p>
      </section>
    );
  return (
    <section className="vv-admin__section" aria-labelledby="paper-heading">
      <h2 id="paper-heading">The paper&apos;s tables, for this class</h2>
      <p className="vv-muted">
        As in the paper (its Tables 3-5): scores in percent of each question&apos;s points, an average row and a
        population standard deviation row per group. Table 2, the survey&apos;s, is in the survey section below.
      </p>
      <h3>Table 3: score per question, Q1 to {questionLabel(half - 1)}</h3>
      <PaperTableView
        id="questions-1"
        caption={`Average score and standard deviation per quiz question for Q1 to ${questionLabel(half - 1)}`}
        table={questionTable(groups, 0, half, false)}
        csvHref={csv("questions")}
        unit="percent"
      />
      {all > half && (
        <>
          <h3>
            Table 4: score per question, {questionLabel(half)} to {last}, and Q1-{last}
          </h3>
          <PaperTableView
            id="questions-2"
            caption={`Average score and standard deviation per quiz question for ${questionLabel(half)} to ${last}, and for all questions (Q1-${last})`}
            table={questionTable(groups, half, all, true)}
            csvHref={csv("questions")}
            unit="percent"
          />
        </>
      )}
      <h3>Table 5: score per question type</h3>
      <PaperTableView
        id="types"
        caption="Average score and standard deviation per question type: data set related or not, text, choice and parameter tasks"
        table={typeTable(groups)}
        csvHref={csv("types")}
        unit="percent; per student the mean over the type's questions"
      />
    </section>
  );
}

function Details({
  s,
  detail,
  csv,
}: {
  s: PlacementStatistics;
  detail: GroupStatistics;
  csv: (t: StatisticsTable) => string;
}) {
  const choice = detail.questions.map((q, i) => ({ q, i })).filter(({ q }) => q.options && q.options.length > 0);
  const tasks = detail.questions
    .map((q, i) => ({ q, i }))
    .filter(({ q }) => (q.criteria && q.criteria.length > 0) || (q.parameters && q.parameters.length > 0));
  return (
    <>
      <section className="vv-admin__section" aria-labelledby="items-heading">
        <h2 id="items-heading">Item statistics</h2>
        <p className="vv-muted">
          Moodle&apos;s quiz statistics: facility is the mean in percent of the points; the discrimination index
          correlates the question with the rest of the test; Moodle flags a discriminative efficiency below 15%. Every
          score counts, whoever gave it: {sourcesWords(detail)}.
        </p>
        <ItemStatisticsTable questions={detail.questions} groupLabel={detail.label} />
        <p>
          <a href={csv("questions")} download>
            Download CSV<span className="vv-visually-hidden"> of the per-question statistics</span>
          </a>
        </p>
        <div className="vv-stats__plots">
          <MeansPlot groups={s.groups} />
          <ScatterPlot questions={detail.questions} groupLabel={detail.label} />
        </div>
      </section>

      <section className="vv-admin__section" aria-labelledby="options-heading">
        <h2 id="options-heading">Choice questions: the options chosen</h2>
        {choice.length === 0 ? (
          <p className="vv-muted">This quiz has no choice questions.</p>
        ) : (
          <>
            <p>
              <a href={csv("options")} download>
                Download CSV<span className="vv-visually-hidden"> of the options chosen</span>
              </a>{" "}
              <span className="vv-muted">(with each option&apos;s point-biserial correlation)</span>
            </p>
            <div className="vv-stats__plots">
              {choice.map(({ q, i }) => (
                <LazyMount key={q.questionId}>
                  <OptionsPlot question={q} label={`${questionLabel(i)}, ${detail.label}`} />
                </LazyMount>
              ))}
            </div>
          </>
        )}
      </section>

      <section className="vv-admin__section" aria-labelledby="tasks-heading">
        <h2 id="tasks-heading">Parameter tasks: which settings students miss</h2>
        {tasks.length === 0 ? (
          <p className="vv-muted">This quiz has no parameter tasks with rubric criteria.</p>
        ) : (
          <>
            <p>
              <a href={csv("criteria")} download>
                Download CSV<span className="vv-visually-hidden"> of the rubric criteria</span>
              </a>
            </p>
            {tasks.map(({ q, i }) => (
              <div key={q.questionId} className="vv-stats__task" data-question={q.questionId}>
                <h3>
                  {questionLabel(i)}
                  {q.title !== questionLabel(i) && `: ${q.title}`}
                </h3>
                <LazyMount minHeight={240}>
                  <div className="vv-stats__plots">
                    {q.criteria && q.criteria.length > 0 && <CriteriaPlot question={q} label={questionLabel(i)} />}
                    {q.parameters && <ParameterPlots distributions={q.parameters} question={questionLabel(i)} />}
                  </div>
                </LazyMount>
              </div>
            ))}
          </>
        )}
      </section>
    </>
  );
}

function sourcesWords(g: GroupStatistics): string {
  const t = g.questions.reduce(
    (a, q) => ({
      auto: a.auto + q.sources.auto,
      grader: a.grader + q.sources.grader,
      staff: a.staff + q.sources.staff,
    }),
    { auto: 0, grader: 0, staff: 0 },
  );
  return `${t.auto} scored automatically (choices), ${t.grader} by the grader, ${t.staff} by a person`;
}

export default function StatisticsPage({ placementId }: { placementId: string }) {
  const location = useLocation();
  const view = useMemo(() => parseView(location.search), [location.search]);
  const stats = useStatistics(placementId, view);
  const elapsed = stats.elapsed;
  const [detailKey, setDetailKey] = useState("all");
  const s = stats.data;

  const setView = (next: StatisticsView) => {
    const query = viewQuery(next);
    navigate(`${location.pathname}${query ? `?${query}` : ""}`, { replace: true, keepScroll: true });
  };
  const csv = (table: StatisticsTable) => csvUrl(placementId, view, table);

  if (!s) {
    // A grouping that no longer exists (a link from before the tags changed): offer the view without it.
    if (stats.error && !stats.loading && stats.error.httpStatus === 400 && view.group)
      return (
        <main id="main" className="vv-page vv-admin vv-stats">
          <h1>The statistics could not be opened</h1>
          <p role="alert">{stats.error.message}</p>
          <button type="button" className="vv-button" onClick={() => setView({ ...view, group: null })}>
            Show the whole class, without a grouping
          </button>
        </main>
      );
    if (stats.error && !stats.loading)
      return (
        <StaffPageError
          title="The statistics could not be opened"
          message={stats.error.message}
          httpStatus={stats.error.httpStatus}
          className="vv-page vv-admin vv-stats"
          onRetry={stats.reload}
        />
      );
    return (
      <main id="main" className="vv-page vv-admin vv-stats">
        <h1>Statistics</h1>
        <p role="status">
          Loading the statistics: every counted score of every student{elapsed > 0 && ` (${elapsed} s)`}…
        </p>
      </main>
    );
  }

  const detail = s.groups.find((g) => g.key === detailKey) ?? s.groups[0]!;
  const all = s.groups[0];
  return (
    <main id="main" className="vv-page vv-admin vv-stats" aria-busy={stats.loading}>
      <h1>Statistics: {s.title || s.quizTitle}</h1>
      <p className="vv-admin__lead">
        {s.quizTitle}: {count(all?.questions.length ?? 0, "question")}, {count(all?.test.students ?? 0, "student")}.{" "}
        <Link href={gradingOverviewPath(placementId)}>Grading overview</Link> ·{" "}
        <Link href={`/placements/${enc(placementId)}/settings`}>Quiz settings</Link> · computed{" "}
        {new Date(s.generatedAt).toLocaleString()}
      </p>
      <StatisticsControls view={view} groupings={s.groupings} onChange={setView} />
      <p role="status" className="vv-stats__status">
        {stats.loading
          ? `Updating the statistics${elapsed > 0 ? ` (${elapsed} s)` : ""}…`
          : `Showing: ${ATTEMPT_WORDS[s.attempts].toLowerCase()}${
              s.grouping
                ? `, split by ${s.grouping.label} (${s.groups.length - 1} groups; a student in several counts in each)`
                : ", the whole class"
            }.`}
      </p>
      {stats.error && !stats.loading && (
        <p role="alert" className="vv-notice vv-notice--error">
          Could not update: {stats.error.message}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={stats.reload}>
            Try again
          </button>
        </p>
      )}
      {all && all.test.n === 0 && (
        <p className="vv-notice vv-notice--info">No submitted attempts yet: the figures appear once students submit.</p>
      )}
      {all && all.test.pendingAnswers > 0 && (
        <p className="vv-notice vv-notice--info">
          {count(all.test.pendingAnswers, "answer")} not scored yet (waiting for the grader or a person) are left out;{" "}
          <Link href={gradingOverviewPath(placementId)}>grade them</Link> for the full figures.
        </p>
      )}

      <section className="vv-admin__section" aria-labelledby="test-heading">
        <h2 id="test-heading">The whole test</h2>
        <TestFigures groups={s.groups} />
        <HistogramPlots groups={s.groups} />
      </section>

      <Tables groups={s.groups} csv={csv} />

      {s.groups.length > 1 && (
        <p className="vv-stats__detail">
          <label>
            Item statistics and plots below for{" "}
            <select value={detail.key} onChange={(e) => setDetailKey(e.target.value)}>
              {s.groups.map((g) => (
                <option key={g.key} value={g.key}>
                  {g.label} ({g.test.n})
                </option>
              ))}
            </select>
          </label>
        </p>
      )}
      <Details s={s} detail={detail} csv={csv} />

      {s.survey ? (
        <SurveySection survey={s.survey} csvHref={csv} />
      ) : (
        <section className="vv-admin__section" aria-labelledby="survey-heading">
          <h2 id="survey-heading">Survey</h2>
          <p className="vv-muted">No survey is attached to this placement, so there is no Table 2.</p>
        </section>
      )}

      <StudentTagsSection placementId={placementId} onChanged={stats.reload} />
    </main>
  );
}
