/**
 * Quaternions: the algebra ℍ (Lecture 1.1, 1.2) and the rotations they give (Lecture 2.2).
 *
 * Conventions (said once, see types.ts): scalar first q = (a0, x) = [a0, a1, a2, a3]; Hamilton's
 * product (ij = k); active rotations x ↦ q x q⁻¹; matrices row-major (m[r * n + c]) acting on columns.
 * Every function returns a fresh value or writes and returns `out` (its last argument), which may
 * alias an input. The kernels (`mul`, `add`, `rotate`, the matrices) do not validate every argument
 * (notes: validation belongs where values enter); they throw a RangeError only where a division by
 * zero would otherwise produce garbage.
 */
import * as internal from './quat-internal';
import { rotationMatrix3 } from './quat-matrix';
import * as tolerances from './tolerances';
import type { AxisAngle, MutQuat, MutVec3, Quat, Vec3 } from './types';
import { hypot3 } from './vec3';

// The thresholds and helpers bound to module-local constants of the same names: the hot paths read
// a local binding, not an imported one (which a dev-server or test transform turns into a getter
// call on every use).
const { badQuat, checkedMax, maxAbs3, maxAbs4, rescaled, scaleByMax, unitByMax } = internal;
const { EPS_ANGLE, HUGE_SQ, TINY_SQ } = tolerances;
/** Scratch for q/max|a_i| (allocation-free). */
const _s: MutQuat = [0, 0, 0, 0];

// ---------------------------------------------------------------------------------------------
// ℍ as the vector space ℝ⁴
// ---------------------------------------------------------------------------------------------

/** p + q = (a0 + b0, x + y): the sum of ℝ⁴. Lecture 1.1. */
export function add(p: Quat, q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  out[0] = p[0] + q[0];
  out[1] = p[1] + q[1];
  out[2] = p[2] + q[2];
  out[3] = p[3] + q[3];
  return out;
}

/** s·q = (s a0, s x): the external action of ℝ. Lecture 1.1. */
export function scale(q: Quat, s: number, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  out[0] = q[0] * s;
  out[1] = q[1] * s;
  out[2] = q[2] * s;
  out[3] = q[3] * s;
  return out;
}

/**
 * p·q = a0b0 + a1b1 + a2b2 + a3b3, the dot product of ℝ⁴ (the • of SLERP, Lecture 2.2; not the ℝ³
 * dot of the product formula, docs/lecture-notes.md §3.9).
 */
