import { describe, expect, it } from "vitest";
import { matchPath, matchRoute, studyPath } from "./routes.ts";

describe("matchRoute", () => {
  it("names every page of the URL contract", () => {
    expect(matchRoute("/")).toEqual({ name: "home", params: {} });
    expect(matchRoute("/study")).toEqual({ name: "study", params: {} });
    expect(matchRoute("/study/fuel")).toEqual({ name: "study", params: { datasetId: "fuel" } });
    expect(matchRoute("/study/fuel/")).toEqual({ name: "study", params: { datasetId: "fuel" } });
    expect(matchRoute("/about")).toEqual({ name: "about", params: {} });
    expect(matchRoute("/sign-in")).toEqual({ name: "sign-in", params: {} });
    const id = "7f4c2d2e-9b1a-4c1e-8f00-1d2e3f4a5b6c";
    expect(matchRoute(`/quiz/${id}`)).toEqual({ name: "quiz", params: { placementId: id } });
    expect(matchRoute(`/placements/${id}/settings`)).toEqual({
      name: "placement-settings",
      params: { placementId: id },
    });
  });

  it("sends anything else to not-found", () => {
    expect(matchRoute("/study/fuel/extra").name).toBe("not-found");
    expect(matchRoute("/nowhere").name).toBe("not-found");
    expect(matchRoute("/placements/x").name).toBe("not-found");
  });

  it("decodes segments and refuses broken escapes", () => {
    expect(matchPath("/study/:datasetId", "/study/a%20b")).toEqual({ datasetId: "a b" });
    expect(matchPath("/study/:datasetId", "/study/%E0%A4%A")).toBeNull();
  });
});

describe("studyPath", () => {
  it("builds the study addresses others link to", () => {
    expect(studyPath()).toBe("/study");
    expect(studyPath("climate")).toBe("/study/climate");
    expect(studyPath("climate", "?v=1&var=salt")).toBe("/study/climate?v=1&var=salt");
    expect(studyPath("local:0a1b2c")).toBe("/study/local:0a1b2c");
    expect(matchPath("/study/:datasetId", "/study/local:0a1b2c")).toEqual({ datasetId: "local:0a1b2c" });
  });
});
