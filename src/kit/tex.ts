/**
 * TeX templates' number formatting. Derivations are data: TeX strings built from these helpers and
 * numbers from the state, never from user text. Every helper returns TeX.
 */
import { COLORS, type ColorToken } from '../render/colors';
import { trimZeros } from './format';
import type { Lang, Text } from './types';

/** Digits after the point for live numbers: enough to see a change, few enough to read. */
export const TEX_DIGITS = 3;

/**
 * A number as TeX: fixed precision, trailing zeros trimmed, a real minus sign, -0 shown as 0, and
 * non-finite values shown as words rather than garbage.
 */
export function num(x: number, digits: number = TEX_DIGITS): string {
  if (Number.isNaN(x)) return '\\text{NaN}';
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : '-\\infty';
  const big = Math.abs(x) >= 1e6;
  let s = big ? x.toExponential(digits) : trimZeros(x.toFixed(digits));
  if (s === '-0') s = '0';
  if (big) {
    const [mant, exp] = s.split('e');
    return `${mant.replace(/\.?0+$/, '')} \\times 10^{${Number(exp)}}`;
  }
  return s;
}

/** Wraps TeX in one of the shared colour tokens (KaTeX `\textcolor`, allowed with `trust: false`). */
export function colored(token: ColorToken, tex: string): string {
  return `\\textcolor{${COLORS[token]}}{${tex}}`;
}

/** A quaternion as the lecture writes it, (a0, (a1, a2, a3)). */
export function quatTex(q: ArrayLike<number>, digits: number = TEX_DIGITS): string {
  return `\\left(${num(q[0], digits)},\\,(${num(q[1], digits)},\\,${num(q[2], digits)},\\,${num(q[3], digits)})\\right)`;
}

/** A quaternion as a0 + a1 i + a2 j + a3 k, with i, j, k in their colours. */
export function quatIjkTex(q: ArrayLike<number>, digits: number = TEX_DIGITS): string {
  const units = ['', colored('i', '\\mathbf{i}'), colored('j', '\\mathbf{j}'), colored('k', '\\mathbf{k}')];
  let out = num(q[0], digits);
  for (let c = 1; c < 4; c++) {
    const v = q[c];
    const s = num(Math.abs(v), digits);
    out += `${v < 0 && s !== '0' ? ' - ' : ' + '}${s}\\,${units[c]}`;
  }
  return out;
}

/** A vector (x, y, z). */
export function vecTex(v: ArrayLike<number>, digits: number = TEX_DIGITS): string {
  return `(${num(v[0], digits)},\\,${num(v[1], digits)},\\,${num(v[2], digits)})`;
}

/** A row-major matrix with `rows` rows and `cols` columns, as a pmatrix. */
export function matTex(
  m: ArrayLike<number>,
  rows: number,
  cols: number,
  digits: number = TEX_DIGITS,
): string {
  const lines: string[] = [];
  for (let r = 0; r < rows; r++) {
    const cells: string[] = [];
    for (let c = 0; c < cols; c++) cells.push(num(m[r * cols + c], digits));
    lines.push(cells.join(' & '));
  }
  return `\\begin{pmatrix}${lines.join(' \\\\ ')}\\end{pmatrix}`;
}

/**
 * An angle given in degrees, as TeX: `{90}^\circ`, braced, so that KaTeX makes the whole number the
 * degree sign's base, one text node whatever its digits (an animation's live numbers are written
 * into it in place; unbraced, the last digit alone is the base, and `8` → `16` changes the typeset
 * structure). It looks the same.
 */
export function degreesTex(deg: number, digits = 1): string {
  return `{${num(deg, digits)}}^\\circ`;
}

/** An angle in radians shown in degrees, as `degreesTex`. */
export function degTex(angleRad: number, digits = 1): string {
  return degreesTex((angleRad * 180) / Math.PI, digits);
}

/** The sine's name in a formula: `\sin`, or `\operatorname{sen}` in Spanish (as Spanish texts write it). */
export function sinTex(lang: Lang): string {
  return lang === 'es' ? '\\operatorname{sen}' : '\\sin';
}

/** Rows set one under another, each centred (KaTeX's `gathered`). */
export function gathered(...rows: readonly string[]): string {
  return `\\begin{gathered}${rows.join(' \\\\ ')}\\end{gathered}`;
}

const TEX_SPECIAL = /[\\{}$&#^_%~]/g;
const TEX_ESCAPE: Readonly<Record<string, string>> = {
  '\\': '\\textbackslash{}',
  '{': '\\{',
  '}': '\\}',
  $: '\\$',
  '&': '\\&',
  '#': '\\#',
  '^': '\\textasciicircum{}',
  _: '\\_',
  '%': '\\%',
  '~': '\\textasciitilde{}',
};

/**
 * Words inside a formula in the reader's language, from a scene's strings (never the reader's own
 * input): `\text{…}`, TeX's special characters escaped.
 */
export function textTex(text: Text, lang: Lang): string {
  return `\\text{${text[lang].replace(TEX_SPECIAL, (c) => TEX_ESCAPE[c])}}`;
}
