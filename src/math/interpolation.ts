/**
 * Interpolation of orientations, measured: the angular speed |ω(t)| of SLERP, nlerp and Euler-angle
 * LERP, the total angle each one turns the body through, the plane of S³ that holds the SLERP arc,
 * and (re-exported from precision.ts) a float32 emulation of SLERP for the lecture's "high
 * resolution" disclaimer. Lecture 2.2;
 * docs/lecture-notes.md §1 (the SLERP row) and §4.1–§4.5.
 *
 * Conventions: src/math's (types.ts): scalar-first unit quaternions, Hamilton's product, active
 * rotations. Angular speed: a unit path q(t) turns the body with angular velocity ω, where
 * (0, ω) = 2 q′ q̄ (space frame), so |ω| = 2|q′| for unit q; it is measured in radians per unit of t
 * (per pass from q_s to q_f). The SLERP θ is the S³ angle, half the rotation angle (docs/lecture-notes.md §1, SLERP).
 *
 * Every function here is pure. Those with an `out` write and return it and allocate nothing, so a
 * frame loop may call them.
 */
import { assertUnitish } from './precision';
import { wantsFlip } from './slerp';
import { SLERP_ANTIPODAL_SIN, SLERP_TAYLOR_THETA } from './tolerances';
import type { EulerAngles, EulerOrder, MutQuat, Quat, SlerpOptions } from './types';

/**
 * Which form the lecture's weights α, μ take for given ends (`slerpWeights`): their Taylor series near
 * θ = 0, the circle through qs·i for antipodal ends, the quotient of sines otherwise. (`slerp` itself
 * needs no Taylor series: see slerp.ts.)
 */
export type SlerpRegime = 'general' | 'near-equal' | 'antipodal';

/** The numbers of the lecture's SLERP derivation for one pair of ends. */
export interface SlerpArc {
  /** qs·qf, the ℝ⁴ dot product of the ends as given (before any flip). */
  readonly dot: number;
  /** True when qf was replaced by −qf (shortest arc and qs·qf < 0; not on the tie qs·qf = 0). */
  readonly flipped: boolean;
  /** The S³ angle θ ∈ [0, π] between qs and the (possibly flipped) qf: 2·atan2(|qs − qf|, |qs + qf|). */
  readonly theta: number;
  /** sin θ, computed as slerp computes it: 2|qs − qf||qs + qf|/(|qs − qf|² + |qs + qf|²). */
  readonly sinTheta: number;
  /**
   * `near-equal`: θ < SLERP_TAYLOR_THETA, the weights α, μ come from their Taylor series (no 0/0).
   * `antipodal`: sin θ < SLERP_ANTIPODAL_SIN with θ near π (only without the flip): the path is the
   * great circle through qs·i (as in `slerp`). `general`: the lecture's quotient of sines.
   */
  readonly regime: SlerpRegime;
}

/**
 * The angle and regime of the SLERP from qs to qf, exactly as `slerp` decides them (Lecture 2.2:
 * qs·qf = cos θ). θ is computed with atan2, not arccos, so it is accurate near 0 and never NaN
 * (docs/lecture-notes.md §4.2). Unit ends.
 * @throws RangeError when an end is not a unit quaternion.
 */
export function slerpArc(qs: Quat, qf: Quat, options?: SlerpOptions): SlerpArc {
  assertUnitish('slerpArc', qs);
  assertUnitish('slerpArc', qf);
  const d = qs[0] * qf[0] + qs[1] * qf[1] + qs[2] * qf[2] + qs[3] * qf[3];
  const flipped = wantsFlip(qs, qf, options);
  const sg = flipped ? -1 : 1;
  let dd = 0;
  let ee = 0;
  for (let i = 0; i < 4; i++) {
    const f = sg * qf[i];
    dd += (qs[i] - f) * (qs[i] - f);
    ee += (qs[i] + f) * (qs[i] + f);
  }
  const dl = Math.sqrt(dd);
  const el = Math.sqrt(ee);
  const theta = 2 * Math.atan2(dl, el);
  const sinTheta = dd + ee > 0 ? (2 * dl * el) / (dd + ee) : 0;
  let regime: SlerpRegime = 'general';
  if (theta < SLERP_TAYLOR_THETA) regime = 'near-equal';
  else if (sinTheta < SLERP_ANTIPODAL_SIN) regime = 'antipodal';
  return { dot: d, flipped, theta, sinTheta, regime };
}

