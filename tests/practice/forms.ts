/**
 * The accepted textual forms of a value, as students write them: each kind's answer written in
 * every form the parser promises to read (the property tests feed them all back to the checker).
 */
import { niceText, piText } from '../../src/practice/nice';
import type { AnswerSpec, ChoiceSpec } from '../../src/practice/types';

const dec = (x: number): string => String(Number(x.toFixed(6)));
const sqrtWords = (s: string): string => s.replace(/√(\d+)/g, 'sqrt($1)');
const unicodeMinus = (s: string): string => s.replace(/-/g, '−');

/** a0 + a1 i + ... written with coefficients from `num`, zero terms left out. */
function sumForm(
  v: readonly number[],
  units: readonly string[],
  num: (x: number) => string,
  paren = false,
): string {
  let out = '';
  v.forEach((x, c) => {
    if (x === 0 || niceText(x) === '0') return;
    const a = num(Math.abs(x));
    const coef = units[c] === '' ? a : a === '1' ? '' : paren ? `(${a})` : `${a} `;
    const term = `${coef}${units[c]}`;
    out += out ? (x < 0 ? ` - ${term}` : ` + ${term}`) : x < 0 ? `-${term}` : term;
  });
  return out || '0';
}

function tupleForms(v: readonly number[], sumUnits: readonly string[]): string[] {
  const nice = v.map((x) => niceText(x));
  const forms = [
    v.map(dec).join(','),
    `(${nice.join(', ')})`,
    `[${v.map(dec).join(' ')}]`,
    unicodeMinus(`(${nice.join(', ')})`),
    sqrtWords(`(${nice.join(', ')})`),
    sumForm(v, sumUnits, dec),
    sumForm(v, sumUnits, (x) => niceText(x)),
    sumForm(v, sumUnits, (x) => sqrtWords(niceText(x))),
    unicodeMinus(sumForm(v, sumUnits, (x) => niceText(x), true)),
  ];
  if (v.length === 4) forms.push(`(${nice[0]}, (${nice.slice(1).join(', ')}))`);
  return forms;
}

/** Every accepted form of `value` for `spec` (scene states have none: the scene hands them over). */
export function formsOf(value: unknown, spec: AnswerSpec): string[] {
  switch (spec.kind) {
    case 'quaternion':
      return tupleForms(value as number[], ['', 'i', 'j', 'k']);
    case 'vector':
      return tupleForms(value as number[], ['i', 'j', 'k']);
    case 'complex': {
      const z = value as number[];
      return [
        sumForm(z, ['', 'i'], dec),
        sumForm(z, ['', 'i'], (x) => niceText(x)),
        unicodeMinus(sumForm(z, ['', 'i'], (x) => sqrtWords(niceText(x)), true)),
      ];
    }
    case 'number': {
      const x = value as number;
      return [dec(x), niceText(x), sqrtWords(niceText(x)), unicodeMinus(niceText(x))];
    }
    case 'angle': {
      const rad = value as number;
      const deg = (rad * 180) / Math.PI;
      const common = [
        `${dec(deg)}°`,
        `${dec(deg)} deg`,
        `${dec(deg)}º`,
        `${dec(rad)} rad`,
        `${piText(rad)} rad`,
      ];
      return spec.unit === 'deg'
        ? [dec(deg), niceText(deg), ...(piText(rad).includes('π') ? [piText(rad)] : []), ...common]
        : [dec(rad), piText(rad), piText(rad).replace('π', 'pi'), ...common];
    }
    case 'choice': {
      const s = spec as ChoiceSpec;
      const i = s.options.findIndex((o) => o.id === value);
      const o = s.options[i];
      return [o.id, String.fromCharCode(97 + i), String(i + 1), o.label.en, o.label.es.toUpperCase()];
    }
    case 'scene-state':
      return [];
  }
}

/** Other right answers the spec's rule accepts: −q for a rotation, λq where scaled, whole turns. */
export function equivalentsOf(value: unknown, spec: AnswerSpec): unknown[] {
  if (spec.kind === 'quaternion' && spec.match === 'rotation') return [(value as number[]).map((x) => -x)];
  if (spec.kind === 'quaternion' && spec.match === 'scaled')
    return [(value as number[]).map((x) => -x), (value as number[]).map((x) => 2.5 * x)];
  if (spec.kind === 'angle' && spec.modulo)
    return [(value as number) + 2 * Math.PI, (value as number) - 4 * Math.PI];
  return [];
}
