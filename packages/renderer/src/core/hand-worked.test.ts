// What the WebGL path and the CPU reference share (packages/renderer/README.md, "What the CPU reference shares with
// the GPU path"): the camera matrices, the volume box, the step and the transfer table are computed once in this
// folder and used by both, so the image tests' agreement says nothing about them. Here they meet values worked out
// on paper from the README's conventions, never from the code under test.
import type { TransferFunction, View } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import {
  cameraDistanceInRadii,
  cameraMatrices,
  clippedBox,
  meshToObject,
  objectToIndex,
  objectToTexture,
  projectToPixel,
  volumeBox,
} from "./camera.ts";
import { transform4, transformPoint } from "./mat4.ts";
import { pixelRay } from "./rays.ts";
import { raySegments, referenceStep, sampleOffset, stepLength } from "./sampling.ts";
import { buildTransferTable, transferColor } from "./transfer-table.ts";

const SQRT3 = Math.sqrt(3);
const identity: View = { rotation: [0, 0, 0, 1], translateX: 0, translateY: 0, scale: 1, projection: "perspective" };
const close = (values: readonly number[], digits = 12) => values.map((v): unknown => expect.closeTo(v, digits));

describe("the camera, by hand", () => {
  // A 200 x 100 viewport: the 60° field of view spans the shorter side (100 px), so f = 1 / tan(30°) = √3 vertically
  // and √3 / 2 horizontally (aspect 2). The camera sits at world (0, 0, 2) looking down -z.
  const wide = { width: 200, height: 100 };

  it("projects known points at the identity view", () => {
    const m = cameraMatrices(identity, wide);
    // (0.5, 0, 0) is 2 in front of the eye: x_ndc = (√3 / 2) * 0.5 / 2 = √3 / 8 = 0.2165; x = (1 + x_ndc) * 100.
    expect(projectToPixel(m, wide, [0.5, 0, 0])).toEqual(close([100 * (1 + SQRT3 / 8), 50]));
    // (0, 0.5, 0.5) is 1.5 in front: y_ndc = √3 * 0.5 / 1.5 = √3 / 3 = 0.5774; rows count down: y = (1 - y_ndc) * 50.
    expect(projectToPixel(m, wide, [0, 0.5, 0.5])).toEqual(close([100, 50 * (1 - SQRT3 / 3)]));
  });

  it("places the near and far planes around the scene's reach, and the center at depth 0.9", () => {
    // Reach = scale * (scene radius 1.6 + |translate|) = 1.6: near = 2 - 1.6 = 0.4, far = 2 + 1.6 = 3.6.
    const m = cameraMatrices(identity, wide);
    expect([m.near, m.far]).toEqual(close([0.4, 3.6]));
    // The origin at eye z = -2: z_clip = (far + near) / (near - far) * -2 + 2 far near / (near - far)
    //   = (4 / -3.2) * -2 + 2.88 / -3.2 = 2.5 - 0.9 = 1.6, w = 2: z_ndc = 0.8, window depth (0.8 + 1) / 2 = 0.9.
    const clip = transform4(m.objectToClip, 0, 0, 0, 1);
    expect((clip[2] / clip[3] + 1) / 2).toBeCloseTo(0.9, 12);
  });

  it("casts the ray through a pixel from the near plane to the far plane", () => {
    const m = cameraMatrices(identity, wide);
    // pixelRay adds half a pixel to reach a center, counting from the bottom left: (149.5, 49.5) aims at (150, 50),
    // x_ndc = 300/200 - 1 = 0.5, y_ndc = 0. Eye-space direction (0.5 / (√3 / 2), 0, -1) = (1/√3, 0, -1), 30° off
    // the axis: the unit direction is (1/2, 0, -√3/2). It starts on the near plane (eye z = -0.4) at x = 0.4 tan 30° = 0.4 / √3, that
    // is object z = 2 - 0.4 = 1.6, and runs to the far plane: (3.6 - 0.4) / cos 30° = 6.4 / √3 = 3.695.
    const ray = pixelRay(m, wide, 149.5, 49.5);
    expect(ray.dir).toEqual(close([0.5, 0, -SQRT3 / 2]));
    expect(ray.origin).toEqual(close([0.4 / SQRT3, 0, 1.6]));
    expect(ray.length).toBeCloseTo(6.4 / SQRT3, 12);
  });

  it("rotates, shifts and zooms the volume as world = scale * (rotation * p + translate)", () => {
    // A quarter turn about +z: q = (0, 0, sin 45°, cos 45°); scale 2, translateX 0.75.
    const view: View = {
      rotation: [0, 0, Math.SQRT1_2, Math.SQRT1_2],
      translateX: 0.75,
      translateY: 0,
      scale: 2,
      projection: "perspective",
    };
    const m = cameraMatrices(view, wide);
    // p = (0.5, 0, 0) turns to (0, 0.5, 0), shifts to (0.75, 0.5, 0), scales to world (1.5, 1, 0), 2 from the eye:
    // x_ndc = (√3/2) * 1.5 / 2 = 3√3/8, y_ndc = √3 * 1 / 2 = √3/2.
    expect(transformPoint(m.model, [0.5, 0, 0])).toEqual(close([1.5, 1, 0]));
    expect(projectToPixel(m, wide, [0.5, 0, 0])).toEqual(close([100 * (1 + (3 * SQRT3) / 8), 50 * (1 - SQRT3 / 2)]));
    // The eye (world (0, 0, 2)) in object space: world / scale - translate = (-0.75, 0, 1), turned back a quarter
    // about z: (0, 0.75, 1).
    expect(m.eyeObject).toEqual(close([0, 0.75, 1, 1]));
    // Its distance from the volume's center in radii: |(2 * 0.75, 0, 2)| / 2 = 2.5 / 2.
    expect(cameraDistanceInRadii(view)).toBeCloseTo(1.25, 14);
  });

  it("turns the headlight with the view: 60° about +x brings the volume's (0, sin 60°, cos 60°) to the camera", () => {
    const half = Math.PI / 6; // half of 60°
    const m = cameraMatrices({ ...identity, rotation: [Math.sin(half), 0, 0, Math.cos(half)] }, wide);
    // Rx(60°) (0, y, z) = (0, y cos 60° - z sin 60°, y sin 60° + z cos 60°) = (0, 0, 1) for (y, z) = (√3/2, 1/2).
    expect(m.lightDirObject).toEqual(close([0, SQRT3 / 2, 0.5]));
  });

  it("spans a half-size of 1 across the shorter side in orthographic projection", () => {
    // 100 x 200: the shorter side is the width, so x spans [-1, 1] and y spans [-2, 2]. At scale 1.5, p = (0.5,
    // 0.5, 0.3) lands at world (0.75, 0.75, 0.45) whatever its depth: x = (1 + 0.75) * 50 = 87.5, y = (1 - 0.375)
    // * 100 = 62.5. The eye is a direction, +z (w = 0).
    const tall = { width: 100, height: 200 };
    const m = cameraMatrices({ ...identity, scale: 1.5, projection: "orthographic" }, tall);
    expect(projectToPixel(m, tall, [0.5, 0.5, 0.3])).toEqual(close([87.5, 62.5]));
    expect(m.eyeObject).toEqual(close([0, 0, 1, 0]));
  });
});

