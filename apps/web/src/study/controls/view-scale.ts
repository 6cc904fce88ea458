// The Scale slider's mapping (Viewing Parameters, groups.tsx), in a module of its own so its test reads the very
// scale the slider uses: centred-logarithmic over the schema's whole range, 1 in the middle (slider-scale.ts).
import { LIMITS } from "../state/params-edits.ts";
import { centredLogScale } from "../state/slider-scale.ts";

export const VIEW_SCALE = centredLogScale(LIMITS.scale[0], LIMITS.scale[1], 300, 3);
