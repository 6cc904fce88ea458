import { afterEach, describe, expect, it, vi } from "vitest";
import { exportUrl, importQuizFile } from "./exchange-api.ts";

const reply = (status: number, body: unknown) =>
  vi.fn(() =>
    Promise.resolve(new Response(JSON.stringify(body), { status, headers: { "content-type": "application/json" } })),
  );

afterEach(() => vi.unstubAllGlobals());

describe("importQuizFile", () => {
  it("gives the new quiz's id", async () => {
    vi.stubGlobal("fetch", reply(201, { id: "c-0123456789" }));
    expect(await importQuizFile("schemaVersion: 1", "a.yaml")).toEqual({ id: "c-0123456789" });
  });

  it("gives a refused file's problems with their lines, parsed with the shared schema", async () => {
    const issues = [{ line: 7, path: "questions[0].points", message: "Too small" }];
    vi.stubGlobal("fetch", reply(422, { error: { code: "import_invalid", message: "no", details: { issues } } }));
    expect(await importQuizFile("x", "a.yaml")).toEqual({ issues });
  });

  it("throws any other refusal, and a 422 whose details are not ImportIssues", async () => {
    vi.stubGlobal(
      "fetch",
      reply(413, { error: { code: "payload_too_large", message: "The request body is too large." } }),
    );
    await expect(importQuizFile("x", "a.yaml")).rejects.toThrow("The request body is too large.");
    vi.stubGlobal(
      "fetch",
      reply(422, { error: { code: "import_invalid", message: "odd", details: { issues: [{}] } } }),
    );
    await expect(importQuizFile("x", "a.yaml")).rejects.toThrow("odd");
  });
});

describe("exportUrl", () => {
  it("names the draft or a published version", () => {
    expect(exportUrl("c-1", "yaml")).toBe("/api/authoring/quizzes/c-1/export.yaml");
    expect(exportUrl("c-1", "moodle.xml", 3)).toBe("/api/authoring/quizzes/c-1/export.moodle.xml?version=3");
  });
});
