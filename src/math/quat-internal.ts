/**
 * Private helpers of src/math (not exported from the module's index): the scale of a quaternion or
 * vector and the RangeError for a zero or non-finite one, the rescaling by max|a_i| that keeps
 * |q|² from under- or overflowing (docs/lecture-notes.md §4.7), a fresh zeroed array.
 */
import type { MutQuat, MutVec3, Quat, Vec3 } from './types';
import { hypot3 } from './vec3';

export function maxAbs4(a: number, b: number, c: number, d: number): number {
  return Math.max(Math.abs(a), Math.abs(b), Math.abs(c), Math.abs(d));
}

export function maxAbs3(a: number, b: number, c: number): number {
  return Math.max(Math.abs(a), Math.abs(b), Math.abs(c));
}

/** Throws the RangeError for a quaternion whose max|a_i| is m (0, Infinity or NaN). */
export function badQuat(fn: string, m: number): never {
  if (m === 0) throw new RangeError(`${fn}: the zero quaternion is not allowed here (it has no inverse)`);
  throw new RangeError(`${fn}: the quaternion has a non-finite component (${m})`);
}

/**
 * q/m into `out` (m = max|a_i|), for a kernel's slow path: |out|² lies in [1, 4], so the kernel's fast
 * path takes it. `out` may be q.
 * @throws RangeError (`badQuat`) for the zero quaternion or a non-finite one.
 */
export function rescaled(fn: string, q: Quat, out: MutQuat): MutQuat {
  const m = maxAbs4(q[0], q[1], q[2], q[3]);
  if (!(m > 0 && m < Infinity)) badQuat(fn, m);
  return divide4(q, m, out);
}

/**
 * Returns m, the largest |component| of a quaternion or vector, when it is finite and non-zero;
 * otherwise throws the RangeError `${fn}: the ${noun} has a non-finite component` (m is Infinity or
 * NaN) or `${fn}: ${zero}` (m is 0).
 */
export function checkedMax(fn: string, m: number, noun: string, zero: string): number {
  if (!(m < Infinity)) throw new RangeError(`${fn}: the ${noun} has a non-finite component`);
  if (m === 0) throw new RangeError(`${fn}: ${zero}`);
  return m;
}

/**
 * Writes q/m into `out` (m = max|a_i|, so out's largest component is ±1 and |out|² lies in [1, 4]:
 * nothing under- or overflows) and returns m. `out` may be q.
 * @throws RangeError `${fn}: the quaternion has a non-finite component` or
 * `${fn}: the zero quaternion ${zero}`.
 */
export function scaleByMax(fn: string, q: Quat, zero: string, out: MutQuat): number {
  const m = checkedMax(fn, maxAbs4(q[0], q[1], q[2], q[3]), 'quaternion', `the zero quaternion ${zero}`);
  divide4(q, m, out);
  return m;
}

function divide4(q: Quat, m: number, out: MutQuat): MutQuat {
  out[0] = q[0] / m;
  out[1] = q[1] / m;
  out[2] = q[2] / m;
  out[3] = q[3] / m;
  return out;
}

/**
 * q/|q| into `out`, computed as (q/m)/|q/m| with m = max|a_i| (robust for tiny and huge q). `out`
 * may be q.
 * @throws RangeError as `scaleByMax`.
 */
export function unitByMax(fn: string, q: Quat, zero: string, out: MutQuat): MutQuat {
  scaleByMax(fn, q, zero, out);
  const a0 = out[0];
  const a1 = out[1];
  const a2 = out[2];
  const a3 = out[3];
  const k = 1 / Math.sqrt(a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3);
  out[0] = a0 * k;
  out[1] = a1 * k;
  out[2] = a2 * k;
  out[3] = a3 * k;
  return out;
}

/**
 * v/|v| into `out` (|v| by `hypot3`, which neither under- nor overflows). `out` may be v.
 * @throws RangeError as `checkedMax(fn, max|v_i|, noun, zero)`.
 */
export function unit3(fn: string, v: Vec3, noun: string, zero: string, out: MutVec3): MutVec3 {
  checkedMax(fn, maxAbs3(v[0], v[1], v[2]), noun, zero);
  const l = hypot3(v[0], v[1], v[2]);
  out[0] = v[0] / l;
  out[1] = v[1] / l;
  out[2] = v[2] / l;
  return out;
}

export function newMat(n: number): number[] {
  const a = new Array<number>(n);
  for (let i = 0; i < n; i++) a[i] = 0;
  return a;
}
