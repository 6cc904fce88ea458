// The grader's three images of a parameter answer (GradedImagesSchema, packages/quiz-schema/src/quiz/attempt.ts):
// the student's rendering, the reference and their difference, side by side at the size the grader rendered them
// (never stretched, so a pixel here is a pixel it compared), with the similarity it measured. Staff see them in
// the attempt grader; students see them with their released results.
import type { GradedImages } from "@volumevisual/quiz-schema";

function GradedFigure(props: { src: string; alt: string; caption: string; width: number; height: number }) {
  return (
    <figure className="vv-graded__figure">
      <img src={props.src} alt={props.alt} width={props.width} height={props.height} loading="lazy" decoding="async" />
      <figcaption>{props.caption}</figcaption>
    </figure>
  );
}

export function GradedImagesView({ images }: { images: GradedImages }) {
  const size = { width: images.width, height: images.height };
  const technique = images.mode === "ir" ? "isosurface rendering" : "direct volume rendering";
  return (
    <div className="vv-graded" data-mode={images.mode}>
      <div className="vv-graded__row">
        <GradedFigure
          {...size}
          src={images.student}
          alt={`The student's rendering (${technique})`}
          caption={`Student's rendering (${images.mode.toUpperCase()})`}
        />
        <GradedFigure {...size} src={images.reference} alt={`The reference (${technique})`} caption="Reference" />
        <GradedFigure
          {...size}
          src={images.difference}
          alt="Difference image: the reference in gray, marked yellow to red where the student's rendering differs from it"
          caption="Difference (yellow to red where they differ; red is most)"
        />
      </div>
      {images.similarity !== null && (
        <p className="vv-graded__similarity">
          Similarity to the reference (SSIM over what either image shows; 1 is identical):{" "}
          <strong>{images.similarity.toFixed(2)}</strong>
        </p>
      )}
    </div>
  );
}
