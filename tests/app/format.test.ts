import { describe, expect, it } from 'vitest';
import { fill, fmt, fmtDeg, fmtQuat, fmtVec } from '../../src/app/format';

describe('app/format', () => {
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
  });
});
