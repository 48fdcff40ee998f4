/** Rotations of S² as Möbius maps (src/math/mobius.ts; docs/lecture-notes.md, claim table item 2.1). */
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { Complex, Quat, Vec3 } from '../../src/math';
import { expectRangeError, fc, unitQuatArb, unitVecArb } from './helpers';

const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];

function closeC(a: Complex | null, b: Complex | null, tol: number): void {
  if (a === null || b === null) {
    expect(a).toBe(b);
    return;
  }
  const s = Math.max(1, Math.hypot(a[0], a[1]));
  expect(Math.hypot(a[0] - b[0], a[1] - b[1]) / s).toBeLessThan(tol);
}

/** A point of S² away from N (its image stays within |z| < 1e4). */
const offPoleArb = unitVecArb.filter((x) => x[2] < 0.999);

describe('mobiusOfQuat', () => {
  it('M_q(p(x)) = p(R_q x) for random q and x', () => {
    fc.assert(
      fc.property(unitQuatArb, offPoleArb, (q, x) => {
        const y = M.rotate(q, x);
        fc.pre(y[2] < 0.999);
        const m = M.mobiusOfQuat(q);
        closeC(M.mobiusApply(m, M.stereographicS2(x)), M.stereographicS2(y), 1e-9);
      }),
    );
  });

  it('ad − bc = 1, c = −b̄, d = ā; a non-unit q gives the map of q/|q|', () => {
    fc.assert(
      fc.property(unitQuatArb, fc.double({ min: 0.1, max: 10, noNaN: true }), (q, s) => {
        const m = M.mobiusOfQuat(q);
        const det = M.mobiusDeterminant(m);
        expect(det[0]).toBeCloseTo(1, 12);
        expect(det[1]).toBeCloseTo(0, 12);
        expect(m[4]).toBeCloseTo(-m[2], 15);
        expect(m[5]).toBeCloseTo(m[3], 15);
        expect(m[6]).toBeCloseTo(m[0], 15);
        expect(m[7]).toBeCloseTo(-m[1], 15);
        expect(M.sameMobius(M.mobiusOfQuat([q[0] * s, q[1] * s, q[2] * s, q[3] * s]), m, 1e-14)).toBe(true);
      }),
    );
  });

  it('golden values: a = a0 + a3 i, b = −a2 + a1 i; a turn about k by θ is z ↦ e^{iθ} z', () => {
    expect(M.mobiusOfQuat([0.5, 0.5, 0.5, 0.5])).toEqual([0.5, 0.5, -0.5, 0.5, 0.5, 0.5, 0.5, -0.5]);
    const t = 1.1;
    const m = M.mobiusOfQuat(M.fromAxisAngle([0, 0, 1], t));
    closeC(M.mobiusApply(m, [2, 0]), [2 * Math.cos(t), 2 * Math.sin(t)], 1e-15);
    expect(M.isEuclideanRotation(m)).toBe(true);
    expect(M.isEuclideanRotation(M.mobiusOfQuat(M.fromAxisAngle([1, 0, 1], t)))).toBe(false);
  });

  it('M_q and M_−q are one map', () => {
    fc.assert(
      fc.property(unitQuatArb, fc.double({ min: -50, max: 50, noNaN: true }), (q, u) => {
        const a = M.mobiusOfQuat(q);
        const b = M.mobiusOfQuat(neg(q));
        expect(M.sameMobius(a, b)).toBe(true);
        closeC(M.mobiusApply(a, [u, 0.3]), M.mobiusApply(b, [u, 0.3]), 1e-12);
      }),
    );
  });

  it('M of a product is the composition of the maps: M_pq = M_p ∘ M_q', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, fc.double({ min: -5, max: 5, noNaN: true }), (p, q, u) => {
        const pq = M.mobiusOfQuat(M.mul(p, q));
        const comp = M.mobiusCompose(M.mobiusOfQuat(p), M.mobiusOfQuat(q));
        expect(M.sameMobius(pq, comp, 1e-12)).toBe(true);
        const z: Complex = [u, -0.7];
        const w = M.mobiusApply(M.mobiusOfQuat(q), z);
        closeC(M.mobiusApply(pq, z), M.mobiusApply(M.mobiusOfQuat(p), w), 1e-8);
      }),
    );
  });

  it('∞ in and out: M(∞) = a/c = p(R_q N), M(−d/c) = ∞', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const m = M.mobiusOfQuat(q);
        const n = M.rotate(q, [0, 0, 1]);
        fc.pre(n[2] < 0.999 && Math.hypot(m[4], m[5]) > 1e-6);
        closeC(M.mobiusApply(m, null), M.stereographicS2(n), 1e-9);
        const pole = M.cDiv([-m[6], -m[7]], [m[4], m[5]]);
        const w = M.mobiusApply(m, pole);
        expect(w === null || Math.hypot(w[0], w[1]) > 1e8).toBe(true);
      }),
    );
  });

  it('throws RangeError for the zero or a non-finite quaternion', () => {
    expectRangeError(() => M.mobiusOfQuat([0, 0, 0, 0]), 'mobiusOfQuat', /zero/);
    expectRangeError(() => M.mobiusOfQuat([NaN, 0, 0, 1]), 'mobiusOfQuat', /non-finite/);
  });

  it('writes out, and out may alias the input of compose', () => {
    const o = new Float64Array(8);
    expect(M.mobiusOfQuat([1, 2, 3, 4], o)).toBe(o);
    const a = M.mobiusOfQuat([1, 2, 3, 4]);
    const b = M.mobiusOfQuat([0.3, -1, 0.2, 0.5]);
    const want = M.mobiusCompose(a, b);
    const alias = [...a];
    expect(M.mobiusCompose(alias, b, alias)).toBe(alias);
    expect(alias).toEqual(want);
  });
});

