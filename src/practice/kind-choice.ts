/**
 * The choice answer: one option, typed as its letter (`b`), its number (`2`), its id or its label
 * in either language (case and accents aside), or picked from the list the page draws. The scene
 * state answer: a placeholder whose value the scene hands over (its parameters); typing is refused
 * with a message that points at the handles.
 */
import { textTex } from '../kit/tex';
import { defineAnswerKind, refuse, tolText } from './kind';
import { PARSE, say } from './strings';
import type { ChoiceSpec } from './types';

/** Case, accents, repeated spaces and a trailing `.` or `)` (as in `b)`) do not count. */
const fold = (s: string): string =>
  s
    .normalize('NFD')
    .replace(/[\u0300-\u036f]/g, '')
    .toLowerCase()
    .replace(/\s+/g, ' ')
    .trim()
    .replace(/^([a-z0-9])[.)]$/, '$1');

/** The letter of option `i` (a, b, c, ...). */
export const optionLetter = (i: number): string => String.fromCharCode(97 + i);

/** The option's index, or −1. */
export function optionIndex(spec: ChoiceSpec, id: string): number {
  return spec.options.findIndex((o) => o.id === id);
}

export const CHOICE = defineAnswerKind<'choice'>({
  name: 'choice',
  parse(text, lang, spec) {
    const s = fold(typeof text === 'string' ? text.slice(0, 200) : '');
    if (!s) return refuse(say(PARSE.empty, lang));
    const opts = spec.options;
    const i = opts.findIndex(
      (o, k) =>
        s === fold(o.id) ||
        s === optionLetter(k) ||
        s === String(k + 1) ||
        s === fold(o.label.en) ||
        s === fold(o.label.es),
    );
    return i < 0 ? refuse(say(PARSE.choice, lang)) : { ok: true, value: opts[i].id };
  },
  format: (id) => id,
  tex(id, spec, lang) {
    const o = spec.options.find((x) => x.id === id);
    return o ? (o.tex ?? textTex(o.label, lang)) : '';
  },
  equal: (a, b) => a === b,
  tolerance: () => '',
});

export const SCENE_STATE = defineAnswerKind<'scene-state'>({
  name: 'scene-state',
  parse: (_text, lang) => refuse(say(PARSE['scene-state'], lang)),
  format(params, spec) {
    return spec.params
      .map((k) => {
        const v = params[k];
        const show = (x: unknown): string =>
          typeof x === 'number' ? String(Number(x.toFixed(4))) : String(x);
        return `${k}=${Array.isArray(v) ? v.map(show).join(',') : show(v)}`;
      })
      .join(';');
  },
  tex: () => '',
  equal(a, b, spec) {
    const tol = spec.tolerance ?? 0.01;
    return spec.params.every((k) => {
      const x = a[k];
      const y = b[k];
      if (typeof x === 'number' && typeof y === 'number') return Math.abs(x - y) <= tol;
      if (Array.isArray(x) && Array.isArray(y))
        return x.length === y.length && x.every((v, i) => Math.abs(Number(v) - Number(y[i])) <= tol);
      return x === y;
    });
  },
  tolerance: (spec, lang) => say(spec.note, lang, { tol: tolText(spec.tolerance ?? 0.01) }),
});
