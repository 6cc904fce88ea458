// Quaternions [x, y, z, w] (three.js's order; RenderParams' view.rotation), for the camera controller's rotations.
import type { Quat, Vec3 } from "./mat4.ts";

/** a * b: the rotation b, then a. */
export function multiplyQuat(a: Quat, b: Quat): [number, number, number, number] {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export function normalizeQuat(q: Quat): [number, number, number, number] {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (n < 1e-12) return [0, 0, 0, 1];
  // One sign per rotation, so equal views compare equal.
  const s = q[3] < 0 ? -1 / n : 1 / n;
  return [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
}

/** The rotation by `angle` radians about `axis` (any length). */
export function quatFromAxisAngle(axis: Vec3, angle: number): [number, number, number, number] {
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  if (n < 1e-12 || angle === 0) return [0, 0, 0, 1];
  const s = Math.sin(angle / 2) / n;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

export function conjugateQuat(q: Quat): [number, number, number, number] {
  return [-q[0], -q[1], -q[2], q[3]];
}

export function rotateVector(q: Quat, v: Vec3): [number, number, number] {
  const [x, y, z, w] = q;
  // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}
