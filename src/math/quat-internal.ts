/**
 * Private helpers shared by quat.ts and quat-matrix.ts (not exported from the module's index): the
 * scale of a quaternion, the RangeError for a zero or non-finite one, a fresh zeroed array.
 */
import { HUGE_SQ, TINY_SQ } from './tolerances';

// Module-local copies of the thresholds: the hot paths read a local constant, not an imported
// binding (which a dev-server or test transform may turn into a getter call on every use).
export const HUGE_SQ_ = HUGE_SQ;
export const TINY_SQ_ = TINY_SQ;

export function maxAbs4(a: number, b: number, c: number, d: number): number {
  return Math.max(Math.abs(a), Math.abs(b), Math.abs(c), Math.abs(d));
}

/** Throws the RangeError for a quaternion whose max|a_i| is m (0, Infinity or NaN). */
export function badQuat(fn: string, m: number): never {
  if (m === 0) throw new RangeError(`${fn}: the zero quaternion is not allowed here (it has no inverse)`);
  throw new RangeError(`${fn}: the quaternion has a non-finite component (${m})`);
}

export function newMat(n: number): number[] {
  const a = new Array<number>(n);
  for (let i = 0; i < n; i++) a[i] = 0;
  return a;
}
