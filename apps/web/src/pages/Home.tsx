// The landing page: what VolumeVisual is and the way into the study component (every study data set, by domain),
// and first, by role, the way to what each person came for: a student's quizzes and where they stand on each, a
// TA's grading dashboards, an instructor's placements, authoring and placing a quiz; for nobody, how to sign in.
import { DatasetCatalogueSchema, type DatasetView, type SessionInfo } from "@volumevisual/quiz-schema";
import { useEffect, useState } from "react";
import { Link } from "../router/router.tsx";
import { studyPath } from "../router/routes.ts";
import { useSession } from "../lib/session/session.ts";
import { SignInInvitation } from "./home/SignInInvitation.tsx";
import { StaffPlacements } from "./home/StaffPlacements.tsx";
import { StudentQuizzes } from "./home/StudentQuizzes.tsx";
import { usePlacements } from "./home/use-placements.ts";
import "./home/home.css";
import { studyDatasets } from "../study/data/catalogue.ts";
import "./pages.css";

function useStudyCatalogue() {
  const [datasets, setDatasets] = useState<DatasetView[] | null>(null);
  const [error, setError] = useState<string | null>(null);
  useEffect(() => {
    let live = true;
    fetch("/api/datasets", { credentials: "same-origin" })
      .then(async (res) => {
        if (!res.ok) throw new Error(`The server answered ${res.status}.`);
        return DatasetCatalogueSchema.parse(await res.json()).datasets;
      })
      .then(
        (d) => live && setDatasets(d),
        (err: unknown) => live && setError(err instanceof Error ? err.message : String(err)),
      );
    return () => {
      live = false;
    };
  }, []);
  return { datasets, error };
}

function DatasetCards({ title, datasets }: { title: string; datasets: DatasetView[] }) {
  if (datasets.length === 0) return null;
  return (
    <section className="vv-home__group" aria-labelledby={`group-${title}`}>
      <h3 id={`group-${title}`}>{title}</h3>
      <ul className="vv-cards">
        {datasets.map((d) => (
          <li key={d.id} className="vv-card">
            <Link href={studyPath(d.id)} className="vv-card__link">
              <span className="vv-card__title">{d.title}</span>
              <span className="vv-card__meta">
                {d.dims.join(" × ")}
                {d.variables.length > 1 ? ` · ${d.variables.length} variables` : ""}
              </span>
              <span className="vv-card__text">{d.description.split(". ")[0]}.</span>
            </Link>
          </li>
        ))}
      </ul>
    </section>
  );
}

function ForRole({ session }: { session: SessionInfo }) {
  const { state, reload } = usePlacements(session.course.id);
  return session.role === "student" ? (
    <StudentQuizzes session={session} state={state} />
  ) : (
    <StaffPlacements session={session} state={state} reload={reload} />
  );
}

export function Home() {
  const session = useSession();
  const who = session.status === "ready" ? session.session : null;
  const { datasets, error } = useStudyCatalogue();
  const groups = datasets ? studyDatasets(datasets) : null;

  return (
    <main id="main" className="vv-page vv-home">
      <section className="vv-hero">
        <h1>VolumeVisual</h1>
        <p className="vv-hero__lead">
          Learn volume visualization by doing it: see the same data with direct volume rendering and isosurface
          rendering side by side, change the transfer function, cut into the volume, light it, and watch both techniques
          respond at once.
        </p>
        <p className="vv-hero__actions">
          <Link className="vv-button vv-button--primary" href="/study">
            Start exploring
          </Link>
          <Link className="vv-button" href="/about">
            What you will learn
          </Link>
        </p>
      </section>

      {session.status === "loading" && (
        <p className="vv-home__section" role="status">
          Loading your course…
        </p>
      )}
      {/* Keyed by the session, so that signing in as someone else starts from that person's list. */}
      {who && <ForRole key={`${who.user.id}/${who.course.id}/${who.role}`} session={who} />}
      {session.status === "ready" && !who && <SignInInvitation devSignIn={session.devSignIn} />}

      <section className="vv-home__section vv-home__learn" aria-labelledby="learn">
        <h2 id="learn">Two techniques, one data set</h2>
        <div className="vv-columns">
          <div>
            <h3>Direct volume rendering</h3>
            <p>
              Rays sample the whole volume; a transfer function gives each value a color and an opacity, and the samples
              are blended front to back. Nothing is extracted: every value can contribute.
            </p>
          </div>
          <div>
            <h3>Isosurface rendering</h3>
            <p>
              Marching cubes turns the surface where the data equals one isovalue into triangles, which are lit and
              drawn. A handful of representative isovalues show the data's main structures.
            </p>
          </div>
          <div>
            <h3>Compared, and combined</h3>
            <p>
              Both panels share one view, one set of cutting planes and one light. The superimposed view puts the
              surface inside the volume, and the pipeline strips show which step each control changes.
            </p>
          </div>
        </div>
      </section>

      <section className="vv-home__section" aria-labelledby="datasets">
        <h2 id="datasets">Data sets to explore</h2>
        {error && <p className="vv-notice vv-notice--error">The data sets could not be listed: {error}</p>}
        {!groups && !error && <p role="status">Loading the data sets…</p>}
        {groups && (
          <>
            <DatasetCards title="Medical" datasets={groups.medical} />
            <DatasetCards title="Scientific" datasets={groups.scientific} />
          </>
        )}
      </section>
    </main>
  );
}