describe("the box of an anisotropic volume, by hand", () => {
  // 9 x 25 x 9 voxels of 1 x 0.5 x 3 mm (the finest axis is y): from the first to the last voxel center (8 * 1,
  // 24 * 0.5, 8 * 3) = (8, 12, 24) mm, a diagonal of 4 * |(2, 3, 6)| = 4 * 7 = 28 mm. The bounding sphere has
  // radius 1, so one millimetre is 2 / 28 = 1/14 object units and half the box is (4, 6, 12) / 14 = (2/7, 3/7, 6/7).
  const box = volumeBox([9, 25, 9], [1, 0.5, 3]);

  it("keeps the physical aspect inside the unit sphere", () => {
    expect(box.extent).toEqual([8, 12, 24]);
    expect(box.objectPerPhysical).toBeCloseTo(1 / 14, 15);
    expect(box.halfSize).toEqual(close([2 / 7, 3 / 7, 6 / 7], 15));
  });

  it("maps object space to voxel index and texture coordinates", () => {
    // One object unit is 14 mm: 14 / 1 = 14 voxels along x, 14 / 0.5 = 28 along y, 14 / 3 = 14/3 along z; the
    // center is voxel (4, 12, 4). Texels are 1/9, 1/25 and 1/9 wide, their centers at (i + 0.5) / n, so the center
    // is at 0.5 and one object unit is 14/9, 28/25 and (14/3)/9 = 14/27 in texture coordinates.
    const idx = objectToIndex(box);
    expect(idx.scale).toEqual(close([14, 28, 14 / 3]));
    expect(idx.offset).toEqual([4, 12, 4]);
    const tex = objectToTexture(box);
    expect(tex.scale).toEqual(close([14 / 9, 28 / 25, 14 / 27]));
    expect(tex.offset).toEqual(close([0.5, 0.5, 0.5], 15));
  });

  it("puts a mesh vertex (index * spacing) at its voxel's place, and cuts per axis", () => {
    // The last voxel (8, 24, 8) is at (8, 12, 24) mm; less half the extent, (4, 6, 12) mm, times 1/14.
    expect(transformPoint(meshToObject(box), [8, 12, 24])).toEqual(close([2 / 7, 3 / 7, 6 / 7]));
    expect(transformPoint(meshToObject(box), [4, 6, 12])).toEqual(close([0, 0, 0]));
    // Keeping x in [0.25, 1], y in [0, 0.5], z in [0.5, 0.75] of the box: (2f - 1) * half on each axis.
    const c = clippedBox(box, { x: [0.25, 1], y: [0, 0.5], z: [0.5, 0.75] });
    expect(c.min).toEqual(close([-1 / 7, -3 / 7, 0]));
    expect(c.max).toEqual(close([2 / 7, 0, 3 / 7]));
  });

  it("steps half a finest voxel, and cuts a ray through it into segments", () => {
    // Half of the finest spacing, 0.5 mm (y), is 0.25 mm = 0.25 / 14 = 1/56 object units; at rate 2, 1/112.
    expect(referenceStep(box)).toBeCloseTo(1 / 56, 15);
    expect(stepLength(box, 2)).toBeCloseTo(1 / 112, 15);
    // A ray along z through the whole box runs 2 * 6/7 = 12/7: 12/7 * 56 = 96 reference steps exactly. At rate
    // 0.7 the step is 1/39.2: 12/7 * 39.2 = 67.2 steps, so 67 full segments and a last one of 0.2 of a step.
    const span = 12 / 7;
    const whole = raySegments(span, referenceStep(box));
    expect([whole.count, whole.lastFraction]).toEqual(close([96, 1], 9));
    const step = stepLength(box, 0.7);
    const seg = raySegments(span, step);
    expect([seg.count, seg.lastFraction]).toEqual(close([68, 0.2], 9));
    // Samples at the segments' middles: the first at 0.5 / 39.2, the last at (67 + 0.5 * 0.2) / 39.2 = 67.1 / 39.2.
    expect(sampleOffset(0, seg, step, 0.5)).toBeCloseTo(0.5 / 39.2, 12);
    expect(sampleOffset(67, seg, step, 0.5)).toBeCloseTo(67.1 / 39.2, 12);
  });
});

