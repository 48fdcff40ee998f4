/**
 * Vectors of ℝ³ (the vectorial part x of a quaternion q = (a0, x), Lecture 1.1).
 * Conventions: see types.ts. Every function returns a fresh value, or writes and returns `out`
 * (its last argument), which may alias an input.
 */
import * as tolerances from './tolerances';
import type { MutVec3, Vec3 } from './types';

// The thresholds bound to module-local constants of the same names: the hot paths then read a local
// constant, not an imported binding (which a dev-server or test transform turns into a getter call
// on every use).
const { HUGE_SQ, TINY_SQ } = tolerances;

/**
 * √(x² + y² + z²) without underflow or overflow: fast path when the sum of squares is a safe
 * normal number, otherwise scaled by max(|x|, |y|, |z|) first (docs/lecture-notes.md §4.7).
 * @internal used across src/math; not part of the lecture.
 */
export function hypot3(x: number, y: number, z: number): number {
  const s = x * x + y * y + z * z;
  if (s >= TINY_SQ && s <= HUGE_SQ) return Math.sqrt(s);
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0 || m === Infinity || m !== m) return m;
  const a = x / m;
  const b = y / m;
  const c = z / m;
  return m * Math.sqrt(a * a + b * b + c * c);
}

/** x + y, componentwise. Lecture 1.1 (ℍ as the vector space ℝ⁴, restricted to the vectorial part). */
export function vec3Add(a: Vec3, b: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}

/** x − y, componentwise. Lecture 1.1. */
export function vec3Sub(a: Vec3, b: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

/** s·x for a real s. Lecture 1.1. */
export function vec3Scale(a: Vec3, s: number, out: MutVec3 = [0, 0, 0]): MutVec3 {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  return out;
}

/** x·y = x1y1 + x2y2 + x3y3, the dot product of ℝ³ (the • of the product formula, Lecture 1.1). */
export function vec3Dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/**
 * x × y, the right-handed cross product (x2y3 − x3y2, x3y1 − x1y3, x1y2 − x2y1), as the product
 * formula of Lecture 1.1 and property (6) need it.
 */
export function vec3Cross(a: Vec3, b: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  out[0] = a1 * b2 - a2 * b1;
  out[1] = a2 * b0 - a0 * b2;
  out[2] = a0 * b1 - a1 * b0;
  return out;
}

/** |x| = √(x·x), computed without underflow or overflow for tiny and huge vectors. Lecture 1.1. */
export function vec3Length(a: Vec3): number {
  return hypot3(a[0], a[1], a[2]);
}

/**
 * x/|x|, the unit vector along x (a point of S², Lecture 2.1). Robust for tiny and huge x.
 * @throws RangeError for the zero vector or a non-finite one.
 */
export function vec3Normalize(a: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const m = Math.max(Math.abs(a[0]), Math.abs(a[1]), Math.abs(a[2]));
  if (!(m < Infinity)) throw new RangeError('vec3Normalize: the vector is not finite');
  if (m === 0) throw new RangeError('vec3Normalize: the zero vector has no direction');
  const x = a[0] / m;
  const y = a[1] / m;
  const z = a[2] / m;
  const inv = 1 / Math.sqrt(x * x + y * y + z * z);
  out[0] = x * inv;
  out[1] = y * inv;
  out[2] = z * inv;
  return out;
}
