/**
 * SLERP (Lecture 2.2) and its pitfalls (docs/lecture-notes.md §4.1–§4.4): the ends, S³, constant speed, the linear
 * system, the short arc, θ → 0, the clamped arccos, antipodal ends; nlerp; three.js as an oracle.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { Quat } from '../../src/math';
import { expectClose, expectRangeError, fc, maxDiff, unitQuatArb, unitVecArb } from './helpers';

const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];
const tArb = fc.double({ min: 0, max: 1, noNaN: true });

/** The lecture's formula, as printed, with θ = arccos(qs·qf) (no flip, no clamp, no fallback). */
function rawSlerp(qs: Quat, qf: Quat, t: number): Quat {
  const th = Math.acos(M.dot(qs, qf));
  const a = Math.sin((1 - t) * th) / Math.sin(th);
  const b = Math.sin(t * th) / Math.sin(th);
  return [a * qs[0] + b * qf[0], a * qs[1] + b * qf[1], a * qs[2] + b * qf[2], a * qs[3] + b * qf[3]];
}

describe('SLERP claims (Lecture 2.2)', () => {
  it('q_t ∈ S³, q_0 = qs and q_1 = qf exactly (qf flipped to −qf when qs·qf < 0)', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (qs, qf, t) => {
        expect(M.norm(M.slerp(qs, qf, t))).toBeCloseTo(1, 14);
        expect(M.slerp(qs, qf, 0)).toEqual([...qs]);
        expect(M.slerp(qs, qf, 1)).toEqual(M.dot(qs, qf) < 0 ? [...neg(qf)] : [...qf]);
        expect(M.slerp(qs, qf, 1, { shortestArc: false })).toEqual([...qf]);
      }),
    );
  });

  it('the linear system: qs·q_t = cos(tθ), qf·q_t = cos((1 − t)θ), and the weights are α = sin((1−t)θ)/sin θ, μ = sin(tθ)/sin θ', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (qs, qf0, t) => {
        const qf = M.dot(qs, qf0) < 0 ? neg(qf0) : qf0;
        const th = Math.acos(Math.min(1, M.dot(qs, qf)));
        fc.pre(th > 1e-3 && th < Math.PI - 1e-3);
        const q = M.slerp(qs, qf, t);
        expect(M.dot(qs, q)).toBeCloseTo(Math.cos(t * th), 12);
        expect(M.dot(qf, q)).toBeCloseTo(Math.cos((1 - t) * th), 12);
        expectClose(q, rawSlerp(qs, qf, t), 1e-12);
      }),
    );
  });

  it('constant speed: the rotation angle from qs to q_t is t times the one from qs to qf (2tθ)', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (qs, qf, t) => {
        const total = M.angleBetween(qs, qf);
        expect(M.angleBetween(qs, M.slerp(qs, qf, t))).toBeCloseTo(t * total, 11);
        expect(M.angleBetween(M.slerp(qs, qf, t), qf)).toBeCloseTo((1 - t) * total, 11);
      }),
    );
  });

  it('the animation x ↦ q_t x q̄_t turns x steadily about the fixed axis of qf qs⁻¹', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (qs, qf) => {
        const rel = M.mul(M.slerp(qs, qf, 0.5), M.conj(qs));
        const full = M.mul(M.slerp(qs, qf, 1), M.conj(qs));
        // rel² = full: half way is half the relative rotation
        expect(M.sameRotation(M.mul(rel, rel), full, 1e-12)).toBe(true);
      }),
    );
  });
});

