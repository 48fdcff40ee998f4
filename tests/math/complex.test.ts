/** Complex arithmetic (src/math/complex.ts). */
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import { expectRangeError, fc } from './helpers';

const num = fc.double({ min: -1e3, max: 1e3, noNaN: true });
const cArb = fc.tuple(num, num);

describe('complex numbers', () => {
  it('field laws: (z/w)·w = z, z·z̄ = |z|², √z² = z for re z > 0', () => {
    fc.assert(
      fc.property(cArb, cArb, (z, w) => {
        fc.pre(Math.hypot(w[0], w[1]) > 1e-6);
        const back = M.cMul(M.cDiv(z, w), w);
        const s = Math.max(1, M.cAbs(z));
        expect(Math.hypot(back[0] - z[0], back[1] - z[1]) / s).toBeLessThan(1e-12);
        const zz = M.cMul(z, M.cConj(z));
        expect(zz[0]).toBeCloseTo(M.cAbs(z) ** 2, 6);
        expect(zz[1]).toBe(0);
        const r = M.cSqrt(M.cMul(z, z));
        if (z[0] > 1e-6) expect(Math.hypot(r[0] - z[0], r[1] - z[1]) / s).toBeLessThan(1e-9);
        expect(M.cAdd(z, w)).toEqual([z[0] + w[0], z[1] + w[1]]);
        expect(M.cSub(z, w)).toEqual([z[0] - w[0], z[1] - w[1]]);
        expect(M.cScale(z, 2)).toEqual([2 * z[0], 2 * z[1]]);
      }),
    );
  });

  it('Smith division does not overflow; division by 0 is a RangeError', () => {
    expect(M.cDiv([1e300, 1e300], [1e300, 1e300])).toEqual([1, 0]);
    expectRangeError(() => M.cDiv([1, 0], [0, 0]), 'cDiv', /division by the complex number 0/);
  });

  it('out may alias an input', () => {
    const z: [number, number] = [1, 2];
    expect(M.cMul(z, [3, -1], z)).toBe(z);
    expect(z).toEqual([5, 5]);
  });
});
