// Where the API's data set catalogue is: DATASETS_ROOT (relative to the repository), else the catalogue that
// @volumevisual/datasets ships. The API gives this root to the datasets package and to the renderer's headless
// catalogue, which know no default of their own (ARCHITECTURE.md, "Who may import whom").
import { resolve } from "node:path";
import { datasetsRoot } from "@volumevisual/datasets";
import { repoRoot } from "../db/migrations.ts";

export function catalogueRoot(configured: string | undefined): string {
  return configured ? resolve(repoRoot, configured) : datasetsRoot;
}
