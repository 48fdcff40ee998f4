/**
 * Reflections in planes (Lecture 2.1 d-f): the point and the matrix of a reflection, the quaternion
 * form n x n, and compositions of reflections. The classification of what they compose to is in
 * isometry.ts.
 *
 * Conventions (types.ts, docs/lecture-notes.md §0): the plane (n, d) is x·n = d, a non-unit n is
 * normalised and (n, d), (−n, −d) are one plane; an isometry's 4x4 is [[1, 0], [v, A]] (homogeneous
 * coordinate first, row-major); compositions read right to left, so S2∘S1 applies plane 1 first.
 */
import { mat4Mul } from './mat';
import { mul } from './quat';
import { newMat } from './quat-internal';
import type { MutMat, MutQuat, MutVec3, Plane, Quat, Vec3 } from './types';

// Scratch (module level, never returned).
const _n: MutVec3 = [0, 0, 0];
const _s = new Float64Array(16);
const _acc = new Float64Array(16);
const _t: MutQuat = [0, 0, 0, 0];

/** Writes the unit normal of `plane` into _n and returns the matching offset d/|n|. */
function unitPlane(fn: string, plane: Plane): number {
  const n = plane.normal;
  const x = n[0];
  const y = n[1];
  const z = n[2];
  const d = plane.offset;
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(m < Infinity) || !Number.isFinite(d))
    throw new RangeError(`${fn}: the plane has a non-finite normal or offset`);
  if (m === 0) throw new RangeError(`${fn}: the plane's normal is the zero vector`);
  const a = x / m;
  const b = y / m;
  const c = z / m;
  const l = Math.sqrt(a * a + b * b + c * c);
  _n[0] = a / l;
  _n[1] = b / l;
  _n[2] = c / l;
  return d / (m * l);
}

/**
 * The same plane with a unit normal: (n/|n|, d/|n|) (Lecture 2.1 d needs n unit).
 * @throws RangeError for a zero normal or non-finite data.
 */
export function normalizePlane(plane: Plane): Plane {
  const d = unitPlane('normalizePlane', plane);
  return { normal: [_n[0], _n[1], _n[2]], offset: d };
}

/**
 * The reflection in the plane x·n = d: S(x) = x + 2(d − x·n) n, n unit (Lecture 2.1 d, corrected:
 * the print drops the minus sign, docs/lecture-notes.md W1). A non-unit normal is normalised.
 * @throws RangeError for a zero normal or non-finite plane data.
 */
export function reflectPoint(plane: Plane, x: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const d = unitPlane('reflectPoint', plane);
  const n0 = _n[0];
  const n1 = _n[1];
  const n2 = _n[2];
  const x0 = x[0];
  const x1 = x[1];
  const x2 = x[2];
  const k = 2 * (d - (x0 * n0 + x1 * n1 + x2 * n2));
  out[0] = x0 + k * n0;
  out[1] = x1 + k * n1;
  out[2] = x2 + k * n2;
  return out;
}

/**
 * The 4x4 matrix of the reflection in x·n = d, in the lecture's layout: [[1, 0], [2dn, Â]] with
 * Â = I − 2nnᵀ (det Â = −1, ÂÂᵀ = I, Â = Âᵀ). Lecture 2.1 d (corrected sign, docs/lecture-notes.md W1).
 * @throws RangeError for a zero normal or non-finite plane data.
 */
export function reflectionMatrix(plane: Plane): number[];
export function reflectionMatrix<T extends MutMat>(plane: Plane, out: T): T;
export function reflectionMatrix<T extends MutMat>(plane: Plane, out?: T): T {
  const o = (out ?? newMat(16)) as T;
  const d = unitPlane('reflectionMatrix', plane);
  const n0 = _n[0];
  const n1 = _n[1];
  const n2 = _n[2];
  const d2 = 2 * d;
  o[0] = 1;
  o[1] = 0;
  o[2] = 0;
  o[3] = 0;
  o[4] = d2 * n0;
  o[5] = 1 - 2 * n0 * n0;
  o[6] = -2 * n0 * n1;
  o[7] = -2 * n0 * n2;
  o[8] = d2 * n1;
  o[9] = -2 * n1 * n0;
  o[10] = 1 - 2 * n1 * n1;
  o[11] = -2 * n1 * n2;
  o[12] = d2 * n2;
  o[13] = -2 * n2 * n0;
  o[14] = -2 * n2 * n1;
  o[15] = 1 - 2 * n2 * n2;
  return o;
}

/**
 * S_n(x) = n x n = −n x n̄ for a pure unit quaternion n = (0, n) and a pure x = (0, x): the
 * reflection in the plane x·n = 0 (Lecture 2.1 e), computed as the two Hamilton products. Both are
 * given and returned as Quat; e.g. S_i(j) = iji = ki = j, S_i(k) = k, S_i(i) = −i. A non-unit pure n
 * is allowed: the result is divided by |n|² (n x n/|n|² = −n x n⁻¹), so n need not be normalised.
 * The scalar parts are used as given (for pure inputs the result is pure).
 * @throws RangeError when n is zero or non-finite.
 */
export function reflectPure(n: Quat, x: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const a0 = n[0];
  const a1 = n[1];
  const a2 = n[2];
  const a3 = n[3];
  const n2 = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  if (!(n2 > 0 && n2 < Infinity)) {
    throw new RangeError(
      n2 === 0 ? 'reflectPure: the zero quaternion is not a plane normal' : 'reflectPure: n is not finite',
    );
  }
  // t = n x, then (t n)/|n|²
  mul(mul(n, x, _t), n, out);
  const k = 1 / n2;
  out[0] *= k;
  out[1] *= k;
  out[2] *= k;
  out[3] *= k;
  return out;
}

/**
 * S_last ∘ … ∘ S_first as a 4x4 in the lecture's layout: the first plane acts first (Lecture 2.1 c,
 * f, g; docs/lecture-notes.md §0 "T = S2∘S1"). No planes give the identity.
 * @throws RangeError for a plane with a zero normal or non-finite data.
 */
export function composeReflections(planes: readonly Plane[]): number[];
export function composeReflections<T extends MutMat>(planes: readonly Plane[], out: T): T;
export function composeReflections<T extends MutMat>(planes: readonly Plane[], out?: T): T {
  const o = (out ?? newMat(16)) as T;
  _acc.fill(0);
  _acc[0] = 1;
  _acc[5] = 1;
  _acc[10] = 1;
  _acc[15] = 1;
  for (let i = 0; i < planes.length; i++) {
    reflectionMatrix(planes[i], _s);
    mat4Mul(_s, _acc, _acc);
  }
  for (let i = 0; i < 16; i++) o[i] = _acc[i];
  return o;
}
