// What the parameter task editor's buttons do to the drafted question, as pure functions (the component only
// calls them): take the workspace's settings as the reference, the starting state or a variant's reference, move
// the task to another data set, and the controls and panel. Each returns a new question and never mutates.
import {
  ControlsSchema,
  RenderParamsSchema,
  type Controls,
  type PanelMode,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { deepEqual } from "../../lib/equal/deep-equal.ts";
import type { DraftQuestion } from "../question-props.ts";

export type Task = DraftQuestion<"parameter-task">;
export type DraftVariant = NonNullable<Task["variants"]>[number];

/** The paper's defaults for the enabled controls (quiz-schema scene.ts ControlsSchema). */
export const PAPER_CONTROLS: Controls = ControlsSchema.parse({});

/** The drafted RenderParams as the schema reads them (defaults filled), or null where they are not valid. */
export function parsedParams(value: unknown): RenderParams | null {
  const parsed = RenderParamsSchema.safeParse(value);
  return parsed.success ? parsed.data : null;
}

/** Whether the workspace shows exactly these drafted settings. */
export function showsParams(current: RenderParams | null, drafted: unknown): boolean {
  const p = parsedParams(drafted);
  return current !== null && p !== null && deepEqual(current, p);
}

export function withReference(q: Task, params: RenderParams): Task {
  return { ...q, reference: params };
}

export function withStartingState(q: Task, params: RenderParams): Task {
  return { ...q, scene: { ...q.scene, initial: params } };
}

/**
 * The task moved to another data set (or variable), starting from its defaults: the starting state and the
 * reference become the defaults, and variants go, since their references were settings of the old data set.
 */
export function withDataset(q: Task, defaults: RenderParams): Task {
  const { variants: _variants, ...rest } = q;
  return {
    ...rest,
    reference: defaults,
    scene: { ...q.scene, dataset: defaults.dataset, initial: defaults },
  };
}

export function withControls(q: Task, patch: Partial<Controls>): Task {
  return { ...q, scene: { ...q.scene, controls: { ...PAPER_CONTROLS, ...q.scene.controls, ...patch } } };
}

export function withPanel(q: Task, panel: PanelMode): Task {
  return { ...q, scene: { ...q.scene, panel } };
}

/** The first "v<n>" not taken. */
export function nextVariantId(variants: readonly { id: string }[]): string {
  const taken = new Set(variants.map((v) => v.id));
  for (let n = 1; ; n++) if (!taken.has(`v${n}`)) return `v${n}`;
}

/**
 * A variant whose reference is `params`. The first one comes with a second: the question's own reference becomes
 * variant "v1", since a task with variants grades every student against a variant's reference (quiz-schema
 * variant.ts) and needs at least two.
 */
export function withVariantAdded(q: Task, params: RenderParams): Task {
  const variants: DraftVariant[] = [...(q.variants ?? [])];
  if (variants.length === 0) {
    const own = parsedParams(q.reference);
    if (own) variants.push({ id: "v1", label: "the question's reference", reference: own });
  }
  variants.push({ id: nextVariantId(variants), label: "", reference: params });
  return { ...q, variants };
}

export function withVariantChanged(q: Task, index: number, patch: Partial<DraftVariant>): Task {
  const variants = (q.variants ?? []).map((v, i) => (i === index ? { ...v, ...patch } : v));
  return { ...q, variants };
}

/** Without variant `index`; without any variants once none is left. */
export function withVariantRemoved(q: Task, index: number): Task {
  const variants = (q.variants ?? []).filter((_, i) => i !== index);
  if (variants.length > 0) return { ...q, variants };
  const { variants: _gone, ...rest } = q;
  return rest;
}

/** A variant's prompt override: an empty text means "the question's prompt". */
export function withVariantPrompt(q: Task, index: number, text: string): Task {
  const variants = (q.variants ?? []).map((v, i) => {
    if (i !== index) return v;
    if (text.trim() === "") {
      const { prompt: _prompt, ...rest } = v;
      return rest;
    }
    return { ...v, prompt: text };
  });
  return { ...q, variants };
}
