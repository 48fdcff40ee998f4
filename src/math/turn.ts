/**
 * The shortest turn from one direction to another: the unit quaternion r with R_r a = b (a, b
 * normalised first) whose rotation is the smallest, about a × b by the angle between them. The
 * stereographic projection's pole frame (N → P), the Hopf fibration's lift (i → b) and the pole's
 * glide in the stereographic scene all use it.
 *
 * r = (1 + a·b, a × b) normalised (the half-angle form: cos(θ/2), sin(θ/2) u up to the factor
 * 2cos(θ/2)). Near b = −a the first component loses its digits to cancellation, so for a·b < 0 it is
 * written through |a × b|² = (1 − a·b)(1 + a·b): r ∝ (|a × b| / (1 − a·b), (a × b) / |a × b|), exact
 * to the last digits there too. At b = −a exactly every half turn about an axis ⊥ a is shortest:
 * `halfTurnAxis` names the one wanted (it must be ⊥ a), else one ⊥ a is chosen.
 */
import { copy4 } from './copy4';
import * as internal from './quat-internal';
import type { MutQuat, MutVec3, Vec3 } from './types';

const { unit3 } = internal;
const _a: MutVec3 = [0, 0, 0];
const _b: MutVec3 = [0, 0, 0];

/**
 * The unit quaternion of the shortest rotation carrying the direction of `from` onto that of `to`.
 * `halfTurnAxis` (a unit vector ⊥ from) is the axis used when they are opposite.
 * @throws RangeError for a zero or non-finite `from` or `to`.
 */
export function shortestTurn(
  from: Vec3,
  to: Vec3,
  halfTurnAxis: Vec3 | null = null,
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  const a = unit3('shortestTurn', from, 'direction', 'the zero vector has no direction', _a);
  const b = unit3('shortestTurn', to, 'direction', 'the zero vector has no direction', _b);
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cx = a[1] * b[2] - a[2] * b[1];
  const cy = a[2] * b[0] - a[0] * b[2];
  const cz = a[0] * b[1] - a[1] * b[0];
  let a0: number;
  let a1: number;
  let a2: number;
  let a3: number;
  if (d >= 0) {
    a0 = 1 + d;
    a1 = cx;
    a2 = cy;
    a3 = cz;
  } else {
    const s = Math.hypot(cx, cy, cz);
    if (s === 0) {
      if (halfTurnAxis) return copy4(0, halfTurnAxis[0], halfTurnAxis[1], halfTurnAxis[2], out);
      // Opposite: a half turn about a × e, e the basis vector least along a.
      const ax = Math.abs(a[0]);
      const ay = Math.abs(a[1]);
      const az = Math.abs(a[2]);
      let px: number;
      let py: number;
      let pz: number;
      if (ax <= ay && ax <= az) [px, py, pz] = [0, a[2], -a[1]];
      else if (ay <= az) [px, py, pz] = [-a[2], 0, a[0]];
      else [px, py, pz] = [a[1], -a[0], 0];
      const n = Math.hypot(px, py, pz);
      return copy4(0, px / n, py / n, pz / n, out);
    }
    a0 = s / (1 - d);
    a1 = cx / s;
    a2 = cy / s;
    a3 = cz / s;
  }
  const n = Math.hypot(a0, a1, a2, a3);
  return copy4(a0 / n, a1 / n, a2 / n, a3 / n, out);
}
