/**
 * Dual quaternions: a rigid motion x ↦ R_q x + t in eight numbers, the step the lecture points to
 * (Lecture 2.1 g: rigid motions are screws; 2.2: quaternions for animation) and does not take
 * (Kavan et al., "Skinning with dual quaternions", 2007). The screw, powers and ScLERP are in
 * dual-quat-screw.ts.
 *
 * Conventions (said once, for both files):
 * - σ = a + ε b with ε² = 0; a (the real part) and b (the dual part) are quaternions, scalar first.
 *   A `DualQuat` is the 8-tuple [a0, a1, a2, a3, b0, b1, b2, b3]: real part first, then dual part.
 *   (gl-matrix's quat2 stores [a1, a2, a3, a0, b1, b2, b3, b0]: scalar last in both halves.)
 * - σ is a unit dual quaternion when |a| = 1 and a·b = 0 (ℝ⁴ dot). The motion of σ = q + ε ½ t q is
 *   x ↦ R_q x + t (rotate first, then translate); t = 2 b q̄ (a pure quaternion).
 * - The product is (a + ε b)(c + ε d) = ac + ε (ad + bc): στ is τ's motion followed by σ's, as the
 *   matrix product M_σ M_τ (compositions read right to left, as everywhere in src/math).
 * - σ and −σ are one motion, as q and −q are one rotation (Lecture 2.2).
 * - Functions that read σ as a motion (dualQuatToRotationTranslation; toScrew, pow and sclerp in
 *   the screw file) need it unit within DUAL_QUAT_UNIT_EPS and throw a RangeError that says what was
 *   wrong otherwise. The kernels do not: mul and the conjugates check nothing (NaN in, NaN out);
 *   transformPoint and toMatrix4 read any σ with a ≠ 0 as the motion of dualQuatNormalize(σ) and
 *   throw only for a zero or non-finite real part.
 * - Every function returns a fresh value or writes and returns `out` (its last argument), which may
 *   alias an input.
 */
import { mat3Det } from './mat';
import { maxAbs4, unitByMax } from './quat-internal';
import { fromRotationMatrix3, rotationMatrix3 } from './quat-matrix';
import * as tolerances from './tolerances';
import { ISOMETRY_ORTHO_EPS } from './tolerances';
import type { MatLike, MutMat, MutQuat, MutVec3, Quat, Vec3 } from './types';

/** A dual quaternion σ = a + ε b as [a0, a1, a2, a3, b0, b1, b2, b3] (real part, then dual part). */
export type DualQuat = readonly [number, number, number, number, number, number, number, number];
/** A writable dual quaternion, for `out` arguments (and what functions return). */
export type MutDualQuat = [number, number, number, number, number, number, number, number];

/** A rigid motion x ↦ R_q x + t as its rotation (unit q, a0 ≥ 0 not promised) and translation. */
export interface RotationTranslation {
  rotation: MutQuat;
  translation: MutVec3;
}

/**
 * How far from unit a dual quaternion may be for the functions that read it as a motion:
 * ||a|² − 1| and |a·b|/max(1, |b|) at most this. Loose enough for float32 data (gl-matrix's storage
 * rounds to ~6e-8) and for long chains of products; a σ outside it is not a rigid motion and is
 * refused with a RangeError that says to normalise it. The same value as precision.ts's unit check.
 */
export const DUAL_QUAT_UNIT_EPS = 1e-6;

/** Default largest component difference between σ and ±τ that `sameMotion` still calls one motion. */
export const DUAL_QUAT_SAME_EPS = 1e-9;

// Module-local copies of the thresholds: the hot paths read a local constant, not an imported binding.
// Bound to locals, as in quat.ts (V8 folds a module-local const into the hot comparisons).
const { HUGE_SQ: HUGE, TINY_SQ: TINY } = tolerances;
const UNIT_EPS = DUAL_QUAT_UNIT_EPS;
const ORTHO_EPS = ISOMETRY_ORTHO_EPS;

// Scratch (module level, never returned).
const _q: MutQuat = [0, 0, 0, 0];
const _s: MutDualQuat = [0, 0, 0, 0, 0, 0, 0, 0];
const _v: MutVec3 = [0, 0, 0];
const _m3 = new Float64Array(9);

