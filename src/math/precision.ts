/**
 * Precision, measured: SLERP evaluated in float32 step for step (`slerpF32`, through `slerpRounded`
 * with Math.fround after every operation), the float32 Hamilton product, and the drift of direct
 * against accumulated evaluation, for the lecture's disclaimer ("if one does not use high
 * resolution, the animation will be defficient"). Lecture 2.2; docs/lecture-notes.md §4.4.
 * Conventions as in interpolation.ts.
 */
import { angleBetween, conj, mul } from './quat';
import { slerp } from './slerp';
import { SLERP_ACOS_SAFE_DOT, SLERP_ANTIPODAL_SIN, SLERP_RENORMALIZE_SIN } from './tolerances';
import type { MutQuat, Quat, SlerpOptions } from './types';

/** Whether SLERP flips qf to −qf: the short arc asked for and qs·qf < 0 (not on the tie). */
export function wantsFlip(qs: Quat, qf: Quat, options?: SlerpOptions): boolean {
  return (
    (options === undefined || options.shortestArc !== false) &&
    qs[0] * qf[0] + qs[1] * qf[1] + qs[2] * qf[2] + qs[3] * qf[3] < 0
  );
}

/** Throws unless q is a unit quaternion to about 1e-6 (the ends of an interpolation). */
export function assertUnitish(fn: string, q: Quat): void {
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(Math.abs(n2 - 1) < 1e-6))
    throw new RangeError(`${fn}: the ends must be unit quaternions (|q|² = ${n2})`);
}

// ---------------------------------------------------------------------------------------------
// float32 emulation: the lecture's "if one does not use high resolution" (docs/lecture-notes.md §4.4)
// ---------------------------------------------------------------------------------------------

const f32 = Math.fround;

/**
 * The Hamilton product computed in float32 (every operation rounded with Math.fround), as a float32
 * renderer would. Lecture 1.1. Allocation-free; `out` may alias an input.
 */
export function mulF32(p: Quat, q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const a0 = f32(p[0]);
  const a1 = f32(p[1]);
  const a2 = f32(p[2]);
  const a3 = f32(p[3]);
  const b0 = f32(q[0]);
  const b1 = f32(q[1]);
  const b2 = f32(q[2]);
  const b3 = f32(q[3]);
  const r0 = f32(f32(f32(f32(a0 * b0) - f32(a1 * b1)) - f32(a2 * b2)) - f32(a3 * b3));
  const r1 = f32(f32(f32(f32(a0 * b1) + f32(a1 * b0)) + f32(a2 * b3)) - f32(a3 * b2));
  const r2 = f32(f32(f32(f32(a0 * b2) - f32(a1 * b3)) + f32(a2 * b0)) + f32(a3 * b1));
  const r3 = f32(f32(f32(f32(a0 * b3) + f32(a1 * b2)) - f32(a2 * b1)) + f32(a3 * b0));
  out[0] = r0;
  out[1] = r1;
  out[2] = r2;
  out[3] = r3;
  return out;
}

/** A rounding applied after every operation: `Math.fround` (float32) or the identity (float64). */
export type Rounding = (x: number) => number;

/**
 * src/math `slerp`'s algorithm, step for step (the same short-arc flip, exact ends, branches and
 * cut-offs: arccos where |cos θ| < SLERP_ACOS_SAFE_DOT, the half-angle form elsewhere, the circle
 * through qs·i below SLERP_ANTIPODAL_SIN, the renormalisation below SLERP_RENORMALIZE_SIN), with
 * `round` applied to the inputs, to every constant and after every operation. With the identity it
 * returns exactly what `slerp` returns, bit for bit (the tests hold this); with `Math.fround` it is
 * `slerpF32`. Allocation-free.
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
  if (dd === 0) return copy4(s0, s1, s2, s3, out);
  const dl = r(Math.sqrt(dd));
  const el = r(Math.sqrt(ee));
  const den = r(dd + ee);
  const sn = r(r(2 * dl) * el);
  const far = !(el >= dl);
  if (far && !(sn >= r(r(SLERP_ANTIPODAL_SIN) * den))) {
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
    const k = r(1 / r(Math.sqrt(r(r(r(r(r0 * r0) + r(r1 * r1)) + r(r2 * r2)) + r(r3 * r3)))));
    r0 = r(r0 * k);
    r1 = r(r1 * k);
    r2 = r(r2 * k);
    r3 = r(r3 * k);
  }
  return copy4(r0, r1, r2, r3, out);
}

function copy4(a: number, b: number, c: number, d: number, out: MutQuat): MutQuat {
  out[0] = a;
  out[1] = b;
  out[2] = c;
  out[3] = d;
  return out;
}

/**
 * SLERP in float32: exactly src/math `slerp`'s algorithm (`slerpRounded` with `Math.fround`), every
 * input, constant and operation rounded to float32 (the transcendental functions correctly rounded),
 * as a float32 renderer would compute it. So the precision figure compares two precisions of one
 * algorithm. Direct evaluation from the keyframes: its error stays at the float32 resolution, a few
 * 1e-7 rad (docs/lecture-notes.md §4.4). Allocation-free.
 */
export function slerpF32(
  qs: Quat,
  qf: Quat,
  t: number,
  options?: SlerpOptions,
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  return slerpRounded(f32, qs, qf, t, options, out);
}

