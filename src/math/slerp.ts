/**
 * Interpolation of orientations on S³: SLERP (Lecture 2.2) and nlerp, for comparison.
 * Conventions: see types.ts. The ends are unit quaternions (points of S³).
 */
import { copy4 } from './copy4';
import * as tolerances from './tolerances';
import type { MutQuat, Quat, SlerpOptions } from './types';

// The thresholds bound to module-local constants of the same names: the hot paths read a local
// constant, not an imported binding (which a dev-server or test transform turns into a getter call
// on every use).
const { SLERP_ACOS_SAFE_DOT, SLERP_ANTIPODAL_SIN, SLERP_RENORMALIZE_SIN } = tolerances;

/**
 * Spherical linear interpolation (Lecture 2.2):
 * q_t = sin((1 − t)θ)/sin θ · qs + sin(tθ)/sin θ · qf, with qs·qf = cos θ (ℝ⁴ dot) and qs, qf unit.
 *
 * - `shortestArc` (default true): qf is replaced by −qf when qs·qf < 0, so the path is the short one
 *   in SO(3) (docs/lecture-notes.md §4.1); on the tie qs·qf = 0 it is not flipped (docs/lecture-notes.md §0). Then q_1 = −qf.
 * - Exact at the ends: t = 0 returns a copy of qs, t = 1 a copy of the (possibly flipped) qf.
 * - Where |qs·qf| < SLERP_ACOS_SAFE_DOT (θ far from 0 and π) the lecture's formula as printed:
 *   θ = arccos(qs·qf), well-conditioned there, and sin θ = √(1 − cos²θ) ≥ 0.71.
 * - Elsewhere θ = 2·atan2(|qs − qf|, |qs + qf|), accurate near 0 and π (arccos(qs·qf) is 0 below
 *   1e-8 and NaN when rounding puts the dot above 1, docs/lecture-notes.md §4.2), evaluated as
 *   2·asin(|qs − qf|/r) or 2·acos(|qs + qf|/r), r = √(|qs − qf|² + |qs + qf|²), whichever argument
 *   is ≤ 1/√2; and q_t is evaluated without dividing by sin θ: e = qs + qf and d = qs − qf are
 *   orthogonal with |e| = 2cos(θ/2), |d| = 2sin(θ/2), so qs = cos(θ/2)ê + sin(θ/2)d̂,
 *   qf = cos(θ/2)ê − sin(θ/2)d̂ and the lecture's q_t (the unique solution of its linear system) is
 *   q_t = cos φ ê + sin φ d̂ with φ = (½ − t)θ: qf = qs gives the constant qs, and a tiny θ needs no
 *   Taylor series and has no 0/0.
 * - qf = −qs with `shortestArc` gives the constant qs (the same rotation, docs/lecture-notes.md §4.3).
 * - qf = −qs with `shortestArc: false` (θ = π, or sin θ < SLERP_ANTIPODAL_SIN): every great circle
 *   through qs passes through −qs, and each of its two halves from qs to −qs has length π, so the
 *   path is not unique. A choice of this lab (the lecture and its notes prescribe none): the circle through
 *   the perpendicular quaternion qs·i = (−a1, a0, a3, −a2), q_t = cos(πt) qs + sin(πt) qs·i, which
 *   stays on S³ (|q_t| = 1). Near θ = π (sin θ < SLERP_RENORMALIZE_SIN) the result is renormalised,
 *   so |q_t| = 1 to rounding everywhere.
 * - t outside [0, 1] extrapolates along the same great circle.
 */