const newDualQuat = (): MutDualQuat => [0, 0, 0, 0, 0, 0, 0, 0];

/**
 * Throws unless σ is a finite unit dual quaternion: ||a|² − 1| ≤ DUAL_QUAT_UNIT_EPS and
 * |a·b| ≤ DUAL_QUAT_UNIT_EPS·max(1, |b|). The RangeError names `fn` and what was wrong.
 * @internal used by the dual-quaternion files; not part of the lecture.
 */
export function assertUnitDualQuat(fn: string, s: DualQuat, name = 'the dual quaternion'): void {
  const aa = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
  const bb = s[4] * s[4] + s[5] * s[5] + s[6] * s[6] + s[7] * s[7];
  if (!(aa + bb < Infinity)) {
    for (let i = 0; i < 8; i++)
      if (!Number.isFinite(s[i])) throw new RangeError(`${fn}: ${name} has a non-finite component`);
  }
  const ab = s[0] * s[4] + s[1] * s[5] + s[2] * s[6] + s[3] * s[7];
  if (!(Math.abs(aa - 1) <= UNIT_EPS)) {
    if (maxAbs4(s[0], s[1], s[2], s[3]) === 0)
      throw new RangeError(`${fn}: ${name} has a zero real part, so it is no rigid motion`);
    throw new RangeError(
      `${fn}: ${name} is not unit (|a|² = ${aa}, not 1): normalise it (dualQuatNormalize)`,
    );
  }
  if (!(Math.abs(ab) <= UNIT_EPS * Math.max(1, Math.sqrt(bb))))
    throw new RangeError(`${fn}: ${name} is not unit (a·b = ${ab}, not 0): normalise it (dualQuatNormalize)`);
}

/** σ/max|a_i| into _s (the same motion, |a|² in [1, 4]); throws for a zero or non-finite real part. */
function rescaledDual(fn: string, s: DualQuat): MutDualQuat {
  const m = maxAbs4(s[0], s[1], s[2], s[3]);
  if (!(m < Infinity)) throw new RangeError(`${fn}: the dual quaternion has a non-finite component`);
  if (m === 0)
    throw new RangeError(`${fn}: the dual quaternion has a zero real part, so it is no rigid motion`);
  for (let i = 0; i < 8; i++) _s[i] = s[i] / m;
  return _s;
}

/**
 * The unit dual quaternion of x ↦ R_q x + t: σ = q + ε ½ t q, with t = (0, t) pure, so
 * b = ½ (−t·x, a0 t + t × x) for q = (a0, x). A non-unit q is normalised (q and λq are one rotation).
 * Lecture 2.2 (R_q), 2.1 b (T(x) = A x + v).
 * @throws RangeError for a zero or non-finite q, or a non-finite t.
 */
export function dualQuatFromRotationTranslation(
  q: Quat,
  t: Vec3,
  out: MutDualQuat = newDualQuat(),
): MutDualQuat {
  const t0 = 0.5 * t[0];
  const t1 = 0.5 * t[1];
  const t2 = 0.5 * t[2];
  if (!Number.isFinite(t0 + t1 + t2))
    throw new RangeError('dualQuatFromRotationTranslation: the translation has a non-finite component');
  unitByMax('dualQuatFromRotationTranslation', q, 'is not a rotation', _q);
  const a0 = _q[0];
  const a1 = _q[1];
  const a2 = _q[2];
  const a3 = _q[3];
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = -(t0 * a1 + t1 * a2 + t2 * a3);
  out[5] = a0 * t0 + (t1 * a3 - t2 * a2);
  out[6] = a0 * t1 + (t2 * a1 - t0 * a3);
  out[7] = a0 * t2 + (t0 * a2 - t1 * a1);
  return out;
}

/**
 * The rotation q = a and the translation t = 2 b ā = 2 (a0 y − b0 x + x × y) of a unit
 * σ = a + ε b, a = (a0, x), b = (b0, y): the inverse of dualQuatFromRotationTranslation (q as stored,
 * so −σ gives −q and the same t).
 * @throws RangeError unless σ is a finite unit dual quaternion (DUAL_QUAT_UNIT_EPS).
 */
