/**
 * The matrices of a quaternion (Lecture 1.2 (8)-(10)) and back: L_q and D_q (p ↦ qp and p ↦ pq,
 * 4x4), R_q as a 3x3 rotation and in the lecture's 4x4 layout, and the quaternion of a rotation
 * matrix (Shepperd's method). Conventions as in quat.ts: scalar first, Hamilton's product, row-major
 * matrices (m[r * n + c]) acting on columns; `out` last, and it may alias an input.
 */
import { newMat, rescaled } from './quat-internal';
import * as tolerances from './tolerances';
import type { MatLike, MutMat, MutQuat, Quat } from './types';

// The thresholds bound to module-local constants of the same names: the hot path reads a local
// constant, not an imported binding (which a dev-server or test transform turns into a getter call
// on every use).
const { HUGE_SQ, TINY_SQ } = tolerances;
/** Scratch for q/max|a_i| (allocation-free). */
const _s: MutQuat = [0, 0, 0, 0];

/**
 * L_q, the 4x4 matrix of p ↦ q p (property (8)), row-major, acting on columns (p0, p1, p2, p3):
 * [[a0, −a1, −a2, −a3], [a1, a0, −a3, a2], [a2, a3, a0, −a1], [a3, −a2, a1, a0]]. L_qᵀL_q = |q|² I.
 */
export function leftMatrix(q: Quat): number[];
export function leftMatrix<T extends MutMat>(q: Quat, out: T): T;
export function leftMatrix<T extends MutMat>(q: Quat, out?: T): T {
  return productMatrix(q, 1, (out ?? newMat(16)) as T);
}

/**
 * D_q, the 4x4 matrix of p ↦ p q (property (9)), row-major:
 * [[a0, −a1, −a2, −a3], [a1, a0, a3, −a2], [a2, −a3, a0, a1], [a3, a2, −a1, a0]].
 */
export function rightMatrix(q: Quat): number[];
export function rightMatrix<T extends MutMat>(q: Quat, out: T): T;
export function rightMatrix<T extends MutMat>(q: Quat, out?: T): T {
  return productMatrix(q, -1, (out ?? newMat(16)) as T);
}

/**
 * L_q (side = 1) or D_q (side = −1): [[a0, −xᵀ], [x, a0 I + side·[x]×]] for q = (a0, x), where
 * [x]× is the matrix of y ↦ x × y. The two differ only in the sign of the cross-product block, since
 * qp and pq differ only in the sign of x × y (Lecture 1.1).
 */
function productMatrix<T extends MutMat>(q: Quat, side: 1 | -1, o: T): T {
  const a0 = q[0];
  const a1 = q[1];
  const a2 = q[2];
  const a3 = q[3];
  const c1 = side * a1;
  const c2 = side * a2;
  const c3 = side * a3;
  o[0] = a0;
  o[1] = -a1;
  o[2] = -a2;
  o[3] = -a3;
  o[4] = a1;
  o[5] = a0;
  o[6] = -c3;
  o[7] = c2;
  o[8] = a2;
  o[9] = c3;
  o[10] = a0;
  o[11] = -c1;
  o[12] = a3;
  o[13] = -c2;
  o[14] = c1;
  o[15] = a0;
  return o;
}

/**
 * The 3x3 block Â of R_q (property (10) with its 1/|q|² factors; observation (d): orthogonal,
 * det 1), row-major, valid for every non-zero q, unit or not:
 * Â = I + (2/|q|²)(a0 [x]× + [x]×²), e.g. Â00 = (a0² + a1² − a2² − a3²)/|q|², Â01 = (2a1a2 − 2a0a3)/|q|².
 * Robust for tiny and huge |q| (docs/lecture-notes.md §4.7).
 * @throws RangeError for the zero quaternion or a non-finite one (only checked off the fast path).
 */
