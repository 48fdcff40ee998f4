/**
 * TeX for the practice mode, built from numbers only (house style: no user text ever reaches TeX):
 * statements, solutions and the live preview of a parsed answer. Nice numbers are written exactly
 * (nice.ts): a statement shows \frac{\sqrt{2}}{2}, not 0.707.
 */
import { sinTex, textTex } from '../kit/tex';
import type { Lang, Text } from '../kit/types';
import { niceTex, piTex } from './nice';

/** A real number, exact when nice. */
export function nTex(x: number): string {
  return niceTex(x);
}

const UNITS = ['', '\\mathbf{i}', '\\mathbf{j}', '\\mathbf{k}'];

/**
 * a0 + a1 i + a2 j + a3 k with the zero terms left out and unit coefficients unwritten
 * (`\frac{1}{2} + \mathbf{i} - 2\mathbf{k}`); the zero quaternion is 0.
 */
export function qTex(q: ArrayLike<number>): string {
  let out = '';
  for (let c = 0; c < 4; c++) {
    const s = niceTex(Math.abs(q[c]));
    if (s === '0') continue;
    const neg = q[c] < 0;
    const coef = c === 0 ? s : s === '1' ? '' : `${s}\\,`;
    const term = `${coef}${UNITS[c]}`;
    out += out ? (neg ? ` - ${term}` : ` + ${term}`) : neg ? `-${term}` : term;
  }
  return out || '0';
}

/** A quaternion as the lecture writes it, (a0, (a1, a2, a3)). */
export function qPairTex(q: ArrayLike<number>): string {
  return `\\left(${niceTex(q[0])},\\,(${niceTex(q[1])},\\,${niceTex(q[2])},\\,${niceTex(q[3])})\\right)`;
}

/** A vector (x, y, z). */
export function vTex(v: ArrayLike<number>): string {
  return `(${niceTex(v[0])},\\,${niceTex(v[1])},\\,${niceTex(v[2])})`;
}

/** A complex number a + b i. */
export function cTex(z: ArrayLike<number>): string {
  return qTex([z[0], z[1], 0, 0]).replace('\\mathbf{i}', 'i');
}

/** An angle given in degrees: `{90}^\circ`. */
export function degTex(deg: number): string {
  return `{${niceTex(deg)}}^\\circ`;
}

/** An angle in radians as a multiple of π when it is one (`\frac{\pi}{2}`), with no unit. */
export function radTex(angleRad: number): string {
  return piTex(angleRad);
}

/** A row-major matrix, its entries exact when nice. */
export function mTex(m: ArrayLike<number>, rows: number, cols: number): string {
  const lines: string[] = [];
  for (let r = 0; r < rows; r++) {
    const cells: string[] = [];
    for (let c = 0; c < cols; c++) cells.push(niceTex(m[r * cols + c]));
    lines.push(cells.join(' & '));
  }
  return `\\begin{pmatrix}${lines.join(' \\\\ ')}\\end{pmatrix}`;
}

/** Words in the reader's language inside a formula, from our own strings (escaped). */
export function words(text: Text, lang: Lang): string {
  return textTex(text, lang);
}

/** The sine's name in a formula: `\\sin`, or `\\operatorname{sen}` in Spanish. */
export function sinName(lang: Lang): string {
  return sinTex(lang);
}
