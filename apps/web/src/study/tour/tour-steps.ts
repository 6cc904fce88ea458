// The onboarding tour (the paper's survey, S6): one step per part of the study component, in the order a
// newcomer meets them. Targets are `data-tour` attributes; a step inside a folded group unfolds it first.
import type { ControlGroupId } from "../store/ui-slice.ts";

export interface TourStep {
  /** The `data-tour` value of the element to point at; null for a step in the middle of the screen. */
  target: string | null;
  title: string;
  body: string;
  /** A control group to unfold before showing the step. */
  group?: ControlGroupId;
}

export const TOUR_STEPS: readonly TourStep[] = [
  {
    target: null,
    title: "Welcome to VolumeVisual",
    body: "One data set, two techniques, side by side. This short tour shows each part; skip it at any time and come back with Help.",
  },
  {
    target: "dvr-panel",
    title: "Direct volume rendering",
    body: "Rays cross the whole volume; every sample gets a color and an opacity from the transfer function, and they are blended front to back. Drag to rotate, right-drag to pan, scroll or pinch to zoom.",
  },
  {
    target: "ir-panel",
    title: "Isosurface rendering",
    body: "The surface where the data equals one isovalue, extracted by marching cubes and lit. It follows the same view, cutting planes and light as the left panel.",
  },
  {
    target: "transfer-function",
    title: "Transfer function",
    body: "Maps values to color and opacity over the data's histogram. Click to add a point, drag to move it, double-click or Delete to remove it; arrow keys nudge the selected point.",
  },
  {
    target: "color-picker",
    title: "Color picker",
    body: "Colors the selected point of the transfer function. The isosurface takes the transfer function's color at its isovalue.",
  },
  {
    target: "toolbar",
    title: "Views and the pipeline",
    body: "Superimposed puts the isosurface inside the volume rendering. The strips under the panels show each technique's pipeline and light up the step the control you change belongs to.",
  },
  {
    target: "dataset",
    title: "Data sets",
    body: "Medical scans and scientific simulations; some have several variables on one grid.",
  },
  {
    target: "cutting",
    title: "Cutting Plane",
    body: "Two sliders per axis keep a slab of the volume, to look inside. Both panels are cut the same.",
    group: "cutting",
  },
  {
    target: "lighting",
    title: "Lighting Parameters",
    body: "Blinn-Phong shading: ambient, diffuse, specular, shininess, and contrast (wrap lighting). Turn lighting off to see the transfer function's colors unshaded.",
    group: "lighting",
  },
  {
    target: "viewing",
    title: "Viewing Parameters",
    body: "Translate and scale with sliders, switch the projection, show the axes. The panels' mouse, touch and keyboard controls change the same view.",
    group: "viewing",
  },
  {
    target: "volume-rendering",
    title: "Volume Rendering",
    body: "The sampling rate: how many samples each ray takes. Opacity is corrected for it (paper eq. 1), so only detail and speed change.",
    group: "volumeRendering",
  },
  {
    target: "isosurface",
    title: "Isosurface Rendering",
    body: "Step through the representative isovalues, chosen with the isosurface similarity map shown below the slider.",
    group: "isosurface",
  },
  {
    target: "reset",
    title: "Reset, share, save",
    body: "Reset All goes back to the data set's defaults. The address always holds the whole view: copy it to share exactly what you see. Save image downloads either panel as a PNG.",
  },
];
