/** The real-number answer: `3/4`, `-√2/2`, `0.707`, `2π/3`. And the complex one: `1/2 + (√3/2)i`. */
import { readLinear } from './expr';
import { defineAnswerKind, exprMessage, maxDiff, refuse, tolText } from './kind';
import { niceText } from './nice';
import { PARSE, TOLERANCE, say } from './strings';
import { cTex, nTex } from './tex';
import type { Complex } from '../math/complex';

export const NUMBER_TOLERANCE = 0.005;

export const NUMBER = defineAnswerKind<'number'>({
  name: 'number',
  parse(text, lang) {
    const r = readLinear(text, [1, 2, 3]);
    if (!r.ok) return refuse(exprMessage(r.error, lang));
    const v = r.value;
    if (v[1] !== 0 || v[2] !== 0 || v[3] !== 0) return refuse(say(PARSE['not-real'], lang));
    return { ok: true, value: v[0] };
  },
  format: (x) => niceText(x),
  tex: (x) => nTex(x),
  equal: (a, b, spec) => Math.abs(a - b) <= (spec.tolerance ?? NUMBER_TOLERANCE),
  tolerance: (spec, lang) =>
    say(TOLERANCE.number, lang, { tol: tolText(spec.tolerance ?? NUMBER_TOLERANCE) }),
});

export const COMPLEX = defineAnswerKind<'complex'>({
  name: 'complex',
  parse(text, lang) {
    const r = readLinear(text, [1]);
    if (!r.ok) return refuse(exprMessage(r.error, lang));
    const z: Complex = [r.value[0], r.value[1]];
    return { ok: true, value: z };
  },
  format(z) {
    const im = niceText(Math.abs(z[1]));
    if (z[1] === 0) return niceText(z[0]);
    return `${niceText(z[0])} ${z[1] < 0 ? '-' : '+'} ${im === '1' ? '' : `${im} `}i`;
  },
  tex: (z) => cTex(z),
  equal: (a, b, spec) => maxDiff(a, b) <= (spec.tolerance ?? NUMBER_TOLERANCE),
  tolerance: (spec, lang) =>
    say(TOLERANCE.components, lang, { tol: tolText(spec.tolerance ?? NUMBER_TOLERANCE) }),
});
