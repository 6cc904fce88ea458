// The form of a criterion's own settings, by its kind.
import type { RenderParams } from "@volumevisual/quiz-schema";
import type { DraftCriterion } from "../criterion-kinds.ts";
import { CuttingBoxForm } from "./CuttingBoxForm.tsx";
import { ImageSsimForm, LightingOnForm, ManualForm } from "./OtherForms.tsx";
import { ParameterRangeForm, ViewRangeForm } from "./RangeForms.tsx";
import { TfColorForm, TfOpacityForm } from "./TransferForms.tsx";
import { ViewDirectionForm } from "./ViewDirectionForm.tsx";

export function CriterionForm(props: {
  criterion: DraftCriterion;
  onChange: (next: DraftCriterion) => void;
  reference: RenderParams | null;
  current: RenderParams | null;
}) {
  const { criterion: c, onChange, reference, current } = props;
  const shared = { reference, current, onChange };
  switch (c.kind) {
    case "parameter-range":
      return <ParameterRangeForm criterion={c} {...shared} />;
    case "cutting-box":
      return <CuttingBoxForm criterion={c} {...shared} />;
    case "tf-color":
      return <TfColorForm criterion={c} {...shared} />;
    case "tf-opacity":
      return <TfOpacityForm criterion={c} {...shared} />;
    case "image-ssim":
      return <ImageSsimForm criterion={c} {...shared} />;
    case "view-range":
      return <ViewRangeForm criterion={c} {...shared} />;
    case "view-direction":
      return <ViewDirectionForm criterion={c} {...shared} />;
    case "lighting-on":
      return <LightingOnForm criterion={c} {...shared} />;
    case "manual":
      return <ManualForm criterion={c} {...shared} />;
  }
}
