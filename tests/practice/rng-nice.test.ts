/**
 * The seeded generator (the same seed, the same numbers; an exercise's id salts it; bounds held;
 * seeds read from the URL) and nice numbers (found in floats, written exactly, read back by the
 * expression reader to the same value).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  NICE_AXES,
  drawEulerDeg,
  drawNormals,
  drawQuat,
  drawRotation,
  nearlyParallel,
} from '../../src/practice/draw';
import { readNumber } from '../../src/practice/expr';
import { isNice, niceForm, niceTex, niceText, piTex, piText } from '../../src/practice/nice';
import { createRng, parseSeed, SEED_MAX } from '../../src/practice/rng';

describe('the seeded generator', () => {
  it('gives the same numbers for the same seed and salt, others for another salt', () => {
    const a = createRng(17, 'algebra-product');
    const b = createRng(17, 'algebra-product');
    const c = createRng(17, 'algebra-inverse');
    const xs = Array.from({ length: 20 }, () => a.next());
    expect(Array.from({ length: 20 }, () => b.next())).toEqual(xs);
    expect(Array.from({ length: 20 }, () => c.next())).not.toEqual(xs);
  });
  it('keeps its draws in bounds', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: SEED_MAX }), fc.integer({ min: -5, max: 5 }), (seed, lo) => {
        const r = createRng(seed);
        for (let i = 0; i < 50; i++) {
          const x = r.next();
          expect(x >= 0 && x < 1).toBe(true);
          const n = r.int(lo, lo + 3);
          expect(n >= lo && n <= lo + 3 && Number.isInteger(n)).toBe(true);
        }
        expect(r.shuffle([1, 2, 3, 4]).sort()).toEqual([1, 2, 3, 4]);
      }),
    );
  });
  it('refuses a bad seed, and reads seeds from the URL', () => {
    expect(() => createRng(-1)).toThrow(RangeError);
    expect(() => createRng(1.5)).toThrow(/integer/);
    expect(() => createRng(0).pick([])).toThrow(RangeError);
    expect(parseSeed('17')).toBe(17);
    expect(parseSeed(' 0 ')).toBe(0);
    for (const bad of ['', '-1', '1e3', '4294967296', 'x', null, undefined])
      expect(parseSeed(bad)).toBeNull();
  });
  it('draws non-degenerate instances', () => {
    for (let seed = 0; seed < 300; seed++) {
      const r = createRng(seed);
      const rot = drawRotation(r);
      expect(Math.abs(Math.abs(rot.q[0]) - 1)).toBeGreaterThan(0.1);
      expect(Math.hypot(...rot.q)).toBeCloseTo(1, 12);
      const [n1, n2] = drawNormals(r);
      expect(nearlyParallel(n1, n2)).toBe(false);
      expect(drawQuat(r).some((x, i) => i > 0 && x !== 0)).toBe(true);
      const e = drawEulerDeg(r);
      expect(Math.abs(Math.abs(e[1]) - 90)).toBeGreaterThanOrEqual(20);
      expect(Math.abs(drawEulerDeg(r, { lock: true })[1])).toBe(90);
    }
    for (const u of NICE_AXES) expect(Math.hypot(...u)).toBeCloseTo(1, 14);
  });
});

describe('nice numbers', () => {
  it.each([
    [0.5, '1/2', '\\frac{1}{2}'],
    [-Math.SQRT1_2, '-√2/2', '-\\frac{\\sqrt{2}}{2}'],
    [Math.sqrt(3) / 2, '√3/2', '\\frac{\\sqrt{3}}{2}'],
    [Math.sqrt(6) / 4, '√6/4', '\\frac{\\sqrt{6}}{4}'],
    [2 * Math.sqrt(2), '2√2', '2\\sqrt{2}'],
    [-5 / 3, '-5/3', '-\\frac{5}{3}'],
    [0, '0', '0'],
    [0.1234567, '0.1235', '0.123'],
  ])('%s is written %s and %s', (x, text, tex) => {
    expect(niceText(x)).toBe(text);
    expect(niceTex(x)).toBe(tex);
  });
  it('multiples of π', () => {
    expect(piText((2 * Math.PI) / 3)).toBe('2π/3');
    expect(piTex(-Math.PI / 2)).toBe('-\\frac{\\pi}{2}');
    expect(piText(1)).toBe('1');
  });
  it('read back to the same value', () => {
    const nice = fc
      .tuple(
        fc.integer({ min: -48, max: 48 }),
        fc.integer({ min: 1, max: 12 }),
        fc.constantFrom(1, 2, 3, 5, 6),
      )
      .map(([p, q, r]) => (p / q) * Math.sqrt(r));
    fc.assert(
      fc.property(nice, (x) => {
        expect(isNice(x)).toBe(true);
        const back = readNumber(niceText(x));
        expect(back.ok && Math.abs(back.value - x) < 1e-12).toBe(true);
      }),
    );
    expect(niceForm(Math.PI)).toBeNull();
  });
});