/**
 * The lecture's weights at t: α(t) = sin((1 − t)θ)/sin θ and μ(t) = sin(tθ)/sin θ, so that
 * q_t = α qs + μ qf (qf flipped when the arc says so). Below SLERP_TAYLOR_THETA their Taylor series
 * (the limits 1 − t and t at θ = 0). In the antipodal regime the lecture's weights do not exist
 * (sin θ = 0): the path is q_t = cos(πt) qs + sin(πt) qs·i and the cosine and sine are returned.
 * Nearly antipodal ends (sin θ below about 1e-8) make α and μ huge and cancelling: slerp then
 * renormalises α qs + μ qf, so these raw weights are only indicative there.
 * Lecture 2.2 (the linear system for α and μ). Writes [α, μ] into `out`.
 */
export function slerpWeights(arc: SlerpArc, t: number, out: [number, number] = [0, 0]): [number, number] {
  const th = arc.theta;
  if (arc.regime === 'near-equal') {
    const u = 1 - t;
    const th2 = (th * th) / 6;
    out[0] = u * (1 + (1 - u * u) * th2);
    out[1] = t * (1 + (1 - t * t) * th2);
  } else if (arc.regime === 'antipodal') {
    out[0] = Math.cos(Math.PI * t);
    out[1] = Math.sin(Math.PI * t);
  } else {
    out[0] = Math.sin((1 - t) * th) / arc.sinTheta;
    out[1] = Math.sin(t * th) / arc.sinTheta;
  }
  return out;
}

const _v4: MutQuat = [0, 0, 0, 0];

/** v ← unit(v − (v·q) q), for a unit q. */
function orthonormalise(v: MutQuat, q: Quat): void {
  const p = v[0] * q[0] + v[1] * q[1] + v[2] * q[2] + v[3] * q[3];
  for (let i = 0; i < 4; i++) v[i] -= p * q[i];
  const n = Math.hypot(v[0], v[1], v[2], v[3]);
  for (let i = 0; i < 4; i++) v[i] /= n;
}

/**
 * |ω(t)| of SLERP by its derivative. The lecture's q_t = α qs + μ qf is the geodesic
 * q_t = cos(tθ) qs + sin(tθ) v with v the unit part of qf orthogonal to qs, so
 * q′ = θ(−sin(tθ) qs + cos(tθ) v) (the same as α′ qs + μ′ qf, without its cancellation when
 * sin θ is small) and |ω| = 2|q′|: analytically 2θ for every t. SLERP turns the body at a constant
 * rate (Lecture 2.2, "the fastest way"; docs/lecture-notes.md §1, SLERP). Near θ = 0 the derivatives of the Taylor weights;
 * in the antipodal regime the circle through qs·i, of speed 2π. Unit ends.
 */
export function slerpAngularSpeed(qs: Quat, qf: Quat, t: number, options?: SlerpOptions): number {
  const arc = slerpArc(qs, qf, options);
  const th = arc.theta;
  if (arc.regime === 'antipodal') return 2 * Math.PI;
  const sg = arc.flipped ? -1 : 1;
  let s = 0;
  if (arc.regime === 'near-equal') {
    const u = 1 - t;
    const th2 = (th * th) / 6;
    const da = -(1 + (1 - 3 * u * u) * th2);
    const db = 1 + (1 - 3 * t * t) * th2;
    for (let i = 0; i < 4; i++) {
      const c = da * qs[i] + db * sg * qf[i];
      s += c * c;
    }
    return 2 * Math.sqrt(s);
  }
  // v: the unit part of qf orthogonal to qs, Gram–Schmidt twice (w is tiny for nearly antipodal ends).
  const d = sg * arc.dot;
  for (let i = 0; i < 4; i++) _v4[i] = sg * qf[i] - d * qs[i];
  orthonormalise(_v4, qs);
  orthonormalise(_v4, qs);
  const c = Math.cos(t * th);
  const sn = Math.sin(t * th);
  for (let i = 0; i < 4; i++) {
    const x = th * (-sn * qs[i] + c * _v4[i]);
    s += x * x;
  }
  return 2 * Math.sqrt(s);
}

/**
 * |ω(t)| of nlerp, by differentiating the normalised path q = p/|p|, p(t) = (1 − t) qs + t qf:
 * q′ = (p′ − q (q·p′))/|p| with p′ = qf − qs, and |ω| = 2|q′|. Not constant unless θ = 0: fastest
 * in the middle of the arc (Lecture 2.2 compares SLERP with it implicitly; docs/lecture-notes.md §4.2). At the
 * chord's zero (antipodal ends, no flip) the path is ±qs and the speed is 0. Unit ends.
 */
