// The data set manifest (ARCHITECTURE.md, "Volume data and the data set catalogue"): what the catalogue ships, where
// each volume came from, and the defaults a data set opens with. One entry per file in datasets/catalogue/<id>.json;
// the API serves them validated by these schemas. Defaults are RenderParams fields, so `datasetRenderParams` turns an
// entry into a complete, valid RenderParams without conversion.
import { z } from "zod";
import {
  LightingSchema,
  RENDER_PARAMS_VERSION,
  TransferFunctionSchema,
  ViewSchema,
  type RenderParams,
} from "./render-params.ts";
import { HexColorSchema } from "./color.ts";

export const DATASET_MANIFEST_VERSION = 1;

/** Lower-case words joined by hyphens: "bonsai", "combustion-oh", "mri-head". */
export const DatasetIdSchema = z
  .string()
  .regex(/^[a-z0-9]+(-[a-z0-9]+)*$/, 'must be lower-case words joined by "-", like "mri-head"')
  .max(60);

export const VoxelTypeSchema = z.enum(["uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64"]);

const positive3 = z.tuple([z.number().positive(), z.number().positive(), z.number().positive()]);
const count3 = z.tuple([z.number().int().min(1), z.number().int().min(1), z.number().int().min(1)]);

/** What a data set opens with: every RenderParams field a data set decides, in RenderParams' own units. */
export const DatasetDefaultsSchema = z.object({
  transferFunction: TransferFunctionSchema,
  view: ViewSchema,
  /** Samples per reference step (RenderParams.samplingRate). */
  samplingRate: z.number().min(0.1).max(16),
  lighting: LightingSchema,
  /** In data units. */
  isovalue: z.number(),
  background: HexColorSchema.default("#ffffff"),
  /**
   * Jitter each ray's first sample in the interactive views and the defaults gallery: it turns the wood-grain rings
   * that sharp surfaces show at a sampling rate of 1 into fine noise. Not a render parameter: grading and quiz
   * reference images never jitter. Absent is off.
   */
  jitter: z.boolean().optional(),
});

/** One scalar field of a data set. Single-variable data sets have exactly one, whose id is "value". */
export const DatasetVariableSchema = z.object({
  id: DatasetIdSchema,
  /** "Salinity (SALT)". */
  name: z.string().min(1).max(100),
  /** Unit of the values, when they have one ("Hounsfield units", "psu"); empty for unitless or rescaled data. */
  unit: z.string().max(60).default(""),
  /** The shipped file, relative to datasets/volumes/. */
  file: z.string().regex(/^[a-z0-9][a-z0-9._/-]*$/, "must be a relative path of lower-case names"),
  /** sha256 of the shipped file's bytes (hex). */
  fileSha256: z.string().regex(/^[0-9a-f]{64}$/),
  fileBytes: z.number().int().positive(),
  type: VoxelTypeSchema,
  /** Smallest and largest finite value, in data units. */
  range: z.tuple([z.number(), z.number()]),
  /** Overrides of the data set's defaults for this variable (its own transfer function and isovalue, typically). */
  defaults: DatasetDefaultsSchema.partial().optional(),
});

/** Where a volume comes from and under what terms: shown in the product and in datasets/README.md. */
export const DatasetCreditSchema = z.object({
  /** Who made or acquired the data, as the source asks to be acknowledged. */
  acknowledgement: z.string().min(1).max(500),
  /** The license or terms as the source states them. */
  license: z.string().min(1).max(300),
  /** Where our copy came from: repository or site, with the commit or version. */
  source: z.string().min(1).max(500),
  /** Links for the reader. */
  url: z.url().optional(),
});

/**
 * How the data set relates to the VolumeVisual paper's Table 1. "same": the paper's own file or bit-exact;
 * "close-copy": the same data, regenerated or a lossy copy; "different-scan": another scan of the same subject;
 * "stand-in": different data of the same kind, used where the paper's is not available.
 */
export const PaperRelationSchema = z.object({
  kind: z.enum(["same", "close-copy", "different-scan", "stand-in"]),
  /** The paper's data set name(s) as Table 1 spells them. */
  for: z.array(z.string().min(1)).min(1),
  /** Said to users wherever the data set is shown: what differs from the paper's data. */
  note: z.string().min(1).max(500),
});

