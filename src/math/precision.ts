/**
 * Precision, measured: SLERP evaluated in float32 step for step (`slerpF32`, through `slerpRounded`
 * with Math.fround after every operation), the float32 Hamilton product, and the drift of direct
 * against accumulated evaluation, for the lecture's disclaimer ("if one does not use high
 * resolution, the animation will be defficient"). Lecture 2.2; docs/lecture-notes.md §4.4.
 * Conventions as in interpolation.ts.
 */
import { copy4 } from './copy4';
import { angleBetween, conj, mul } from './quat';
import { slerp, slerpRounded, wantsFlip } from './slerp';
import type { MutQuat, Quat, SlerpOptions } from './types';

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
  return copy4(r0, r1, r2, r3, out);
}

/**
 * SLERP in float32: exactly src/math `slerp`'s algorithm (its step-for-step twin `slerpRounded` in
 * slerp.ts, with `Math.fround`), every input, constant and operation rounded to float32 (the
 * transcendental functions correctly rounded), as a float32 renderer would compute it. So the
 * precision figure compares two precisions of one algorithm. Direct evaluation from the keyframes:
 * its error stays at the float32 resolution, a few 1e-7 rad (docs/lecture-notes.md §4.4).
 * Allocation-free.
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