export function nlerpAngularSpeed(qs: Quat, qf: Quat, t: number, options?: SlerpOptions): number {
  const sg = wantsFlip(qs, qf, options) ? -1 : 1;
  const u = 1 - t;
  let n2 = 0;
  let qp = 0;
  for (let i = 0; i < 4; i++) {
    const p = u * qs[i] + t * sg * qf[i];
    n2 += p * p;
    qp += p * (sg * qf[i] - qs[i]);
  }
  if (!(n2 > 1e-24)) return 0;
  const n = Math.sqrt(n2);
  qp /= n; // q·p′ with q = p/|p|
  let s = 0;
  for (let i = 0; i < 4; i++) {
    const p = u * qs[i] + t * sg * qf[i];
    const c = sg * qf[i] - qs[i] - (p / n) * qp;
    s += c * c;
  }
  return (2 * Math.sqrt(s)) / n;
}

const AXIS_INDEX: Record<string, number> = { x: 0, y: 1, z: 2, X: 0, Y: 1, Z: 2 };

/** Rotates v (in place) by angle about coordinate axis `axis` (0, 1, 2), right-hand rule. */
function rotAbout(axis: number, angleRad: number, v: number[]): void {
  const c = Math.cos(angleRad);
  const s = Math.sin(angleRad);
  const a = (axis + 1) % 3;
  const b = (axis + 2) % 3;
  const va = v[a];
  const vb = v[b];
  v[a] = c * va - s * vb;
  v[b] = s * va + c * vb;
}

const _w = [0, 0, 0];
const _e = [0, 0, 0];

/**
 * _w += rate · R_outer R_inner e_axis: the unit vector along coordinate axis `axis`, turned first by
 * angle `innerRad` about `inner` (skipped when inner is −1), then by `outerRad` about `outer`.
 */
function addRate(
  rate: number,
  axis: number,
  inner: number,
  innerRad: number,
  outer: number,
  outerRad: number,
): void {
  _e[0] = 0;
  _e[1] = 0;
  _e[2] = 0;
  _e[axis] = 1;
  if (inner >= 0) rotAbout(inner, innerRad, _e);
  rotAbout(outer, outerRad, _e);
  for (let i = 0; i < 3; i++) _w[i] += rate * _e[i];
}

/**
 * |ω(t)| of Euler-angle LERP: the angles go linearly from `start` to `end` (as given: no unwrapping,
 * which is what interpolating Euler angles does), and ω is the sum of the three angle rates along
 * their axes (the Euler-rate Jacobian). For extrinsic 'abc' (M = R_c(γ) R_b(β) R_a(α), the lecture's
 * 'xyz' is M = Rz(ψ) Ry(φ) Rx(θ), docs/lecture-notes.md §0): ω = γ′ e_c + β′ R_c e_b + α′ R_c R_b e_a; for
 * intrinsic 'ABC' (M = R_A R_B R_C): ω = α′ e_A + β′ R_A e_B + γ′ R_A R_B e_C. For 'xyz' this is
 * |ω|² = θ′² + φ′² + ψ′² − 2 θ′ ψ′ sin φ. Angles in radians, order as src/math's `fromEuler`.
 * Allocation-free. Lecture 2.1 h), 2.2.
 * @throws RangeError for an unknown order.
 */
export function eulerAngularSpeed(
  start: EulerAngles,
  end: EulerAngles,
  t: number,
  order: EulerOrder = 'xyz',
): number {
  if (typeof order !== 'string' || order.length !== 3 || !(order[0] in AXIS_INDEX))
    throw new RangeError(`eulerAngularSpeed: unknown Euler order ${String(order)}`);
  const extrinsic = order === order.toLowerCase();
  const ax0 = AXIS_INDEX[order[0]];
  const ax1 = AXIS_INDEX[order[1]];
  const ax2 = AXIS_INDEX[order[2]];
  const a1 = start[1] + t * (end[1] - start[1]);
  const a0 = start[0] + t * (end[0] - start[0]);
  const a2 = start[2] + t * (end[2] - start[2]);
  const r0 = end[0] - start[0];
  const r1 = end[1] - start[1];
  const r2 = end[2] - start[2];
  _w[0] = 0;
  _w[1] = 0;
  _w[2] = 0;
  if (extrinsic) {
    // γ′ e_c + β′ R_c e_b + α′ R_c R_b e_a
    _w[ax2] += r2;
    addRate(r1, ax1, -1, 0, ax2, a2);
    addRate(r0, ax0, ax1, a1, ax2, a2);
  } else {
    // α′ e_A + β′ R_A e_B + γ′ R_A R_B e_C
    _w[ax0] += r0;
    addRate(r1, ax1, -1, 0, ax0, a0);
    addRate(r2, ax2, ax1, a1, ax0, a0);
  }
  return Math.sqrt(_w[0] * _w[0] + _w[1] * _w[1] + _w[2] * _w[2]);
}

