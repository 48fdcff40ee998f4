/**
 * Stereographic projection S³ → ℝ³ from the pole −1 onto the hyperplane a0 = 0 (Lecture 2.1's
 * "stereographic projection(s)", docs/lecture-notes.md §3.11, §4.10): p(q) = x/(1 + a0) = tan(θ/4) u for
 * q = (cos θ/2, sin θ/2 u), the modified Rodrigues parameters. p(−q) = −p(q)/|p(q)|².
 */
import type { Complex, MutComplex } from './complex';
import { copy4 } from './copy4';
import type { MutQuat, MutVec3, Quat, Vec3 } from './types';
import * as quat from './quat';
import * as internal from './quat-internal';
import { shortestTurn } from './turn';
import { hypot3 } from './vec3';

// Module-local bindings of the kernels' helpers: a dev-server or test transform may turn an imported
// binding into a getter call on every use, and these run per point of a frame.
const { checkedMax, unit3, unitByMax } = internal;
const { conj, rotate } = quat;
const NORTH: Vec3 = [0, 0, 1];
/** The half turn's axis for the pole −N. */
const I_AXIS: Vec3 = [1, 0, 0];

const _u: MutQuat = [0, 0, 0, 0];
const _v: MutVec3 = [0, 0, 0];

/**
 * p(q) = x/(1 + a0) for q/|q| = (a0, x) on S³ (a non-unit q is first normalised: the point of S³ on
 * its ray), projected from the pole −1. Accurate near the pole: for a0 < 0 it uses the equal
 * x(1 − a0)/|x|² (since 1 − a0² = |x|² on S³), whose relative error stays ~1e-16 where x/(1 + a0)
 * loses digits (docs/lecture-notes.md §4.10). Returns `null` exactly at the pole (x = 0, a0 < 0: the point at
 * infinity). Lecture 2.1; docs/lecture-notes.md §3.11.
 * @throws RangeError for the zero quaternion or a non-finite one.
 */
export function stereographic(q: Quat, out: MutVec3 = [0, 0, 0]): MutVec3 | null {
  const u = unitByMax('stereographic', q, 'is not a point of S³', _u);
  const a0 = u[0];
  let x = u[1];
  let y = u[2];
  let z = u[3];
  let f: number;
  if (a0 >= 0) {
    f = 1 / (1 + a0);
  } else {
    // x(1 − a0)/|x|², written as (x/|x|)·((1 − a0)/|x|) so that a tiny |x| does not underflow
    const l = hypot3(x, y, z);
    if (l === 0) return null;
    x /= l;
    y /= l;
    z /= l;
    f = (1 - a0) / l;
  }
  out[0] = x * f;
  out[1] = y * f;
  out[2] = z * f;
  return out;
}

/**
 * The inverse projection ℝ³ → S³ ∖ {−1}: q(p) = ((1 − |p|²)/(1 + |p|²), 2p/(1 + |p|²)), a unit
 * quaternion; computed without overflow for huge |p| (divided by max|p_i| first). `null` (the point
 * at infinity, what `stereographic` returns at the pole) maps to the pole −1 = (−1, 0, 0, 0), so
 * inverseStereographic(stereographic(q)) = q/|q| everywhere. A non-finite component also counts
 * as the point at infinity. Lecture 2.1; docs/lecture-notes.md §3.11.
 */
export function inverseStereographic(p: Vec3 | null, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  if (p === null || !(Math.abs(p[0]) < Infinity && Math.abs(p[1]) < Infinity && Math.abs(p[2]) < Infinity)) {
    if (p !== null && (p[0] !== p[0] || p[1] !== p[1] || p[2] !== p[2]))
      throw new RangeError('inverseStereographic: the point has a NaN component');
    return copy4(-1, 0, 0, 0, out);
  }
  const p0 = p[0];
  const p1 = p[1];
  const p2 = p[2];
  const m = Math.max(Math.abs(p0), Math.abs(p1), Math.abs(p2));
  if (m <= 1) {
    const r2 = p0 * p0 + p1 * p1 + p2 * p2;
    const k = 1 / (1 + r2);
    out[0] = (1 - r2) * k;
    out[1] = 2 * p0 * k;
    out[2] = 2 * p1 * k;
    out[3] = 2 * p2 * k;
    return out;
  }
  // Divide numerator and denominator by m²: with w = p/m, i = 1/m,
  // a0 = (i² − |w|²)/(i² + |w|²), x = 2 i w/(i² + |w|²).
  const inv = 1 / m;
  const w0 = p0 * inv;
  const w1 = p1 * inv;
  const w2 = p2 * inv;
  const w2s = w0 * w0 + w1 * w1 + w2 * w2;
  const i2 = inv * inv;
  const k = 1 / (i2 + w2s);
  out[0] = (i2 - w2s) * k;
  out[1] = 2 * inv * w0 * k;
  out[2] = 2 * inv * w1 * k;
  out[3] = 2 * inv * w2 * k;
  return out;
}