/** An entry's fields without the checks across them (what api/datasets.ts builds the API's views from). */
export const DatasetEntryFieldsSchema = z.object({
  id: DatasetIdSchema,
  title: z.string().min(1).max(80),
  domain: z.enum(["medical", "scientific"]),
  /** The paper splits its data sets into a study set and a quiz set of data students have not explored. */
  set: z.enum(["study", "quiz"]),
  /** Samples along x, y, z (all variables share the grid). */
  dims: count3,
  /** Distance between samples along x, y, z, in `spacingUnit`. */
  spacing: positive3,
  spacingUnit: z.enum(["mm", "voxel", "unit"]),
  /** Our own words, for students. */
  description: z.string().min(1).max(1500),
  variables: z.array(DatasetVariableSchema).min(1),
  defaultVariable: DatasetIdSchema,
  credit: DatasetCreditSchema,
  /** Null for data sets that are not in the paper. */
  paper: PaperRelationSchema.nullable(),
  /** Notes a teacher should know (lossy copy, rescaled values). */
  notes: z.array(z.string().min(1).max(400)).default([]),
  defaults: DatasetDefaultsSchema,
});

export const DatasetEntrySchema = DatasetEntryFieldsSchema.superRefine((entry, ctx) => {
  const ids = entry.variables.map((v) => v.id);
  if (new Set(ids).size !== ids.length)
    ctx.addIssue({ code: "custom", path: ["variables"], message: "variable ids must be unique" });
  if (!ids.includes(entry.defaultVariable))
    ctx.addIssue({ code: "custom", path: ["defaultVariable"], message: `must be one of ${ids.join(", ")}` });
  for (const [i, v] of entry.variables.entries()) {
    if (!(v.range[1] >= v.range[0]))
      ctx.addIssue({ code: "custom", path: ["variables", i, "range"], message: "min must not exceed max" });
  }
});

export const DatasetManifestSchema = z
  .object({
    version: z.literal(DATASET_MANIFEST_VERSION),
    datasets: z.array(DatasetEntrySchema),
  })
  .superRefine((m, ctx) => {
    const seen = new Set<string>();
    m.datasets.forEach((d, i) => {
      if (seen.has(d.id))
        ctx.addIssue({ code: "custom", path: ["datasets", i, "id"], message: `duplicate id "${d.id}"` });
      seen.add(d.id);
    });
  });

export type DatasetDefaults = z.output<typeof DatasetDefaultsSchema>;
export type DatasetVariable = z.output<typeof DatasetVariableSchema>;
export type DatasetCredit = z.output<typeof DatasetCreditSchema>;
export type PaperRelation = z.output<typeof PaperRelationSchema>;
export type DatasetEntry = z.output<typeof DatasetEntrySchema>;
export type DatasetEntryInput = z.input<typeof DatasetEntrySchema>;
export type DatasetManifest = z.output<typeof DatasetManifestSchema>;

/** The variable (the default one unless named); undefined for an unknown id. */
export function datasetVariable(entry: DatasetEntry, variable?: string): DatasetVariable | undefined {
  return entry.variables.find((v) => v.id === (variable ?? entry.defaultVariable));
}

/** A data set's defaults for one variable: the data set's, overridden by the variable's own. */
export function datasetDefaults(entry: DatasetEntry, variable?: string): DatasetDefaults {
  const own = datasetVariable(entry, variable)?.defaults ?? {};
  const defined = Object.fromEntries(
    Object.entries(own).filter(([, v]) => v !== undefined),
  ) as Partial<DatasetDefaults>;
  return { ...entry.defaults, ...defined };
}

/** Complete RenderParams for a data set and variable, straight from the manifest's defaults. */
export function datasetRenderParams(entry: DatasetEntry, variable?: string): RenderParams {
  const v = datasetVariable(entry, variable);
  if (!v) throw new RangeError(`data set "${entry.id}" has no variable "${variable ?? entry.defaultVariable}"`);
  const d = datasetDefaults(entry, v.id);
  return renderParamsFromDefaults(entry.variables.length > 1 ? { id: entry.id, variable: v.id } : { id: entry.id }, d);
}

/** Complete RenderParams for `dataset` from its defaults: nothing cut away, no axes. */
export function renderParamsFromDefaults(
  dataset: RenderParams["dataset"],
  d: Pick<RenderParams, "transferFunction" | "samplingRate" | "lighting" | "view" | "isovalue" | "background">,
): RenderParams {
  return {
    schemaVersion: RENDER_PARAMS_VERSION,
    dataset,
    transferFunction: d.transferFunction,
    samplingRate: d.samplingRate,
    lighting: d.lighting,
    cutting: { x: [0, 1], y: [0, 1], z: [0, 1] },
    view: d.view,
    isovalue: d.isovalue,
    axes: false,
    background: d.background,
  };
}