export function dualQuatToRotationTranslation(
  s: DualQuat,
  out: RotationTranslation = { rotation: [0, 0, 0, 0], translation: [0, 0, 0] },
): RotationTranslation {
  assertUnitDualQuat('dualQuatToRotationTranslation', s);
  const a0 = s[0];
  const a1 = s[1];
  const a2 = s[2];
  const a3 = s[3];
  const b0 = s[4];
  const b1 = s[5];
  const b2 = s[6];
  const b3 = s[7];
  const r = out.rotation;
  const t = out.translation;
  r[0] = a0;
  r[1] = a1;
  r[2] = a2;
  r[3] = a3;
  t[0] = 2 * (a0 * b1 - b0 * a1 + (a2 * b3 - a3 * b2));
  t[1] = 2 * (a0 * b2 - b0 * a2 + (a3 * b1 - a1 * b3));
  t[2] = 2 * (a0 * b3 - b0 * a3 + (a1 * b2 - a2 * b1));
  return out;
}

/**
 * The product στ = (a + ε b)(c + ε d) = ac + ε (ad + bc), Hamilton products (Lecture 1.1): the motion
 * of τ followed by that of σ (M_στ = M_σ M_τ). Unit times unit is unit. Not checked.
 */
export function dualQuatMul(s: DualQuat, u: DualQuat, out: MutDualQuat = newDualQuat()): MutDualQuat {
  const a0 = s[0];
  const a1 = s[1];
  const a2 = s[2];
  const a3 = s[3];
  const b0 = s[4];
  const b1 = s[5];
  const b2 = s[6];
  const b3 = s[7];
  const c0 = u[0];
  const c1 = u[1];
  const c2 = u[2];
  const c3 = u[3];
  const d0 = u[4];
  const d1 = u[5];
  const d2 = u[6];
  const d3 = u[7];
  out[0] = a0 * c0 - a1 * c1 - a2 * c2 - a3 * c3;
  out[1] = a0 * c1 + a1 * c0 + a2 * c3 - a3 * c2;
  out[2] = a0 * c2 - a1 * c3 + a2 * c0 + a3 * c1;
  out[3] = a0 * c3 + a1 * c2 - a2 * c1 + a3 * c0;
  out[4] = a0 * d0 - a1 * d1 - a2 * d2 - a3 * d3 + (b0 * c0 - b1 * c1 - b2 * c2 - b3 * c3);
  out[5] = a0 * d1 + a1 * d0 + a2 * d3 - a3 * d2 + (b0 * c1 + b1 * c0 + b2 * c3 - b3 * c2);
  out[6] = a0 * d2 - a1 * d3 + a2 * d0 + a3 * d1 + (b0 * c2 - b1 * c3 + b2 * c0 + b3 * c1);
  out[7] = a0 * d3 + a1 * d2 - a2 * d1 + a3 * d0 + (b0 * c3 + b1 * c2 - b2 * c1 + b3 * c0);
  return out;
}

/**
 * The quaternion conjugate of both parts, σ̄ = ā + ε b̄ (gl-matrix's quat2.conjugate): for a unit σ
 * it is the inverse, σ σ̄ = 1 (the reverse motion), since a b̄ + b ā = 2 a·b = 0. Lecture 1.1 (q̄).
 */
export function dualQuatConj(s: DualQuat, out: MutDualQuat = newDualQuat()): MutDualQuat {
  out[0] = s[0];
  out[1] = -s[1];
  out[2] = -s[2];
  out[3] = -s[3];
  out[4] = s[4];
  out[5] = -s[5];
  out[6] = -s[6];
  out[7] = -s[7];
  return out;
}

/**
 * The dual-number conjugate σ° = a − ε b (the sign of ε flipped, the parts not conjugated). Together
 * with the quaternion conjugate it gives the sandwich that moves points: for x̂ = 1 + ε x,
 * σ x̂ (σ̄)° = 1 + ε (R_a x + t), (σ̄)° = ā − ε b̄ (see dualQuatTransformPoint).
 */
export function dualQuatDualConj(s: DualQuat, out: MutDualQuat = newDualQuat()): MutDualQuat {
  out[0] = s[0];
  out[1] = s[1];
  out[2] = s[2];
  out[3] = s[3];
  out[4] = -s[4];
  out[5] = -s[5];
  out[6] = -s[6];
  out[7] = -s[7];
  return out;
}