// ---------------------------------------------------------------------------------------------
// The lower rungs of the ladder: S¹ → ℝ and S² → ℂ from the north pole (Lecture 2.1's
// "stereographic projection(s)"; docs/lecture-notes.md, claim table item 2.1 and §3.13)
// ---------------------------------------------------------------------------------------------

/** A circle or a line of the plane ℂ (what a circle of S² becomes under `stereographicS2`). */
export type PlaneCurve =
  | { readonly kind: 'circle'; readonly centre: MutComplex; readonly radius: number }
  | { readonly kind: 'line'; readonly point: MutComplex; readonly direction: MutComplex };

const _x: MutVec3 = [0, 0, 0];

/** Below this |n₃ − d| a circle of S² counts as passing through N: its image is a line. */
export const THROUGH_POLE_EPS = 1e-14;

/**
 * S¹ → ℝ from the pole N = (0, 1) onto the line x₂ = 0: p(x₁, x₂) = x₁/(1 − x₂) (a non-unit
 * point is first scaled onto S¹). Accurate near N: for x₂ > 0 it uses the equal (1 + x₂)/x₁.
 * Returns `null` at N itself (the point at infinity). Lecture 2.1.
 * @throws RangeError for the zero vector or a non-finite component.
 */
export function stereographicS1(x1: number, x2: number): number | null {
  checkedMax(
    'stereographicS1',
    Math.max(Math.abs(x1), Math.abs(x2)),
    'point',
    'the zero vector is not a point of S¹',
  );
  const l = Math.hypot(x1, x2);
  const a = x1 / l;
  const b = x2 / l;
  if (b <= 0) return a / (1 - b);
  if (a === 0) return null;
  return (1 + b) / a;
}

/**
 * ℝ → S¹ ∖ {N}: t ↦ (2t, t² − 1)/(t² + 1); `null` (the point at infinity) maps to N = (0, 1).
 * Lecture 2.1.
 * @throws RangeError for NaN.
 */
export function inverseStereographicS1(t: number | null, out: [number, number] = [0, 0]): [number, number] {
  if (t !== null && Number.isNaN(t)) throw new RangeError('inverseStereographicS1: t is NaN');
  if (t === null || !Number.isFinite(t)) {
    out[0] = 0;
    out[1] = 1;
    return out;
  }
  if (Math.abs(t) <= 1) {
    const k = 1 / (t * t + 1);
    out[0] = 2 * t * k;
    out[1] = (t * t - 1) * k;
  } else {
    const s = 1 / t;
    const k = 1 / (1 + s * s);
    out[0] = 2 * s * k;
    out[1] = (1 - s * s) * k;
  }
  return out;
}

/**
 * S² → ℂ from N = (0, 0, 1) onto the plane x₃ = 0: z = (x₁ + i x₂)/(1 − x₃) (a non-unit point is
 * first scaled onto S²). Accurate near N: for x₃ > 0 it uses the equal (x₁ + i x₂)(1 + x₃)/(x₁² + x₂²).
 * Returns `null` at N (the point at infinity of ℂ). The equator goes to the unit circle, the south
 * pole to 0. Lecture 2.1.
 * @throws RangeError for the zero vector or a non-finite component.
 */
export function stereographicS2(x: Vec3, out: MutComplex = [0, 0]): MutComplex | null {
  const u3 = unit3('stereographicS2', x, 'point', 'the zero vector is not a point of S²', _v);
  const a = u3[0];
  const b = u3[1];
  const c = u3[2];
  if (c <= 0) {
    const k = 1 / (1 - c);
    out[0] = a * k;
    out[1] = b * k;
    return out;
  }
  const r = Math.hypot(a, b);
  if (r === 0) return null;
  const k = (1 + c) / r;
  out[0] = (a / r) * k;
  out[1] = (b / r) * k;
  return out;
}

/**
 * ℂ → S² ∖ {N}: z ↦ (2 Re z, 2 Im z, |z|² − 1)/(|z|² + 1), without overflow for huge |z|; `null`
 * (∞) and a non-finite z map to N = (0, 0, 1). Lecture 2.1.
 * @throws RangeError for a NaN component.
 */