describe("the transfer table, by hand", () => {
  // Orange #ff8000 = (1, 128/255, 0) everywhere; opacity 0.19 per reference step up to the middle, rising to 0.75
  // at the top.
  const tf: TransferFunction = {
    colorNodes: [{ value: 0, color: "#ff8000" }],
    opacityNodes: [
      { value: 0, opacity: 0.19 },
      { value: 0.5, opacity: 0.19 },
      { value: 1, opacity: 0.75 },
    ],
  };
  const entry = (table: Float32Array, i: number) => Array.from(table.slice(i * 4, i * 4 + 4));

  it("corrects each entry's opacity for the step (paper eq. 1) and premultiplies the color", () => {
    // Rate 2 halves the step (for the box above, 1/112 instead of 1/56 object units), so an entry holds the opacity
    // of half a reference step: 1 - (1 - A0)^(1/2). Entry 0: 1 - √0.81 = 0.1, color (0.1, 0.1 * 128/255, 0).
    // The last entry (value 1): 1 - √0.25 = 0.5, color (0.5, 0.5 * 128/255, 0).
    const table = buildTransferTable(tf, 2);
    expect(table.length).toBe(1024 * 4);
    expect(entry(table, 0)).toEqual(close([0.1, (0.1 * 128) / 255, 0, 0.1], 7));
    expect(entry(table, 1023)).toEqual(close([0.5, (0.5 * 128) / 255, 0, 0.5], 7));
    // Rate 0.5 doubles the step: 1 - (1 - 0.75)^2 = 0.9375 at the top, 1 - 0.81^2 = 0.3439 at the bottom.
    const coarse = buildTransferTable(tf, 0.5);
    expect(entry(coarse, 1023)[3]).toBeCloseTo(0.9375, 7);
    expect(entry(coarse, 0)[3]).toBeCloseTo(0.3439, 7);
    // Entry 767 sits at 767/1023 = 0.74976: A0 = 0.19 + 0.56 * (0.74976 - 0.5) / 0.5 = 0.469726, and at rate 1
    // the table holds it as it is.
    const a0 = 0.19 + (0.56 * (767 / 1023 - 0.5)) / 0.5;
    expect(entry(buildTransferTable(tf, 1), 767)[3]).toBeCloseTo(a0, 7);
    expect(a0).toBeCloseTo(0.469726, 6);
  });

  it("gives the isosurface the transfer color at the normalized isovalue, unpremultiplied", () => {
    // From black at 0 to orange at 1: at 0.25 a quarter of (1, 128/255, 0).
    const ramp: TransferFunction = {
      colorNodes: [
        { value: 0, color: "#000000" },
        { value: 1, color: "#ff8000" },
      ],
      opacityNodes: [{ value: 0, opacity: 0 }],
    };
    expect(transferColor(ramp, 0.25)).toEqual(close([0.25, 32 / 255, 0]));
  });
});
