import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import type { ParameterTask, Question } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { parseQuizYaml } from "../load-yaml.ts";
import { everyQuizImage, findQuestionImage, imageHash, questionImages } from "./image-spec.ts";

const file = fileURLToPath(new URL("../../../../../quizzes/volumevisual-paper.yaml", import.meta.url));
const quiz = parseQuizYaml(readFileSync(file, "utf8"), file);
const byId = (id: string) => quiz.questions.find((q) => q.id === id) as Question;

describe("questionImages", () => {
  it("shows a parameter task's reference in the mode it asks for, and none where it says none", () => {
    const q18 = byId("q18") as ParameterTask;
    expect(questionImages(q18)).toEqual([{ name: "reference", mode: "ir", params: q18.reference }]);
    expect(questionImages(byId("q8"))).toEqual([]); // referenceImage: none
    expect(questionImages(byId("q2"))).toEqual([]);
  });

  it("lists figures by id with their own mode and parameters", () => {
    const images = questionImages(byId("q21"));
    expect(images.map((i) => [i.name, i.mode])).toEqual([
      ["figure:first", "ir"],
      ["figure:second", "dvr"],
    ]);
    expect(findQuestionImage(byId("q21"), "figure:second")?.mode).toBe("dvr");
    expect(findQuestionImage(byId("q21"), "figure:third")).toBeUndefined();
    expect(findQuestionImage(byId("q21"), "reference")).toBeUndefined();
  });

  it("addresses an image by everything that decides its pixels", () => {
    const [first, second] = questionImages(byId("q21"));
    // The same parameters in two modes are two images; so are two sizes; the same request is the same hash.
    expect(imageHash(first!, 128)).not.toBe(imageHash(second!, 128));
    expect(imageHash(first!, 128)).not.toBe(imageHash(first!, 256));
    expect(imageHash(first!, 128)).toBe(imageHash({ ...first!, params: structuredClone(first!.params) }, 128));
    const brighter = { ...first!, params: { ...first!.params, background: "#000000" } };
    expect(imageHash(brighter, 128)).not.toBe(imageHash(first!, 128));
  });
});

describe("everyQuizImage", () => {
  it("has each variant's reference and the figures once, so every attempt's images are rendered ahead", () => {
    const q18 = byId("q18") as ParameterTask;
    const darker = { ...q18.reference, background: "#101010" };
    const withVariants: ParameterTask = {
      ...q18,
      figures: [{ id: "hint", mode: "dvr", params: q18.reference, caption: "A hint" }],
      variants: [
        { id: "a", label: "As written", reference: q18.reference },
        { id: "b", label: "Darker", reference: darker },
      ],
    };
    const images = everyQuizImage({ ...quiz, questions: [byId("q21"), withVariants] });
    expect(images.map((i) => [i.questionId, i.spec.name, i.spec.params.background])).toEqual([
      ["q21", "figure:first", byId("q21").figures[0]!.params.background],
      ["q21", "figure:second", byId("q21").figures[1]!.params.background],
      ["q18", "reference", q18.reference.background],
      ["q18", "figure:hint", q18.reference.background],
      ["q18", "reference", "#101010"],
    ]);
    // The whole paper quiz: its twelve images (routes/quiz-images.int.test.ts lists them).
    expect(everyQuizImage(quiz)).toHaveLength(12);
  });
});
