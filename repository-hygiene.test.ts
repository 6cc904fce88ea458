// Comments and docs point at things in the repository (a file, a doc, a section of ARCHITECTURE.md), never at issue
// numbers or at guides that are not here: a reader of the code has the repository, not the tracker.
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";

const TEXT = /\.(ts|tsx|mts|mjs|js|css|glsl|md|yaml|yml|html|py)$/;
// Frozen copies of the schema as each migration left it, and the lock file, are history, not prose.
const SKIP = [/^prisma\/migrations\//, /package-lock\.json$/];
const FORBIDDEN: [RegExp, string][] = [
  [/\b[Ii]ssues? #?\d+/, "an issue number"],
  [/\bSTYLE\.md\b/, "a style guide that is not in the repository"],
];

function trackedFiles(): string[] {
  const out = execFileSync("git", ["ls-files", "--cached", "--others", "--exclude-standard"], { encoding: "utf8" });
  return out.split("\n").filter((f) => f && TEXT.test(f) && !SKIP.some((s) => s.test(f)));
}

describe("the repository's prose", () => {
  it("points at nothing outside the repository", () => {
    const found: string[] = [];
    for (const file of trackedFiles()) {
      let text: string;
      try {
        text = readFileSync(file, "utf8");
      } catch {
        continue; // deleted in the working tree
      }
      text.split("\n").forEach((line, i) => {
        for (const [pattern, what] of FORBIDDEN) if (pattern.test(line)) found.push(`${file}:${i + 1}: ${what}`);
      });
    }
    expect(found).toEqual([]);
  });
});
