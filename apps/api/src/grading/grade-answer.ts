// Grading one parameter answer: render the student's parameters and the question's reference the same way (one
// size, the mode of each image criterion, no jitter), measure how similar the renders are, score every rubric
// criterion, and make the three images staff and (after release) the student see: the student's render, the
// reference and a heat map of where they differ. The reference render is the same for every student, so it is
// cached by the content hash of what decides its pixels.
import { createHash } from "node:crypto";
import {
  answerProblem,
  type CriterionResult,
  type ParameterTask,
  type RenderMode,
  type RenderParams,
  taskMode,
} from "@volumevisual/quiz-schema";
import type { RgbaImage } from "@volumevisual/renderer/core";
import { encodePng } from "@volumevisual/volume";
import { checkRubric } from "./criteria.ts";
import { differenceImage } from "./difference-image.ts";
import { GradingFailure } from "./failures.ts";
import { gradingSimilarity } from "./similarity.ts";

/** Bump when the same parameters should give other grading images (a renderer or grader change). */
export const GRADER_IMAGE_REVISION = 1;

/** What the grader needs of a renderer: one panel's RGBA pixels, rendered without jitter. */
export interface GradingRenderer {
  render(params: RenderParams, mode: RenderMode, size: number): Promise<RgbaImage>;
}

export interface Png {
  bytes: Uint8Array;
  /** sha256 of the bytes, hex: the image's name in GradingImage. */
  hash: string;
  width: number;
  height: number;
}

export interface GradedAnswer {
  /** `needs_review` while a `manual` criterion waits for a person. */
  status: "graded" | "needs_review";
  /** The sum over every decided criterion. */
  points: number;
  criteria: CriterionResult[];
  feedback: string;
  images: {
    mode: RenderMode;
    similarity: number | null;
    student: Png;
    reference: Png;
    difference: Png;
  };
  /** Milliseconds per phase. */
  timings: { render: number; score: number; encode: number };
}

interface CachedReference {
  image: RgbaImage;
  png: Png;
}

/** Reference renders by content hash, the few most recent (one per question a worker grades). */
export class ReferenceCache {
  private readonly entries = new Map<string, Promise<CachedReference>>();
  constructor(private readonly capacity = 16) {}

  get(key: string, make: () => Promise<CachedReference>): Promise<CachedReference> {
    let entry = this.entries.get(key);
    if (entry) this.entries.delete(key);
    else {
      entry = make();
      entry.catch(() => this.entries.delete(key));
    }
    this.entries.set(key, entry);
    while (this.entries.size > this.capacity) this.entries.delete(this.entries.keys().next().value!);
    return entry;
  }
}

export function renderKey(params: RenderParams, mode: RenderMode, size: number): string {
  return createHash("sha256")
    .update(JSON.stringify([GRADER_IMAGE_REVISION, mode, size, params]))
    .digest("hex");
}

/** The mode the stored images use: the one the task asks the student to work in (quiz-schema quiz/task-mode.ts). */
export function imageMode(q: ParameterTask): RenderMode {
  return taskMode(q);
}

function backgroundOf(params: RenderParams): [number, number, number] {
  const hex = params.background.replace("#", "");
  return [0, 2, 4].map((i) => parseInt(hex.slice(i, i + 2), 16)) as [number, number, number];
}

async function png(image: RgbaImage): Promise<Png> {
  const bytes = await encodePng(image.width, image.height, Uint8Array.from(image.pixels));
  return {
    bytes,
    hash: createHash("sha256").update(bytes).digest("hex"),
    width: image.width,
    height: image.height,
  };
}

const sum = (criteria: readonly { points: number }[]) =>
  Math.round(criteria.reduce((n, c) => n + c.points, 0) * 1000) / 1000;

export interface GradeOptions {
  renderer: GradingRenderer;
  references: ReferenceCache;
  /** Square render size in pixels. */
  size: number;
}

/** Grades `params` as an answer to `q`. Throws a GradingFailure when the answer cannot be graded. */
export async function gradeAnswer(q: ParameterTask, params: RenderParams, o: GradeOptions): Promise<GradedAnswer> {
  const problem = answerProblem(q, { kind: "parameter-task", params });
  if (problem) throw new GradingFailure("invalid-submission", `The answer cannot be graded: ${problem}.`);
  const display = imageMode(q);
  const modes = [
    ...new Set<RenderMode>([display, ...q.rubric.criteria.flatMap((c) => (c.kind === "image-ssim" ? [c.mode] : []))]),
  ];
  const background = backgroundOf(q.reference);

  const renderStarted = performance.now();
  const pairs = new Map<RenderMode, { student: RgbaImage; reference: CachedReference }>();
  for (const mode of modes) {
    const reference = await o.references.get(renderKey(q.reference, mode, o.size), async () => {
      const image = await o.renderer.render(q.reference, mode, o.size);
      return { image, png: await png(image) };
    });
    pairs.set(mode, { student: await o.renderer.render(params, mode, o.size), reference });
  }
  const render = performance.now() - renderStarted;

  const scoreStarted = performance.now();
  const similarities = new Map(
    [...pairs].map(([mode, p]) => [mode, gradingSimilarity(p.student, p.reference.image, { background }).score]),
  );
  const checks = checkRubric(q.rubric, params, (mode) => similarities.get(mode));
  const criteria: CriterionResult[] = checks.map((c) => ({
    id: c.id,
    label: c.label,
    points: c.points ?? 0,
    maxPoints: c.maxPoints,
    comment: c.comment,
    pending: c.points === null,
  }));
  const shown = pairs.get(display)!;
  const heat = differenceImage(shown.student, shown.reference.image, { background });
  const score = performance.now() - scoreStarted;

  const encodeStarted = performance.now();
  const [studentPng, differencePng] = await Promise.all([png(shown.student), png(heat)]);
  const encode = performance.now() - encodeStarted;

  const pending = criteria.filter((c) => c.pending);
  const points = sum(criteria);
  const automatic = criteria.filter((c) => !c.pending);
  const max = sum(automatic.map((c) => ({ points: c.maxPoints })));
  // What waits for a person is told by the pending criteria themselves, so this stays true once they are scored.
  const feedback = `The automatic grader gave ${points} of the ${max} points it decides.`;
  return {
    status: pending.length > 0 ? "needs_review" : "graded",
    points,
    criteria,
    feedback,
    images: {
      mode: display,
      similarity: similarities.get(display) ?? null,
      student: studentPng,
      reference: shown.reference.png,
      difference: differencePng,
    },
    timings: { render, score, encode },
  };
}
