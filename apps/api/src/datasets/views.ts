// The JSON the data set routes answer with: manifest entries as they are, plus for each variable the URLs of its
// files and the state of its build (with the representative isosurfaces once built). Typed by the shared schemas
// (quiz-schema api/datasets.ts) that the routes serialize through and the web app parses with.
import {
  datasetDefaults,
  type DatasetBuild,
  type DatasetEntry,
  type DatasetVariable,
  type DatasetVariableView,
  type DatasetView,
} from "@volumevisual/quiz-schema";
import type { BuildRecord } from "@volumevisual/datasets";
import type { JobStatus } from "./builder.ts";

export const datasetUrl = (id: string) => `/api/datasets/${encodeURIComponent(id)}`;
export const variableUrl = (id: string, variable: string) =>
  `${datasetUrl(id)}/variables/${encodeURIComponent(variable)}`;

/** The name a client should give the volume's bytes (importVolume detects the format from it and the magic). */
export function volumeFileName(entry: DatasetEntry, variable: DatasetVariable): string {
  const ext = /\.(nii\.gz|vti|nrrd)$/.exec(variable.file)?.[1] ?? "nrrd";
  return `${entry.id}${entry.variables.length > 1 ? `-${variable.id}` : ""}.${ext}`;
}

export function buildView(
  record: BuildRecord | null,
  job: JobStatus | undefined,
  id: string,
  variable: string,
): DatasetBuild {
  if (record) {
    return {
      state: "built" as const,
      builtAt: record.builtAt,
      isovalues: record.similarity.isovalues,
      representatives: record.representatives.map((r, index) => ({
        isovalue: r.isovalue,
        rank: r.rank,
        vertices: r.vertices,
        triangles: r.triangles,
        bytes: record.files[r.file]?.bytes ?? 0,
        meshBytes: r.meshBytes,
        url: `${variableUrl(id, variable)}/meshes/${index}`,
        ...(r.coarse
          ? {
              coarse: {
                vertices: r.coarse.vertices,
                triangles: r.coarse.triangles,
                bytes: record.files[r.coarse.file]?.bytes ?? 0,
                meshBytes: r.coarse.meshBytes,
                error: r.coarse.error,
                url: `${variableUrl(id, variable)}/meshes/${index}/coarse`,
              },
            }
          : {}),
      })),
    };
  }
  if (!job) return { state: "not built" as const };
  return {
    state: job.state === "built" ? ("building" as const) : job.state,
    ...(job.stage !== undefined ? { stage: job.stage } : {}),
    ...(job.fraction !== undefined ? { fraction: job.fraction } : {}),
    ...(job.error !== undefined ? { error: job.error } : {}),
  };
}

export function variableView(
  entry: DatasetEntry,
  v: DatasetVariable,
  record: BuildRecord | null,
  job: JobStatus | undefined,
): DatasetVariableView {
  const base = variableUrl(entry.id, v.id);
  return {
    id: v.id,
    name: v.name,
    unit: v.unit,
    type: v.type,
    range: v.range,
    fileBytes: v.fileBytes,
    fileName: volumeFileName(entry, v),
    defaults: datasetDefaults(entry, v.id),
    urls: {
      volume: `${base}/volume`,
      renderParams: `${base}/render-params`,
      stats: `${base}/stats.json`,
      similarity: `${base}/similarity.json`,
      similarityImage: `${base}/similarity.png`,
    },
    build: buildView(record, job, entry.id, v.id),
  };
}

export function datasetView(entry: DatasetEntry, variables: DatasetVariableView[]): DatasetView {
  const { variables: _shipped, ...rest } = entry;
  return { ...rest, url: datasetUrl(entry.id), variables };
}
