// The dependency direction of ARCHITECTURE.md is enforced by lint; these cases prove a forbidden import fails
// and an allowed one passes, using the repository's own eslint.config.js.
import { readFileSync } from "node:fs";
import { ESLint } from "eslint";
import tseslint from "typescript-eslint";
import { describe, expect, it } from "vitest";

// Type information is irrelevant to import rules and the probe files do not exist on disk, so lint them untyped.
const eslint = new ESLint({ overrideConfig: [{ files: ["**/*.{ts,tsx}"], ...tseslint.configs.disableTypeChecked }] });

async function importErrors(filePath: string, code: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath });
  return (result?.messages ?? [])
    .filter((m) => m.ruleId === "no-restricted-imports" || m.ruleId === "no-restricted-syntax")
    .map((m) => m.message);
}

describe("dependency direction", () => {
  it.each([
    [
      "packages/renderer/src/probe.ts",
      `import { useState } from "react";\nexport const x = useState;\n`,
      /React or zustand/,
    ],
    [
      "packages/renderer/src/probe.ts",
      `import { createStore } from "zustand/vanilla";\nexport const x = createStore;\n`,
      /React or zustand/,
    ],
    ["packages/quiz-schema/src/probe.ts", `import * as THREE from "three";\nexport const x = THREE;\n`, /zod alone/],
    ["packages/quiz-schema/src/probe.ts", `import { parse } from "yaml";\nexport const x = parse;\n`, /zod alone/],
    [
      "packages/volume/src/probe.ts",
      `import { createApp } from "@volumevisual/api/app";\nexport const x = createApp;\n`,
      /apps -> packages/,
    ],
    [
      "packages/renderer/src/probe.ts",
      `import { App } from "../../../apps/web/src/App.tsx";\nexport const x = App;\n`,
      /apps -> packages/,
    ],
    // volume, quiz-schema and the test LMS import no other workspace, by name or by path.
    [
      "packages/volume/src/probe.ts",
      `import { createViewer } from "@volumevisual/renderer";\nexport const x = createViewer;\n`,
      /volume imports no other workspace/,
    ],
    [
      "packages/volume/src/node/probe.ts",
      `import { loadCatalogueVolume } from "../../../renderer/src/headless/catalogue.ts";\nexport const x = loadCatalogueVolume;\n`,
      /volume imports no other workspace/,
    ],
    [
      "packages/volume/src/probe.ts",
      `import { RenderParamsSchema } from "@volumevisual/quiz-schema";\nexport const x = RenderParamsSchema;\n`,
      /volume imports no other workspace/,
    ],
    [
      "packages/quiz-schema/src/probe.ts",
      `import { createVolume } from "../../volume/src/volume.ts";\nexport const x = createVolume;\n`,
      /quiz-schema imports no other workspace/,
    ],
    [
      "packages/quiz-schema/src/probe.test.ts",
      `import { encodeNrrd } from "@volumevisual/volume";\nexport const x = encodeNrrd;\n`,
      /quiz-schema imports no other workspace/,
    ],
    [
      "packages/test-lms/src/probe.ts",
      `import { LtiClaimsSchema } from "@volumevisual/quiz-schema";\nexport const x = LtiClaimsSchema;\n`,
      /test-lms imports no other workspace/,
    ],
    [
      "packages/test-lms/src/probe.ts",
      `import { CLAIM } from "../../../apps/api/src/lti/claims.ts";\nexport const x = CLAIM;\n`,
      /apps -> packages/,
    ],
    // Packages take the data set catalogue's root from their caller.
    [
      "packages/renderer/src/probe.ts",
      `import { datasetsRoot } from "@volumevisual/datasets";\nexport const x = datasetsRoot;\n`,
      /catalogue's package/,
    ],
    [
      "packages/renderer/src/headless/probe.ts",
      `export const root = new URL("../../../../datasets/", import.meta.url);\n`,
      /by a path of their own/,
    ],
    [
      "packages/renderer/scripts/probe.ts",
      "export const file = (id: string) => `../../datasets/catalogue/${id}.json`;\n",
      /by a path of their own/,
    ],
    // The data set pipeline: packages by name, and from the renderer only its pure core.
    [
      "datasets/src/probe.ts",
      `import { createApp } from "@volumevisual/api/app";\nexport const x = createApp;\n`,
      /apps -> packages/,
    ],
    [
      "datasets/src/commands/probe.ts",
      `import { createRenderPool } from "@volumevisual/renderer/headless";\nexport const x = createRenderPool;\n`,
      /only @volumevisual\/renderer\/core/,
    ],
    [
      "datasets/src/probe.ts",
      `import { createViewer } from "@volumevisual/renderer";\nexport const x = createViewer;\n`,
      /only @volumevisual\/renderer\/core/,
    ],
    [
      "datasets/src/probe.ts",
      `import { histogram } from "../../packages/volume/src/index.ts";\nexport const x = histogram;\n`,
      /package name/,
    ],
    [
      "datasets/src/probe.ts",
      `import { test } from "../../e2e/fixtures.ts";\nexport const x = test;\n`,
      /browser tests/,
    ],
    // Nothing imports e2e; only tests import the test LMS.
    [
      "apps/api/src/lti/probe.int.test.ts",
      `import { startTestLms } from "../../../../e2e/test-lms/index.ts";\nexport const x = startTestLms;\n`,
      /browser tests/,
    ],
    [
      "apps/api/src/lti/probe.ts",
      `import { startTestLms } from "@volumevisual/test-lms";\nexport const x = startTestLms;\n`,
      /Only tests use the test LMS/,
    ],
    [
      "apps/web/src/probe.tsx",
      `import { ROLE } from "@volumevisual/test-lms";\nexport const x = ROLE;\n`,
      /Only tests use the test LMS/,
    ],
    [
      "packages/renderer/src/probe.ts",
      `import { startTestLms } from "@volumevisual/test-lms";\nexport const x = startTestLms;\n`,
      /Only tests use the test LMS/,
    ],
  ])("%s: forbids %j", async (filePath, code, message) => {
    const errors = await importErrors(filePath, code);
    expect(errors.length).toBeGreaterThan(0);
    expect(errors.join("\n")).toMatch(message);
  });

  it.each([
    [
      "packages/quiz-schema/src/probe.ts",
      `import { z } from "zod";\nimport { a } from "./other.ts";\nexport const x = [z, a];\n`,
    ],
    [
      "packages/renderer/src/probe.ts",
      `import * as THREE from "three";\nimport { z } from "@volumevisual/quiz-schema";\nexport const x = [THREE, z];\n`,
    ],
    [
      "apps/web/src/probe.tsx",
      `import { useState } from "react";\nimport { r } from "@volumevisual/renderer";\nexport const x = [useState, r];\n`,
    ],
    [
      "packages/volume/src/node/probe.ts",
      `import { gunzipSync } from "node:zlib";\nimport { v } from "../volume.ts";\nexport const x = [gunzipSync, v];\n`,
    ],
    [
      "datasets/src/commands/probe.ts",
      `import { z } from "@volumevisual/quiz-schema";\nimport { v } from "@volumevisual/volume/node";\nimport { q } from "@volumevisual/renderer/core";\nexport const x = [z, v, q];\n`,
    ],
    [
      "apps/api/src/lti/probe.int.test.ts",
      `import { startTestLms } from "@volumevisual/test-lms";\nimport { d } from "../datasets/service.ts";\nexport const x = [startTestLms, d];\n`,
    ],
    [
      "apps/api/src/lti/testing/probe.ts",
      `import { startTestLms } from "@volumevisual/test-lms";\nexport const x = startTestLms;\n`,
    ],
    [
      "e2e/tests/lti/probe.ts",
      `import { startTestLms } from "@volumevisual/test-lms";\nimport { r } from "@volumevisual/renderer/headless";\nexport const x = [startTestLms, r];\n`,
    ],
    [
      "packages/renderer/src/headless/probe.ts",
      `export const root = (datasetsRoot: string) => new URL("catalogue/", datasetsRoot);\n`,
    ],
  ])("%s: allows %j", async (filePath, code) => {
    expect(await importErrors(filePath, code)).toEqual([]);
  });

  it("declares the same direction in package.json", () => {
    const manifest = (path: string) =>
      JSON.parse(readFileSync(path, "utf8")) as {
        dependencies?: Record<string, string>;
        devDependencies?: Record<string, string>;
      };
    const depsOf = (path: string) => {
      const m = manifest(`${path}/package.json`);
      return Object.keys({ ...m.dependencies, ...m.devDependencies });
    };
    expect(Object.keys(manifest("packages/quiz-schema/package.json").dependencies ?? {})).toEqual(["zod"]);
    for (const pkg of ["packages/renderer", "packages/volume", "packages/quiz-schema", "packages/test-lms"]) {
      expect(
        depsOf(pkg).filter((d) => /^(react|react-dom|zustand)$|^@volumevisual\/(api|web|e2e|datasets)$/.test(d)),
      ).toEqual([]);
    }
    for (const pkg of ["packages/volume", "packages/quiz-schema", "packages/test-lms"])
      expect(depsOf(pkg).filter((d) => d.startsWith("@volumevisual/"))).toEqual([]);
    expect(depsOf("datasets").filter((d) => /^@volumevisual\/(api|web|e2e|test-lms)$/.test(d))).toEqual([]);
    expect(depsOf("apps/web")).not.toContain("@volumevisual/test-lms");
  });
});