export function rotationMatrix3(q: Quat): number[];
export function rotationMatrix3<T extends MutMat>(q: Quat, out: T): T;
export function rotationMatrix3<T extends MutMat>(q: Quat, out?: T): T {
  const o = (out ?? newMat(9)) as T;
  const a0 = q[0];
  const a1 = q[1];
  const a2 = q[2];
  const a3 = q[3];
  const n2 = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  // Off the fast path: the same matrix from q/max|a_i|, whose |q|² lies in [1, 4].
  if (!(n2 >= TINY_SQ && n2 <= HUGE_SQ)) return rotationMatrix3(rescaled('rotationMatrix3', q, _s), o);
  const s = 2 / n2;
  const x = a1 * s;
  const y = a2 * s;
  const z = a3 * s;
  const xx = a1 * x;
  const yy = a2 * y;
  const zz = a3 * z;
  const xy = a1 * y;
  const xz = a1 * z;
  const yz = a2 * z;
  const wx = a0 * x;
  const wy = a0 * y;
  const wz = a0 * z;
  o[0] = 1 - yy - zz;
  o[1] = xy - wz;
  o[2] = xz + wy;
  o[3] = xy + wz;
  o[4] = 1 - xx - zz;
  o[5] = yz - wx;
  o[6] = xz - wy;
  o[7] = yz + wx;
  o[8] = 1 - xx - yy;
  return o;
}

/**
 * R_q, the 4x4 matrix of x ↦ q x q⁻¹ on all of ℍ (property (10)), row-major:
 * [[1, 0], [0, Â]] with Â = rotationMatrix3(q). R_q = L_q D_{q⁻¹}; R_{λq} = R_q (observation (b)).
 * Valid for non-unit q; robust for tiny and huge |q|.
 * @throws RangeError for the zero quaternion or a non-finite one.
 */
export function rotationMatrix4(q: Quat): number[];
export function rotationMatrix4<T extends MutMat>(q: Quat, out: T): T;
export function rotationMatrix4<T extends MutMat>(q: Quat, out?: T): T {
  const o = (out ?? newMat(16)) as T;
  rotationMatrix3(q, _m3);
  o[0] = 1;
  o[1] = 0;
  o[2] = 0;
  o[3] = 0;
  o[4] = 0;
  o[5] = _m3[0];
  o[6] = _m3[1];
  o[7] = _m3[2];
  o[8] = 0;
  o[9] = _m3[3];
  o[10] = _m3[4];
  o[11] = _m3[5];
  o[12] = 0;
  o[13] = _m3[6];
  o[14] = _m3[7];
  o[15] = _m3[8];
  return o;
}
const _m3 = new Float64Array(9);

/**
 * The unit quaternion q with a0 ≥ 0 whose R_q is the rotation matrix m (3x3, row-major), by
 * Shepperd's method: the largest of 1 + tr, and 1 + 2m_ii − tr picks the component computed by a
 * square root, the others come from sums and differences of off-diagonal entries. Stable at every
 * angle, π included (docs/lecture-notes.md §4.9: the naive a0 = √(1 + tr)/2 fails there). The result is
 * normalised, so a slightly non-orthogonal m gives a unit quaternion. Lecture 2.2 (SO(3) ≅ S³/{±1}).
 */
export function fromRotationMatrix3(m: MatLike, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const m00 = m[0];
  const m01 = m[1];
  const m02 = m[2];
  const m10 = m[3];
  const m11 = m[4];
  const m12 = m[5];
  const m20 = m[6];
  const m21 = m[7];
  const m22 = m[8];
  const tr = m00 + m11 + m22;
  let a0: number;
  let a1: number;
  let a2: number;
  let a3: number;
  if (tr >= m00 && tr >= m11 && tr >= m22) {
    const r = Math.sqrt(1 + tr) * 2; // r = 4 a0
    a0 = 0.25 * r;
    a1 = (m21 - m12) / r;
    a2 = (m02 - m20) / r;
    a3 = (m10 - m01) / r;
  } else if (m00 >= m11 && m00 >= m22) {
    const r = Math.sqrt(1 + m00 - m11 - m22) * 2; // r = 4 a1
    a0 = (m21 - m12) / r;
    a1 = 0.25 * r;
    a2 = (m01 + m10) / r;
    a3 = (m02 + m20) / r;
  } else if (m11 >= m22) {
    const r = Math.sqrt(1 - m00 + m11 - m22) * 2; // r = 4 a2
    a0 = (m02 - m20) / r;
    a1 = (m01 + m10) / r;
    a2 = 0.25 * r;
    a3 = (m12 + m21) / r;
  } else {
    const r = Math.sqrt(1 - m00 - m11 + m22) * 2; // r = 4 a3
    a0 = (m10 - m01) / r;
    a1 = (m02 + m20) / r;
    a2 = (m12 + m21) / r;
    a3 = 0.25 * r;
  }
  let k = 1 / Math.sqrt(a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3);
  if (a0 < 0) k = -k;
  out[0] = a0 * k + 0; // + 0 turns −0 into 0
  out[1] = a1 * k;
  out[2] = a2 * k;
  out[3] = a3 * k;
  return out;
}