export function slerp(
  qs: Quat,
  qf: Quat,
  t: number,
  options?: SlerpOptions,
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  const s0 = qs[0];
  const s1 = qs[1];
  const s2 = qs[2];
  const s3 = qs[3];
  let f0 = qf[0];
  let f1 = qf[1];
  let f2 = qf[2];
  let f3 = qf[3];
  if ((options === undefined || options.shortestArc !== false) && s0 * f0 + s1 * f1 + s2 * f2 + s3 * f3 < 0) {
    f0 = -f0;
    f1 = -f1;
    f2 = -f2;
    f3 = -f3;
  }
  if (t === 0) {
    out[0] = s0;
    out[1] = s1;
    out[2] = s2;
    out[3] = s3;
    return out;
  }
  if (t === 1) {
    out[0] = f0;
    out[1] = f1;
    out[2] = f2;
    out[3] = f3;
    return out;
  }
  const cosTheta = s0 * f0 + s1 * f1 + s2 * f2 + s3 * f3;
  if (cosTheta > -SLERP_ACOS_SAFE_DOT && cosTheta < SLERP_ACOS_SAFE_DOT) {
    // Away from θ = 0 and θ = π, arccos is well-conditioned (|d acos/dx| ≤ 1/√(1 − 0.7²) < 1.5)
    // and sin θ = √(1 − cos²θ) is far from 0: the lecture's formula as printed, at its cheapest.
    const theta = Math.acos(cosTheta);
    const inv = 1 / Math.sqrt(1 - cosTheta * cosTheta);
    const a = Math.sin((1 - t) * theta) * inv;
    const b = Math.sin(t * theta) * inv;
    out[0] = a * s0 + b * f0;
    out[1] = a * s1 + b * f1;
    out[2] = a * s2 + b * f2;
    out[3] = a * s3 + b * f3;
    return out;
  }
  const d0 = s0 - f0;
  const d1 = s1 - f1;
  const d2 = s2 - f2;
  const d3 = s3 - f3;
  const e0 = s0 + f0;
  const e1 = s1 + f1;
  const e2 = s2 + f2;
  const e3 = s3 + f3;
  const dd = d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
  const ee = e0 * e0 + e1 * e1 + e2 * e2 + e3 * e3;
  if (dd === 0) {
    // qf = qs (after the flip): the constant path
    out[0] = s0;
    out[1] = s1;
    out[2] = s2;
    out[3] = s3;
    return out;
  }
  const dl = Math.sqrt(dd);
  const el = Math.sqrt(ee);
  const den = dd + ee;
  // Near θ = π (|e| < |d|), sin θ = 2|d||e|/(|d|² + |e|²) is compared without dividing;
  // written so that el = 0 (qf = −qs exactly) takes the antipodal branch.
  const sn = 2 * dl * el;
  const far = !(el >= dl);
  if (far && !(sn >= SLERP_ANTIPODAL_SIN * den)) {
    // Antipodal ends: the circle through qs·i (see the doc comment).
    const c = Math.cos(Math.PI * t);
    const s = Math.sin(Math.PI * t);
    out[0] = c * s0 - s * s1;
    out[1] = c * s1 + s * s0;
    out[2] = c * s2 + s * s3;
    out[3] = c * s3 - s * s2;
    return out;
  }
  // θ/2 = atan2(|d|, |e|), taken as asin of the smaller of sin(θ/2) = |d|/r and cos(θ/2) = |e|/r
  // (r = √(|d|² + |e|²) = 2 for unit ends): both ≤ 1/√2, where asin and acos are well-conditioned,
  // and cheaper than atan2.
  const ir = 1 / Math.sqrt(den);
  const phi = (1 - 2 * t) * (dl < el ? Math.asin(dl * ir) : Math.acos(el * ir)); // (½ − t)θ
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const a = c / el;
  const b = s / dl;
  let r0 = a * e0 + b * d0;
  let r1 = a * e1 + b * d1;
  let r2 = a * e2 + b * d2;
  let r3 = a * e3 + b * d3;
  if (far && sn < SLERP_RENORMALIZE_SIN * den) {
    // Nearly antipodal: ê is ill-determined and only nearly ⟂ d̂; renormalise so |q_t| stays 1.
    const k = 1 / Math.sqrt(r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3);
    r0 *= k;
    r1 *= k;
    r2 *= k;
    r3 *= k;
  }
  out[0] = r0;
  out[1] = r1;
  out[2] = r2;
  out[3] = r3;
  return out;
}

/** A rounding applied after every operation: `Math.fround` (float32) or the identity (float64). */
export type Rounding = (x: number) => number;

/**
 * `slerp`'s algorithm, step for step (the same short-arc flip, exact ends, branches and cut-offs:
 * arccos where |cos θ| < SLERP_ACOS_SAFE_DOT, the half-angle form elsewhere, the circle through qs·i
 * below SLERP_ANTIPODAL_SIN, the renormalisation below SLERP_RENORMALIZE_SIN), with `round` applied
 * to the inputs, to every constant and after every operation. With the identity it returns exactly
 * what `slerp` returns, bit for bit (tests/math/interpolation.test.ts holds this on every branch);
 * with `Math.fround` it is `slerpF32` (precision.ts): one algorithm in two precisions. Allocation-free.
 *
 * Written twice on purpose: `slerp` is the float64 hot path, and calling it through this kernel with
 * an identity rounding measured 18% slower when only float64 is used and 8x slower once float32 is
 * used too (the call to `round` is then polymorphic and no longer inlined). So the two stay side by
 * side in this file; a change to one is a change to the other, and the test above fails otherwise.
 */
