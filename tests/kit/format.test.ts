import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fill, fmt, fmtDeg, fmtQuat, fmtVec, trimZeros } from '../../src/kit/format';
import { num } from '../../src/kit/tex';

describe('kit/format', () => {
  it('fmt trims zeros, writes a real minus sign, never −0, and names non-finite values', () => {
    expect(fmt(0.5)).toBe('0.5');
    expect(fmt(-1.25, 1)).toBe('−1.3');
    expect(fmt(-0.0001)).toBe('0');
    expect(fmt(2, 2, { trim: false })).toBe('2.00');
    expect(fmt(-0.001, 2, { trim: false })).toBe('0.00');
    expect(fmt(-3, 1, { asciiMinus: true })).toBe('-3');
    expect(fmt(NaN)).toBe('NaN');
    expect(fmt(Infinity)).toBe('∞');
    expect(fmt(-Infinity)).toBe('−∞');
    expect(fmt(1234567, 2)).toBe('1.23e+6');
  });
  it('vectors, quaternions and degrees', () => {
    expect(fmtVec([1, -0.5, 0])).toBe('(1, −0.5, 0)');
    expect(fmtQuat([0.5, 1, 0, -2])).toBe('(0.5, (1, 0, −2))');
    expect(fmtDeg(Math.PI / 2)).toBe('90°');
  });
  it('fill replaces every known slot and leaves unknown ones', () => {
    expect(fill('{a} and {a}, {b}; {c}', { a: 1, b: 'x' })).toBe('1 and 1, x; {c}');
    expect(fill('no slots')).toBe('no slots');
    expect(fill('{toString}', {})).toBe('{toString}');
    expect(fill('{{a}} {a b} {} {a}{b}', { a: 1, b: 2 })).toBe('{1} {a b} {} 12');
  });
  it('fill (cut once, then joined) is the regular-expression filler it replaced', () => {
    const byRegex = (template: string, slots: Record<string, string | number>): string =>
      template.replace(/\{(\w+)\}/g, (whole, name: string) =>
        Object.prototype.hasOwnProperty.call(slots, name) ? String(slots[name]) : whole,
      );
    const piece = fc.constantFrom('{', '}', 'a', 'b', 'x_1', '9', ' ', 'é', '\\', '$', '{a}', '{b}', '{zz}');
    const template = fc.array(piece, { maxLength: 14 }).map((p) => p.join(''));
    const slots = fc.dictionary(
      fc.constantFrom('a', 'b', 'x_1', '9', 'toString'),
      fc.oneof(fc.string(), fc.integer()),
    );
    fc.assert(
      fc.property(template, slots, (t, s) => {
        // Twice: the second call takes the cut from the cache.
        expect(fill(t, s)).toBe(byRegex(t, s));
        expect(fill(t, s)).toBe(byRegex(t, s));
      }),
      { numRuns: 2000 },
    );
  });
});

/** The regular-expression forms fmt and num had before trimZeros: the oracle for the char-by-char ones. */
function fmtByRegex(x: number, digits: number, trim: boolean, asciiMinus: boolean): string {
  if (Number.isNaN(x)) return 'NaN';
  if (!Number.isFinite(x)) return x > 0 ? '∞' : '−∞';
  let s = Math.abs(x) >= 1e6 ? x.toExponential(digits) : x.toFixed(digits);
  if (trim && !s.includes('e') && s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (/^-0(\.0*)?$/.test(s)) s = s.slice(1);
  return asciiMinus ? s : s.replace('-', '−');
}
function numByRegex(x: number, digits: number): string {
  if (Number.isNaN(x)) return '\\text{NaN}';
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : '-\\infty';
  const big = Math.abs(x) >= 1e6;
  let s = big ? x.toExponential(digits) : x.toFixed(digits);
  if (!big && s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (/^-0(\.0*)?$/.test(s)) s = '0';
  if (big) {
    const [mant, exp] = s.split('e');
    return `${mant.replace(/\.?0+$/, '')} \\times 10^{${Number(exp)}}`;
  }
  return s;
}

describe('trimZeros, fmt and num without regular expressions', () => {
  // Values that round to zero, to whole numbers, to trailing zeros, and huge ones.
  const value = fc.oneof(
    fc.double({ noNaN: false }),
    fc.double({ min: -1e-3, max: 1e-3 }),
    fc.integer({ min: -2000, max: 2000 }).map((n) => n / 8),
    fc.integer({ min: -100, max: 100 }).map((n) => n / 1000 - 0.0004),
    fc.constantFrom(0, -0, 1e6, -1e6, 999999.9999, -1e21, Infinity, -Infinity, NaN),
  );
  const digits = fc.integer({ min: 0, max: 6 });
  it('fmt writes what the regular-expression form wrote, for every option', () => {
    fc.assert(
      fc.property(value, digits, fc.boolean(), fc.boolean(), (x, d, trim, asciiMinus) => {
        expect(fmt(x, d, { trim, asciiMinus })).toBe(fmtByRegex(x, d, trim, asciiMinus));
      }),
      { numRuns: 3000 },
    );
  });
  it('num writes what the regular-expression form wrote', () => {
    fc.assert(
      fc.property(value, digits, (x, d) => {
        expect(num(x, d)).toBe(numByRegex(x, d));
      }),
      { numRuns: 3000 },
    );
  });
  it('trimZeros', () => {
    expect(trimZeros('0.500')).toBe('0.5');
    expect(trimZeros('2.000')).toBe('2');
    expect(trimZeros('-0.000')).toBe('-0');
    expect(trimZeros('120')).toBe('120');
    expect(trimZeros('10.010')).toBe('10.01');
  });
});
