// Choosing from the data set catalogue (GET /api/datasets, parsed with the shared DatasetCatalogueSchema): a data
// set's variable, the study set as the menu groups it, and where /study without an id goes.
import type { DatasetVariableView, DatasetView } from "@volumevisual/quiz-schema";

/** The variable (the default one unless named); undefined for an unknown id. */
export function variableOf(dataset: DatasetView, variable?: string | null): DatasetVariableView | undefined {
  return dataset.variables.find((v) => v.id === (variable ?? dataset.defaultVariable));
}

/** The data sets the study component offers: the study set, medical first, each group by title. */
export function studyDatasets(datasets: readonly DatasetView[]) {
  const study = datasets
    .filter((d) => d.set === "study" && !d.courseVolume)
    .sort((a, b) => a.title.localeCompare(b.title));
  return {
    medical: study.filter((d) => d.domain === "medical"),
    scientific: study.filter((d) => d.domain === "scientific"),
  };
}

/** The volumes an instructor shared to the session's course, as the listing orders them (newest first). */
export const courseDatasets = (datasets: readonly DatasetView[]) => datasets.filter((d) => d.courseVolume);

/** The first study data set (where /study without an id goes): the menu's first entry. */
export function firstStudyDataset(datasets: readonly DatasetView[]): DatasetView | undefined {
  const { medical, scientific } = studyDatasets(datasets);
  return medical[0] ?? scientific[0] ?? datasets[0];
}
