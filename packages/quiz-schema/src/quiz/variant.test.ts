// variantIndex: the same attempt always gets the same variant, attempts spread evenly over the variants, and the
// choice for one question says nothing about the choice for another.
import { describe, expect, it } from "vitest";
import { chosenVariantId, questionForAttempt, variantIndex } from "./variant.ts";
import type { ParameterTask } from "./question.ts";

const SEEDS = Array.from({ length: 3000 }, (_, i) => (i * 2654435761) % 2 ** 31);

describe("variantIndex", () => {
  it("is the same for the same seed and question, every time", () => {
    expect(SEEDS.slice(0, 50).map((s) => variantIndex(s, "q10", 3))).toEqual(
      SEEDS.slice(0, 50).map((s) => variantIndex(s, "q10", 3)),
    );
  });

  // Pinned: a running attempt must keep its variant across releases, so the function may not change its answers.
  it("keeps the variants of existing seeds", () => {
    expect([1, 2, 3, 12345, 2 ** 31 - 2].map((s) => variantIndex(s, "q10", 4))).toEqual([1, 2, 3, 1, 1]);
  });

  it("is always one of the variants", () => {
    for (const count of [2, 3, 7, 20])
      for (const s of SEEDS.slice(0, 500)) {
        const i = variantIndex(s, "q6", count);
        expect(Number.isInteger(i) && i >= 0 && i < count, `${s} of ${count}: ${i}`).toBe(true);
      }
  });

  it("spreads 3000 attempts over 3 variants within 10% of a third each", () => {
    const counts = [0, 0, 0];
    for (const s of SEEDS) counts[variantIndex(s, "q10", 3)]!++;
    expect(counts.reduce((a, b) => a + b, 0)).toBe(3000);
    for (const c of counts) expect(Math.abs(c - 1000) < 100, `counts ${counts.join(", ")}`).toBe(true);
  });

  it("chooses independently per question: two questions agree about half the time with two variants", () => {
    const same = SEEDS.filter((s) => variantIndex(s, "q6", 2) === variantIndex(s, "q8", 2)).length;
    expect(Math.abs(same - 1500) < 150, `agreed ${same} of 3000`).toBe(true);
  });
});

describe("questionForAttempt", () => {
  const reference = { marker: "base" } as unknown as ParameterTask["reference"];
  const task = {
    id: "q10",
    kind: "parameter-task",
    prompt: "Base prompt.",
    reference,
    rubric: { criteria: [] },
    variants: [
      { id: "a", label: "", prompt: "Prompt A.", reference: { marker: "a" } },
      { id: "b", label: "", reference: { marker: "b" } },
    ],
  } as unknown as ParameterTask;
  const seedOf = (i: number) => SEEDS.find((s) => variantIndex(s, "q10", 2) === i)!;

  it("applies the chosen variant's prompt and reference and drops the list", () => {
    const a = questionForAttempt(task, seedOf(0));
    expect([a.prompt, (a.reference as unknown as { marker: string }).marker, "variants" in a]).toEqual([
      "Prompt A.",
      "a",
      false,
    ]);
    // Variant b has no prompt of its own: the question's stays.
    const b = questionForAttempt(task, seedOf(1));
    expect([b.prompt, (b.reference as unknown as { marker: string }).marker]).toEqual(["Base prompt.", "b"]);
    expect([chosenVariantId(task, seedOf(0)), chosenVariantId(task, seedOf(1))]).toEqual(["a", "b"]);
  });
});
