/** The app's SVG plot (src/kit/plot.ts): its pure parts, scales, ticks and tick labels. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { logTicks, niceMax, niceTicks, pointsOf, pow10Label, scaleOf, tickLabel } from '../../src/kit/plot';

describe('kit/plot: nice numbers', () => {
  it('niceMax rounds up to a nice number and guards non-positive input', () => {
    expect(niceMax(2.3)).toBe(2.5);
    expect(niceMax(7.1)).toBe(8);
    expect(niceMax(0.011)).toBeCloseTo(0.015, 15);
    expect(niceMax(0)).toBe(1);
    expect(niceMax(NaN)).toBe(1);
    expect(niceMax(5)).toBe(5);
  });

  it('niceTicks gives a handful of ticks for any scale, tiny ones included (no endless loop)', () => {
    for (const max of [1e-17, 1.1e-9, 0.5, 1, 2.5, 8, 15, 1e6]) {
      const ticks = niceTicks(0, niceMax(max));
      expect(ticks.length).toBeGreaterThanOrEqual(2);
      expect(ticks.length).toBeLessThanOrEqual(11);
      expect(ticks[0]).toBe(0);
      expect(ticks[ticks.length - 1]).toBeLessThanOrEqual(niceMax(max) * (1 + 1e-9));
    }
  });

  it('niceTicks: evenly spaced nice multiples inside the range, for random ranges', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -100, max: 100, noNaN: true }),
        fc.double({ min: 1e-6, max: 1e6, noNaN: true }),
        (offset, span) => {
          const min = offset * span;
          const max = min + span;
          const ticks = niceTicks(min, max);
          expect(ticks.length).toBeGreaterThanOrEqual(2);
          expect(ticks.length).toBeLessThanOrEqual(12);
          const step = ticks[1] - ticks[0];
          const m = step / Math.pow(10, Math.floor(Math.log10(step) + 1e-9));
          expect([1, 2, 2.5, 5, 10].some((n) => Math.abs(m - n) < 1e-6)).toBe(true);
          for (const v of ticks) {
            expect(v).toBeGreaterThanOrEqual(min - 1e-9 * span);
            expect(v).toBeLessThanOrEqual(max + 1e-9 * span);
          }
        },
      ),
      { numRuns: 200 },
    );
    expect(niceTicks(0, 1)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(niceTicks(0, 0.3, 3)).toEqual([0, 0.1, 0.2, 0.3]);
    expect(() => niceTicks(1, 1)).toThrow(RangeError);
    expect(() => niceTicks(0, Infinity)).toThrow(RangeError);
  });

  it('logTicks: the powers of ten in the range, every n-th', () => {
    expect(logTicks(1, 1e5)).toEqual([1, 10, 100, 1000, 1e4, 1e5]);
    expect(logTicks(1e-17, 1, 4)).toEqual([1e-16, 1e-12, 1e-8, 1e-4, 1]);
    expect(() => logTicks(0, 1)).toThrow(RangeError);
  });
});

describe('kit/plot: scales and labels', () => {
  it('linear and log scales map the range onto the pixels; log values ≤ 0 go to the bottom', () => {
    const lin = scaleOf({ scale: 'linear', min: 0, max: 2, label: '' }, 10, 110);
    expect(lin(0)).toBe(10);
    expect(lin(1)).toBe(60);
    expect(lin(2)).toBe(110);
    const log = scaleOf({ scale: 'log', min: 1e-4, max: 1, label: '' }, 200, 0);
    expect(log(1e-4)).toBe(200);
    expect(log(1e-2)).toBeCloseTo(100, 12);
    expect(log(1)).toBe(0);
    expect(log(0)).toBe(200);
    expect(log(1e-9)).toBe(200);
    expect(() => scaleOf({ scale: 'log', min: 0, max: 1, label: '' }, 0, 1)).toThrow(RangeError);
    expect(() => scaleOf({ scale: 'linear', min: 1, max: 1, label: '' }, 0, 1)).toThrow(RangeError);
  });

  it('tick labels: 10 with superscript exponents on log axes, plain numbers otherwise', () => {
    expect(pow10Label(-8)).toBe('10⁻⁸');
    expect(pow10Label(0)).toBe('1');
    expect(pow10Label(12)).toBe('10¹²');
    expect(tickLabel(1e-16, 'log')).toBe('10⁻¹⁶');
    expect(tickLabel(100, 'log')).toBe('10²');
    expect(tickLabel(0.25, 'linear')).toBe('0.25');
    expect(tickLabel(-1.5, 'linear')).toBe('−1.5');
    expect(tickLabel(3, 'linear')).toBe('3');
  });

  it('pointsOf leaves out non-finite values and, on a log axis, values ≤ 0', () => {
    const px = (x: number): number => x * 10;
    const py = (y: number): number => 100 - y;
    expect(pointsOf({ x: [0, 1, 2, 3], y: [1, NaN, 0, 2] }, px, py, false)).toBe(
      '0.0,99.0 20.0,100.0 30.0,98.0',
    );
    expect(pointsOf({ x: [0, 1, 2, 3], y: [1, NaN, 0, 2] }, px, py, true)).toBe('0.0,99.0 30.0,98.0');
  });
});

describe('pointsOf, digit by digit', () => {
  /** The toFixed form it replaces: the oracle. */
  const byToFixed = (x: number[], y: number[], yLog: boolean): string =>
    x
      .map((xi, i) => [xi, y[i]] as const)
      .filter(([, yi]) => Number.isFinite(yi) && !(yLog && !(yi > 0)))
      .map(([xi, yi]) => `${xi.toFixed(1)},${yi.toFixed(1)}`)
      .join(' ');
  // Pixel-like values, exact ties (x.x5 and x.x25), tiny negatives, huge values, non-finite x.
  const value = fc.oneof(
    fc.double({ min: -2000, max: 2000, noNaN: true }),
    fc.integer({ min: -40000, max: 40000 }).map((n) => n / 20),
    fc.integer({ min: -40000, max: 40000 }).map((n) => n / 40),
    fc.double({ min: -0.06, max: 0.06, noNaN: true }),
    fc.constantFrom(0, -0, 1e6, -1e6 - 0.05, 123456789.25, 1e21, NaN, Infinity),
  );
  it('spells every point as toFixed(1) does, and skips what it skipped', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(value, value), { maxLength: 300 }), fc.boolean(), (pts, yLog) => {
        const x = pts.map((p) => p[0]);
        const y = pts.map((p) => p[1]);
        const id = (v: number): number => v;
        expect(pointsOf({ x, y }, id, id, yLog)).toBe(byToFixed(x, y, yLog));
      }),
      { numRuns: 400 },
    );
  });
});
