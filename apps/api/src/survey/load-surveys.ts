// Survey files (surveys/*.yaml) as authors write them, validated by SurveySchema with every problem reported as
// `file:line:column: path: message`, as quiz files are (quiz/load-yaml.ts). Surveys are not stored as such: the
// installed files are read once at start and kept in memory, and attaching one to a placement snapshots its parsed
// content into PlacementSurvey.content, so responses keep the items they answered if the file changes later.
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { SurveySchema, type Survey } from "@volumevisual/quiz-schema";
import type { Logger } from "../logger.ts";
import { formatIssue, parseYamlFile, QuizFileError, quizFileName } from "../quiz/load-yaml.ts";

/** Where the shipped surveys live: `surveys/` at the repository root. */
export const defaultSurveyDir = fileURLToPath(new URL("../../../../surveys/", import.meta.url));

/** Parses and validates one survey file; throws QuizFileError (the same file:line:column report) on any problem. */
export function parseSurveyYaml(text: string, file: string): Survey {
  return parseYamlFile(text, file, (raw) => SurveySchema.safeParse(raw));
}

export interface LoadedSurvey {
  survey: Survey;
  /** Relative to the repository, e.g. "surveys/volumevisual-paper.yaml". */
  file: string;
}

/** Every `*.yaml`/`*.yml`/`*.json` survey in a directory (not recursive); invalid files are reported, not thrown. */
export function loadSurveyDirectory(dir: string): { surveys: LoadedSurvey[]; errors: QuizFileError[] } {
  const surveys: LoadedSurvey[] = [];
  const errors: QuizFileError[] = [];
  let names: string[];
  try {
    names = readdirSync(dir).filter((n) => /\.(ya?ml|json)$/.test(n));
  } catch {
    return { surveys, errors };
  }
  const byId = new Map<string, string>();
  for (const name of names.sort()) {
    const path = join(dir, name);
    const file = quizFileName(path);
    try {
      const survey = parseSurveyYaml(readFileSync(path, "utf8"), file);
      const other = byId.get(survey.id);
      if (other) {
        const message = `"${survey.id}" is also the id of ${other}`;
        errors.push(new QuizFileError([{ file, line: 1, column: 1, path: "id", message }]));
        continue;
      }
      byId.set(survey.id, file);
      surveys.push({ survey, file });
    } catch (err) {
      errors.push(
        err instanceof QuizFileError
          ? err
          : new QuizFileError([{ file, line: 1, column: 1, path: "", message: String(err) }]),
      );
    }
  }
  return { surveys, errors };
}

let installed: LoadedSurvey[] | null = null;

/**
 * The installed surveys, read from `surveys/` on first use (at start, see loadInstalledSurveys); an invalid file is
 * left out, so staff cannot attach it, and logged with its file and line.
 */
export function installedSurveys(log?: Logger): LoadedSurvey[] {
  if (!installed) {
    const { surveys, errors } = loadSurveyDirectory(defaultSurveyDir);
    for (const err of errors)
      for (const issue of err.issues) log?.error({ surveyFile: issue.file }, formatIssue(issue));
    installed = surveys;
  }
  return installed;
}

/** Reads and validates the installed surveys at start, so a broken file is reported then rather than on first use. */
export function loadInstalledSurveys(log: Logger): void {
  const surveys = installedSurveys(log);
  for (const s of surveys) log.info({ survey: s.survey.id, file: s.file }, "survey loaded");
}
