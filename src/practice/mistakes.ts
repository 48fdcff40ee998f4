/**
 * The common wrong answers, written once and used by every exercise that can meet them: each
 * factory takes how to read the instance's numbers and returns a mistake (its key, the wrong answer
 * for the instance, and its feedback in en and es; an exercise may give feedback of its own words).
 *
 * - `inverse`: q̄ for q (the conjugate: the rotation turned back).
 * - `swapped-product`: qp for pq.
 * - `passive`: q̄ x q instead of q x q̄ (the passive rotation).
 * - `negated`: −q where q itself was asked (or −v).
 * - `deg-as-rad`, `rad-as-deg`: the angle's degrees read as radians, and the reverse.
 * - `lost-minus`: n x n̄ for the reflection −n x n̄ (the printed formula's lost minus sign).
 */
import { conj, mul, rotate } from '../math/quat';
import type { Quat, Vec3 } from '../math/types';
import type { MistakeDef } from './exercise';
import { MISTAKE } from './strings';
import type { Text } from './types';

const DEG = Math.PI / 180;

/** A mistake of the exercise's own: a key, the wrong answer for the instance, the feedback. */
export function mistake<D, V>(
  key: string,
  wrong: (data: D) => NoInfer<V> | null,
  feedback: Text,
): MistakeDef<D, V> {
  return { key, wrong, feedback };
}

/** The inverse q̄ (the conjugate) given for q. */
export function inverseMistake<D>(
  q: (data: D) => Quat,
  feedback: Text = MISTAKE.inverse,
): MistakeDef<D, Quat> {
  return { key: 'inverse', wrong: (d) => conj(q(d)), feedback };
}

/** qp given for pq. */
export function swappedProductMistake<D>(
  factors: (data: D) => readonly [Quat, Quat],
  feedback: Text = MISTAKE['swapped-product'],
): MistakeDef<D, Quat> {
  return {
    key: 'swapped-product',
    wrong: (d) => {
      const [p, q] = factors(d);
      return mul(q, p);
    },
    feedback,
  };
}

/** q̄ x q (passive) given for the active R_q(x) = q x q⁻¹. */
export function passiveMistake<D>(
  rotation: (data: D) => readonly [Quat, Vec3],
  feedback: Text = MISTAKE.passive,
): MistakeDef<D, Vec3> {
  return {
    key: 'passive',
    wrong: (d) => {
      const [q, x] = rotation(d);
      return rotate(conj(q), x);
    },
    feedback,
  };
}

/** −v given for v (a quaternion asked itself, sign included; or a vector, a complex number). */
export function negatedMistake<D, V extends readonly number[]>(
  value: (data: D) => NoInfer<V>,
  feedback: Text = MISTAKE.negated,
): MistakeDef<D, V> {
  return { key: 'negated', wrong: (d) => value(d).map((x) => -x) as unknown as V, feedback };
}

/**
 * Radians asked, and the number of degrees typed bare: read as that many radians. Compared as
 * typed (no whole turns taken off), within the angle's tolerance.
 */
export function degreesAsRadiansMistake<D>(
  angleRad: (data: D) => number,
  tolRad: number,
  feedback: Text = MISTAKE['deg-as-rad'],
): MistakeDef<D, number> {
  const wrong = (d: D): number => angleRad(d) / DEG;
  return { key: 'deg-as-rad', wrong, detect: (d, r) => Math.abs(r - wrong(d)) <= tolRad, feedback };
}

/** Degrees asked, and the number of radians typed bare: read as that many degrees. */
export function radiansAsDegreesMistake<D>(
  angleRad: (data: D) => number,
  tolRad: number,
  feedback: Text = MISTAKE['rad-as-deg'],
): MistakeDef<D, number> {
  const wrong = (d: D): number => angleRad(d) * DEG;
  return { key: 'rad-as-deg', wrong, detect: (d, r) => Math.abs(r - wrong(d)) <= tolRad, feedback };
}

/**
 * n x n̄ given for the reflection S_n(x) = −n x n̄ (n a pure unit quaternion, x pure): the printed
 * formula without its minus sign, which is −S_n(x) = 2(x·n)n − x.
 */
export function lostMinusMistake<D>(
  reflection: (data: D) => readonly [Vec3, Vec3],
  feedback: Text = MISTAKE['lost-minus'],
): MistakeDef<D, Vec3> {
  return {
    key: 'lost-minus',
    wrong: (d) => {
      const [n, x] = reflection(d);
      const nq: Quat = [0, n[0], n[1], n[2]];
      const r = mul(mul(nq, [0, x[0], x[1], x[2]]), conj(nq));
      const n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      return [r[1] / n2, r[2] / n2, r[3] / n2];
    },
    feedback,
  };
}

/** The mistake only where `applies(data)`: elsewhere it cannot happen (its wrong answer is null). */
export function when<D, V>(applies: (data: D) => boolean, m: MistakeDef<D, V>): MistakeDef<D, V> {
  const detect = m.detect;
  return {
    ...m,
    wrong: (d) => (applies(d) ? m.wrong(d) : null),
    ...(detect ? { detect: (d: D, r: V) => applies(d) && detect(d, r) } : {}),
  };
}
