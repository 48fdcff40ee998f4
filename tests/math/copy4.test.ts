/**
 * copy4 (src/math/copy4.ts), the one writer of a quaternion's four components into `out`, and the
 * places that use it: mulF32 against its formula spelled out, bit for bit, and the special cases
 * that now return through it.
 */
import { describe, expect, it } from 'vitest';
import { copy4 } from '../../src/math/copy4';
import { hopfLift, inverseStereographic, mulF32, poleFrame } from '../../src/math';
import type { MutQuat, Quat } from '../../src/math';
import { fc, quatArb } from './helpers';

const anyDouble = fc.double();
const sameBits = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  a.length === b.length && Array.from(a).every((x, i) => Object.is(x, b[i]));

describe('copy4', () => {
  it('writes the four numbers in order into out, bit for bit (−0 and NaN too), and returns out', () => {
    fc.assert(
      fc.property(anyDouble, anyDouble, anyDouble, anyDouble, (a, b, c, d) => {
        const out: MutQuat = [9, 9, 9, 9];
        const r = copy4(a, b, c, d, out);
        expect(r).toBe(out);
        expect(sameBits(out, [a, b, c, d])).toBe(true);
      }),
    );
    const f = new Float64Array(4);
    expect(copy4(-0, NaN, Infinity, 1, f as unknown as MutQuat)).toBe(f);
    expect(sameBits(f, [-0, NaN, Infinity, 1])).toBe(true);
  });

  it('may be given a component of out itself (read before any write)', () => {
    const out: MutQuat = [1, 2, 3, 4];
    copy4(out[3], out[2], out[1], out[0], out);
    expect(out).toEqual([4, 3, 2, 1]);
  });
});

/** mulF32 as it wrote its result itself: the Hamilton product, every operation rounded to float32. */
function mulF32Ref(p: Quat, q: Quat): number[] {
  const f = Math.fround;
  const [a0, a1, a2, a3] = p.map(f);
  const [b0, b1, b2, b3] = q.map(f);
  return [
    f(f(f(f(a0 * b0) - f(a1 * b1)) - f(a2 * b2)) - f(a3 * b3)),
    f(f(f(f(a0 * b1) + f(a1 * b0)) + f(a2 * b3)) - f(a3 * b2)),
    f(f(f(f(a0 * b2) - f(a1 * b3)) + f(a2 * b0)) + f(a3 * b1)),
    f(f(f(f(a0 * b3) + f(a1 * b2)) - f(a2 * b1)) + f(a3 * b0)),
  ];
}

describe('the writers that use copy4 return what they returned before', () => {
  it('mulF32, bit for bit, into out (also when out is an input)', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        const want = mulF32Ref(p, q);
        expect(sameBits(mulF32(p, q), want)).toBe(true);
        const alias: MutQuat = [p[0], p[1], p[2], p[3]];
        expect(mulF32(alias, q, alias)).toBe(alias);
        expect(sameBits(alias, want)).toBe(true);
      }),
    );
  });

  it('hopfLift at b = −i (its special case) and at b = i', () => {
    const out: MutQuat = [7, 7, 7, 7];
    expect(hopfLift([-2, 0, 0], out)).toBe(out);
    expect(sameBits(out, [0, 0, 1, 0])).toBe(true);
    // From i to i: the shortest turn (1 + 1, i × i = 0) normalised, every zero positive.
    expect(sameBits(hopfLift([3, 0, 0]), [1, 0, 0, 0])).toBe(true);
  });

  it('poleFrame at P = −N is the half turn about i; inverseStereographic at ∞ is −1', () => {
    expect(sameBits(poleFrame([0, 0, -5]), [0, 1, 0, 0])).toBe(true);
    expect(sameBits(poleFrame([0, 0, 2]), [1, 0, 0, 0])).toBe(true);
    expect(sameBits(inverseStereographic(null), [-1, 0, 0, 0])).toBe(true);
    expect(sameBits(inverseStereographic([Infinity, 0, 0]), [-1, 0, 0, 0])).toBe(true);
    const out: MutQuat = [7, 7, 7, 7];
    expect(inverseStereographic(null, out)).toBe(out);
    expect(poleFrame([0, 0, -1], out)).toBe(out);
  });
});
