// @volumevisual/renderer/core: the renderer's pure TypeScript, for Node and browsers alike (no WebGL, no DOM):
// camera and box conventions, transfer-function tables, sampling, the CPU reference renderers, SSIM, and the
// synthetic volumes. The grader and the tests use it without a bundler. One public name a line.

// Camera, box and conventions (README "Conventions").
export type { CameraMatrices, CuttingSpans, Viewport, VolumeBox } from "./core/camera.ts";
export {
  CAMERA_DISTANCE,
  FIELD_OF_VIEW_DEG,
  ORTHOGRAPHIC_HALF_SIZE,
  VolumeShapeError,
  cameraDistanceInRadii,
  cameraMatrices,
  clippedBox,
  meshToObject,
  objectToIndex,
  objectToTexture,
  projectToPixel,
  volumeBox,
} from "./core/camera.ts";
export type { PixelBounds } from "./core/view-fit.ts";
export { boxFitsViewport, projectedBoxBounds } from "./core/view-fit.ts";
export type { Mat4, Quat, Vec3 } from "./core/mat4.ts";
export { conjugateQuat, multiplyQuat, normalizeQuat, quatFromAxisAngle, rotateVector } from "./core/quat.ts";
export { SCREEN_DIRECTION_VECTORS, VOLUME_AXIS_VECTORS, axisAngleDeg } from "./core/view-axes.ts";
export type { Ray } from "./core/rays.ts";
export { intersectBox, pixelRay } from "./core/rays.ts";

// The camera controller's keys, for help text (pure: no WebGL).
export type { KeyBinding } from "./interaction/keys.ts";
export { CAMERA_KEYS } from "./interaction/keys.ts";

// The server-rendered image for browsers without WebGL2 (GET /api/render).
export type { RenderImageUrlOptions } from "./core/render-url.ts";
export { renderImageUrl } from "./core/render-url.ts";

// What the shaders compute, in TypeScript.
export { EARLY_TERMINATION_ALPHA, pixelJitter, raySegments, referenceStep, stepLength } from "./core/sampling.ts";
export { opacityStatistic } from "./core/opacity-statistic.ts";
export type { TransferTableOptions } from "./core/transfer-table.ts";
export {
  TRANSFER_TABLE_SIZE,
  buildTransferTable,
  correctOpacity,
  evaluateTransfer,
  lookupTransfer,
  transferColor,
} from "./core/transfer-table.ts";
export { GRADIENT_FULL_NORMAL, shade } from "./core/lighting.ts";
export type { GpuCapabilities, TextureFormat, VolumeEncoding } from "./core/volume-encoding.ts";
export { chooseVolumeEncoding, encodeVoxels } from "./core/volume-encoding.ts";
export type { BlockRanges } from "./core/empty-space.ts";
export { BLOCK_SIZE, blockOccupancy, blockRanges } from "./core/empty-space.ts";

// CPU reference renderers.
export type { ReferenceImage, ReferenceOptions } from "./reference/dvr.ts";
export { renderDvrReference } from "./reference/dvr.ts";
export type { IsosurfaceRaster, IsosurfaceVolumeInfo } from "./reference/isosurface.ts";
export { rasterizeIsosurface, renderIsosurfaceReference } from "./reference/isosurface.ts";
export { renderSuperimposedReference } from "./reference/superimposed.ts";
export type { IsoMesh } from "./core/iso-mesh.ts";

// Image comparison.
export type { ImageComparison, RgbaImage, SsimMap, SsimWindow } from "./image/ssim.ts";
export { SSIM_WINDOW, compareImages, ssimChannel, ssimMap } from "./image/ssim.ts";
export type { CoverageOptions, CoveredComparison, CoveredSsim, Rgb } from "./image/coverage.ts";
export {
  DEFAULT_COVERAGE_THRESHOLD,
  compareCovered,
  coverageMask,
  coveredSsim,
  maskFraction,
  unionMask,
} from "./image/coverage.ts";

// Volumes made in code.
export type { SyntheticKind, SyntheticOptions } from "./synthetic/volumes.ts";
export { SYNTHETIC_KINDS, syntheticFromId, syntheticVolume } from "./synthetic/volumes.ts";
export { boxMesh, sphereMesh } from "./synthetic/meshes.ts";
export type { AxesGeometry } from "./core/axes-geometry.ts";
export { AXIS_COLORS, AXIS_LENGTH, axesGeometry } from "./core/axes-geometry.ts";