describe('SLERP pitfalls (docs/lecture-notes.md §4.1–§4.3)', () => {
  it('4.1 qs·qf < 0: the short arc stays within the target angle; the raw formula sweeps the long way', () => {
    const qs = M.fromAxisAngle([0, 0, 1], 0);
    const qf = neg(M.fromAxisAngle([0, 0, 1], 0.1)); // the same rotation as 0.10 rad, but qs·qf < 0
    let ours = 0;
    let raw = 0;
    for (let i = 0; i <= 100; i++) {
      ours = Math.max(ours, M.angleBetween(qs, M.slerp(qs, qf, i / 100)));
      raw = Math.max(raw, M.angleBetween(qs, rawSlerp(qs, qf, i / 100)));
    }
    expect(ours).toBeLessThanOrEqual(0.1 + 1e-15);
    expect(raw).toBeGreaterThan(3.1);
    expectClose(M.slerp(qs, qf, 1), neg(qf), 0); // q_1 = −qf: continuous from qs
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (a, b, t) => {
        expect(M.angleBetween(a, M.slerp(a, b, t))).toBeLessThanOrEqual(M.angleBetween(a, b) + 1e-12);
      }),
    );
  });

  it('the tie qs·qf = 0 is not flipped', () => {
    const qs: Quat = [1, 0, 0, 0];
    const qf: Quat = [0, 0, 1, 0];
    expect(M.slerp(qs, qf, 1)).toEqual(qf);
    expectClose(M.slerp(qs, qf, 0.5), [Math.SQRT1_2, 0, Math.SQRT1_2, 0], 4e-16);
    const qf2: Quat = [-0, 0, -1, 0]; // qs·qf2 = −0: still a tie
    expect(M.slerp(qs, qf2, 1)).toEqual(qf2);
  });

  it('4.2 θ → 0: no NaN, exact for qf = qs, accurate for a 1e-9 rad step (arccos returns 0 there: 0/0)', () => {
    fc.assert(
      fc.property(
        unitQuatArb,
        unitVecArb,
        tArb,
        fc.constantFrom(0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-5, 1e-4),
        (qs, u, t, d) => {
          const qf = M.mul(qs, M.fromAxisAngle(u, d));
          const q = M.slerp(qs, qf, t);
          for (const x of q) expect(Number.isFinite(x)).toBe(true);
          expect(M.norm(q)).toBeCloseTo(1, 15);
          // exact expected value: qs · (t-th power of the relative rotation)
          const expected = M.mul(qs, M.fromAxisAngle(u, t * d));
          expect(maxDiff(q, expected)).toBeLessThan(1e-15 + 1e-9 * d);
        },
      ),
    );
    const q = M.normalize([1, 2, 3, 4]);
    expect(maxDiff(M.slerp(q, q, 0.3), q)).toBeLessThanOrEqual(2.3e-16);
    const one: Quat = [1, 0, 0, 0];
    const near = M.fromAxisAngle([1, 0, 0], 1e-9);
    expect(rawSlerp(one, near, 0.5).some(Number.isNaN)).toBe(true); // the naive formula: 0/0
    expectClose(M.slerp(one, near, 0.5), M.fromAxisAngle([1, 0, 0], 5e-10), 1e-16);
  });

  it('regression: ends a few ulps apart (sin θ ~ 1e-15) are not mistaken for antipodal ones', () => {
    const qs: Quat = [5e-324, -0.7071067811865474, -8.234574428221423e-180, -0.7071067811865478];
    const qf: Quat = [
      -1.3387178348596242e-284, -0.7071067811865478, 2.951276916156558e-134, -0.7071067811865474,
    ];
    for (const t of [1.7626930959980796e-10, 0.5, 1 - 1e-12]) {
      const q = M.slerp(qs, qf, t);
      expect(M.angleBetween(qs, q)).toBeLessThan(1e-14);
      expect(Math.abs(q[0]) + Math.abs(q[2])).toBeLessThan(1e-100);
    }
  });

  it('4.2 the clamped arccos: q·q > 1 after normalising makes arccos NaN; slerp(q, q, t) is still q', () => {
    let found = 0;
    fc.assert(
      fc.property(unitQuatArb, tArb, (q, t) => {
        if (M.dot(q, q) > 1) found++;
        const r = M.slerp(q, q, t);
        expect(maxDiff(r, q)).toBeLessThan(3e-16);
      }),
      { numRuns: 200 },
    );
    expect(found).toBeGreaterThan(0);
  });

  it('4.3 qf = −qs with shortestArc: the constant qs (the same rotation); the raw formula returns garbage', () => {
    fc.assert(
      fc.property(unitQuatArb, tArb, (qs, t) => {
        expect(maxDiff(M.slerp(qs, neg(qs), t), qs)).toBeLessThan(3e-16);
      }),
    );
    const qs = M.normalize([1, 2, 3, 4]);
    const raw = rawSlerp(qs, neg(qs), 0.25);
    expect(raw.some(Number.isNaN) || Math.abs(M.norm(raw) - 1) > 0.1).toBe(true);
  });

  it('4.3 qf = −qs without shortestArc: a half great circle through qs·i, |q_t| = 1, ends exact', () => {
    fc.assert(
      fc.property(unitQuatArb, tArb, (qs, t) => {
        const q = M.slerp(qs, neg(qs), t, { shortestArc: false });
        expect(M.norm(q)).toBeCloseTo(1, 15);
        expectClose(
          q,
          M.add(M.scale(qs, Math.cos(Math.PI * t)), M.scale(M.mul(qs, [0, 1, 0, 0]), Math.sin(Math.PI * t))),
          1e-15,
        );
        // nearly antipodal (1e-9 apart): still on S³ and continuous at the ends
        const far = neg(M.mul(qs, M.fromAxisAngle([0, 1, 0], 1e-9)));
        const r = M.slerp(qs, far, t, { shortestArc: false });
        expect(M.norm(r)).toBeCloseTo(1, 14);
      }),
    );
    const qs = M.normalize([1, 2, 3, 4]);
    expect(M.slerp(qs, neg(qs), 0, { shortestArc: false })).toEqual([...qs]);
    expect(M.slerp(qs, neg(qs), 1, { shortestArc: false })).toEqual([...neg(qs)]);
  });

  it('4.4 evaluating q_t from the keyframes every frame keeps |q_t| = 1 (no accumulation)', () => {
    const qs = M.normalize([0.3, -1, 2, 0.5]);
    const qf = M.normalize([2, 1, -0.5, 1]);
    let worst = 0;
    for (let i = 0; i <= 10000; i++)
      worst = Math.max(worst, Math.abs(M.norm(M.slerp(qs, qf, i / 10000)) - 1));
    expect(worst).toBeLessThan(6e-16);
  });
});