export function dot(p: Quat, q: Quat): number {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

// ---------------------------------------------------------------------------------------------
// The product, conjugate, norm and inverse
// ---------------------------------------------------------------------------------------------

/**
 * The Hamilton product pq = (a0b0 − x·y, a0y + b0x + x×y), for p = (a0, x), q = (b0, y).
 * Lecture 1.1; properties (6), (7): ij = k.
 */
export function mul(p: Quat, q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const a0 = p[0];
  const a1 = p[1];
  const a2 = p[2];
  const a3 = p[3];
  const b0 = q[0];
  const b1 = q[1];
  const b2 = q[2];
  const b3 = q[3];
  out[0] = a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3;
  out[1] = a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2;
  out[2] = a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1;
  out[3] = a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0;
  return out;
}

/** The conjugate q̄ = (a0, −x). Lecture 1.1; q q̄ = |q|² is property (1). */
export function conj(q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  out[0] = q[0];
  out[1] = -q[1];
  out[2] = -q[2];
  out[3] = -q[3];
  return out;
}

/**
 * |q|² = a0² + a1² + a2² + a3² (Lecture 1.1, property (1): q q̄ = |q|²). Computed directly: it
 * underflows for |q| below about 1e-154 and overflows above 1e154; use `norm` when that matters.
 */
export function normSq(q: Quat): number {
  return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
}

/**
 * The norm |q| = √(a0² + a1² + a2² + a3²), Lecture 1.1. Never underflows or overflows: outside the
 * safe range it divides by max|a_i| first (docs/lecture-notes.md §4.7).
 */
export function norm(q: Quat): number {
  const a0 = q[0];
  const a1 = q[1];
  const a2 = q[2];
  const a3 = q[3];
  const s = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  if (s >= TINY_SQ && s <= HUGE_SQ) return Math.sqrt(s);
  const m = maxAbs4(a0, a1, a2, a3);
  if (m === 0 || m === Infinity || m !== m) return m;
  const b0 = a0 / m;
  const b1 = a1 / m;
  const b2 = a2 / m;
  const b3 = a3 / m;
  return m * Math.sqrt(b0 * b0 + b1 * b1 + b2 * b2 + b3 * b3);
}

/**
 * The inverse q⁻¹ = q̄/|q|², a two-sided inverse (property (2)); for |q| = 1 it is q̄ (property (3)).
 * Robust for tiny and huge q (scaled by max|a_i| first).
 * @throws RangeError for the zero quaternion or a non-finite one.
 */
export function inverse(q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const m = scaleByMax('inverse', q, 'has no inverse', _s);
  const a0 = _s[0];
  const a1 = _s[1];
  const a2 = _s[2];
  const a3 = _s[3];
  // q⁻¹ = (q/m)‾ / (m |q/m|²)
  const k = 1 / ((a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3) * m);
  out[0] = a0 * k;
  out[1] = -a1 * k;
  out[2] = -a2 * k;
  out[3] = -a3 * k;
  return out;
}

/**
 * q/|q|, the point of S³ on q's ray (Lecture 1.1; observation (c)). Robust for tiny and huge q.
 * @throws RangeError for the zero quaternion or a non-finite one.
 */
export function normalize(q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  return unitByMax('normalize', q, 'has no direction', out);
}

// ---------------------------------------------------------------------------------------------
// Polar form
// ---------------------------------------------------------------------------------------------

/**
 * The unit quaternion of the rotation by θ about the axis u: q = (cos θ/2, sin θ/2 u)
 * (Lecture 1.1 polar form, Theorem 2.1: R_q turns by θ counterclockwise seen from the tip of u, the
 * right-hand rule; docs/lecture-notes.md W3). A non-unit axis is normalised.
 * @throws RangeError for a zero or non-finite axis, or a non-finite angle.
 */
export function fromAxisAngle(axis: Vec3, angleRad: number, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  if (!Number.isFinite(angleRad))
    throw new RangeError(`fromAxisAngle: the angle is not finite (${angleRad})`);
  const x = axis[0];
  const y = axis[1];
  const z = axis[2];
  const m = checkedMax('fromAxisAngle', maxAbs3(x, y, z), 'axis', 'the zero vector is not an axis');
  const ux = x / m;
  const uy = y / m;
  const uz = z / m;
  const half = 0.5 * angleRad;
  const k = Math.sin(half) / Math.sqrt(ux * ux + uy * uy + uz * uz);
  out[0] = Math.cos(half);
  out[1] = ux * k;
  out[2] = uy * k;
  out[3] = uz * k;
  return out;
}

/**
 * The polar form of q/|q| = (cos θ/2, sin θ/2 u): `{ axis: u, angleRad: θ }` with θ = 2·atan2(|x|, a0)
 * in [0, 2π] (accurate at every angle, unlike 2·acos a0). For q = ±1 (any real q) the axis is
 * arbitrary and [1, 0, 0] is returned (docs/lecture-notes.md §1.1). Lecture 1.1, Theorem 2.1.
 * @throws RangeError for the zero quaternion or a non-finite one.
 */
export function toAxisAngle(q: Quat, out: AxisAngle = { axis: [0, 0, 0], angleRad: 0 }): AxisAngle {
  scaleByMax('toAxisAngle', q, 'is not a rotation', _s);
  const a0 = _s[0];
  const x = _s[1];
  const y = _s[2];
  const z = _s[3];
  const s = Math.sqrt(x * x + y * y + z * z);
  out.angleRad = 2 * Math.atan2(s, a0);
  const axis = out.axis;
  if (s === 0) {
    axis[0] = 1;
    axis[1] = 0;
    axis[2] = 0;
  } else {
    axis[0] = x / s;
    axis[1] = y / s;
    axis[2] = z / s;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Rotations
// ---------------------------------------------------------------------------------------------

/**
 * R_q(v) = q v q⁻¹ for any non-zero q (Theorem 2.1; property (10)), computed as
 * v + (2/|q|²)(a0 (x×v) + x×(x×v)), which needs no inverse and is exact for non-unit q (docs/lecture-notes.md §4.5).
 * Robust for tiny and huge |q| (scaled by max|a_i| first, docs/lecture-notes.md §4.7).
 * @throws RangeError for the zero quaternion or a non-finite one (only checked off the fast path).
 */
export function rotate(q: Quat, v: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const a0 = q[0];
  const a1 = q[1];
  const a2 = q[2];
  const a3 = q[3];
  const n2 = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  // Off the fast path: the same rotation of q/max|a_i|, whose |q|² lies in [1, 4].
  if (!(n2 >= TINY_SQ && n2 <= HUGE_SQ)) return rotate(rescaled('rotate', q, _s), v, out);
  const s = 2 / n2;
  const v0 = v[0];
  const v1 = v[1];
  const v2 = v[2];
  const c0 = a2 * v2 - a3 * v1;
  const c1 = a3 * v0 - a1 * v2;
  const c2 = a1 * v1 - a2 * v0;
  out[0] = v0 + s * (a0 * c0 + a2 * c2 - a3 * c1);
  out[1] = v1 + s * (a0 * c1 + a3 * c0 - a1 * c2);
  out[2] = v2 + s * (a0 * c2 + a1 * c1 - a2 * c0);
  return out;
}

/**
 * The rotation angle in [0, π] of the orientation q (any non-zero q; q and −q give the same):
 * 2·atan2(|x|, |a0|), accurate at every angle (2·acos|a0| loses half the digits near 0).
 * Theorem 2.1 (q = (cos θ/2, sin θ/2 u)), Lecture 2.2 (the class {q, −q}).
 */
export function rotationAngle(q: Quat): number {
  return 2 * Math.atan2(hypot3(q[1], q[2], q[3]), Math.abs(q[0]));
}

/**
 * The rotation angle in [0, π] between the orientations p and q (q and −q the same; any non-zero,
 * unit or not): the angle of the relative rotation r = p̄ q, 2·atan2(|Im r|, |Re r|). Accurate near
 * 0, where 2·acos|p·q| loses half the digits (docs/lecture-notes.md §4.2); for unit p, q it equals
 * 4·atan2(|p − q'|, |p + q'|) with q' = ±q on p's side. Lecture 2.2.
 * @throws RangeError when p or q is zero or non-finite.
 */
export function angleBetween(p: Quat, q: Quat): number {
  const mp = maxAbs4(p[0], p[1], p[2], p[3]);
  const mq = maxAbs4(q[0], q[1], q[2], q[3]);
  if (!(mp > 0 && mp < Infinity)) badQuat('angleBetween', mp);
  if (!(mq > 0 && mq < Infinity)) badQuat('angleBetween', mq);
  const p0 = p[0] / mp;
  const p1 = p[1] / mp;
  const p2 = p[2] / mp;
  const p3 = p[3] / mp;
  const q0 = q[0] / mq;
  const q1 = q[1] / mq;
  const q2 = q[2] / mq;
  const q3 = q[3] / mq;
  // r = p̄ q = (p0q0 + px·qx, p0 qx − q0 px − px × qx)
  const r0 = p0 * q0 + p1 * q1 + p2 * q2 + p3 * q3;
  const r1 = p0 * q1 - q0 * p1 - (p2 * q3 - p3 * q2);
  const r2 = p0 * q2 - q0 * p2 - (p3 * q1 - p1 * q3);
  const r3 = p0 * q3 - q0 * p3 - (p1 * q2 - p2 * q1);
  return 2 * Math.atan2(Math.sqrt(r1 * r1 + r2 * r2 + r3 * r3), Math.abs(r0));
}

/**
 * True when p and q are one rotation (R_p = R_q; q and −q included, any non-zero scale): the
 * rotation angle between them is at most `eps` radians (default EPS_ANGLE = 1e-9). Lecture 2.2,
 * observation (b); SO(3) ≅ S³/{±1}.
 */
export function sameRotation(p: Quat, q: Quat, eps: number = EPS_ANGLE): boolean {
  return angleBetween(p, q) <= eps;
}

/**
 * Rotates `count` points (default: all) stored flat as x, y, z in `src` by R_q, writing `dst`
 * (which may be `src`). Allocation-free: builds Â = rotationMatrix3(q) once (valid for non-unit q)
 * and applies it. The frame workload of SLERP (Lecture 2.2: "multiplying a number of 3D points by a
 * family of unit quaternions"). Returns dst.
 * @throws RangeError for the zero quaternion or a non-finite one, or when dst or src is too short.
 */
export function rotatePoints<T extends Float64Array | Float32Array | number[]>(
  q: Quat,
  src: ArrayLike<number>,
  dst: T,
  count: number = Math.floor(src.length / 3),
): T {
  if (count * 3 > src.length || count * 3 > dst.length)
    throw new RangeError(
      `rotatePoints: ${count} points do not fit in src (${src.length}) or dst (${dst.length})`,
    );
  rotationMatrix3(q, _r);
  const m00 = _r[0];
  const m01 = _r[1];
  const m02 = _r[2];
  const m10 = _r[3];
  const m11 = _r[4];
  const m12 = _r[5];
  const m20 = _r[6];
  const m21 = _r[7];
  const m22 = _r[8];
  const n = count * 3;
  for (let i = 0; i < n; i += 3) {
    const x = src[i];
    const y = src[i + 1];
    const z = src[i + 2];
    dst[i] = m00 * x + m01 * y + m02 * z;
    dst[i + 1] = m10 * x + m11 * y + m12 * z;
    dst[i + 2] = m20 * x + m21 * y + m22 * z;
  }
  return dst;
}
const _r = new Float64Array(9);
