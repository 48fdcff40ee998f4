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

/** A template cut at its slots: literal, slot name, literal, …, literal (always an odd count). */
type Cut = readonly string[];
/** Templates seen, cut once: they are the catalogues' strings, a bounded set (cleared if it grows). */
const cuts = new Map<string, Cut>();
const CUTS_MAX = 2048;

/** Whether char code c is a word character (a regular expression's `\w`: A-Z, a-z, 0-9, _). */
export function isWordChar(c: number): boolean {
  return (c >= 48 && c <= 57) || (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95;
}

/** `{name}` slots (name: one or more word characters), left to right, as `/\{(\w+)\}/g` finds them. */
function cutTemplate(template: string): Cut {
  const out: string[] = [];
  let from = 0;
  for (let i = template.indexOf('{'); i >= 0; i = template.indexOf('{', i + 1)) {
    let j = i + 1;
    while (j < template.length && isWordChar(template.charCodeAt(j))) j++;
    if (j === i + 1 || template.charCodeAt(j) !== 125) continue; // '}'
    out.push(template.slice(from, i), template.slice(i + 1, j));
    from = j + 1;
    i = j;
  }
  out.push(template.slice(from));
  return out;
}

/**
 * Fills `{name}` slots of a template with plain-text values (every occurrence; unknown slots are
 * left as they are). The result is text: it goes to `textContent`, never to HTML or TeX. A template
 * is cut at its slots once and then joined: live sentences and derivation prose are filled several
 * times a frame during an animation, and a regular expression with a callback per slot was a large
 * part of what such a frame allocated.
 */
export function fill(template: string, slots: Readonly<Record<string, string | number>> = {}): string {
  let cut = cuts.get(template);
  if (cut === undefined) {
    if (cuts.size >= CUTS_MAX) cuts.clear();
    cut = cutTemplate(template);
    cuts.set(template, cut);
  }
  let out = cut[0];
  for (let i = 1; i < cut.length; i += 2) {
    const name = cut[i];
    out += Object.prototype.hasOwnProperty.call(slots, name) ? String(slots[name]) : `{${name}}`;
    out += cut[i + 1];
  }
  return out;
}
