/**
 * Plain-text numbers for panels, readouts and screen-reader sentences (TeX has its own, tex.ts), and
 * the `{slot}` filler for strings. One of each for the whole app: scenes never write their own.
 */

/** Digits after the point for live plain-text numbers. */
export const TEXT_DIGITS = 3;

export interface FormatOptions {
  /** Trim trailing zeros (default true): 0.500 → 0.5. */
  readonly trim?: boolean;
  /** Use the ASCII hyphen instead of the real minus sign − (default false). */
  readonly asciiMinus?: boolean;
}

/**
 * `toFixed`'s text without its trailing zeros (and then without a trailing point): 0.500 → 0.5,
 * 2.000 → 2, -0.000 → -0. Char by char, no regular expression: live numbers go through it several
 * times a frame.
 */
export function trimZeros(s: string): string {
  if (s.indexOf('.') < 0) return s;
  let end = s.length;
  while (s.charCodeAt(end - 1) === 48) end--; // '0'
  if (s.charCodeAt(end - 1) === 46) end--; // '.'
  return end === s.length ? s : s.slice(0, end);
}

/**
 * x with `digits` decimals: trailing zeros trimmed (unless `trim: false`), a real minus sign,
 * −0 shown as 0, |x| ≥ 1e6 in exponent form, and non-finite values as NaN, ∞ or −∞.
 */
export function fmt(x: number, digits: number = TEXT_DIGITS, opts: FormatOptions = {}): string {
  if (Number.isNaN(x)) return 'NaN';
  if (!Number.isFinite(x)) return x > 0 ? '∞' : '−∞';
  const big = Math.abs(x) >= 1e6;
  let s = big ? x.toExponential(digits) : x.toFixed(digits);
  if (opts.trim !== false && !big) s = trimZeros(s);
  if (s.charCodeAt(0) !== 45) return s; // '-'
  if (isNegativeZero(s)) return s.slice(1);
  return opts.asciiMinus ? s : `−${s.slice(1)}`;
}

/** Whether `-…` (a `toFixed` text) spells zero: -0, -0.0, -0.000. */
function isNegativeZero(s: string): boolean {
  for (let i = 1; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c !== 48 && !(c === 46 && i === 2)) return false;
  }
  return s.length > 1 && s.charCodeAt(1) === 48;
}

/** A vector (x, y, z) (or any length), each component by `fmt`. */
export function fmtVec(v: ArrayLike<number>, digits: number = TEXT_DIGITS, opts: FormatOptions = {}): string {
  const parts: string[] = [];
  for (let i = 0; i < v.length; i++) parts.push(fmt(v[i], digits, opts));
  return `(${parts.join(', ')})`;
}

/** A quaternion as the lecture writes it: (a0, (a1, a2, a3)). */
export function fmtQuat(
  q: ArrayLike<number>,
  digits: number = TEXT_DIGITS,
  opts: FormatOptions = {},
): string {
  return `(${fmt(q[0], digits, opts)}, (${fmt(q[1], digits, opts)}, ${fmt(q[2], digits, opts)}, ${fmt(q[3], digits, opts)}))`;
}

/** An angle given in radians, written in degrees with the ° sign. */
export function fmtDeg(angleRad: number, digits = 1, opts: FormatOptions = {}): string {
  return `${fmt((angleRad * 180) / Math.PI, digits, opts)}°`;
}

/**
 * Fills `{name}` slots of a template with plain-text values (every occurrence; unknown slots are
 * left as they are). The result is text: it goes to `textContent`, never to HTML or TeX.
 */
export function fill(template: string, slots: Readonly<Record<string, string | number>> = {}): string {
  return template.replace(/\{(\w+)\}/g, (whole, name: string) =>
    Object.prototype.hasOwnProperty.call(slots, name) ? String(slots[name]) : whole,
  );
}