/**
 * ∫₀¹ f(t) dt by composite Simpson's rule on `intervals` (even, ≥ 2) intervals: the total angle a
 * path turns the body through is ∫₀¹ |ω(t)| dt (radians). For SLERP it is 2θ, the rotation angle
 * between the ends.
 * @throws RangeError for an odd or too small interval count.
 */
export function integrate01(f: (t: number) => number, intervals = 128): number {
  if (!(Number.isInteger(intervals) && intervals >= 2 && intervals % 2 === 0))
    throw new RangeError(`integrate01: the interval count must be an even integer ≥ 2 (got ${intervals})`);
  const h = 1 / intervals;
  let s = f(0) + f(1);
  for (let k = 1; k < intervals; k++) s += (k % 2 === 1 ? 4 : 2) * f(k * h);
  return (s * h) / 3;
}

// ---------------------------------------------------------------------------------------------
// The plane of S³ that holds the SLERP arc
// ---------------------------------------------------------------------------------------------

/** An orthonormal pair of ℝ⁴ spanning the plane through 0, qs and qf. */
export interface GreatCircleBasis {
  /** e1 = qs. */
  readonly e1: MutQuat;
  /** e2 ⊥ e1, on qf's side: qf = cos θ₀ e1 + sin θ₀ e2 with θ₀ = arccos(qs·qf) ∈ [0, π]. */
  readonly e2: MutQuat;
}

/**
 * The plane of ℝ⁴ through 0, qs and qf cuts S³ in the great circle the SLERP path runs on (both for
 * qf and −qf, which lie on it). e1 = qs, e2 = the unit part of qf orthogonal to qs. When qf = ±qs the
 * plane is not unique (|qf − (qs·qf) qs| < SLERP_ANTIPODAL_SIN); then e2 = qs·i = (−a1, a0, a3, −a2), the circle slerp follows for antipodal
 * ends. Lecture 2.2. Unit ends.
 */
export function greatCircleBasis(qs: Quat, qf: Quat): GreatCircleBasis {
  assertUnitish('greatCircleBasis', qs);
  assertUnitish('greatCircleBasis', qf);
  const d = qs[0] * qf[0] + qs[1] * qf[1] + qs[2] * qf[2] + qs[3] * qf[3];
  const w: MutQuat = [qf[0] - d * qs[0], qf[1] - d * qs[1], qf[2] - d * qs[2], qf[3] - d * qs[3]];
  let n = Math.hypot(w[0], w[1], w[2], w[3]);
  // |w| = sin of the angle between qs and qf: the same test slerp uses for antipodal ends.
  if (n < SLERP_ANTIPODAL_SIN) {
    w[0] = -qs[1];
    w[1] = qs[0];
    w[2] = qs[3];
    w[3] = -qs[2];
    n = 1;
  }
  // Re-orthogonalise once against qs for accuracy.
  const d2 = (qs[0] * w[0] + qs[1] * w[1] + qs[2] * w[2] + qs[3] * w[3]) / n;
  for (let i = 0; i < 4; i++) w[i] = w[i] / n - d2 * qs[i];
  const n2 = Math.hypot(w[0], w[1], w[2], w[3]);
  for (let i = 0; i < 4; i++) w[i] /= n2;
  return { e1: [qs[0], qs[1], qs[2], qs[3]], e2: w };
}

/** Coordinates (q·e1, q·e2) of q in the plane of `basis` (its orthogonal projection). Allocation-free. */
export function planeCoordinates(
  basis: GreatCircleBasis,
  q: Quat,
  out: [number, number] = [0, 0],
): [number, number] {
  const { e1, e2 } = basis;
  out[0] = q[0] * e1[0] + q[1] * e1[1] + q[2] * e1[2] + q[3] * e1[3];
  out[1] = q[0] * e2[0] + q[1] * e2[1] + q[2] * e2[2] + q[3] * e2[3];
  return out;
}

// The float32 emulation (mulF32, slerpF32, precisionDrift) is in precision.ts; slerp's kernel
// (slerpRounded) and nlerpSafe are in slerp.ts.
export { mulF32, precisionDrift, slerpF32, type PrecisionDrift } from './precision';
export { nlerpSafe, slerpRounded, type Rounding } from './slerp';
