/**
 * Powers and ScLERP of dual quaternions (src/math/dual-quat-screw.ts): σ^τ along the screw, and
 * σ_t = σ0 (σ̄0 σ1)^t with one screw axis at constant speed; against SLERP (Lecture 2.2), the screw
 * of the matrices and gl-matrix's quat2.multiply for integer powers. Each case that trips
 * implementations up has a test: equal rotations (no division by sin θ), opposite ends, the tie
 * a0·a1 = 0, tiny and subnormal angles, the long way, non-unit input.
 */
import { quat2 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { DualQuat, Vec3 } from '../../src/math';
import { dualArb, dualOf, expectSameScrew, fromGl, negDual, screwArb, toGl } from './dual-quat-helpers';
import { expectClose, expectRangeError, fc, unitQuatArb, vecArb } from './helpers';

const tArb = fc.double({ min: 0, max: 1, noNaN: true });
const ONE: DualQuat = [1, 0, 0, 0, 0, 0, 0, 0];
const move = (s: DualQuat, x: Vec3) => M.dualQuatTransformPoint(s, x);
/** The world-frame step from σ0 to σ: σ σ̄0. */
const step = (s: DualQuat, s0: DualQuat) => M.dualQuatMul(s, M.dualQuatConj(s0));
/** σ, or −σ where that is the short way from σ0 (the sign sclerp takes at t = 1). */
const near = (s0: DualQuat, s: DualQuat) =>
  M.dot(s0.slice(0, 4) as never, s.slice(0, 4) as never) < 0 ? negDual(s) : s;

describe('pow: σ^τ along the screw', () => {
  it('σ^0 = 1, σ^1 = σ (the short-way sign), σ^a σ^b = σ^(a+b), integer powers are products (gl-matrix)', () => {
    fc.assert(
      fc.property(dualArb, tArb, tArb, (s, a, b) => {
        const sp = s[0] < 0 ? negDual(s) : s;
        expectClose(M.dualQuatPow(s, 0), ONE, 1e-16);
        expectClose(M.dualQuatPow(s, 1), sp, 1e-14);
        expect(
          M.sameMotion(
            M.dualQuatMul(M.dualQuatPow(s, a), M.dualQuatPow(s, b)),
            M.dualQuatPow(s, a + b),
            1e-12,
          ),
        ).toBe(true);
        let g = toGl(s);
        for (let k = 0; k < 2; k++) g = Array.from(quat2.multiply(new Array(8).fill(0), g, toGl(s)));
        expect(M.sameMotion(M.dualQuatPow(s, 3), fromGl(g), 1e-12)).toBe(true);
        // σ and −σ give the same powers, except on the tie a0 = 0 (a half turn: both ways are π)
        if (s[0] !== 0) expectClose(M.dualQuatPow(negDual(s), a), M.dualQuatPow(s, a), 1e-15);
      }),
    );
  });

  it('on the tie a0 = 0 (a half turn) σ is not flipped: σ^½ and (−σ)^½ are the two quarter turns', () => {
    const s: DualQuat = [0, 0, 0, 1, 0, 0, 0, 0]; // the half turn about z
    const c = Math.SQRT1_2;
    expectClose(M.dualQuatPow(s, 0.5), [c, 0, 0, c, 0, 0, 0, 0], 2e-16);
    expectClose(M.dualQuatPow(negDual(s), 0.5), [c, 0, 0, -c, 0, 0, 0, 0], 2e-16);
  });

  it('keeps the axis and scales angle and slide: toScrew(σ^τ) = (τθ, u, p, τh)', () => {
    fc.assert(
      fc.property(screwArb, tArb, (sc, tau) => {
        fc.pre(tau > 1e-3);
        const s = M.dualQuatFromScrew(sc);
        const got = M.dualQuatToScrew(M.dualQuatPow(s, tau));
        const want = M.dualQuatToScrew(s);
        want.angleRad *= tau;
        want.slide *= tau;
        expectSameScrew(want, got, 1e-10);
      }),
    );
  });

  it('a pure translation or a tiny turn needs no division by sin θ: σ^τ stays finite and exact', () => {
    const t = M.dualQuatFromRotationTranslation([1, 0, 0, 0], [1e-3, 2, -3]);
    expectClose(
      M.dualQuatPow(t, 0.3),
      M.dualQuatFromRotationTranslation([1, 0, 0, 0], [3e-4, 0.6, -0.9]),
      1e-16,
    );
    for (const angleRad of [1e-12, 1e-200, 1e-320]) {
      for (const tau of [0.5, 1e-7]) {
        const sc = { angleRad, axisDirection: [1, 0, 0] as Vec3, axisPoint: [0, 1, 0] as Vec3, slide: 1 };
        const part = { ...sc, angleRad: tau * angleRad, slide: tau };
        expectClose(M.dualQuatPow(M.dualQuatFromScrew(sc), tau), M.dualQuatFromScrew(part), 1e-16);
      }
    }
    // a subnormal half angle: sin(τφ) underflows, yet the translation part still scales by τ
    const sub: DualQuat = [1, 0, 0, 3.5e-323, 0, 0, -5, 0];
    expectClose(M.dualQuatPow(sub, 1e-7), [1, 0, 0, 0, 0, 0, -5e-7, 0], 1e-16);
  });

  it('refuses a non-unit σ and a non-finite exponent', () => {
    const s = dualOf({ q: [0.5, 0.5, 0.5, 0.5], t: [1, 0, 0] });
    expectRangeError(() => M.dualQuatPow(s.map((v) => 1.01 * v) as never, 0.5), 'dualQuatPow', /not unit/);
    expectRangeError(() => M.dualQuatPow(s, NaN), 'dualQuatPow', /exponent is not finite/);
    expectRangeError(() => M.dualQuatPow([0, 0, 0, 0, 0, 0, 0, 0], 0.5), 'dualQuatPow', /zero real part/);
  });
});

describe('ScLERP: one screw axis at constant speed', () => {
  it('gives the ends exactly at t = 0 and 1 (σ1 flipped to the short way), the same motions', () => {
    fc.assert(
      fc.property(dualArb, dualArb, (s0, s1) => {
        expect(M.sclerp(s0, s1, 0)).toEqual([...s0]);
        expect(M.sclerp(s0, s1, 1)).toEqual([...near(s0, s1)]);
        expect(M.sclerp(s0, s1, 1, { shortestArc: false })).toEqual([...s1]);
        expect(M.sameMotion(M.sclerp(s0, s1, 1e-300), s0, 1e-15)).toBe(true);
        expect(M.sameMotion(M.sclerp(s0, s1, 1 - 1e-16), s1, 1e-12)).toBe(true);
      }),
    );
  });

  it('keeps the screw axis of σ1 σ̄0 and moves angle and slide linearly in t', () => {
    fc.assert(
      fc.property(dualArb, dualArb, tArb, (s0, s1, t) => {
        const whole = M.dualQuatToScrew(step(near(s0, s1), s0));
        fc.pre(whole.angleRad > 0.05 && t > 1e-3);
        const part = M.dualQuatToScrew(step(M.sclerp(s0, s1, t), s0));
        expectSameScrew({ ...whole, angleRad: t * whole.angleRad, slide: t * whole.slide }, part, 1e-9);
      }),
    );
  });

  it('a marked point runs along a helix at constant speed: fixed distance to the axis, linear height and angle', () => {
    fc.assert(
      fc.property(dualArb, dualArb, vecArb, (s0, s1, x) => {
        const w = M.dualQuatToScrew(step(near(s0, s1), s0));
        fc.pre(w.angleRad > 0.05);
        const x0 = move(s0, x);
        const rel = (y: Vec3) => M.vec3Sub(y, w.axisPoint);
        const radius = (y: Vec3) => M.vec3Length(M.vec3Cross(rel(y), w.axisDirection));
        const height = (y: Vec3) => M.vec3Dot(rel(y), w.axisDirection);
        const speeds: number[] = [];
        let prev = x0;
        for (let k = 1; k <= 8; k++) {
          const y = move(M.sclerp(s0, s1, k / 8), x);
          expect(radius(y)).toBeCloseTo(radius(x0), 9);
          expect(height(y) - height(x0)).toBeCloseTo((k / 8) * w.slide, 9);
          speeds.push(M.vec3Length(M.vec3Sub(y, prev)));
          prev = y;
        }
        for (const v of speeds) expect(v).toBeCloseTo(speeds[0], 9);
      }),
    );
  });

  it('with no translation it is SLERP (Lecture 2.2), dual part zero', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (q0, q1, t) => {
        const s = M.sclerp(dualOf({ q: q0, t: [0, 0, 0] }), dualOf({ q: q1, t: [0, 0, 0] }), t);
        expectClose(s.slice(0, 4), M.slerp(M.normalize(q0), M.normalize(q1), t), 1e-14);
        expectClose(s.slice(4), [0, 0, 0, 0], 1e-16);
      }),
    );
  });

  it('σ1 and −σ1 are one motion: the short way gives the same path', () => {
    fc.assert(
      fc.property(dualArb, dualArb, tArb, (s0, s1, t) => {
        // not on the tie a0·a1 = 0 (relative half turn), where the two ways are equally short
        fc.pre(Math.abs(M.dot(s0.slice(0, 4) as never, s1.slice(0, 4) as never)) > 1e-9);
        expectClose(M.sclerp(s0, negDual(s1), t), M.sclerp(s0, s1, t), 1e-13);
      }),
    );
  });

  it('equal rotations (a pure translation between the ends): the straight line, no division by sin θ', () => {
    fc.assert(
      fc.property(unitQuatArb, vecArb, vecArb, tArb, fc.boolean(), (q, ta, tb, t, neg) => {
        const s1 = dualOf({ q, t: tb });
        const s = M.sclerp(dualOf({ q, t: ta }), neg ? negDual(s1) : s1, t);
        const lerp = M.vec3Add(M.vec3Scale(ta, 1 - t), M.vec3Scale(tb, t));
        expect(M.sameMotion(s, dualOf({ q, t: lerp }), 1e-13)).toBe(true);
      }),
    );
  });

  it('opposite ends: σ1 = −σ0 stays at σ0; without the short way it turns once about the body’s x-axis', () => {
    fc.assert(
      fc.property(dualArb, tArb, (s0, t) => {
        expectClose(M.sclerp(s0, negDual(s0), t), s0, 1e-14);
        const long = M.sclerp(s0, negDual(s0), t, { shortestArc: false });
        M.assertUnitDualQuat('test', long);
        const turn = M.dualQuatFromScrew({
          angleRad: 2 * Math.PI * t,
          axisDirection: [1, 0, 0],
          axisPoint: null,
          slide: 0,
        });
        expectClose(long, M.dualQuatMul(s0, turn), 1e-13);
      }),
    );
  });

  it('without the short way it takes the long turn: the midpoint turns by π − θ/2, not θ/2', () => {
    fc.assert(
      fc.property(dualArb, dualArb, (s0, s1) => {
        const whole = M.dualQuatToScrew(step(near(s0, s1), s0)).angleRad;
        fc.pre(whole > 0.05 && whole < Math.PI - 0.05);
        const far = negDual(near(s0, s1));
        const mid = M.dualQuatToScrew(step(M.sclerp(s0, far, 0.5, { shortestArc: false }), s0));
        expect(mid.angleRad).toBeCloseTo(Math.PI - whole / 2, 10);
        const short = M.dualQuatToScrew(step(M.sclerp(s0, far, 0.5), s0));
        expect(short.angleRad).toBeCloseTo(whole / 2, 10);
      }),
    );
  });

  it('half-turn ends (a0·a1 = 0, the tie): not flipped, finite, unit', () => {
    const s0 = dualOf({ q: [1, 0, 0, 0], t: [1, 0, 0] });
    const s1 = dualOf({ q: [0, 0, 0, 1], t: [0, 2, 0] });
    for (const t of [0.25, 0.5, 0.75]) M.assertUnitDualQuat('test', M.sclerp(s0, s1, t));
    expect(M.sclerp(s0, s1, 1)).toEqual([...s1]);
    expect(M.dualQuatToScrew(step(M.sclerp(s0, s1, 0.5), s0)).angleRad).toBeCloseTo(Math.PI / 2, 14);
  });

  it('refuses non-unit ends, zero, NaN and a non-finite t, saying which end', () => {
    const s = dualOf({ q: [0.5, 0.5, 0.5, 0.5], t: [1, 0, 0] });
    const skew = [...s] as M.MutDualQuat;
    skew[5] += 0.1;
    expectRangeError(() => M.sclerp(skew, s, 0.5), 'sclerp', /the first end is not unit \(a·b/);
    expectRangeError(
      () => M.sclerp(s, s.map((v) => 3 * v) as never, 0.5),
      'sclerp',
      /the second end is not unit/,
    );
    expectRangeError(
      () => M.sclerp(s, [0, 0, 0, 0, 0, 0, 0, 0], 0.5),
      'sclerp',
      /second end has a zero real part/,
    );
    expectRangeError(
      () => M.sclerp([NaN, 0, 0, 0, 0, 0, 0, 0], s, 0.5),
      'sclerp',
      /first end has a non-finite/,
    );
    expectRangeError(() => M.sclerp(s, s, Infinity), 'sclerp', /t is not finite/);
  });
});