export function inverseStereographicS2(z: Complex | null, out: MutVec3 = [0, 0, 0]): MutVec3 {
  if (z !== null && (Number.isNaN(z[0]) || Number.isNaN(z[1])))
    throw new RangeError('inverseStereographicS2: the point has a NaN component');
  if (z === null || !Number.isFinite(z[0]) || !Number.isFinite(z[1])) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 1;
    return out;
  }
  const u = z[0];
  const v = z[1];
  const m = Math.max(Math.abs(u), Math.abs(v));
  if (m <= 1) {
    const r2 = u * u + v * v;
    const k = 1 / (1 + r2);
    out[0] = 2 * u * k;
    out[1] = 2 * v * k;
    out[2] = (r2 - 1) * k;
    return out;
  }
  const i = 1 / m;
  const wu = u * i;
  const wv = v * i;
  const w2 = wu * wu + wv * wv;
  const k = 1 / (i * i + w2);
  out[0] = 2 * i * wu * k;
  out[1] = 2 * i * wv * k;
  out[2] = (w2 - i * i) * k;
  return out;
}

/**
 * The rotation r (a unit quaternion) that carries the north pole N = (0, 0, 1) to the unit vector
 * `pole` by the shortest turn (about N × pole; a half turn about i when pole = −N). With it the
 * projection from any pole P reads p_P(x) = p(R_r̄ x), onto the plane through 0 perpendicular to P,
 * whose complex coordinate is ζ ↦ R_r(Re ζ, Im ζ, 0). docs/lecture-notes.md, claim table item 2.1.
 * @throws RangeError for a zero or non-finite pole.
 */
export function poleFrame(pole: Vec3, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const u3 = unit3('poleFrame', pole, 'pole', 'the zero vector is not a pole', _v);
  return shortestTurn(NORTH, u3, I_AXIS, out);
}

/**
 * The projection from the pole P = R_r N (r from `poleFrame`) onto the plane through 0 perpendicular
 * to P, in that plane's complex coordinate: p_P(x) = p(R_r̄ x). `null` at P. No allocation.
 * @throws RangeError as `stereographicS2`.
 */
export function stereographicFromPole(r: Quat, x: Vec3, out: MutComplex = [0, 0]): MutComplex | null {
  rotate(conj(r, _rc), x, _x); // R_r̄ x
  return stereographicS2(_x, out);
}
const _rc: MutQuat = [1, 0, 0, 0];

/**
 * The image under `stereographicS2` of the circle {x ∈ S² : n·x = d} (n normalised here, |d| < 1):
 * with x = p⁻¹(z) the plane's equation becomes (n₃ − d)|z|² + 2(n₁ Re z + n₂ Im z) − (n₃ + d) = 0,
 * a circle with centre −(n₁ + i n₂)/(n₃ − d) and radius √(1 − d²)/|n₃ − d|, or, when the circle
 * passes through N (n₃ = d), the line n₁ Re z + n₂ Im z = d. Circles go to circles or lines.
 * Lecture 2.1; docs/lecture-notes.md, claim table item 2.1.
 * @throws RangeError for a zero or non-finite normal, or |d| ≥ |n| (no circle).
 */
export function circleImageS2(normal: Vec3, offset: number): PlaneCurve {
  const m = Math.max(Math.abs(normal[0]), Math.abs(normal[1]), Math.abs(normal[2]));
  if (!(m < Infinity) || !Number.isFinite(offset))
    throw new RangeError('circleImageS2: the plane has a non-finite number');
  if (m === 0) throw new RangeError('circleImageS2: the zero vector is not a normal');
  const l = hypot3(normal[0], normal[1], normal[2]);
  const n1 = normal[0] / l;
  const n2 = normal[1] / l;
  const n3 = normal[2] / l;
  const d = offset / l;
  if (!(Math.abs(d) < 1)) throw new RangeError('circleImageS2: the plane misses the sphere (|d| ≥ 1)');
  const den = n3 - d;
  if (Math.abs(den) <= THROUGH_POLE_EPS) {
    const s = Math.hypot(n1, n2);
    // The foot of the perpendicular from 0 to the line n₁u + n₂v = d, and its direction.
    return {
      kind: 'line',
      point: [(n1 * d) / (s * s), (n2 * d) / (s * s)],
      direction: [-n2 / s, n1 / s],
    };
  }
  return {
    kind: 'circle',
    centre: [-n1 / den, -n2 / den],
    radius: Math.sqrt((1 - d) * (1 + d)) / Math.abs(den),
  };
}
