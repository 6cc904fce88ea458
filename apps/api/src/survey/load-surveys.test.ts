// The shipped survey loads as the paper prints it (Appendix A.1), and a broken survey file is reported with its
// file, line and path, as quiz files are.
import { mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { QuizFileError } from "../quiz/load-yaml.ts";
import { defaultSurveyDir, loadSurveyDirectory, parseSurveyYaml } from "./load-surveys.ts";

// As printed in the paper's Appendix A.1 (the paper itself is not part of the repository).
const PRINTED: Record<string, string> = {
  S1:
    "The two side-by-side panels of direct volume rendering and isosurface rendering help me better understand the " +
    "pros and cons of these two different volume visualization techniques.",
  S7: 'The "about" page of VolumeVisual provides enough background knowledge about VolumeVisual.',
  S9:
    "For each data set, the default settings (transfer function, lighting and viewing parameters, etc.) for all " +
    "the parameters are ideal.",
  S18: "The isovalues provided for all the data sets are sufficient and representative.",
  S21:
    "What one change to the items above, or other parts of VolumeVisual, would improve your learning of volume " +
    "visualization?",
};

describe("the shipped paper survey", () => {
  const { surveys, errors } = loadSurveyDirectory(defaultSurveyDir);
  const paper = surveys.find((s) => s.survey.id === "volumevisual-paper")!.survey;

  it("loads without errors", () => {
    expect(errors).toEqual([]);
    expect(paper.title).toBe("VolumeVisual survey");
  });

  it("has S1-S21 in the paper's categories, S21 open, the rest rated and none reverse-coded", () => {
    const paperItems = paper.items.filter((i) => i.id !== "visualization-course");
    expect(paperItems.map((i) => i.label)).toEqual(Array.from({ length: 21 }, (_, i) => `S${i + 1}`));
    const inCategory = (c: string) => paperItems.filter((i) => i.category === c).map((i) => i.label);
    expect(inCategory("user-interface")).toHaveLength(14);
    expect(inCategory("data-sets")).toEqual(["S15", "S16", "S17", "S18"]);
    expect(inCategory("general")).toEqual(["S19", "S20", "S21"]);
    expect(paperItems.filter((i) => i.kind === "likert")).toHaveLength(20);
    expect(paperItems.find((i) => i.label === "S21")?.kind).toBe("text");
    expect(paperItems.some((i) => i.kind === "likert" && i.reverse)).toBe(false);
  });

  it("words the items as Appendix A.1 prints them", () => {
    for (const [label, text] of Object.entries(PRINTED))
      expect(paper.items.find((i) => i.label === label)?.text, label).toBe(text);
  });

  it("asks the background question the paper split its groups by, in a category that is not rated", () => {
    const bg = paper.items.find((i) => i.id === "visualization-course");
    expect(bg).toMatchObject({ kind: "choice", text: "Have you taken a course on visualization?" });
    expect(bg?.kind === "choice" && bg.options.map((o) => o.id)).toEqual(["yes", "no"]);
    expect(paper.categories.find((c) => c.id === bg?.category)?.rated).toBe(false);
  });
});

describe("a broken survey file", () => {
  it("is reported with file, line, column and path, and left out of the directory", () => {
    const text = [
      "schemaVersion: 1",
      "id: broken",
      "title: Broken",
      "categories:",
      "  - { id: c, label: C }",
      "items:",
      "  - { id: s1, label: S1, kind: likert, category: nowhere, text: Hi }",
      "",
    ].join("\n");
    expect(() => parseSurveyYaml(text, "surveys/broken.yaml")).toThrow(QuizFileError);
    expect(() => parseSurveyYaml(text, "surveys/broken.yaml")).toThrow(
      'surveys/broken.yaml:7:50: items[0].category: no category "nowhere"',
    );
    const dir = mkdtempSync(join(tmpdir(), "vv-surveys-"));
    writeFileSync(join(dir, "broken.yaml"), text);
    writeFileSync(
      join(dir, "typo.yaml"),
      text.replace("nowhere", "c").replace("title: Broken", "title: T\ndescripton: D"),
    );
    const { surveys, errors } = loadSurveyDirectory(dir);
    expect(surveys).toEqual([]);
    expect(errors.map((e) => e.issues.map((i) => `${i.line}: ${i.path}: ${i.message}`))).toEqual([
      ['7: items[0].category: no category "nowhere"'],
      ['4: descripton: unknown key "descripton"'],
    ]);
  });
});