export function slerpRounded(
  round: Rounding,
  qs: Quat,
  qf: Quat,
  t: number,
  options?: SlerpOptions,
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  const r = round;
  const s0 = r(qs[0]);
  const s1 = r(qs[1]);
  const s2 = r(qs[2]);
  const s3 = r(qs[3]);
  let f0 = r(qf[0]);
  let f1 = r(qf[1]);
  let f2 = r(qf[2]);
  let f3 = r(qf[3]);
  const tt = r(t);
  const flipDot = r(r(r(r(s0 * f0) + r(s1 * f1)) + r(s2 * f2)) + r(s3 * f3));
  if ((options === undefined || options.shortestArc !== false) && flipDot < 0) {
    f0 = -f0;
    f1 = -f1;
    f2 = -f2;
    f3 = -f3;
  }
  if (tt === 0) return copy4(s0, s1, s2, s3, out);
  if (tt === 1) return copy4(f0, f1, f2, f3, out);
  const cosTheta = r(r(r(r(s0 * f0) + r(s1 * f1)) + r(s2 * f2)) + r(s3 * f3));
  const acosSafe = r(SLERP_ACOS_SAFE_DOT);
  if (cosTheta > -acosSafe && cosTheta < acosSafe) {
    // Away from θ = 0 and θ = π, arccos is well-conditioned (|d acos/dx| ≤ 1/√(1 − 0.7²) < 1.5)
    // and sin θ = √(1 − cos²θ) is far from 0: the lecture's formula as printed, at its cheapest.
    const theta = r(Math.acos(cosTheta));
    const inv = r(1 / r(Math.sqrt(r(1 - r(cosTheta * cosTheta)))));
    const a = r(r(Math.sin(r(r(1 - tt) * theta))) * inv);
    const b = r(r(Math.sin(r(tt * theta))) * inv);
    return copy4(
      r(r(a * s0) + r(b * f0)),
      r(r(a * s1) + r(b * f1)),
      r(r(a * s2) + r(b * f2)),
      r(r(a * s3) + r(b * f3)),
      out,
    );
  }
  const d0 = r(s0 - f0);
  const d1 = r(s1 - f1);
  const d2 = r(s2 - f2);
  const d3 = r(s3 - f3);
  const e0 = r(s0 + f0);
  const e1 = r(s1 + f1);
  const e2 = r(s2 + f2);
  const e3 = r(s3 + f3);
  const dd = r(r(r(r(d0 * d0) + r(d1 * d1)) + r(d2 * d2)) + r(d3 * d3));
  const ee = r(r(r(r(e0 * e0) + r(e1 * e1)) + r(e2 * e2)) + r(e3 * e3));
  // qf = qs (after the flip): the constant path
  if (dd === 0) return copy4(s0, s1, s2, s3, out);
  const dl = r(Math.sqrt(dd));
  const el = r(Math.sqrt(ee));
  const den = r(dd + ee);
  // Near θ = π (|e| < |d|), sin θ = 2|d||e|/(|d|² + |e|²) is compared without dividing;
  // written so that el = 0 (qf = −qs exactly) takes the antipodal branch.
  const sn = r(r(2 * dl) * el);
  const far = !(el >= dl);
  if (far && !(sn >= r(r(SLERP_ANTIPODAL_SIN) * den))) {
    // Antipodal ends: the circle through qs·i (see slerp's doc comment).
    const pt = r(r(Math.PI) * tt);
    const c = r(Math.cos(pt));
    const s = r(Math.sin(pt));
    return copy4(
      r(r(c * s0) - r(s * s1)),
      r(r(c * s1) + r(s * s0)),
      r(r(c * s2) + r(s * s3)),
      r(r(c * s3) - r(s * s2)),
      out,
    );
  }
  // θ/2 = atan2(|d|, |e|), taken as asin of the smaller of sin(θ/2) = |d|/r and cos(θ/2) = |e|/r
  // (r = √(|d|² + |e|²) = 2 for unit ends): both ≤ 1/√2, where asin and acos are well-conditioned,
  // and cheaper than atan2. φ = (½ − t)θ.
  const ir = r(1 / r(Math.sqrt(den)));
  const phi = r(r(1 - r(2 * tt)) * (dl < el ? r(Math.asin(r(dl * ir))) : r(Math.acos(r(el * ir)))));
  const c = r(Math.cos(phi));
  const s = r(Math.sin(phi));
  const a = r(c / el);
  const b = r(s / dl);
  let r0 = r(r(a * e0) + r(b * d0));
  let r1 = r(r(a * e1) + r(b * d1));
  let r2 = r(r(a * e2) + r(b * d2));
  let r3 = r(r(a * e3) + r(b * d3));
  if (far && sn < r(r(SLERP_RENORMALIZE_SIN) * den)) {
    // Nearly antipodal: ê is ill-determined and only nearly ⟂ d̂; renormalise so |q_t| stays 1.
    const k = r(1 / r(Math.sqrt(r(r(r(r(r0 * r0) + r(r1 * r1)) + r(r2 * r2)) + r(r3 * r3)))));
    r0 = r(r0 * k);
    r1 = r(r1 * k);
    r2 = r(r2 * k);
    r3 = r(r3 * k);
  }
  return copy4(r0, r1, r2, r3, out);
}

