import { describe, expect, it } from "vitest";
import { safeReturnPath, signInPath } from "./return-path.ts";

describe("safeReturnPath", () => {
  it("keeps paths of the app, with their query and hash", () => {
    expect(safeReturnPath("/")).toBe("/");
    expect(safeReturnPath("/quiz/7f4c2d2e-9b1a-4c1e-8f00-1d2e3f4a5b6c")).toBe(
      "/quiz/7f4c2d2e-9b1a-4c1e-8f00-1d2e3f4a5b6c",
    );
    expect(safeReturnPath("/study/fuel?tf=a#b")).toBe("/study/fuel?tf=a#b");
    expect(safeReturnPath("/authoring")).toBe("/authoring");
  });

  it("refuses anything that could leave the origin", () => {
    for (const evil of [
      "//evil.example",
      "//evil.example/quiz",
      "https://evil.example",
      "http:evil.example",
      "/\\evil",
      "\\\\evil",
      "/\\/evil.example",
      "javascript:alert(1)",
      "/\t/evil.example",
      "/\n/evil.example",
      " //evil.example",
      "evil.example",
      "",
    ])
      expect(safeReturnPath(evil), evil).toBeNull();
    expect(safeReturnPath(null)).toBeNull();
    expect(safeReturnPath(undefined)).toBeNull();
  });

  it("refuses server paths and the sign-in page itself", () => {
    expect(safeReturnPath("/api/session")).toBeNull();
    expect(safeReturnPath("/lti/launch")).toBeNull();
    expect(safeReturnPath("/datasets/fuel/volume.raw")).toBeNull();
    expect(safeReturnPath("/sign-in")).toBeNull();
    expect(safeReturnPath("/sign-in?next=/x")).toBeNull();
    // A path that only starts like a server path is an app path (the not-found page shows it).
    expect(safeReturnPath("/apiary")).toBe("/apiary");
  });
});

describe("signInPath", () => {
  it("carries a safe path back, and drops an unsafe one or home", () => {
    expect(signInPath("/quiz/abc?x=1")).toBe("/sign-in?next=%2Fquiz%2Fabc%3Fx%3D1");
    expect(signInPath("//evil.example")).toBe("/sign-in");
    expect(signInPath("/")).toBe("/sign-in");
    expect(signInPath(null)).toBe("/sign-in");
  });
});
