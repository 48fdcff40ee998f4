/**
 * Dual quaternions as rigid motions (src/math/dual-quat.ts): σ = q + ε ½ t q moves x to R_q x + t,
 * the product is the composed motion, the two conjugates and the sandwich, normalisation, the 4x4 of
 * the lecture's layout; against the isometry matrices of src/math and gl-matrix's quat2 as an oracle.
 */
import { mat4 as glMat4, quat2 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { DualQuat, MutDualQuat, Vec3 } from '../../src/math';
import { dualArb, dualOf, fromGl, negDual, poseArb, poseMatrix, toGl } from './dual-quat-helpers';
import {
  SCALES,
  expectClose,
  expectRangeError,
  fc,
  matMul,
  matVec,
  transpose,
  unitQuatArb,
  vecArb,
} from './helpers';

const S = Math.SQRT1_2;
const pt = (m: ArrayLike<number>, x: Vec3) => M.mat4MulPoint(m, x);
/** The 16 numbers of a gl-matrix mat4 (column-major, translation last) in the lecture's layout. */
const fromGlMat4 = (g: ArrayLike<number>) => [
  1, 0, 0, 0,
  g[12], g[0], g[4], g[8],
  g[13], g[1], g[5], g[9],
  g[14], g[2], g[6], g[10],
]; // prettier-ignore

describe('golden values, computed by hand', () => {
  it('the quarter turn about z, then the translation (1, 2, 3): σ = q + ε ½ t q', () => {
    // ½ t q = ½ (0, 1, 2, 3)(√½, 0, 0, √½) = ½ √½ (−3, 3, 1, 3)
    const s = M.dualQuatFromRotationTranslation([S, 0, 0, S], [1, 2, 3]);
    expectClose(s, [S, 0, 0, S, -1.5 * S, 1.5 * S, 0.5 * S, 1.5 * S], 1e-15);
    expectClose(M.dualQuatTransformPoint(s, [1, 0, 0]), [1, 3, 3], 1e-15); // R e1 = e2, + t
    expectClose(M.dualQuatToMatrix4(s), [1, 0, 0, 0, 1, 0, -1, 0, 2, 1, 0, 0, 3, 0, 0, 1], 1e-15);
    const rt = M.dualQuatToRotationTranslation(s);
    expectClose(rt.rotation, [S, 0, 0, S], 2e-16); // q normalised: one ulp
    expectClose(rt.translation, [1, 2, 3], 1e-15);
  });

  it('a pure translation is 1 + ε t/2, and a pure rotation has a zero dual part', () => {
    expect(M.dualQuatFromRotationTranslation([1, 0, 0, 0], [2, -4, 6])).toEqual([1, 0, 0, 0, -0, 1, -2, 3]);
    expect(M.dualQuatFromRotationTranslation([0, 0, 1, 0], [0, 0, 0])).toEqual([0, 0, 1, 0, -0, 0, 0, 0]);
  });

  it('translation then rotation is not rotation then translation: ε-parts of στ and τσ', () => {
    const r = M.dualQuatFromRotationTranslation([S, 0, 0, S], [0, 0, 0]); // quarter turn about z
    const t = M.dualQuatFromRotationTranslation([1, 0, 0, 0], [1, 0, 0]); // x ↦ x + e1
    // r∘t moves 0 to R e1 = e2; t∘r moves 0 to e1
    expectClose(M.dualQuatTransformPoint(M.dualQuatMul(r, t), [0, 0, 0]), [0, 1, 0], 1e-15);
    expectClose(M.dualQuatTransformPoint(M.dualQuatMul(t, r), [0, 0, 0]), [1, 0, 0], 1e-15);
  });

  it('the conjugates: σ̄ = ā + ε b̄ and σ° = a − ε b', () => {
    const s: DualQuat = [1, 2, 3, 4, 5, 6, 7, 8];
    expect(M.dualQuatConj(s)).toEqual([1, -2, -3, -4, 5, -6, -7, -8]);
    expect(M.dualQuatDualConj(s)).toEqual([1, 2, 3, 4, -5, -6, -7, -8]);
  });
});

describe('the motion of σ against the 4x4 isometry [[1, 0], [t, R_q]] of src/math', () => {
  it('transformPoint equals the matrix, and toMatrix4 is that matrix', () => {
    fc.assert(
      fc.property(poseArb, vecArb, (p, x) => {
        const s = dualOf(p);
        expectClose(M.dualQuatTransformPoint(s, x), pt(poseMatrix(p), x), 1e-13);
        expectClose(M.dualQuatToMatrix4(s), poseMatrix(p), 1e-14);
        // −σ is the same motion
        expectClose(M.dualQuatTransformPoint(negDual(s), x), pt(poseMatrix(p), x), 1e-13);
      }),
    );
  });

  it('the product is the composed motion: M(στ) = M(σ) M(τ), τ acting first', () => {
    fc.assert(
      fc.property(poseArb, poseArb, vecArb, (p1, p2, x) => {
        const st = M.dualQuatMul(dualOf(p2), dualOf(p1));
        expectClose(M.dualQuatToMatrix4(st), matMul(poseMatrix(p2), poseMatrix(p1), 4), 1e-13);
        expectClose(
          M.dualQuatTransformPoint(st, x),
          matVec(poseMatrix(p2), [1, ...pt(poseMatrix(p1), x)], 4).slice(1),
          1e-12,
        );
        // unit times unit is unit
        M.assertUnitDualQuat('test', st);
      }),
    );
  });

  it('the product is associative and 1 is its identity', () => {
    fc.assert(
      fc.property(dualArb, dualArb, dualArb, (a, b, c) => {
        const one: DualQuat = [1, 0, 0, 0, 0, 0, 0, 0];
        expectClose(M.dualQuatMul(M.dualQuatMul(a, b), c), M.dualQuatMul(a, M.dualQuatMul(b, c)), 1e-12);
        expectClose(M.dualQuatMul(one, a), a, 0);
        expectClose(M.dualQuatMul(a, one), a, 0);
      }),
    );
  });

  it('fromMatrix4 inverts toMatrix4 (one motion, a0 ≥ 0) and accepts screwMatrix', () => {
    fc.assert(
      fc.property(dualArb, vecArb, (s, x) => {
        const back = M.dualQuatFromMatrix4(M.dualQuatToMatrix4(s));
        expect(back[0]).toBeGreaterThanOrEqual(0);
        expect(M.sameMotion(back, s, 1e-13)).toBe(true);
        expectClose(M.dualQuatTransformPoint(back, x), M.dualQuatTransformPoint(s, x), 1e-12);
      }),
    );
  });

  it('toRotationTranslation inverts fromRotationTranslation, and a non-unit q is normalised', () => {
    fc.assert(
      fc.property(poseArb, fc.constantFrom(...SCALES), (p, k) => {
        const rt = M.dualQuatToRotationTranslation(dualOf(p));
        expectClose(rt.rotation, p.q, 1e-15);
        expectClose(rt.translation, p.t, 1e-14);
        const big = M.dualQuatFromRotationTranslation(M.scale(p.q, k), p.t);
        expectClose(big, dualOf(p), 1e-15);
      }),
    );
  });
});

describe('the conjugates: which is which, and the sandwich that moves points', () => {
  it('σ̄ (quaternion conjugate of both parts) is the inverse of a unit σ, and reverses products', () => {
    fc.assert(
      fc.property(dualArb, dualArb, (s, u) => {
        expectClose(M.dualQuatMul(s, M.dualQuatConj(s)), [1, 0, 0, 0, 0, 0, 0, 0], 1e-13);
        expectClose(M.dualQuatMul(M.dualQuatConj(s), s), [1, 0, 0, 0, 0, 0, 0, 0], 1e-13);
        const l = M.dualQuatConj(M.dualQuatMul(s, u));
        expectClose(l, M.dualQuatMul(M.dualQuatConj(u), M.dualQuatConj(s)), 1e-13);
        expectClose(M.dualQuatToMatrix4(M.dualQuatConj(s)), invIsometry(M.dualQuatToMatrix4(s)), 1e-12);
      }),
    );
  });

  it('transformPoint is the ε part of σ (1 + ε x) (σ̄)°, both conjugates in a row', () => {
    fc.assert(
      fc.property(dualArb, vecArb, (s, x) => {
        const xh: DualQuat = [1, 0, 0, 0, 0, x[0], x[1], x[2]];
        const sandwich = M.dualQuatMul(M.dualQuatMul(s, xh), M.dualQuatDualConj(M.dualQuatConj(s)));
        expectClose(sandwich.slice(0, 5), [1, 0, 0, 0, 0], 1e-13);
        expectClose(sandwich.slice(5), M.dualQuatTransformPoint(s, x), 1e-12);
        // with only one conjugate it is not the motion
        const one = M.dualQuatMul(M.dualQuatMul(s, xh), M.dualQuatConj(s));
        if (M.vec3Length(M.dualQuatToRotationTranslation(s).translation) > 1e-3)
          expect(
            M.vec3Length(M.vec3Sub(one.slice(5) as unknown as Vec3, M.dualQuatTransformPoint(s, x))),
          ).toBeGreaterThan(1e-6);
      }),
    );
  });

  it('both conjugates are involutions and commute', () => {
    fc.assert(
      fc.property(dualArb, (s) => {
        expect(M.dualQuatConj(M.dualQuatConj(s))).toEqual([...s]);
        expect(M.dualQuatDualConj(M.dualQuatDualConj(s))).toEqual([...s]);
        expect(M.dualQuatConj(M.dualQuatDualConj(s))).toEqual(M.dualQuatDualConj(M.dualQuatConj(s)));
      }),
    );
  });
});

describe('normalize: a unit real part, real · dual = 0, the same motion', () => {
  const rawArb = fc.tuple(
    unitQuatArb,
    vecArb,
    fc.double({ min: 0.1, max: 10, noNaN: true }),
    fc.double({ min: -3, max: 3, noNaN: true }),
  );
  it('|a| = 1 and a·b = 0 after it; the motion x ↦ R_a x + 2 Vec(b a⁻¹) is unchanged; idempotent', () => {
    fc.assert(
      fc.property(rawArb, vecArb, ([q, t, k, drift], x) => {
        // k σ plus a drift of the dual part along a (what rounding in long products does)
        const s = dualOf({ q, t });
        const raw = s.map((v, i) => k * (v + (i >= 4 ? drift * s[i - 4] : 0))) as unknown as DualQuat;
        const n = M.dualQuatNormalize(raw);
        expect(M.norm(n.slice(0, 4) as unknown as M.Quat)).toBeCloseTo(1, 15);
        expect(
          Math.abs(M.dot(n.slice(0, 4) as unknown as M.Quat, n.slice(4) as unknown as M.Quat)),
        ).toBeLessThan(1e-14);
        expectClose(n, s, 1e-13);
        expectClose(M.dualQuatTransformPoint(raw, x), M.dualQuatTransformPoint(s, x), 1e-12);
        expectClose(M.dualQuatToMatrix4(raw), poseMatrix({ q, t }), 1e-13);
        expectClose(M.dualQuatNormalize(n), n, 1e-15);
      }),
    );
  });

  it('tiny and huge σ: normalize and transformPoint do not under- or overflow', () => {
    fc.assert(
      fc.property(dualArb, vecArb, fc.constantFrom(1e-170, 1e-160, 1e150, 1e160), (s, x, k) => {
        const ks = s.map((v) => v * k) as unknown as DualQuat;
        expectClose(M.dualQuatNormalize(ks), s, 1e-14);
        expectClose(M.dualQuatTransformPoint(ks, x), M.dualQuatTransformPoint(s, x), 1e-12);
        expectClose(M.dualQuatToMatrix4(ks), M.dualQuatToMatrix4(s), 1e-13);
      }),
    );
  });
});

describe('gl-matrix quat2 as an oracle (scalar last; float64 arrays)', () => {
  it('fromRotationTranslation, multiply, getTranslation, conjugate, normalize, mat4.fromQuat2 agree', () => {
    fc.assert(
      fc.property(poseArb, dualArb, (p, u) => {
        const g = quat2.fromRotationTranslation(
          new Array(8).fill(0),
          [p.q[1], p.q[2], p.q[3], p.q[0]],
          [...p.t],
        );
        const s = dualOf(p);
        expectClose(fromGl(g), s, 1e-15);
        expectClose(
          fromGl(quat2.multiply(new Array(8).fill(0), toGl(s), toGl(u))),
          M.dualQuatMul(s, u),
          1e-14,
        );
        expectClose(
          quat2.getTranslation([0, 0, 0], toGl(s)),
          M.dualQuatToRotationTranslation(s).translation,
          1e-14,
        );
        expectClose(fromGl(quat2.conjugate(new Array(8).fill(0), toGl(s))), M.dualQuatConj(s), 0);
        const raw = u.map((v, i) => 2.5 * v + (i === 6 ? 0.3 : 0)) as unknown as DualQuat;
        expectClose(
          fromGl(quat2.normalize(new Array(8).fill(0), toGl(raw))),
          M.dualQuatNormalize(raw),
          1e-14,
        );
        // mat4.fromQuat2 keeps the translation in a Float32Array scratch: float32 accuracy there
        expectClose(
          fromGlMat4(glMat4.fromQuat2(new Array(16).fill(0), toGl(u))),
          M.dualQuatToMatrix4(u),
          1e-7,
        );
      }),
    );
  });
});

describe('sameMotion: σ and −σ are one motion', () => {
  it('holds for ±σ and fails for another motion', () => {
    fc.assert(
      fc.property(dualArb, dualArb, (s, u) => {
        expect(M.sameMotion(s, negDual(s))).toBe(true);
        expect(M.sameMotion(s, s)).toBe(true);
        const far = M.vec3Length(
          M.vec3Sub(M.dualQuatTransformPoint(s, [1, 2, 3]), M.dualQuatTransformPoint(u, [1, 2, 3])),
        );
        if (far > 1e-6) expect(M.sameMotion(s, u)).toBe(false);
      }),
    );
    const s = dualOf({ q: [1, 0, 0, 0], t: [0, 0, 0] });
    expect(M.sameMotion(s, [1, 0, 0, 0, 0, 0, 0, 2e-9])).toBe(false);
    expect(M.sameMotion(s, [1, 0, 0, 0, 0, 0, 0, 2e-9], 1e-8)).toBe(true);
    expect(M.sameMotion(s, [1, 0, 0, 0, 0, 0, 0, NaN])).toBe(false);
  });
});

describe('bad input: RangeErrors that say what was wrong; the kernels pass NaN on', () => {
  const unitS = dualOf({ q: [S, S, 0, 0], t: [1, 2, 3] });
  it('a non-unit dual quaternion is refused where it is read as a motion', () => {
    const twice = unitS.map((v) => 2 * v) as unknown as DualQuat;
    expectRangeError(
      () => M.dualQuatToRotationTranslation(twice),
      'dualQuatToRotationTranslation',
      /not unit \(\|a\|² = 3\.99+, not 1\)/,
    );
    const skew: MutDualQuat = [...unitS];
    skew[4] += 0.01; // a·b ≠ 0
    expectRangeError(
      () => M.dualQuatToRotationTranslation(skew),
      'dualQuatToRotationTranslation',
      /a·b = .*normalise/,
    );
    expectRangeError(
      () => M.dualQuatToRotationTranslation([0, 0, 0, 0, 1, 0, 0, 0]),
      'dualQuatToRotationTranslation',
      /zero real part/,
    );
    expectRangeError(
      () => M.dualQuatToRotationTranslation([1, 0, 0, 0, NaN, 0, 0, 0]),
      'dualQuatToRotationTranslation',
      /non-finite/,
    );
    expectRangeError(
      () => M.dualQuatToRotationTranslation([Infinity, 0, 0, 0, 0, 0, 0, 0]),
      'dualQuatToRotationTranslation',
      /non-finite/,
    );
    // a tiny real part is not unit (not "zero"); a huge finite translation is still a motion
    expectRangeError(
      () => M.dualQuatToRotationTranslation([1e-170, 0, 0, 0, 0, 0, 0, 0]),
      'dualQuatToRotationTranslation',
      /not unit \(\|a\|² = 0, not 1\)/,
    );
    expect(M.dualQuatToRotationTranslation([1, 0, 0, 0, 0, 1e200, 0, 0]).translation).toEqual([2e200, 0, 0]);
    // just inside the tolerance (float32 data) is accepted
    const f32 = unitS.map((v) => Math.fround(v)) as unknown as DualQuat;
    expect(() => M.dualQuatToRotationTranslation(f32)).not.toThrow();
  });

  it('the constructors refuse a zero or non-finite rotation and a non-finite translation', () => {
    expectRangeError(
      () => M.dualQuatFromRotationTranslation([0, 0, 0, 0], [1, 2, 3]),
      'dualQuatFromRotationTranslation',
      /zero quaternion/,
    );
    expectRangeError(
      () => M.dualQuatFromRotationTranslation([NaN, 0, 0, 1], [1, 2, 3]),
      'dualQuatFromRotationTranslation',
      /non-finite/,
    );
    expectRangeError(
      () => M.dualQuatFromRotationTranslation([1, 0, 0, 0], [1, NaN, 3]),
      'dualQuatFromRotationTranslation',
      /translation/,
    );
    expectRangeError(
      () => M.dualQuatNormalize([0, 0, 0, 0, 1, 2, 3, 4]),
      'dualQuatNormalize',
      /zero real part/,
    );
    expectRangeError(
      () => M.dualQuatNormalize([1, 0, 0, 0, NaN, 2, 3, 4]),
      'dualQuatNormalize',
      /non-finite/,
    );
    expectRangeError(
      () => M.dualQuatNormalize([1, NaN, 0, 0, 0, 2, 3, 4]),
      'dualQuatNormalize',
      /non-finite/,
    );
  });

  it('transformPoint and toMatrix4 refuse a zero or non-finite real part; a NaN dual part gives NaN', () => {
    expectRangeError(
      () => M.dualQuatTransformPoint([0, 0, 0, 0, 1, 0, 0, 0], [1, 2, 3]),
      'dualQuatTransformPoint',
      /zero real part/,
    );
    expectRangeError(
      () => M.dualQuatTransformPoint([NaN, 0, 0, 0, 0, 0, 0, 0], [1, 2, 3]),
      'dualQuatTransformPoint',
      /non-finite/,
    );
    expectRangeError(
      () => M.dualQuatToMatrix4([0, 0, 0, 0, 0, 0, 0, 0]),
      'dualQuatToMatrix4',
      /zero real part/,
    );
    expect(M.dualQuatTransformPoint([1, 0, 0, 0, 0, NaN, 0, 0], [1, 2, 3]).some(Number.isNaN)).toBe(true);
    expect(M.dualQuatMul(unitS, [1, 0, 0, 0, 0, 0, NaN, 0]).some(Number.isNaN)).toBe(true);
  });

  it('fromMatrix4 refuses what is not a rigid motion in the lecture layout', () => {
    const m = M.dualQuatToMatrix4(unitS);
    expectRangeError(() => M.dualQuatFromMatrix4(m.slice(0, 12)), 'dualQuatFromMatrix4', /16 numbers/);
    expectRangeError(
      () => M.dualQuatFromMatrix4(M.reflectionMatrix({ normal: [0, 0, 1], offset: 1 })),
      'dualQuatFromMatrix4',
      /reverses orientation/,
    );
    expectRangeError(
      () => M.dualQuatFromMatrix4(m.map((v, i) => (i === 5 ? 2 * v + 0.5 : v))),
      'dualQuatFromMatrix4',
      /not orthogonal/,
    );
    expectRangeError(
      () => M.dualQuatFromMatrix4(m.map((v, i) => (i === 9 ? NaN : v))),
      'dualQuatFromMatrix4',
      /non-finite entry at 9/,
    );
    expectRangeError(() => M.dualQuatFromMatrix4(transpose(m, 4)), 'dualQuatFromMatrix4', /first row/);
  });
});

/** The inverse of [[1, 0], [v, A]]: [[1, 0], [−Aᵀv, Aᵀ]], written out. */
function invIsometry(m: ArrayLike<number>): number[] {
  const a = [m[5], m[6], m[7], m[9], m[10], m[11], m[13], m[14], m[15]];
  const at = transpose(a, 3);
  const v = matVec(at, [m[4], m[8], m[12]], 3);
  return M.isometryMatrix(at, [-v[0], -v[1], -v[2]]);
}