describe('mobiusFixedPoints', () => {
  it('the fixed points of M_q are p(u) and p(−u), u the axis of q; c = 0 puts one at ∞', () => {
    fc.assert(
      fc.property(unitVecArb, fc.double({ min: 0.1, max: 6, noNaN: true }), (u, t) => {
        fc.pre(Math.abs(u[2]) < 0.999);
        const m = M.mobiusOfQuat(M.fromAxisAngle(u, t));
        const fp = M.mobiusFixedPoints(m)!;
        const want = [M.stereographicS2(u), M.stereographicS2([-u[0], -u[1], -u[2]] as Vec3)];
        for (const z of fp) {
          const w = M.mobiusApply(m, z);
          closeC(w, z, 1e-7);
        }
        const match = (a: Complex | null, b: Complex | null) =>
          a === null || b === null
            ? a === b
            : Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-7 * Math.max(1, Math.hypot(b[0], b[1]));
        expect(
          (match(fp[0], want[0]) && match(fp[1], want[1])) ||
            (match(fp[0], want[1]) && match(fp[1], want[0])),
        ).toBe(true);
      }),
    );
    const polar = M.mobiusFixedPoints(M.mobiusOfQuat(M.fromAxisAngle([0, 0, 1], 1)))!;
    expect(polar[0]).toBeNull();
    expect(Math.hypot(...polar[1]!)).toBe(0);
    expect(M.mobiusFixedPoints(M.mobiusOfQuat([1, 0, 0, 0]))).toBeNull();
  });
});

describe('mobiusOfQuatFromPole', () => {
  it('p_P(R_q x) = M^P_q(p_P(x)); Euclidean exactly when the pole is on the axis', () => {
    fc.assert(
      fc.property(unitQuatArb, unitVecArb, unitVecArb, (q, pole, x) => {
        const r = M.poleFrame(pole);
        const y = M.rotate(q, x);
        const zx = M.stereographicFromPole(r, x);
        const zy = M.stereographicFromPole(r, y);
        fc.pre(zx !== null && zy !== null && Math.hypot(...zx) < 1e3 && Math.hypot(...zy) < 1e3);
        closeC(M.mobiusApply(M.mobiusOfQuatFromPole(q, pole), zx), zy, 1e-8);
      }),
    );
    fc.assert(
      fc.property(unitVecArb, fc.double({ min: 0.2, max: 6, noNaN: true }), (u, t) => {
        const q = M.fromAxisAngle(u, t);
        expect(M.isEuclideanRotation(M.mobiusOfQuatFromPole(q, u), 1e-9)).toBe(true);
        expect(M.isEuclideanRotation(M.mobiusOfQuatFromPole(q, [-u[0], -u[1], -u[2]]), 1e-9)).toBe(true);
      }),
    );
  });

  it('the pole N gives M_q itself', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        expect(M.sameMobius(M.mobiusOfQuatFromPole(q, [0, 0, 1]), M.mobiusOfQuat(q), 1e-15)).toBe(true);
      }),
    );
  });
});