describe('nlerp', () => {
  it('lies on the same great-circle arc as slerp, with the same ends, within 1e-6 rad of slerp above SLERP_NLERP_DOT', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (qs, qf, t) => {
        const n = M.nlerp(qs, qf, t);
        expect(M.norm(n)).toBeCloseTo(1, 15);
        expect(M.nlerp(qs, qf, 0)).toEqual([...qs]);
        expect(M.nlerp(qs, qf, 1)).toEqual(M.slerp(qs, qf, 1));
        // n is slerp at some parameter: the angle along the arc is monotone and between the ends
        const a = M.angleBetween(qs, n);
        expect(M.sameRotation(M.slerp(qs, qf, a / Math.max(M.angleBetween(qs, qf), 1e-300)), n, 1e-7)).toBe(
          true,
        );
      }),
    );
    fc.assert(
      fc.property(unitQuatArb, unitVecArb, tArb, (qs, u, t) => {
        const qf = M.mul(qs, M.fromAxisAngle(u, 2 * Math.acos(M.SLERP_NLERP_DOT)));
        expect(M.angleBetween(M.nlerp(qs, qf, t), M.slerp(qs, qf, t))).toBeLessThan(1.1e-6);
      }),
    );
  });

  it('throws a RangeError when the chord passes through 0', () => {
    const qs = M.normalize([1, 2, 3, 4]);
    expectRangeError(() => M.nlerp(qs, neg(qs), 0.5, { shortestArc: false }), 'nlerp', /antipodal/);
  });
});

describe('three.js Quaternion.slerpQuaternions as an oracle', () => {
  it('agrees on the same random inputs (three also takes the short arc)', () => {
    const toT = (q: Quat) => new THREE.Quaternion(q[1], q[2], q[3], q[0]);
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (qs, qf, t) => {
        const r = new THREE.Quaternion().slerpQuaternions(toT(qs), toT(qf), t);
        expect(M.sameRotation(M.slerp(qs, qf, t), [r.w, r.x, r.y, r.z], 1e-7)).toBe(true);
      }),
    );
  });
});