/** Whether SLERP flips qf to −qf: the short arc asked for and qs·qf < 0 (not on the tie). */
export function wantsFlip(qs: Quat, qf: Quat, options?: SlerpOptions): boolean {
  return (
    (options === undefined || options.shortestArc !== false) &&
    qs[0] * qf[0] + qs[1] * qf[1] + qs[2] * qf[2] + qs[3] * qf[3] < 0
  );
}

/**
 * Normalised linear interpolation, for comparison with SLERP (Lecture 2.2):
 * q_t = ((1 − t) qs + t qf)/|(1 − t) qs + t qf|, with the same short-arc flip and end rules as `slerp`
 * (exact copies at t = 0 and 1). It follows the same great-circle arc as slerp but not at constant
 * speed (docs/lecture-notes.md §4.2: for qs·qf > SLERP_NLERP_DOT it deviates ≤ 1e-6 rad).
 * @throws RangeError when the chord passes through 0 (qf = −qs with `shortestArc: false`, at t = ½).
 */
export function nlerp(
  qs: Quat,
  qf: Quat,
  t: number,
  options?: SlerpOptions,
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  if (chord(qs, qf, t, options, out, 1e-300)) return out;
  throw new RangeError('nlerp: the chord between the ends passes through 0 (antipodal ends, no direction)');
}

/**
 * nlerp that never throws: like `nlerp` (same flip and end rules), except where the chord
 * (1 − t) qs + t qf passes through 0 (qf = −qs without the flip, t = ½), where it returns qs: on both
 * sides of that instant the path is ±qs, one rotation, so the body does not move. Allocation-free.
 */
export function nlerpSafe(
  qs: Quat,
  qf: Quat,
  t: number,
  options?: SlerpOptions,
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  return chord(qs, qf, t, options, out, 1e-24) ? out : copy4(qs[0], qs[1], qs[2], qs[3], out);
}

/**
 * The point of nlerp into `out` (the short-arc flip, exact copies at t = 0 and 1, the normalised
 * chord between), and true; false (out untouched) where |(1 − t) qs + t qf|² ≤ minSq.
 */
function chord(
  qs: Quat,
  qf: Quat,
  t: number,
  options: SlerpOptions | undefined,
  out: MutQuat,
  minSq: number,
): boolean {
  const sg = wantsFlip(qs, qf, options) ? -1 : 1;
  if (t === 0) {
    copy4(qs[0], qs[1], qs[2], qs[3], out);
    return true;
  }
  if (t === 1) {
    copy4(sg * qf[0], sg * qf[1], sg * qf[2], sg * qf[3], out);
    return true;
  }
  const u = 1 - t;
  const ts = t * sg;
  const r0 = u * qs[0] + ts * qf[0];
  const r1 = u * qs[1] + ts * qf[1];
  const r2 = u * qs[2] + ts * qf[2];
  const r3 = u * qs[3] + ts * qf[3];
  const n2 = r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3;
  if (!(n2 > minSq)) return false;
  const k = 1 / Math.sqrt(n2);
  copy4(r0 * k, r1 * k, r2 * k, r3 * k, out);
  return true;
}
