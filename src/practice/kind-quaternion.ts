/**
 * The quaternion answer: `0.5,1,0,0`, `(0.5, 1, 0, 0)`, `[0.5 1 0 0]`, the lecture's
 * `(0.5, (1, 0, 0))`, or a sum of units `0.5 + i - 2k`, `-j`, `1/2 + (√3/2)k`, `sqrt(3)/2 k`, with a
 * unicode minus or a plain one. Matched exactly, up to sign (a rotation), or up to a real factor.
 */
import { readTuple } from './expr';
import { defineAnswerKind, exprMessage, maxDiff, refuse, tolText } from './kind';
import { niceText } from './nice';
import { PARSE, TOLERANCE, say } from './strings';
import { qTex } from './tex';
import type { QuaternionSpec } from './types';
import type { Quat } from '../math/types';

export const QUAT_TOLERANCE = 0.005;

function unitOf(q: Quat): Quat | null {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return n > 0 && Number.isFinite(n) ? [q[0] / n, q[1] / n, q[2] / n, q[3] / n] : null;
}

/** Whether a and b are equal under the spec's match rule and tolerance. */
export function quatMatch(a: Quat, b: Quat, spec: QuaternionSpec): boolean {
  const tol = spec.tolerance ?? QUAT_TOLERANCE;
  const match = spec.match ?? 'exact';
  if (match === 'exact') return maxDiff(a, b) <= tol;
  let p: Quat | null = a;
  let q: Quat | null = b;
  if (match === 'scaled') {
    p = unitOf(a);
    q = unitOf(b);
    if (!p || !q) return false;
  }
  const neg: Quat = [-q[0], -q[1], -q[2], -q[3]];
  return Math.min(maxDiff(p, q), maxDiff(p, neg)) <= tol;
}

export const QUATERNION = defineAnswerKind<'quaternion'>({
  name: 'quaternion',
  parse(text, lang, spec) {
    const r = readTuple(text, 4, [1, 2, 3]);
    if (!r.ok) return refuse(exprMessage(r.error, lang, 4));
    const v = 'list' in r.value ? r.value.list : r.value.linear;
    const q: Quat = [v[0], v[1], v[2], v[3]];
    if (!q.every(Number.isFinite)) return refuse(say(PARSE['not-finite'], lang));
    if ((spec.match ?? 'exact') !== 'exact' && q.every((x) => x === 0)) return refuse(say(PARSE.zero, lang));
    return { ok: true, value: q };
  },
  format(q) {
    return q.map((x) => niceText(x)).join(', ');
  },
  tex(q) {
    return qTex(q);
  },
  equal: quatMatch,
  tolerance(spec, lang) {
    const tol = tolText(spec.tolerance ?? QUAT_TOLERANCE);
    const key = spec.match === 'rotation' ? 'rotation' : spec.match === 'scaled' ? 'scaled' : 'components';
    return say(TOLERANCE[key], lang, { tol });
  },
});
