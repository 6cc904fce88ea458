// Puts the image planes of one series in order and finds the distance between them. The standard's way: project
// each ImagePositionPatient on the slice normal, the cross product of the row and column directions of
// ImageOrientationPatient (PS3.3 C.7.6.2.1.1), and sort by that. Without positions, InstanceNumber (a count the
// modality assigns, not a geometry) orders the slices and the caller is told so.
import { VolumeError } from "../errors.ts";
import type { Vec3 } from "../volume.ts";
import { F, type DicomFile, type DicomFrame } from "./dicom-file.ts";

export interface Plane {
  file: DicomFile;
  frame: DicomFrame;
  /** Index of the frame in its file. */
  index: number;
}

export interface OrderedPlanes {
  planes: Plane[];
  /** Distance between neighbouring planes along the normal. */
  step: number;
  origin: Vec3;
  notes: string[];
}

type Six = [number, number, number, number, number, number];

function normalOf(o: Six): Vec3 {
  const [rx, ry, rz, cx, cy, cz] = o;
  const n: Vec3 = [ry * cz - rz * cy, rz * cx - rx * cz, rx * cy - ry * cx];
  const len = Math.hypot(...n);
  if (!(len > 1e-6)) return [0, 0, 0];
  return [n[0] / len, n[1] / len, n[2] / len];
}

const label = (p: Plane) => (p.file.frames.length > 1 ? `"${p.file.name}" frame ${p.index + 1}` : `"${p.file.name}"`);

function fallbackStep(file: DicomFile, notes: string[]): number {
  const step = file.spacingBetweenSlices ?? file.sliceThickness;
  if (step !== null && step > 0) {
    notes.push(
      `slice spacing ${step} from ${file.spacingBetweenSlices !== null ? "SpacingBetweenSlices" : "SliceThickness"}`,
    );
    return step;
  }
  notes.push("no slice spacing in the headers: 1 is used");
  return 1;
}

function naturalCompare(a: string, b: string): number {
  return a.localeCompare(b, undefined, { numeric: true, sensitivity: "base" });
}

export function orderPlanes(planes: Plane[]): OrderedPlanes {
  const notes: string[] = [];
  const first = planes[0];
  if (!first) throw new VolumeError("bad_header", F, "the series has no images");
  const orientation = first.frame.orientation;
  const geometric = orientation !== null && planes.every((p) => p.frame.position !== null && p.frame.orientation);
  const normal = orientation ? normalOf(orientation) : ([0, 0, 0] as Vec3);
  if (geometric && Math.hypot(...normal) > 0) {
    for (const p of planes) {
      const o = p.frame.orientation as Six;
      if (o.some((v, i) => Math.abs(v - (orientation[i] as number)) > 1e-3))
        throw new VolumeError(
          "unsupported",
          F,
          `${label(p)} is oriented ${o.join("\\")}, the series' first image ${orientation.join("\\")}: ` +
            "the images do not form one volume",
        );
    }
    const depth = (p: Plane) => {
      const [x, y, z] = p.frame.position as Vec3;
      return x * normal[0] + y * normal[1] + z * normal[2];
    };
    const sorted = planes.map((p) => ({ p, d: depth(p) })).sort((a, b) => a.d - b.d);
    const steps: number[] = [];
    for (let i = 1; i < sorted.length; i++) {
      const a = sorted[i - 1] as { p: Plane; d: number };
      const b = sorted[i] as { p: Plane; d: number };
      const s = b.d - a.d;
      if (s < 1e-4)
        throw new VolumeError(
          "unsupported",
          F,
          `${label(a.p)} and ${label(b.p)} lie at the same position (${a.d.toFixed(3)} along the slice normal): ` +
            "the series holds more than one volume (echoes, phases or repeats); drop one of them",
        );
      steps.push(s);
    }
    // A gap of about two or more of the closest spacing is a slice that was not given (a file left out of a
    // copy or an upload), not an uneven protocol: the mean spacing would stretch the volume around it.
    const closest = Math.min(...steps);
    const gap = steps.findIndex((s) => s > 1.5 * closest);
    if (gap >= 0) {
      const a = sorted[gap] as { p: Plane; d: number };
      const b = sorted[gap + 1] as { p: Plane; d: number };
      const s = steps[gap] as number;
      const missing = Math.max(1, Math.round(s / closest) - 1);
      throw new VolumeError(
        "truncated",
        F,
        `${missing === 1 ? "a slice is" : `${missing} slices are`} missing between ${label(a.p)} and ${label(b.p)} ` +
          `(${s.toFixed(3)} apart along the slice normal, the other slices ${closest.toFixed(3)}): give the whole series`,
      );
    }
    let step: number;
    if (steps.length === 0) step = fallbackStep(first.file, notes);
    else {
      step = steps.reduce((x, y) => x + y, 0) / steps.length;
      const lo = Math.min(...steps);
      const hi = Math.max(...steps);
      if (hi - lo > Math.max(0.01, 0.01 * step))
        notes.push(
          `the slices are unevenly spaced (${lo.toFixed(3)} to ${hi.toFixed(3)}): the mean ${step.toFixed(3)} is used`,
        );
    }
    const axisAligned = [orientation.slice(0, 3), orientation.slice(3, 6)].every(
      (v) => Math.max(...v.map(Math.abs)) > 1 - 1e-4,
    );
    if (!axisAligned) notes.push("the slices are oblique: the volume is shown in its own row, column and slice axes");
    const origin = (sorted[0] as { p: Plane }).p.frame.position as Vec3;
    return { planes: sorted.map((s) => s.p), step, origin, notes };
  }
  let ordered: Plane[];
  if (planes.every((p) => p.file === first.file)) {
    notes.push("the frames carry no ImagePositionPatient: they are kept in the order the file stores them");
    ordered = [...planes].sort((a, b) => a.index - b.index);
  } else if (planes.every((p) => p.file.instanceNumber !== null)) {
    notes.push("no ImagePositionPatient: slices are ordered by InstanceNumber, which may not follow the anatomy");
    ordered = [...planes].sort(
      (a, b) =>
        (a.file.instanceNumber ?? 0) - (b.file.instanceNumber ?? 0) ||
        naturalCompare(a.file.name, b.file.name) ||
        a.index - b.index,
    );
  } else {
    notes.push("no ImagePositionPatient or InstanceNumber: slices are ordered by file name");
    ordered = [...planes].sort((a, b) => naturalCompare(a.file.name, b.file.name) || a.index - b.index);
  }
  return { planes: ordered, step: fallbackStep(first.file, notes), origin: [0, 0, 0], notes };
}
