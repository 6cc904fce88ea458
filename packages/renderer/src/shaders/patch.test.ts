import { describe, expect, it } from "vitest";
import { patchShaderSources } from "./patch.ts";
import { SHIPPED_SHADERS, dvrProgram } from "./programs.ts";

describe("patched shader sources (the image tests' negative controls)", () => {
  const variant = { lighting: false, jitter: false, skipEmpty: false };

  it("changes only the patched text, in a copy", () => {
    const patched = patchShaderSources(SHIPPED_SHADERS, [
      { file: "dvr.frag", find: "float jitter = 0.5;", replace: "float jitter = 0.0;" },
      { file: "transfer", find: "uniform sampler2D uTransfer;", replace: "uniform sampler2D uTransfer; // patched" },
    ]);
    const code = dvrProgram(variant, patched).fragment.code;
    expect(code).toContain("float jitter = 0.0;");
    expect(code).not.toContain("float jitter = 0.5;");
    expect(code).toContain("// patched");
    expect(dvrProgram(variant).fragment.code).toContain("float jitter = 0.5;");
    expect(SHIPPED_SHADERS.shaders["dvr.frag"]).toContain("float jitter = 0.5;");
  });

  it("refuses a patch that would not inject exactly one change", () => {
    const patch = (file: string, find: string) => () =>
      patchShaderSources(SHIPPED_SHADERS, [{ file, find, replace: "" }]);
    expect(patch("dvr.frag", "no such line")).toThrow(/occurs nowhere in dvr.frag/);
    expect(patch("dvr.frag", "#include")).toThrow(/occurs more than once in dvr.frag/);
    expect(patch("nothing.frag", "x")).toThrow(/no shader or chunk "nothing.frag"/);
  });
});
