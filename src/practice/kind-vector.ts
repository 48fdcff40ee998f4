/** The vector answer: `1,0,0`, `(1, 0, 0)`, `[1 0 0]`, or a pure quaternion `i - k`, `√2/2 (i + j)`. */
import { readTuple } from './expr';
import { defineAnswerKind, exprMessage, maxDiff, refuse, tolText } from './kind';
import { niceText } from './nice';
import { PARSE, TOLERANCE, say } from './strings';
import { vTex } from './tex';
import type { Vec3 } from '../math/types';

export const VECTOR_TOLERANCE = 0.005;

export const VECTOR = defineAnswerKind<'vector'>({
  name: 'vector',
  parse(text, lang) {
    const r = readTuple(text, 3, [1, 2, 3]);
    if (!r.ok) return refuse(exprMessage(r.error, lang, 3));
    let v: Vec3;
    if ('list' in r.value) v = [r.value.list[0], r.value.list[1], r.value.list[2]];
    else {
      const l = r.value.linear;
      if (l[0] !== 0) return refuse(say(PARSE['not-pure'], lang));
      v = [l[1], l[2], l[3]];
    }
    if (!v.every(Number.isFinite)) return refuse(say(PARSE['not-finite'], lang));
    return { ok: true, value: v };
  },
  format(v) {
    return `(${v.map((x) => niceText(x)).join(', ')})`;
  },
  tex(v) {
    return vTex(v);
  },
  equal(a, b, spec) {
    return maxDiff(a, b) <= (spec.tolerance ?? VECTOR_TOLERANCE);
  },
  tolerance(spec, lang) {
    return say(TOLERANCE.components, lang, { tol: tolText(spec.tolerance ?? VECTOR_TOLERANCE) });
  },
});
