// A CSV of students' figures as a download: one file name rule and one set of headers for every staff export
// (the gradebook and scores of routes/dashboard-overview.ts, the tables of routes/statistics.ts).
import type { Response } from "express";

/** A file name part: letters, digits and dashes only, at most `max`. */
export function fileNamePart(text: string, max = 60): string {
  return text
    .replace(/[^A-Za-z0-9]+/g, "-")
    .replace(/^-+|-+$/g, "")
    .slice(0, max);
}

/**
 * The stem of a placement's downloads: its title as a file name part (accents decomposed first, so "Résumé" keeps
 * its letters), "quiz" when that leaves nothing.
 */
export const placementFileStem = (p: { title: string }) =>
  fileNamePart((p.title || "quiz").normalize("NFKD")) || "quiz";

export function sendCsv(res: Response, fileName: string, text: string): void {
  res.status(200);
  res.setHeader("Content-Type", "text/csv; charset=utf-8");
  res.setHeader("Content-Disposition", `attachment; filename="${fileName}"`);
  // Students' scores: kept by no cache on the way.
  res.setHeader("Cache-Control", "private, no-store");
  res.send(text);
}
