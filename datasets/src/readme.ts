// datasets/README.md, written from the catalogue so credits never drift from what ships:
// `npm run datasets -- readme` rewrites it, and a test fails when it is out of date.
import type { DatasetEntry } from "@volumevisual/quiz-schema";
import type { Catalogue } from "./catalogue.ts";
import { PAPER_TABLE_1 } from "./paper-table.ts";

const RELATION: Record<string, string> = {
  same: "the paper's data",
  "close-copy": "a close copy of the paper's data",
  "different-scan": "a different scan of the paper's subject",
  "stand-in": "a stand-in for",
};

function relation(d: DatasetEntry): string {
  if (!d.paper) return "";
  return d.paper.kind === "stand-in"
    ? `stand-in for ${d.paper.for.join(", ")}`
    : `${d.paper.kind} (${d.paper.for.join(", ")})`;
}

function section(d: DatasetEntry): string {
  const spacing = d.spacing.every((s) => s === 1) ? "isotropic" : `spacing ${d.spacing.join(" x ")} ${d.spacingUnit}`;
  const lines = [
    `### \`${d.id}\`: ${d.title}`,
    "",
    d.description,
    "",
    `- Grid: ${d.dims.join(" x ")} samples, ${spacing}; ${d.domain}.`,
    `- Variables: ${d.variables.map((v) => `\`${v.id}\` ${v.name} (${v.type}, ${Number(v.range[0].toPrecision(6))} to ${Number(v.range[1].toPrecision(6))}${v.unit ? ` ${v.unit}` : ""}; \`volumes/${v.file}\`)`).join("; ")}.`,
  ];
  if (d.paper)
    lines.push(
      `- Paper: ${RELATION[d.paper.kind]}${d.paper.kind === "stand-in" ? ` ${d.paper.for.join(", ")}` : ""}. ${d.paper.note}`,
    );
  for (const note of d.notes) lines.push(`- Note: ${note}`);
  lines.push(
    `- Credit: ${d.credit.acknowledgement}`,
    `- License: ${d.credit.license}`,
    `- Source: ${d.credit.source}${d.credit.url ? ` (<${d.credit.url}>)` : ""}`,
  );
  return lines.join("\n");
}

export function renderReadme(catalogue: Catalogue): string {
  const ds = catalogue.manifest.datasets;
  const covered = new Set(ds.flatMap((d) => d.paper?.for ?? []));
  const missing = PAPER_TABLE_1.filter((n) => !covered.has(n));
  const table = [
    "| id | title | set | domain | grid | type | relation to the paper |",
    "|---|---|---|---|---|---|---|",
    ...ds.map(
      (d) =>
        `| \`${d.id}\` | ${d.title} | ${d.set} | ${d.domain} | ${d.dims.join("x")} | ${[...new Set(d.variables.map((v) => v.type))].join(", ")} | ${relation(d)} |`,
    ),
  ];
  return `# Data sets

The volumes VolumeVisual ships, their credits and licenses, and how the catalogue works. This file is generated
from \`catalogue/*.json\` by \`npm run datasets -- readme\`; edit the entries, not this file.

## How the catalogue works

- \`catalogue/<id>.json\` is one data set: title, our description for students, credit and license, how it relates
  to the VolumeVisual paper's Table 1, the variables and their files, and the defaults it opens with (transfer
  function, view, sampling rate, lighting, isovalue) in \`RenderParams\` units. The schema is \`DatasetEntrySchema\`
  in \`packages/quiz-schema/src/dataset-manifest.ts\`. Edit an entry to change its defaults and check the result with
  \`npm run datasets -- preview ID\` (a PNG of the default DVR and isosurface); \`npm run datasets -- list\` shows the ids.
  \`npm run datasets -- gallery [ID...]\` redraws \`docs/defaults-gallery.md\`, the previews of the whole study set, so
  the change shows in its images' diff. Where jittered rays look better (sharp surfaces that ring at sampling rate 1),
  the defaults say \`"jitter": true\`: the study component's views jitter them; grading never does.
- \`volumes/<id>/<variable>.<ext>\` is the shipped volume: the source's own compressed file where it has one (VTK XML
  \`.vti\` with zlib, NIfTI \`.nii.gz\`), otherwise gzip-encoded NRRD. Nothing ships uncompressed.
- \`npm run datasets -- build [ID...]\` derives what the product serves, into \`DATA_DIR/datasets\` (\`.data/datasets\` by
  default): value histogram and gradient statistics, the isosurface similarity map (JSON and PNG) and one mesh per
  representative isovalue. These are build outputs, never committed; the API builds them in the background at start
  and on first request.
- \`npm run datasets -- import FILE --id ID\` adds a volume in any supported format (raw, NRRD, NIfTI, VTI,
  MetaImage, legacy VTK) to the catalogue.

**Domain**: *medical* for scans of living things (CT, MRI of people, animals and plants, the way the paper's Table 1
files its Bonsai and Lobster scans under medical), *scientific* for simulated or synthetic data and for industrial
scans of machines and objects (engine, car part, teapot). **Set**: as in the paper, the *study* set is for
exploring, the *quiz* set holds data students first meet in a quiz. **Relation to the paper**: *same* (the paper's
file, or bit-exact), *close copy* (the same data regenerated, or a lossy copy), *different scan* (another scan of the
same kind of subject), *stand-in* (different data of the same kind, used where the paper's is not available; it is
never given the paper's name).

## Catalogue

${table.join("\n")}

Not available in any form, so not in the catalogue: ${missing.join(", ")}.

## Study set

${ds
  .filter((d) => d.set === "study")
  .map(section)
  .join("\n\n")}

## Quiz set

${ds
  .filter((d) => d.set === "quiz")
  .map(section)
  .join("\n\n")}
`;
}
