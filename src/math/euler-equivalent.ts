/**
 * The other Euler angles of one orientation (Lecture 2.1 h): the second triple every orientation has
 * away from the lock, and, of all the triples of an orientation, the one nearest to given angles
 * (what keeps a gimbal's rings continuous while an orientation is tracked). Orders as in
 * euler-rates.ts; radians.
 */
import { parseEulerOrder } from './euler-rates';
import type { MutVec3, Vec3 } from './types';

function finiteAngles(fn: string, anglesRad: Vec3): void {
  if (!(Number.isFinite(anglesRad[0]) && Number.isFinite(anglesRad[1]) && Number.isFinite(anglesRad[2])))
    throw new RangeError(`${fn}: the angles must be finite numbers (radians)`);
}

/** x wrapped into (−π, π]. */
export function wrapAngle(x: number): number {
  const y = x - 2 * Math.PI * Math.floor((x + Math.PI) / (2 * Math.PI));
  return y === -Math.PI ? Math.PI : y;
}

/**
 * The other Euler triple of the same orientation: (t1 + π, π − t2, t3 + π) for Tait–Bryan orders and
 * (t1 + π, −t2, t3 + π) for proper Euler orders, each wrapped into (−π, π]. Away from the lock these
 * two (up to multiples of 2π) are the only triples of one orientation.
 */
export function equivalentEulerAngles(
  anglesRad: Vec3,
  order: string = 'xyz',
  out: MutVec3 = [0, 0, 0],
): MutVec3 {
  const seq = parseEulerOrder(order);
  finiteAngles('equivalentEulerAngles', anglesRad);
  const t1 = anglesRad[0],
    t2 = anglesRad[1],
    t3 = anglesRad[2];
  out[0] = wrapAngle(t1 + Math.PI);
  out[1] = wrapAngle(seq.proper ? -t2 : Math.PI - t2);
  out[2] = wrapAngle(t3 + Math.PI);
  return out;
}

const _alt: MutVec3 = [0, 0, 0];

/**
 * Of the triples equal to `anglesRad` as orientations (it, its `equivalentEulerAngles`, each angle
 * shifted by multiples of 2π), the one nearest to `referenceRad` (least sum of squared differences).
 * It keeps a gimbal's rings continuous when an orientation is tracked frame by frame: the rings never
 * jump by 2π, and they swing fast, not jump, only where the middle angle passes near the lock.
 */
export function nearestEulerAngles(
  anglesRad: Vec3,
  referenceRad: Vec3,
  order: string = 'xyz',
  out: MutVec3 = [0, 0, 0],
): MutVec3 {
  finiteAngles('nearestEulerAngles', referenceRad);
  equivalentEulerAngles(anglesRad, order, _alt);
  let best0 = 0;
  let best1 = 0;
  let best2 = 0;
  let bestCost = Infinity;
  for (let k = 0; k < 2; k++) {
    const a0 = k === 0 ? anglesRad[0] : _alt[0];
    const a1 = k === 0 ? anglesRad[1] : _alt[1];
    const a2 = k === 0 ? anglesRad[2] : _alt[2];
    const c0 = referenceRad[0] + wrapAngle(a0 - referenceRad[0]);
    const c1 = referenceRad[1] + wrapAngle(a1 - referenceRad[1]);
    const c2 = referenceRad[2] + wrapAngle(a2 - referenceRad[2]);
    const cost = (c0 - referenceRad[0]) ** 2 + (c1 - referenceRad[1]) ** 2 + (c2 - referenceRad[2]) ** 2;
    if (cost < bestCost) {
      bestCost = cost;
      best0 = c0;
      best1 = c1;
      best2 = c2;
    }
  }
  out[0] = best0;
  out[1] = best1;
  out[2] = best2;
  return out;
}
