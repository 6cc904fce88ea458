// The survey's report on the statistics page: the paper's Table 2 (rating per category by group), per group the
// categories with Cronbach's alpha and each statement's figures, the diverging bars, and the open answers. A group
// of fewer than 5 respondents shows no figure (docs/survey.md "Small groups") and says why.
import type { SurveyReport } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { TableHead } from "../lib/dom/TableHead.tsx";
import { count, fixed2, NONE } from "./format.ts";
import { DivergingBars } from "./plots/DivergingBars.tsx";
import { PaperTableView } from "./tables/PaperTableView.tsx";
import { surveyTable } from "./tables/paper-tables.ts";

export const SUPPRESSED_WORDS = "fewer than 5 respondents: not shown";

export function SurveySection({
  survey,
  csvHref,
}: {
  survey: SurveyReport;
  csvHref: (table: "survey" | "survey-items") => string;
}) {
  const [groupKey, setGroupKey] = useState(survey.groups[0]?.key ?? "all");
  const group = survey.groups.find((g) => g.key === groupKey) ?? survey.groups[0];
  return (
    <section className="vv-admin__section" aria-labelledby="survey-heading">
      <h2 id="survey-heading">Survey: {survey.title}</h2>
      <p className="vv-muted">
        {count(survey.respondents, "respondent")}
        {survey.anonymous ? "; anonymous: answers are not linked to students." : "."} Ratings 1 (strongly disagree) to 5
        (strongly agree), reverse-coded statements turned around so that higher is better; &ldquo;not applicable&rdquo;
        answers are left out.
      </p>
      <h3>Table 2: rating per category</h3>
      <PaperTableView
        id="survey"
        caption="Average rating and standard deviation per survey category and all categories"
        table={surveyTable(survey)}
        csvHref={csvHref("survey")}
        hiddenWords={`${SUPPRESSED_WORDS}, so that no one's answers can be picked out.`}
        unit="ratings 1-5"
      />
      {survey.groups.length > 1 && (
        <p>
          <label>
            Details for{" "}
            <select value={group?.key} onChange={(e) => setGroupKey(e.target.value)}>
              {survey.groups.map((g) => (
                <option key={g.key} value={g.key}>
                  {g.label} ({g.respondents})
                </option>
              ))}
            </select>
          </label>
        </p>
      )}
      {group && group.suppressed && (
        <p className="vv-notice vv-notice--info" data-suppressed={group.key}>
          {group.label}: {count(group.respondents, "respondent")}, {SUPPRESSED_WORDS}, so that no one&apos;s answers can
          be picked out.
        </p>
      )}
      {group && !group.suppressed && (
        <>
          <div className="vv-admin__scroll">
            <table className="vv-admin__table vv-stats__table" data-table="survey-categories">
              <caption>
                Categories, {group.label} (population SD; Cronbach&apos;s alpha over respondents who rated every
                statement)
              </caption>
              <TableHead
                columns={["Category", "Statements", "Respondents", "Mean", "SD (population)", "Cronbach's alpha"]}
              />
              <tbody>
                {group.categories.map((c) => (
                  <tr key={c.category}>
                    <th scope="row">{c.label}</th>
                    <td className="vv-stats__num">{c.items}</td>
                    <td className="vv-stats__num">{c.n}</td>
                    <td className="vv-stats__num">{fixed2(c.mean)}</td>
                    <td className="vv-stats__num">{fixed2(c.sdPopulation)}</td>
                    <td className="vv-stats__num">{fixed2(c.cronbachAlpha)}</td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
          <DivergingBars items={group.items} groupLabel={group.label} />
          <div className="vv-admin__scroll">
            <table className="vv-admin__table vv-stats__table" data-table="survey-items">
              <caption>Statements, {group.label} (population SD)</caption>
              <TableHead
                columns={["Statement", "n", "Not applicable", "Mean", "SD (population)", "Median", "IQR (Q1–Q3)"]}
              />
              <tbody>
                {group.items
                  .filter((it) => it.kind === "likert")
                  .map((it) => (
                    <tr key={it.itemId}>
                      <th scope="row">
                        {it.label}
                        {it.reverse && <span className="vv-muted"> (reverse-coded)</span>}{" "}
                        <span className="vv-stats__statement">{it.text}</span>
                      </th>
                      <td className="vv-stats__num">{it.n}</td>
                      <td className="vv-stats__num">{it.notApplicable}</td>
                      <td className="vv-stats__num">{fixed2(it.mean)}</td>
                      <td className="vv-stats__num">{fixed2(it.sdPopulation)}</td>
                      <td className="vv-stats__num">{fixed2(it.median)}</td>
                      <td className="vv-stats__num">
                        {it.q1 === null || it.q3 === null ? NONE : `${fixed2(it.q1)}–${fixed2(it.q3)}`}
                      </td>
                    </tr>
                  ))}
              </tbody>
            </table>
          </div>
          <p>
            <a href={csvHref("survey-items")} download>
              Download CSV<span className="vv-visually-hidden"> of the survey statements</span>
            </a>
          </p>
          <h3>Open answers, {group.label}</h3>
          {group.openAnswers.every((o) => o.texts.length === 0) ? (
            <p className="vv-muted">No open answers.</p>
          ) : (
            group.openAnswers.map((o) => {
              const item = group.items.find((it) => it.itemId === o.itemId);
              return (
                <div key={o.itemId} className="vv-stats__open" data-item={o.itemId}>
                  <h4>
                    {item ? `${item.label} ${item.text}` : o.itemId}{" "}
                    <span className="vv-muted">({count(o.texts.length, "answer")})</span>
                  </h4>
                  <ul>
                    {o.texts.map((t, i) => (
                      <li key={i}>{t}</li>
                    ))}
                  </ul>
                </div>
              );
            })
          )}
        </>
      )}
    </section>
  );
}
