/**
 * The screw of a dual quaternion (src/math/dual-quat-screw.ts): toScrew and fromScrew, against the
 * isometry matrices of src/math (screwMatrix, screwOf, composeReflections, reflectionsOf), and the
 * dual quaternion of four reflections. Golden values, the degenerate screws (translation, identity,
 * half turn), tiny angles (θ from atan2), bad input. Powers and ScLERP: dual-quat-sclerp.test.ts.
 */
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { DualQuat, DualQuatScrew, Plane, Vec3 } from '../../src/math';
import {
  dualArb,
  dualOf,
  expectSameScrew,
  nearestPoint,
  negDual,
  poseArb,
  screwArb,
} from './dual-quat-helpers';
import { expectClose, expectRangeError, fc, planeArb, unitVecArb, vecArb } from './helpers';

const S = Math.SQRT1_2;
const ONE: DualQuat = [1, 0, 0, 0, 0, 0, 0, 0];
const pt = (m: ArrayLike<number>, x: Vec3) => M.mat4MulPoint(m, x);
const move = (s: DualQuat, x: Vec3) => M.dualQuatTransformPoint(s, x);

describe('golden screws, computed by hand', () => {
  it('the quarter turn about the z-axis through (1, 0, 0), sliding 2: θ = π/2, pitch 4/π', () => {
    const sc = {
      angleRad: Math.PI / 2,
      axisDirection: [0, 0, 1] as Vec3,
      axisPoint: [1, 0, 0] as Vec3,
      slide: 2,
    };
    const s = M.dualQuatFromScrew(sc);
    // m = p × u = (0, −1, 0); b = (−½ · √½, ½ · √½ u + √½ m) = √½ (−1, 0, −1, 1)
    expectClose(s, [S, 0, 0, S, -S, 0, -S, S], 2e-16);
    expectClose(move(s, [0, 0, 0]), [1, -1, 2], 1e-15); // R(0 − p) + p + 2 e3
    const back = M.dualQuatToScrew(s);
    expect(back.angleRad).toBeCloseTo(Math.PI / 2, 15);
    expectClose(back.axisDirection, [0, 0, 1], 1e-16);
    expectClose(back.axisPoint, [1, 0, 0], 1e-15);
    expect(back.slide).toBeCloseTo(2, 15);
    expect(back.pitch).toBeCloseTo(4 / Math.PI, 15);
  });

  it('the half turn about the x-axis through (0, 1, 0): σ = i + ε(−k)', () => {
    const s: DualQuat = [0, 1, 0, 0, 0, 0, 0, -1];
    expectClose(move(s, [0, 0, 0]), [0, 2, 0], 1e-16);
    const sc = M.dualQuatToScrew(s);
    expect(sc).toMatchObject({ angleRad: Math.PI, axisDirection: [1, 0, 0], slide: 0, pitch: 0 });
    expectClose(sc.axisPoint, [0, 1, 0], 0);
  });

  it('a pure translation: θ = 0, u = t/|t|, p = the origin, h = |t|, pitch = ∞; the identity: pitch 0', () => {
    const s = M.dualQuatFromRotationTranslation([1, 0, 0, 0], [0, 3, 4]);
    expect(M.dualQuatToScrew(s)).toEqual({
      angleRad: 0,
      axisDirection: [0, 0.6, 0.8],
      axisPoint: [0, 0, 0],
      slide: 5,
      pitch: Infinity,
    });
    expect(M.dualQuatToScrew(negDual(s)).slide).toBe(5);
    expect(M.dualQuatToScrew(ONE)).toEqual({
      angleRad: 0,
      axisDirection: [1, 0, 0],
      axisPoint: [0, 0, 0],
      slide: 0,
      pitch: 0,
    });
    expect(M.dualQuatToScrew(negDual(ONE)).angleRad).toBe(0);
    // fromScrew of screwOf's identity (nulls) and of this identity
    expect(M.dualQuatFromScrew({ angleRad: 0, axisDirection: null, axisPoint: null, slide: 0 })).toEqual([
      ...ONE,
    ]);
    expectClose(M.dualQuatFromScrew(M.dualQuatToScrew(ONE)), ONE, 0);
  });

  it('pow and sclerp: half of the quarter turn is the eighth turn; half of a translation is half of it', () => {
    const r = M.dualQuatFromRotationTranslation([S, 0, 0, S], [0, 0, 0]);
    const c = Math.cos(Math.PI / 8);
    const sn = Math.sin(Math.PI / 8);
    expectClose(M.dualQuatPow(r, 0.5), [c, 0, 0, sn, 0, 0, 0, 0], 1e-16);
    expectClose(M.sclerp(ONE, r, 0.5), [c, 0, 0, sn, 0, 0, 0, 0], 1e-16);
    const t = M.dualQuatFromRotationTranslation([1, 0, 0, 0], [2, 4, 6]);
    expectClose(M.dualQuatPow(t, 0.5), [1, 0, 0, 0, 0, 0.5, 1, 1.5], 0);
    expectClose(M.sclerp(ONE, t, 0.25), [1, 0, 0, 0, 0, 0.25, 0.5, 0.75], 0);
  });
});

