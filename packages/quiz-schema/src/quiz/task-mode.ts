// The rendering a parameter task asks the student to work in: the mode of its first image criterion (what the
// grader compares), else the panel's own mode, with DVR for a panel that switches. Not the reference image's mode:
// Q12 and Q18 of the paper quiz show an isosurface reference for a task worked in DVR. The grader's stored images
// (apps/api/src/grading/grade-answer.ts), the staff answer view and the grading page all take the mode from here.
import type { Rubric } from "./rubric.ts";
import type { PanelMode, RenderMode } from "./scene.ts";

export function taskMode(task: { scene: { panel: PanelMode }; rubric?: Rubric | undefined }): RenderMode {
  const image = task.rubric?.criteria.find((c) => c.kind === "image-ssim");
  if (image?.kind === "image-ssim") return image.mode;
  return task.scene.panel === "ir" ? "ir" : "dvr";
}
