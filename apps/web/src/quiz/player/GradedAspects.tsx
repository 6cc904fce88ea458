// What a parameter task's answer will be graded on, told before submitting (StudentParameterTaskSchema's
// gradedAspects, packages/quiz-schema/src/quiz/question.ts): each criterion's label and points, and which ones a
// person judges. The thresholds stay with the rubric; the student sees what is checked, not the numbers.
import type { GradedAspect } from "@volumevisual/quiz-schema";
import { useId } from "react";
import { formatPoints } from "../../lib/format/numbers.ts";

export function GradedAspects({ aspects }: { aspects: readonly GradedAspect[] }) {
  const headingId = useId();
  if (aspects.length === 0) return null;
  return (
    <section className="vv-aspects" aria-labelledby={headingId}>
      <h3 id={headingId}>What will be graded</h3>
      <ul>
        {aspects.map((a, i) => (
          <li key={i}>
            {a.label}{" "}
            <span className="vv-aspects__points">
              ({formatPoints(a.points)} {a.points === 1 ? "point" : "points"}
              {a.byPerson ? "; judged by a person" : ""})
            </span>
          </li>
        ))}
      </ul>
    </section>
  );
}