describe('toScrew and fromScrew (Chasles, Lecture 2.1 g, docs/lecture-notes.md W5)', () => {
  it('fromScrew is the dual quaternion of screwMatrix: the same motion', () => {
    fc.assert(
      fc.property(screwArb, vecArb, (sc, x) => {
        expectClose(move(M.dualQuatFromScrew(sc), x), pt(M.screwMatrix(sc), x), 1e-12);
      }),
    );
  });

  it('toScrew ∘ fromScrew is the identity (with p the point nearest the origin), and pitch = h/θ', () => {
    fc.assert(
      fc.property(screwArb, (sc) => {
        const back = M.dualQuatToScrew(M.dualQuatFromScrew(sc));
        const want: DualQuatScrew = {
          angleRad: sc.angleRad,
          axisDirection: [...sc.axisDirection!],
          axisPoint: [...nearestPoint(sc.axisPoint!, sc.axisDirection!)],
          slide: sc.slide,
          pitch: sc.slide / sc.angleRad,
        };
        expectSameScrew(want, back, 1e-12);
        expect(back.pitch).toBeCloseTo(want.pitch, 10);
        expect(M.vec3Dot(back.axisPoint, back.axisDirection)).toBeCloseTo(0, 13);
      }),
    );
  });

  it('fromScrew ∘ toScrew is σ up to sign, for every motion (degenerate ones included)', () => {
    fc.assert(
      fc.property(dualArb, (s) => {
        // up to the report's threshold: a translation shorter than DUAL_QUAT_ZERO_EPS is the identity
        expect(M.sameMotion(M.dualQuatFromScrew(M.dualQuatToScrew(s)), s, M.DUAL_QUAT_ZERO_EPS)).toBe(true);
      }),
    );
  });

  it('toScrew agrees with screwOf on the matrix of the same motion', () => {
    fc.assert(
      fc.property(poseArb, (p) => {
        const s = dualOf(p);
        expectSameScrew(M.screwOf(M.dualQuatToMatrix4(s)), M.dualQuatToScrew(s), 1e-9);
      }),
    );
  });

  it('θ from atan2, not 2·acos: tiny angles keep their digits (2·acos(cos 5e-9) is 0)', () => {
    for (const angleRad of [1e-8, 1e-9, 3e-10]) {
      const sc = { angleRad, axisDirection: [0, 0.6, 0.8] as Vec3, axisPoint: [2, 0, 0] as Vec3, slide: 0.5 };
      const s = M.dualQuatFromScrew(sc);
      expect(2 * Math.acos(s[0])).toBe(0);
      const back = M.dualQuatToScrew(s);
      expect(Math.abs(back.angleRad - angleRad) / angleRad).toBeLessThan(1e-15);
      expectClose(back.axisPoint, [2, 0, 0], 1e-6);
      expect(back.slide).toBeCloseTo(0.5, 14);
    }
    // below DUAL_QUAT_ZERO_EPS it is reported as the translation it nearly is, as screwOf does
    const tiny = M.dualQuatFromScrew({
      angleRad: 1e-11,
      axisDirection: [0, 0, 1],
      axisPoint: [0, 0, 0],
      slide: 2,
    });
    expect(M.dualQuatToScrew(tiny)).toMatchObject({ angleRad: 0, slide: 2, pitch: Infinity });
  });
});

