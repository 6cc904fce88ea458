// Quiz text where students and staff read it (descriptions, prompts, options, explanations, feedback, grader notes):
// the full rich text (lib/rich-text/: CommonMark, TeX, course images), loaded on first use so that the quiz
// player's first load does not wait for markdown-it, KaTeX and sanitize-html (about 200 KB gzipped). Until it has
// loaded, and until the session says which course's images may show, the text is shown by the small Markdown
// renderer beside this file, so nothing blinks or waits.
import { lazy, Suspense } from "react";
import { useSession } from "../../lib/session/session.ts";
import { courseImageBase } from "../../lib/rich-text/url-policy.ts";
import { Markdown } from "./Markdown.tsx";

const RichText = lazy(() => import("../../lib/rich-text/RichText.tsx").then((m) => ({ default: m.RichText })));

export interface QuizTextProps {
  source: string;
  className?: string;
  /** Inline text (an option's label): no paragraph margins. */
  inline?: boolean;
}

export function QuizText({ source, className, inline }: QuizTextProps) {
  const session = useSession();
  const classes = [inline ? "vv-quiz-text--inline" : "", className ?? ""].filter(Boolean).join(" ");
  const fallback = <Markdown source={source} className={classes} />;
  if (session.status === "loading") return fallback;
  const courseId = session.session?.course.id;
  return (
    <Suspense fallback={fallback}>
      <RichText
        source={source}
        className={classes}
        {...(courseId !== undefined && { imageBase: courseImageBase(courseId) })}
      />
    </Suspense>
  );
}
