// The students' settings of one parameter task against the reference (ParameterDistributionSchema): a number as a
// histogram with the reference line and the accepted range shaded, the cutting planes as intervals per axis with
// the target box, and the transfer function's color at the criterion's value as swatches beside the target.
import type { ParameterDistribution } from "@volumevisual/quiz-schema";
import { BoxPlot } from "./BoxPlot.tsx";
import { NumberPlot } from "./NumberPlot.tsx";
import { SwatchPlot } from "./SwatchPlot.tsx";

export function ParameterPlots({
  distributions,
  question,
}: {
  distributions: readonly ParameterDistribution[];
  question: string;
}) {
  return (
    <>
      {distributions.map((d, i) =>
        d.kind === "number" ? (
          <NumberPlot key={i} d={d} question={question} />
        ) : d.kind === "cutting-box" ? (
          <BoxPlot key={i} d={d} question={question} />
        ) : (
          <SwatchPlot key={i} d={d} question={question} />
        ),
      )}
    </>
  );
}
