/**
 * "Nice" numbers: the exact values a student computes by hand, ±(p/q)√r with a small denominator
 * and r ∈ {1, 2, 3, 5, 6} (0, ±1/2, ±1, ±√2/2, ±√3/2, √6/4, 2, ...), recognised in a float and
 * written back exactly, as TeX (for statements and solutions) or as plain text (what a student could
 * type). A number that is not nice is written with a few decimals. Numbers only: no text reaches TeX.
 */
import { trimZeros } from '../kit/format';
import { num } from '../kit/tex';

/** x = sign · (p/q) · √r. */
export interface NiceForm {
  readonly sign: 1 | -1;
  readonly p: number;
  readonly q: number;
  readonly r: number;
}

const ROOTS = [1, 2, 3, 6, 5];
const MAX_DEN = 12;
const MAX_NUM = 48;
/** How close a float must be to p/q·√r to be that number (rounding of a few operations). */
const NICE_EPS = 1e-9;

function gcd(a: number, b: number): number {
  while (b) [a, b] = [b, a % b];
  return a;
}

/** The exact form of x, or null when x is not nice. */
export function niceForm(x: number): NiceForm | null {
  if (!Number.isFinite(x)) return null;
  const sign = x < 0 ? -1 : 1;
  const ax = Math.abs(x);
  if (ax < NICE_EPS) return { sign: 1, p: 0, q: 1, r: 1 };
  for (const r of ROOTS) {
    const y = ax / Math.sqrt(r);
    for (let q = 1; q <= MAX_DEN; q++) {
      const p = Math.round(y * q);
      if (p === 0 || p > MAX_NUM * q) continue;
      if (Math.abs(p / q - y) < NICE_EPS && gcd(p, q) === 1) return { sign, p, q, r };
    }
  }
  return null;
}

/** Whether x is nice (see the file's comment). */
export function isNice(x: number): boolean {
  return niceForm(x) !== null;
}

/** Rational numbers among the nice ones (r = 1). */
export function isRational(x: number): boolean {
  const f = niceForm(x);
  return f !== null && f.r === 1;
}

/** x as TeX: `\frac{\sqrt{3}}{2}`, `-\frac{1}{2}`, `2\sqrt{2}`, or `num(x, digits)` when not nice. */
export function niceTex(x: number, digits = 3): string {
  const f = niceForm(x);
  if (!f) return num(x, digits);
  if (f.p === 0) return '0';
  const root = f.r === 1 ? '' : `\\sqrt{${f.r}}`;
  const top = f.p === 1 && root ? root : `${f.p}${root}`;
  const body = f.q === 1 ? top : `\\frac{${top}}{${f.q}}`;
  return f.sign < 0 ? `-${body}` : body;
}

/** x as plain text a student could type back: `√3/2`, `-1/2`, `2√2`, or decimals when not nice. */
export function niceText(x: number, digits = 4): string {
  const f = niceForm(x);
  if (!f) {
    const s = trimZeros(x.toFixed(digits));
    return s === '-0' ? '0' : s;
  }
  if (f.p === 0) return '0';
  const root = f.r === 1 ? '' : `√${f.r}`;
  const top = f.p === 1 && root ? root : `${f.p}${root}`;
  const body = f.q === 1 ? top : `${top}/${f.q}`;
  return f.sign < 0 ? `-${body}` : body;
}

/**
 * An angle in radians as a multiple of π in TeX (`\frac{2\pi}{3}`, `-\frac{\pi}{2}`, `\pi`), or in
 * decimals when it is not a rational multiple of π with a small denominator.
 */
export function piTex(angleRad: number, digits = 3): string {
  const f = niceForm(angleRad / Math.PI);
  if (!f || f.r !== 1) return num(angleRad, digits);
  if (f.p === 0) return '0';
  const top = f.p === 1 ? '\\pi' : `${f.p}\\pi`;
  const body = f.q === 1 ? top : `\\frac{${top}}{${f.q}}`;
  return f.sign < 0 ? `-${body}` : body;
}

/** An angle in radians as plain text in multiples of π (`2π/3`), or in decimals. */
export function piText(angleRad: number, digits = 4): string {
  const f = niceForm(angleRad / Math.PI);
  if (!f || f.r !== 1) return trimZeros(angleRad.toFixed(digits));
  if (f.p === 0) return '0';
  const top = f.p === 1 ? 'π' : `${f.p}π`;
  const body = f.q === 1 ? top : `${top}/${f.q}`;
  return f.sign < 0 ? `-${body}` : body;
}