/**
 * The point σ moves x to: x ↦ R_a x + t, the ε part of the sandwich σ (1 + ε x) (σ̄)° with both
 * conjugates (quaternion and dual), t = 2 b ā. Computed directly as
 * x + k (a0 (x⃗×x) + x⃗×(x⃗×x)) + k (a0 y − b0 x⃗ + x⃗ × y), k = 2/|a|², for a = (a0, x⃗), b = (b0, y):
 * exact for a non-unit σ too (the motion of dualQuatNormalize(σ)). Theorem 2.1, Lecture 2.1 b.
 * @throws RangeError for a zero or non-finite real part (only checked off the fast path).
 */
export function dualQuatTransformPoint(s: DualQuat, x: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const a0 = s[0];
  const a1 = s[1];
  const a2 = s[2];
  const a3 = s[3];
  const n2 = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  if (!(n2 >= TINY && n2 <= HUGE))
    return dualQuatTransformPoint(rescaledDual('dualQuatTransformPoint', s), x, out);
  const k = 2 / n2;
  const b0 = s[4];
  const b1 = s[5];
  const b2 = s[6];
  const b3 = s[7];
  const v0 = x[0];
  const v1 = x[1];
  const v2 = x[2];
  const c0 = a2 * v2 - a3 * v1;
  const c1 = a3 * v0 - a1 * v2;
  const c2 = a1 * v1 - a2 * v0;
  out[0] = v0 + k * (a0 * c0 + a2 * c2 - a3 * c1 + (a0 * b1 - b0 * a1 + (a2 * b3 - a3 * b2)));
  out[1] = v1 + k * (a0 * c1 + a3 * c0 - a1 * c2 + (a0 * b2 - b0 * a2 + (a3 * b1 - a1 * b3)));
  out[2] = v2 + k * (a0 * c2 + a1 * c1 - a2 * c0 + (a0 * b3 - b0 * a3 + (a1 * b2 - a2 * b1)));
  return out;
}

/**
 * The unit dual quaternion of the same motion: σ/‖σ‖ with the dual norm ‖σ‖ = |a| + ε a·b/|a|, i.e.
 * a' = a/|a| and b' = b/|a| − (a'·b/|a|) a', so |a'| = 1 and a'·b' = 0 (gl-matrix's quat2.normalize).
 * The motion x ↦ R_a x + 2 Vec(b a⁻¹) is unchanged. Robust for tiny and huge a (divided by max|a_i|).
 * @throws RangeError for a zero real part or a non-finite component.
 */
export function dualQuatNormalize(s: DualQuat, out: MutDualQuat = newDualQuat()): MutDualQuat {
  const fn = 'dualQuatNormalize';
  if (!Number.isFinite(s[4] + s[5] + s[6] + s[7]))
    throw new RangeError(`${fn}: the dual quaternion has a non-finite component`);
  const r = rescaledDual(fn, s);
  const a0 = r[0];
  const a1 = r[1];
  const a2 = r[2];
  const a3 = r[3];
  const k = 1 / Math.sqrt(a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3);
  const u0 = a0 * k;
  const u1 = a1 * k;
  const u2 = a2 * k;
  const u3 = a3 * k;
  const b0 = r[4] * k;
  const b1 = r[5] * k;
  const b2 = r[6] * k;
  const b3 = r[7] * k;
  const ab = u0 * b0 + u1 * b1 + u2 * b2 + u3 * b3;
  out[0] = u0;
  out[1] = u1;
  out[2] = u2;
  out[3] = u3;
  out[4] = b0 - ab * u0;
  out[5] = b1 - ab * u1;
  out[6] = b2 - ab * u2;
  out[7] = b3 - ab * u3;
  return out;
}

/**
 * The 4x4 of σ's motion in the lecture's layout, [[1, 0], [t, R_a]] with t = 2 b ā/|a|² (Lecture 2.1
 * b; docs/lecture-notes.md §0): what dualQuatTransformPoint does, as a matrix. Valid for a non-unit σ
 * (the motion of dualQuatNormalize(σ)).
 * @throws RangeError for a zero or non-finite real part.
 */