/** The rotation angle between p and q; π (the largest) when p has overflowed or is zero. */
function safeAngle(p: Quat, q: Quat): number {
  const m = Math.max(Math.abs(p[0]), Math.abs(p[1]), Math.abs(p[2]), Math.abs(p[3]));
  return m > 0 && m < Infinity ? angleBetween(p, q) : Math.PI;
}

/** ||q| − 1|, capped at Number.MAX_VALUE so that the report stays finite. */
function normError(q: Quat): number {
  const e = Math.abs(Math.hypot(q[0], q[1], q[2], q[3]) - 1);
  return e <= Number.MAX_VALUE ? e : Number.MAX_VALUE;
}

/** What `precisionDrift` measures, at each checkpoint frame. */
export interface PrecisionDrift {
  /** Frame numbers k (1 … frames) of the checkpoints, log-spaced; t = k / frames. */
  readonly frames: number[];
  /** Rotation angle (rad) between direct float32 slerp at t and the float64 one. */
  readonly direct32: number[];
  /** Rotation angle (rad) between the float32 accumulated q_k = qs·dq^k and float64 slerp at t. */
  readonly accumulated32: number[];
  /** The same, accumulated in float64. */
  readonly accumulated64: number[];
  /** ||q_k| − 1| of the float32 accumulated quaternion. */
  readonly norm32: number[];
  /** ||q_k| − 1| of the float64 accumulated quaternion. */
  readonly norm64: number[];
}

/**
 * Plays the SLERP from qs to qf over `frames` frames two ways and measures the error against float64
 * slerp evaluated directly from the keyframes (the reference): direct float32 evaluation at every
 * checkpoint, and accumulation q ← q·dq from qs with the per-frame step dq = (q̄s qf)^(1/frames)
 * (itself a slerp from 1), in float32 and in float64. docs/lecture-notes.md §4.4: direct float32 stays at about
 * 1e-7 rad; accumulation drifts with the frame count; the rule is to evaluate from the keyframes.
 * The rotation angle between two orientations is src/math `angleBetween` (norm-independent).
 * `checkpoints` log-spaced frames are reported (the last is `frames`). Unit ends.
 * @throws RangeError when frames or checkpoints is not a positive integer.
 */
export function precisionDrift(
  qs: Quat,
  qf: Quat,
  frames: number,
  options?: SlerpOptions,
  checkpoints = 24,
): PrecisionDrift {
  if (!(Number.isInteger(frames) && frames >= 1) || !(Number.isInteger(checkpoints) && checkpoints >= 1))
    throw new RangeError(
      `precisionDrift: frames and checkpoints must be positive integers (${frames}, ${checkpoints})`,
    );
  assertUnitish('precisionDrift', qs);
  assertUnitish('precisionDrift', qf);
  const sg = wantsFlip(qs, qf, options) ? -1 : 1;
  const qfe: MutQuat = [sg * qf[0], sg * qf[1], sg * qf[2], sg * qf[3]];
  const one: Quat = [1, 0, 0, 0];
  const noFlip: SlerpOptions = { shortestArc: false };
  // Relative rotation r = q̄s qf and the step dq = r^(1/frames), in each precision.
  const r64 = mul(conj(qs), qfe);
  const dq64 = slerp(one, r64, 1 / frames, noFlip);
  const qs32: MutQuat = [f32(qs[0]), f32(qs[1]), f32(qs[2]), f32(qs[3])];
  const r32 = mulF32([qs32[0], -qs32[1], -qs32[2], -qs32[3]], qfe);
  const dq32 = slerpF32(one, r32, f32(1 / frames), noFlip);
  // Log-spaced checkpoints, distinct, ending at `frames`.
  const marks: number[] = [];
  for (let c = 0; c < checkpoints; c++) {
    const k = Math.max(1, Math.round(Math.pow(frames, checkpoints === 1 ? 1 : c / (checkpoints - 1))));
    if (marks.length === 0 || k > marks[marks.length - 1]) marks.push(k);
  }
  if (marks[marks.length - 1] !== frames) marks.push(frames);
  const out: PrecisionDrift = {
    frames: marks,
    direct32: [],
    accumulated32: [],
    accumulated64: [],
    norm32: [],
    norm64: [],
  };
  const acc64: MutQuat = [qs[0], qs[1], qs[2], qs[3]];
  const acc32: MutQuat = [qs32[0], qs32[1], qs32[2], qs32[3]];
  const ref: MutQuat = [0, 0, 0, 0];
  const d32: MutQuat = [0, 0, 0, 0];
  let next = 0;
  for (let k = 1; k <= frames; k++) {
    mul(acc64, dq64, acc64);
    mulF32(acc32, dq32, acc32);
    if (k === marks[next]) {
      const t = k / frames;
      slerp(qs, qfe, t, noFlip, ref);
      slerpF32(qs, qfe, t, noFlip, d32);
      out.direct32.push(safeAngle(d32, ref));
      out.accumulated32.push(safeAngle(acc32, ref));
      out.accumulated64.push(safeAngle(acc64, ref));
      out.norm32.push(normError(acc32));
      out.norm64.push(normError(acc64));
      next++;
    }
  }
  return out;
}
