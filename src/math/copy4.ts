import type { MutQuat } from './types';

/**
 * The four numbers (a0, a1, a2, a3) written into `out`, which is returned: the last step of a
 * function that has computed a quaternion's components into locals (an end copied, a special case,
 * a result divided by its norm). Allocation-free.
 */
export function copy4(a0: number, a1: number, a2: number, a3: number, out: MutQuat): MutQuat {
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  return out;
}
