// What opening the app on /study/<id> starts before React renders (called once by main.tsx): the study page's code
// and the data the first DVR frame needs (data/early-fetch.ts), side by side instead of one after the other.
import { startEarlyStudyFetch, studyTarget } from "./data/early-fetch.ts";

export function startStudyEarly(location: Pick<Location, "pathname" | "search">): void {
  if (!studyTarget(location.pathname, location.search) && location.pathname.replace(/\/$/, "") !== "/study") return;
  // The same module App.tsx loads lazily: the browser fetches and compiles it while the shell renders.
  void import("./StudyPage.tsx").catch(() => undefined);
  startEarlyStudyFetch(location.pathname, location.search);
}
