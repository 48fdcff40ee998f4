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
 * x with `digits` decimals: trailing zeros trimmed (unless `trim: false`), a real minus sign,
 * −0 shown as 0, |x| ≥ 1e6 in exponent form, and non-finite values as NaN, ∞ or −∞.
 */
export function fmt(x: number, digits: number = TEXT_DIGITS, opts: FormatOptions = {}): string {
  if (Number.isNaN(x)) return 'NaN';
  if (!Number.isFinite(x)) return x > 0 ? '∞' : '−∞';
  let s = Math.abs(x) >= 1e6 ? x.toExponential(digits) : x.toFixed(digits);
  if (opts.trim !== false && !s.includes('e') && s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (/^-0(\.0*)?$/.test(s)) s = s.slice(1);
  return opts.asciiMinus ? s : s.replace('-', '−');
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