describe('four reflections make a screw (Lecture 2.1 c, g): the same screw from planes, matrix and dual quaternion', () => {
  it('reflectionsOf(screwMatrix(S)): screwOf of their composition = toScrew of the product of the planes π = n + ε d', () => {
    fc.assert(
      fc.property(screwArb, (sc) => {
        const planes = M.reflectionsOf(M.screwMatrix(sc));
        // four planes exactly when the slide is not zero (below ISOMETRY_EPS it counts as zero)
        if (Math.abs(sc.slide) > 1e-9) expect(planes.length).toBe(4);
        if (Math.abs(sc.slide) < 1e-11) expect(planes.length).toBe(2);
        const m = M.composeReflections(planes);
        const fromPlanes = M.dualQuatToScrew(M.dualQuatFromReflections(planes));
        expectSameScrew(M.screwOf(m), fromPlanes, 1e-9);
        expectSameScrew(M.dualQuatToScrew(M.dualQuatFromMatrix4(m)), fromPlanes, 1e-9);
      }),
    );
  });

  it('any four planes: the dual quaternion π4 π3 π2 π1 moves points as S4∘S3∘S2∘S1, and has screwOf’s screw', () => {
    fc.assert(
      fc.property(fc.array(planeArb, { minLength: 4, maxLength: 4 }), vecArb, (planes, x) => {
        const s = M.dualQuatFromReflections(planes);
        M.assertUnitDualQuat('test', s);
        let y: Vec3 = x;
        for (const p of planes) y = M.reflectPoint(p, y);
        expectClose(move(s, x), y, 1e-10);
        const m = M.composeReflections(planes);
        const sc = M.dualQuatToScrew(s);
        fc.pre(sc.angleRad > 0.05); // a well-defined axis (|p| ~ |v|/θ)
        expectSameScrew(M.screwOf(m), sc, 1e-8);
      }),
    );
  });

  it('two planes: a rotation about their line, or a translation by twice their distance', () => {
    const planes: Plane[] = [
      { normal: [0, 0, 2], offset: 2 }, // z = 1 (a non-unit normal)
      { normal: [0, 0, 1], offset: 4 },
    ];
    // π2° π1 = (k − 4ε)(k + ε) = −1 − 3εk: −(1 + ε t/2) with t = 6k, the same motion
    expectClose(M.dualQuatFromReflections(planes), [-1, 0, 0, 0, 0, 0, 0, -3], 1e-16);
    expectClose(move(M.dualQuatFromReflections(planes), [1, 2, 3]), [1, 2, 9], 1e-15);
    const cross: Plane[] = [
      { normal: [1, 0, 0], offset: 1 },
      { normal: [S, S, 0], offset: S },
    ];
    // planes through the line x = 1, y = 0 at π/4: the rotation by π/2 about it
    expectSameScrew(
      { angleRad: Math.PI / 2, axisDirection: [0, 0, 1], axisPoint: [1, 0, 0], slide: 0 },
      M.dualQuatToScrew(M.dualQuatFromReflections(cross)),
      1e-15,
    );
    expect(M.dualQuatFromReflections([])).toEqual([...ONE]);
  });
});

describe('bad screws and planes', () => {
  it('fromScrew and fromReflections refuse what is no rigid motion', () => {
    const u: Vec3 = [0, 0, 1];
    expectRangeError(
      () => M.dualQuatFromScrew({ angleRad: 1, axisDirection: [0, 0, 0], axisPoint: null, slide: 0 }),
      'dualQuatFromScrew',
      /zero vector/,
    );
    expectRangeError(
      () => M.dualQuatFromScrew({ angleRad: 1, axisDirection: null, axisPoint: null, slide: 0 }),
      'dualQuatFromScrew',
      /needs an axisDirection/,
    );
    expectRangeError(
      () => M.dualQuatFromScrew({ angleRad: NaN, axisDirection: u, axisPoint: null, slide: 0 }),
      'dualQuatFromScrew',
      /finite/,
    );
    expectRangeError(
      () => M.dualQuatFromScrew({ angleRad: 1, axisDirection: u, axisPoint: [0, Infinity, 0], slide: 0 }),
      'dualQuatFromScrew',
      /axisPoint/,
    );
    expectRangeError(() => M.dualQuatToScrew([2, 0, 0, 0, 0, 0, 0, 0]), 'dualQuatToScrew', /not unit/);
    const p: Plane = { normal: [0, 0, 1], offset: 1 };
    expectRangeError(
      () => M.dualQuatFromReflections([p, p, p]),
      'dualQuatFromReflections',
      /3 reflections reverse orientation/,
    );
    expectRangeError(
      () => M.dualQuatFromReflections([p, { normal: [0, 0, 0], offset: 1 }]),
      'dualQuatFromReflections',
      /zero vector/,
    );
    expectRangeError(
      () => M.dualQuatFromReflections([p, { normal: [0, 0, 1], offset: NaN }]),
      'dualQuatFromReflections',
      /non-finite/,
    );
  });

  it('a direction of any length is normalised, and p need not be ⊥ u', () => {
    fc.assert(
      fc.property(
        screwArb,
        unitVecArb,
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        (sc, _w, k, along) => {
          const u = sc.axisDirection!;
          const p = sc.axisPoint!;
          const moved = {
            ...sc,
            axisDirection: M.vec3Scale(u, k),
            axisPoint: M.vec3Add(p, M.vec3Scale(u, along)),
          };
          expectClose(M.dualQuatFromScrew(moved), M.dualQuatFromScrew(sc), 1e-13);
        },
      ),
    );
  });
});