export function dualQuatToMatrix4(s: DualQuat): number[];
export function dualQuatToMatrix4<T extends MutMat>(s: DualQuat, out: T): T;
export function dualQuatToMatrix4<T extends MutMat>(s: DualQuat, out?: T): T {
  const o = (out ?? new Array<number>(16).fill(0)) as T;
  const r = rescaledDual('dualQuatToMatrix4', s);
  const a0 = r[0];
  const a1 = r[1];
  const a2 = r[2];
  const a3 = r[3];
  const b0 = r[4];
  const b1 = r[5];
  const b2 = r[6];
  const b3 = r[7];
  const k = 2 / (a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3);
  _q[0] = a0;
  _q[1] = a1;
  _q[2] = a2;
  _q[3] = a3;
  rotationMatrix3(_q, _m3);
  o[0] = 1;
  o[1] = 0;
  o[2] = 0;
  o[3] = 0;
  o[4] = k * (a0 * b1 - b0 * a1 + (a2 * b3 - a3 * b2));
  o[8] = k * (a0 * b2 - b0 * a2 + (a3 * b1 - a1 * b3));
  o[12] = k * (a0 * b3 - b0 * a3 + (a1 * b2 - a2 * b1));
  for (let i = 0; i < 3; i++) {
    o[5 + 4 * i] = _m3[3 * i];
    o[6 + 4 * i] = _m3[3 * i + 1];
    o[7 + 4 * i] = _m3[3 * i + 2];
  }
  return o;
}

/**
 * The unit dual quaternion (a0 ≥ 0) of the orientation-preserving isometry m = [[1, 0], [v, A]]
 * (lecture layout): q from A by Shepperd's method (fromRotationMatrix3, stable at π), then
 * σ = q + ε ½ v q. Lecture 2.1 b, g.
 * @throws RangeError unless m is a finite isometry matrix (first row (1, 0, 0, 0), AᵀA = I within
 * ISOMETRY_ORTHO_EPS) with det A = +1.
 */
export function dualQuatFromMatrix4(m: MatLike, out: MutDualQuat = newDualQuat()): MutDualQuat {
  const fn = 'dualQuatFromMatrix4';
  if (m.length < 16) throw new RangeError(`${fn}: a 4x4 matrix needs 16 numbers, got ${m.length}`);
  for (let i = 0; i < 16; i++)
    if (!Number.isFinite(m[i])) throw new RangeError(`${fn}: the matrix has a non-finite entry at ${i}`);
  if (Math.abs(m[0] - 1) + Math.abs(m[1]) + Math.abs(m[2]) + Math.abs(m[3]) > ORTHO_EPS)
    throw new RangeError(`${fn}: the first row of an isometry matrix must be (1, 0, 0, 0) (lecture layout)`);
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) _m3[3 * r + c] = m[5 + 4 * r + c];
  for (let r = 0; r < 3; r++) {
    for (let c = r; c < 3; c++) {
      const g = _m3[r] * _m3[c] + _m3[3 + r] * _m3[3 + c] + _m3[6 + r] * _m3[6 + c];
      if (Math.abs(g - (r === c ? 1 : 0)) > ORTHO_EPS)
        throw new RangeError(`${fn}: the linear block A is not orthogonal (AᵀA ≠ I), so this is no isometry`);
    }
  }
  if (mat3Det(_m3) < 0)
    throw new RangeError(
      `${fn}: the isometry reverses orientation (det A = −1): no dual quaternion moves so`,
    );
  fromRotationMatrix3(_m3, _q);
  _v[0] = m[4];
  _v[1] = m[8];
  _v[2] = m[12];
  return dualQuatFromRotationTranslation(_q, _v, out);
}

/**
 * True when σ and τ are one motion: max_i |σ_i − s τ_i| ≤ eps with s = ±1 the sign of a·c (real
 * parts; + on the tie), since σ and −σ are one motion (Lecture 2.2 for q and −q). Componentwise, so
 * eps is a length for the dual part (half a translation) and about half an angle for the real part.
 */
export function sameMotion(s: DualQuat, u: DualQuat, eps: number = DUAL_QUAT_SAME_EPS): boolean {
  const sg = s[0] * u[0] + s[1] * u[1] + s[2] * u[2] + s[3] * u[3] < 0 ? -1 : 1;
  let d = 0;
  for (let i = 0; i < 8; i++) {
    const e = Math.abs(s[i] - sg * u[i]);
    if (!(e <= d)) d = e; // NaN propagates
  }
  return d <= eps;
}
