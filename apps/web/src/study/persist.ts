// What the study component remembers between visits, in localStorage: the folded groups, the pipeline strips,
// and whether the onboarding tour was seen (it is skippable and remembered). Read through zod, so a
// hand-edited or older entry falls back to the defaults instead of breaking the page.
import { z } from "zod";
import { CONTROL_GROUPS, type UiPreferences } from "./store/ui-slice.ts";

const PREFERENCES_KEY = "vv.study.ui.v1";
export const TOUR_KEY = "vv.tour.v1";

const PreferencesSchema = z.object({
  openGroups: z.partialRecord(z.enum(CONTROL_GROUPS), z.boolean()).optional(),
  showPipeline: z.boolean().optional(),
});

function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

export function loadPreferences(): UiPreferences {
  try {
    const raw = storage()?.getItem(PREFERENCES_KEY);
    if (!raw) return {};
    const parsed = PreferencesSchema.safeParse(JSON.parse(raw));
    if (!parsed.success) return {};
    const out: UiPreferences = {};
    if (parsed.data.openGroups) out.openGroups = parsed.data.openGroups;
    if (parsed.data.showPipeline !== undefined) out.showPipeline = parsed.data.showPipeline;
    return out;
  } catch {
    return {};
  }
}

export function savePreferences(prefs: UiPreferences): void {
  try {
    storage()?.setItem(PREFERENCES_KEY, JSON.stringify(prefs));
  } catch {
    // Private mode or a full quota: preferences are a courtesy.
  }
}

export type TourRecord = "done" | "skipped";

export function tourRecord(): TourRecord | null {
  try {
    const v = storage()?.getItem(TOUR_KEY);
    return v === "done" || v === "skipped" ? v : null;
  } catch {
    return null;
  }
}

export function rememberTour(record: TourRecord): void {
  try {
    storage()?.setItem(TOUR_KEY, record);
  } catch {
    // As above.
  }
}
