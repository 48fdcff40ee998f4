/**
 * Isometries (Lecture 2.1 a–g, Theorem 2.1 with its corrected proof, docs/lecture-notes.md W1, W2, W5, 4.8):
 * reflections, their compositions, the classification, Chasles' screw parameters and the
 * decomposition into at most four reflections; three.js Matrix4 as an oracle.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { Mat4, Plane, Quat, Vec3 } from '../../src/math';
import {
  angleArb,
  expectClose,
  expectRangeError,
  fc,
  identity,
  matMul,
  maxDiff,
  planeArb,
  transpose,
  unitVecArb,
  vecArb,
} from './helpers';

const unit = (p: Plane): Plane => M.normalizePlane(p);
const pt = (m: Mat4, x: Vec3) => M.mat4MulPoint(m, x);
const block = (m: Mat4) => [m[5], m[6], m[7], m[9], m[10], m[11], m[13], m[14], m[15]];

/** Random isometries of every type, built from their parameters. */
const screwArb = fc
  .tuple(
    unitVecArb,
    vecArb,
    fc.double({ min: 0.01, max: Math.PI, noNaN: true }),
    fc.double({ min: -5, max: 5, noNaN: true }),
  )
  .map(([u, p, a, h]) => M.screwMatrix({ axisDirection: u, axisPoint: p, angleRad: a, slide: h }));
const isometryArb: fc.Arbitrary<Mat4> = fc.oneof(
  screwArb,
  fc.constant(identity(4)),
  vecArb.map((v) => M.translationMatrix(v)),
  fc
    .tuple(unitVecArb, vecArb, fc.double({ min: 0.01, max: Math.PI, noNaN: true }))
    .map(([u, p, a]) => M.screwMatrix({ axisDirection: u, axisPoint: p, angleRad: a, slide: 0 })),
  planeArb.map((p) => M.reflectionMatrix(p)),
  fc.tuple(planeArb, screwArb).map(([p, s]) => M.mat4Mul(s, M.reflectionMatrix(p))),
  fc.tuple(planeArb, vecArb).map(([p, v]) => M.mat4Mul(M.translationMatrix(v), M.reflectionMatrix(p))),
  vecArb.map((c) => M.isometryMatrix([-1, 0, 0, 0, -1, 0, 0, 0, -1], M.vec3Scale(c, 2))),
);

describe('2.1 a), b): translations and isometries in the lecture layout [[1, 0], [v, A]]', () => {
  it('a) translationMatrix is the printed matrix and moves points by v', () => {
    expect(M.translationMatrix([1, 2, 3])).toEqual([1, 0, 0, 0, 1, 1, 0, 0, 2, 0, 1, 0, 3, 0, 0, 1]);
    fc.assert(
      fc.property(vecArb, vecArb, (v, x) =>
        expectClose(pt(M.translationMatrix(v), x), M.vec3Add(x, v), 1e-15),
      ),
    );
  });

  it('b) isometryMatrix(A, v) gives T(x) = A x + v, and composition is the product M2·M1 (M1 first)', () => {
    fc.assert(
      fc.property(isometryArb, isometryArb, vecArb, (m1, m2, x) => {
        expectClose(pt(M.mat4Mul(m2, m1), x), pt(m2, pt(m1, x)), 1e-12);
        const A = block(m1);
        const v: Vec3 = [m1[4], m1[8], m1[12]];
        expectClose(M.isometryMatrix(A, v), m1, 0);
        expectClose(pt(m1, x), M.vec3Add(M.mat3MulVec(A, x), v), 1e-13);
      }),
    );
  });
});

describe('2.1 d): the reflection S(x) = x + 2(d − x·n) n (the printed formula drops the minus sign, W1)', () => {
  it('is an involution fixing its plane and preserving distances; the printed formula is not an involution', () => {
    fc.assert(
      fc.property(planeArb, vecArb, vecArb, (p, x, y) => {
        const s = M.reflectPoint(p, x);
        expectClose(M.reflectPoint(p, s), x, 1e-12);
        const { normal: n, offset: d } = unit(p);
        expect(M.vec3Dot(M.vec3Add(x, s), n) / 2).toBeCloseTo(d, 12); // the midpoint is on the plane
        const onPlane = M.vec3Add(M.vec3Sub(x, M.vec3Scale(n, M.vec3Dot(x, n))), M.vec3Scale(n, d));
        expectClose(M.reflectPoint(p, onPlane), onPlane, 1e-12);
        expect(M.vec3Length(M.vec3Sub(M.reflectPoint(p, x), M.reflectPoint(p, y)))).toBeCloseTo(
          M.vec3Length(M.vec3Sub(x, y)),
          11,
        );
      }),
    );
    // the print: x + 2(d x·n) n
    const printed = (n: Vec3, d: number, x: Vec3) => M.vec3Add(x, M.vec3Scale(n, 2 * d * M.vec3Dot(x, n)));
    const n: Vec3 = [0, 0, 1];
    expect(maxDiff(printed(n, 1, printed(n, 1, [1, 2, 3])), [1, 2, 3])).toBeGreaterThan(1);
    expectClose(M.reflectPoint({ normal: n, offset: 1 }, [1, 2, 3]), [1, 2, -1], 0);
  });

  it('its matrix is [[1, 0], [2dn, Â]], Â = I − 2nnᵀ symmetric, orthogonal, det −1; (n, d) and (−n, −d) are one plane', () => {
    fc.assert(
      fc.property(planeArb, vecArb, (p, x) => {
        const m = M.reflectionMatrix(p);
        const { normal: n, offset: d } = unit(p);
        const A = block(m);
        expectClose([m[0], m[1], m[2], m[3]], [1, 0, 0, 0], 0);
        expectClose([m[4], m[8], m[12]], M.vec3Scale(n, 2 * d), 1e-14);
        expectClose(A, transpose(A, 3), 0);
        expectClose(matMul(A, A, 3), identity(3), 1e-15);
        expect(M.mat3Det(A)).toBeCloseTo(-1, 14);
        expectClose(
          A,
          identity(3).map((v, i) => v - 2 * n[Math.floor(i / 3)] * n[i % 3]),
          1e-15,
        );
        expectClose(pt(m, x), M.reflectPoint(p, x), 1e-13);
        const flipped: Plane = { normal: M.vec3Scale(p.normal, -1), offset: -p.offset };
        expectClose(M.reflectionMatrix(flipped), m, 1e-15);
        const scaled: Plane = { normal: M.vec3Scale(p.normal, 1e-170), offset: p.offset * 1e-170 };
        expectClose(M.reflectionMatrix(scaled), m, 1e-13);
      }),
    );
  });
});

describe('2.1 e): S_n(x) = n x n for pure unit n', () => {
  it('golden: S_i(j) = iji = ki = j, S_i(k) = iki = −ji = k, S_i(i) = iii = −i (the yz-plane)', () => {
    const i: Quat = [0, 1, 0, 0];
    const j: Quat = [0, 0, 1, 0];
    const k: Quat = [0, 0, 0, 1];
    const eq = (a: Quat, b: Quat) => expect(maxDiff(a, b)).toBe(0);
    eq(M.reflectPure(i, j), j);
    eq(M.mul(M.mul(i, j), i), M.mul(k, i));
    eq(M.mul(k, i), j);
    eq(M.reflectPure(i, k), k);
    eq(M.mul(M.mul(i, k), i), M.scale(M.mul(j, i), -1));
    eq(M.reflectPure(i, i), [0, -1, 0, 0]);
    // the yz-plane
    expectClose(M.reflectPoint({ normal: [1, 0, 0], offset: 0 }, [3, 4, 5]), [-3, 4, 5], 0);
  });

  it('n x n = −n x n̄ = (0, x − 2(x·n)n) = the reflection in x·n = 0', () => {
    fc.assert(
      fc.property(unitVecArb, vecArb, (n, x) => {
        const nq: Quat = [0, ...n];
        const xq: Quat = [0, ...x];
        const r = M.reflectPure(nq, xq);
        expectClose(r, M.mul(M.mul(nq, xq), nq), 1e-13);
        expectClose(r, M.scale(M.mul(M.mul(nq, xq), M.conj(nq)), -1), 1e-13);
        expectClose(r, [0, ...M.reflectPoint({ normal: n, offset: 0 }, x)], 1e-13);
        // a non-unit pure n gives the same reflection
        expectClose(M.reflectPure(M.scale(nq, 3.7), xq), r, 1e-13);
      }),
    );
  });
});

describe('2.1 f), g) and Theorem 2.1 with the corrected proof (W2)', () => {
  it('f) S_{n2} S_{n1}(x) = (n2 n1) x (n2 n1)⁻¹ with |n2 n1| = 1 (planes through 0, n1 first)', () => {
    fc.assert(
      fc.property(unitVecArb, unitVecArb, vecArb, (n1, n2, x) => {
        const q = M.mul([0, ...n2], [0, ...n1]);
        expect(M.norm(q)).toBeCloseTo(1, 15);
        const m = M.composeReflections([
          { normal: n1, offset: 0 },
          { normal: n2, offset: 0 },
        ]);
        expectClose(block(m), M.rotationMatrix3(q), 1e-14);
        expectClose(
          pt(m, x),
          M.reflectPoint({ normal: n2, offset: 0 }, M.reflectPoint({ normal: n1, offset: 0 }, x)),
          1e-13,
        );
        expectClose(q, [-M.vec3Dot(n2, n1), ...M.vec3Cross(n2, n1)], 1e-15); // n2n1 = (−n2·n1, n2×n1)
      }),
    );
  });

  it('Theorem 2.1, corrected: n1·n2 = cos θ/2, n1×n2 = sin θ/2 u ⇒ n2 n1 = −q and S_{n2}∘S_{n1} = R_q', () => {
    fc.assert(
      fc.property(unitVecArb, fc.double({ min: 0.01, max: 2 * Math.PI - 0.01, noNaN: true }), (u, t) => {
        const q = M.fromAxisAngle(u, t);
        const n1 = M.vec3Normalize(M.vec3Cross(u, Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
        const n2 = M.rotate(M.fromAxisAngle(u, t / 2), n1); // n1 turned by +θ/2 about u
        expect(M.vec3Dot(n1, n2)).toBeCloseTo(Math.cos(t / 2), 14);
        expectClose(M.vec3Cross(n1, n2), M.vec3Scale(u, Math.sin(t / 2)), 1e-14);
        expectClose(M.mul([0, ...n2], [0, ...n1]), M.scale(q, -1), 1e-14);
        const m = M.composeReflections([
          { normal: n1, offset: 0 },
          { normal: n2, offset: 0 },
        ]);
        expectClose(block(m), M.rotationMatrix3(q), 1e-14);
      }),
    );
  });

  it('… while the printed hypothesis (n2·n1 = cos θ/2, n2×n1 = sin θ/2 u) gives n2 n1 = −q̄ and R_{q̄} = R_q⁻¹', () => {
    fc.assert(
      fc.property(unitVecArb, fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true }), (u, t) => {
        const q = M.fromAxisAngle(u, t);
        const n1 = M.vec3Normalize(M.vec3Cross(u, Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
        const n2 = M.rotate(M.fromAxisAngle(u, -t / 2), n1); // then n2 × n1 = sin θ/2 u
        expectClose(M.vec3Cross(n2, n1), M.vec3Scale(u, Math.sin(t / 2)), 1e-14);
        expectClose(M.mul([0, ...n2], [0, ...n1]), M.scale(M.conj(q), -1), 1e-14);
        const m = M.composeReflections([
          { normal: n1, offset: 0 },
          { normal: n2, offset: 0 },
        ]);
        expectClose(block(m), M.rotationMatrix3(M.conj(q)), 1e-14);
        expect(maxDiff(block(m), M.rotationMatrix3(q))).toBeGreaterThan(1e-3);
      }),
    );
  });

  it('g) parallel planes: a translation by 2(d2 − d1) n, from plane 1 towards plane 2; n2 = −n1 works too', () => {
    fc.assert(
      fc.property(
        unitVecArb,
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        vecArb,
        (n, d1, d2, x) => {
          const m = M.composeReflections([
            { normal: n, offset: d1 },
            { normal: n, offset: d2 },
          ]);
          expectClose(pt(m, x), M.vec3Add(x, M.vec3Scale(n, 2 * (d2 - d1))), 1e-12);
          const m2 = M.composeReflections([
            { normal: n, offset: d1 },
            { normal: M.vec3Scale(n, -1), offset: -d2 },
          ]);
          expectClose(m2, m, 1e-13);
          const info = M.classifyIsometry(m);
          if (Math.abs(d2 - d1) > 1e-9) {
            expect(info.type).toBe('translation');
            expectClose(info.translation!, M.vec3Scale(n, 2 * (d2 - d1)), 1e-12);
          }
        },
      ),
    );
  });

  it('g) coincident planes compose to the identity (classified as such)', () => {
    fc.assert(
      fc.property(planeArb, (p) => {
        const flipped: Plane = { normal: M.vec3Scale(p.normal, -2), offset: -2 * p.offset };
        expect(M.classifyIsometry(M.composeReflections([p, p])).type).toBe('identity');
        expect(M.classifyIsometry(M.composeReflections([p, flipped])).type).toBe('identity');
      }),
    );
  });

  it('g) intersecting planes: the rotation by 2φ about the line, sense n1 → n2, quaternion −n2 n1 = (n1·n2, n1×n2)', () => {
    fc.assert(
      fc.property(planeArb, planeArb, (p1, p2) => {
        const a = unit(p1);
        const b = unit(p2);
        const c = M.vec3Cross(a.normal, b.normal);
        fc.pre(M.vec3Length(c) > 1e-3);
        const m = M.composeReflections([p1, p2]);
        const info = M.classifyIsometry(m);
        expect(info.type).toBe('rotation');
        const phi = Math.acos(M.vec3Dot(a.normal, b.normal));
        const u = M.vec3Normalize(c);
        const want =
          2 * phi <= Math.PI
            ? { angle: 2 * phi, u }
            : { angle: 2 * Math.PI - 2 * phi, u: M.vec3Scale(u, -1) };
        expect(info.angleRad!).toBeCloseTo(want.angle, 10);
        // at angle π the axis direction is defined up to sign
        if (Math.PI - want.angle > 1e-6) expectClose(info.axisDirection!, want.u, 1e-9);
        else expect(Math.abs(M.vec3Dot(info.axisDirection!, u))).toBeCloseTo(1, 9);
        // the axis is the intersection line: its point lies on both planes
        expect(M.vec3Dot(info.axisPoint!, a.normal)).toBeCloseTo(a.offset, 9);
        expect(M.vec3Dot(info.axisPoint!, b.normal)).toBeCloseTo(b.offset, 9);
        const q: Quat = [M.vec3Dot(a.normal, b.normal), ...c];
        expectClose(block(m), M.rotationMatrix3(q), 1e-13);
        expectClose(M.scale(M.mul([0, ...b.normal], [0, ...a.normal]), -1), q, 1e-15);
      }),
    );
  });

  it('g) four reflections give a screw T(x) = R(x − p) + p + h u (W5); the printed R(x) + v, v ∥ axis, misses off-origin axes', () => {
    fc.assert(
      fc.property(
        unitVecArb,
        vecArb,
        fc.double({ min: 0.01, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        vecArb,
        (u, p0, angle, h, x) => {
          const p = M.vec3Sub(p0, M.vec3Scale(u, M.vec3Dot(p0, u))); // p ⟂ u
          fc.pre(M.vec3Length(p) > 0.1);
          const m = M.screwMatrix({ axisDirection: u, axisPoint: p, angleRad: angle, slide: h });
          const R = M.rotationMatrix3(M.fromAxisAngle(u, angle));
          const want = M.vec3Add(M.vec3Add(M.mat3MulVec(R, M.vec3Sub(x, p)), p), M.vec3Scale(u, h));
          expectClose(pt(m, x), want, 1e-12);
          const planes = M.reflectionsOf(m);
          expect(planes).toHaveLength(4);
          expectClose(M.composeReflections(planes), m, 1e-9);
          // the translation part v = p − Rp + h u is not along the axis
          const v: Vec3 = [m[4], m[8], m[12]];
          expect(M.vec3Length(M.vec3Cross(v, u))).toBeGreaterThan(1e-3);
        },
      ),
    );
  });
});

describe('classifyIsometry and screwOf', () => {
  it('finds each type with its parameters', () => {
    fc.assert(
      fc.property(
        unitVecArb,
        vecArb,
        fc.double({ min: 1e-7, max: Math.PI, noNaN: true }),
        fc.double({ min: 1e-6, max: 5, noNaN: true }),
        (u, p0, angle, h) => {
          const p = M.vec3Sub(p0, M.vec3Scale(u, M.vec3Dot(p0, u)));
          const rot = M.classifyIsometry(
            M.screwMatrix({ axisDirection: u, axisPoint: p, angleRad: angle, slide: 0 }),
          );
          expect(rot.type).toBe('rotation');
          expect(rot.angleRad! / angle).toBeCloseTo(1, angle < 1e-3 ? 6 : 10);
          if (angle > 1e-3) {
            expectClose(rot.axisDirection!, u, 1e-9);
            expectClose(rot.axisPoint!, p, 1e-8);
          }
          const sc = M.classifyIsometry(
            M.screwMatrix({ axisDirection: u, axisPoint: p, angleRad: angle, slide: h }),
          );
          expect(sc.type).toBe('screw');
          if (angle > 1e-3) {
            expect(sc.slide!).toBeCloseTo(h, 10);
            expectClose(sc.translation!, M.vec3Scale(u, h), 1e-10);
          }
        },
      ),
    );
    expect(M.classifyIsometry(identity(4))).toEqual({ type: 'identity' });
    const tr = M.classifyIsometry(M.translationMatrix([0, 3, 4]));
    expect(tr).toEqual({
      type: 'translation',
      translation: [0, 3, 4],
      axisDirection: [0, 0.6, 0.8],
      slide: 5,
    });
    const refl = M.classifyIsometry(M.reflectionMatrix({ normal: [0, 0, 2], offset: 3 }));
    expect(refl.type).toBe('reflection');
    const rn = refl.plane!;
    expect(Math.abs(rn.normal[2])).toBe(1);
    expect(rn.offset * rn.normal[2]).toBeCloseTo(1.5, 15);
    const glide = M.classifyIsometry(
      M.mat4Mul(M.translationMatrix([1, 2, 0]), M.reflectionMatrix({ normal: [0, 0, 1], offset: 3 })),
    );
    expect(glide.type).toBe('glide-reflection');
    expectClose(glide.translation!, [1, 2, 0], 1e-15);
    expect(glide.slide).toBeCloseTo(Math.sqrt(5), 15);
    const inv = M.classifyIsometry(M.isometryMatrix([-1, 0, 0, 0, -1, 0, 0, 0, -1], [2, 4, 6]));
    expect(inv.type).toBe('rotoreflection');
    expect(inv.angleRad).toBe(Math.PI);
    expectClose(inv.axisPoint!, [1, 2, 3], 1e-15);
    // a rotoreflection by 0.5 about the z-axis through (1, 0, 0), plane z = 2
    const rr = M.mat4Mul(
      M.screwMatrix({ axisDirection: [0, 0, 1], axisPoint: [1, 0, 0], angleRad: 0.5, slide: 0 }),
      M.reflectionMatrix({ normal: [0, 0, 1], offset: 2 }),
    );
    const ri = M.classifyIsometry(rr);
    expect(ri.type).toBe('rotoreflection');
    expect(ri.angleRad).toBeCloseTo(0.5, 14);
    expectClose(ri.axisPoint!, [1, 0, 2], 1e-14);
    expect(Math.abs(ri.axisDirection![2])).toBeCloseTo(1, 15);
    expect(ri.plane!.offset * ri.plane!.normal[2]).toBeCloseTo(2, 14);
    // the fixed point is fixed; the reflection-then-rotation reading reproduces the matrix
    expectClose(pt(rr, ri.axisPoint!), ri.axisPoint!, 1e-14);
    const rebuilt = M.mat4Mul(
      M.screwMatrix({
        axisDirection: ri.axisDirection!,
        axisPoint: ri.axisPoint!,
        angleRad: ri.angleRad!,
        slide: 0,
      }),
      M.reflectionMatrix(ri.plane!),
    );
    expectClose(rebuilt, rr, 1e-14);
  });

  it('a rotation by 1e-7 rad is still a rotation; 1e-12 rad about the origin is the identity', () => {
    const m = M.screwMatrix({ axisDirection: [1, 1, 0], axisPoint: [0, 0, 1], angleRad: 1e-7, slide: 0 });
    const info = M.classifyIsometry(m);
    expect(info.type).toBe('rotation');
    expect(info.angleRad! / 1e-7).toBeCloseTo(1, 8);
    expectClose(info.axisPoint!, [0, 0, 1], 1e-7);
    expect(M.classifyIsometry(M.rotationMatrix4(M.fromAxisAngle([1, 2, 3], 1e-12))).type).toBe('identity');
  });

  it('4.8 nearly parallel planes (δ = 1e-5 … 1e-12): a rotation with a far but finite axis, no NaN', () => {
    for (const delta of [1e-5, 1e-7, 1e-9]) {
      const p1: Plane = { normal: [1, 0, 0], offset: 0 };
      const p2: Plane = { normal: [Math.cos(delta), Math.sin(delta), 0], offset: 1 };
      const m = M.composeReflections([p1, p2]);
      const info = M.classifyIsometry(m);
      expect(info.type).toBe('rotation');
      expect(info.angleRad! / (2 * delta)).toBeCloseTo(1, 5);
      for (const x of info.axisPoint!) expect(Number.isFinite(x)).toBe(true);
      expect(M.vec3Length(info.axisPoint!)).toBeCloseTo(1 / delta, -Math.log10(1 / delta) + 4);
      expect(maxDiff(M.composeReflections(M.reflectionsOf(m)), m)).toBeLessThan(
        1e-9 * Math.max(1, 1 / delta) * 10,
      );
    }
    // at δ = 1e-12 the angle 2e-12 is below ISOMETRY_EPS: a translation, still no NaN
    const m = M.composeReflections([
      { normal: [1, 0, 0], offset: 0 },
      { normal: [Math.cos(1e-12), Math.sin(1e-12), 0], offset: 1 },
    ]);
    const info = M.classifyIsometry(m);
    expect(info.type).toBe('translation');
    expectClose(info.translation!, [2, 0, 0], 1e-9);
  });

  it('screwOf: angle in [0, π], p ⟂ u, h = v·u, and screwMatrix(screwOf(m)) = m', () => {
    fc.assert(
      fc.property(isometryArb, (m) => {
        fc.pre(M.mat3Det(block(m)) > 0);
        const s = M.screwOf(m);
        expect(s.angleRad).toBeGreaterThanOrEqual(0);
        expect(s.angleRad).toBeLessThanOrEqual(Math.PI);
        if (s.axisPoint !== null && s.axisDirection !== null) {
          expect(Math.abs(M.vec3Dot(s.axisPoint, s.axisDirection))).toBeLessThan(
            1e-9 * Math.max(1, M.vec3Length(s.axisPoint)),
          );
          expect(s.slide).toBeCloseTo(
            m[4] * s.axisDirection[0] + m[8] * s.axisDirection[1] + m[12] * s.axisDirection[2],
            10,
          );
        }
        expectClose(M.screwMatrix(s), m, 1e-10);
      }),
    );
    expect(M.screwOf(identity(4))).toEqual({ angleRad: 0, axisDirection: null, axisPoint: null, slide: 0 });
    expect(M.screwOf(M.translationMatrix([3, 0, 4]))).toEqual({
      angleRad: 0,
      axisDirection: [0.6, 0, 0.8],
      axisPoint: null,
      slide: 5,
    });
    // docs/lecture-notes.md W5 formula p = ½(v⊥ + cot(θ/2) u×v⊥) on a worked case: R = Rz(π/2), v = (1, 0, 2)
    const m = M.isometryMatrix(M.eulerMatrix3([0, 0, Math.PI / 2]), [1, 0, 2]);
    const s = M.screwOf(m);
    expect(s.angleRad).toBeCloseTo(Math.PI / 2, 15);
    expectClose(s.axisDirection!, [0, 0, 1], 1e-15);
    expect(s.slide).toBeCloseTo(2, 15);
    expectClose(s.axisPoint!, [0.5, 0.5, 0], 1e-15); // ½((1,0,0) + 1·(0,1,0))
  });

  it('reflectionsOf: at most four planes composing back to m within 1e-9, for random isometries of all types', () => {
    const seen = new Set<string>();
    fc.assert(
      fc.property(isometryArb, (m) => {
        const info = M.classifyIsometry(m);
        seen.add(info.type);
        const planes = M.reflectionsOf(m);
        expect(planes.length).toBeLessThanOrEqual(4);
        expectClose(M.composeReflections(planes), m, 1e-9);
        // parity: det A = (−1)^(number of planes)
        expect(Math.sign(M.mat3Det(block(m)))).toBe(planes.length % 2 === 0 ? 1 : -1);
      }),
      { numRuns: 250 },
    );
    expect([...seen].sort()).toEqual(
      [
        'glide-reflection',
        'identity',
        'reflection',
        'rotation',
        'rotoreflection',
        'screw',
        'translation',
      ].sort(),
    );
  });
});

describe('three.js Matrix4 as an oracle (layout [[A, v], [0, 1]], column-major)', () => {
  const toThree = (m: Mat4) =>
    new THREE.Matrix4().set(
      m[5],
      m[6],
      m[7],
      m[4],
      m[9],
      m[10],
      m[11],
      m[8],
      m[13],
      m[14],
      m[15],
      m[12],
      0,
      0,
      0,
      1,
    );
  it('composeReflections and mat4Mul agree with three multiply; mat4MulPoint with applyMatrix4', () => {
    fc.assert(
      fc.property(fc.array(planeArb, { minLength: 1, maxLength: 4 }), vecArb, (planes, x) => {
        const t = new THREE.Matrix4();
        for (const p of planes) {
          const { normal: n, offset: d } = unit(p);
          const r = new THREE.Matrix4().set(
            1 - 2 * n[0] * n[0], -2 * n[0] * n[1], -2 * n[0] * n[2], 2 * d * n[0],
            -2 * n[1] * n[0], 1 - 2 * n[1] * n[1], -2 * n[1] * n[2], 2 * d * n[1],
            -2 * n[2] * n[0], -2 * n[2] * n[1], 1 - 2 * n[2] * n[2], 2 * d * n[2],
            0, 0, 0, 1,
          ); // prettier-ignore
          t.premultiply(r);
        }
        const ours = M.composeReflections(planes);
        expectClose(toThree(ours).elements, t.elements, 1e-12);
        expectClose(pt(ours, x), new THREE.Vector3(...x).applyMatrix4(t).toArray(), 1e-11);
      }),
    );
  });
  it('rotationMatrix4-based isometries: mat4Mul(a, b) = three a.multiply(b)', () => {
    fc.assert(
      fc.property(angleArb, unitVecArb, vecArb, vecArb, (a, u, v, w) => {
        const A = M.isometryMatrix(M.rotationMatrix3(M.fromAxisAngle(u, a)), v);
        const B = M.translationMatrix(w);
        expectClose(toThree(M.mat4Mul(A, B)).elements, toThree(A).multiply(toThree(B)).elements, 1e-13);
      }),
    );
  });
});

describe('bad input', () => {
  it('zero or non-finite plane normals, non-isometries, orientation-reversing screwOf: RangeError', () => {
    const zero: Plane = { normal: [0, 0, 0], offset: 1 };
    expectRangeError(() => M.reflectPoint(zero, [1, 2, 3]), 'reflectPoint', /zero vector/);
    expectRangeError(() => M.reflectionMatrix(zero), 'reflectionMatrix', /zero vector/);
    expectRangeError(
      () => M.reflectionMatrix({ normal: [NaN, 0, 1], offset: 0 }),
      'reflectionMatrix',
      /non-finite/,
    );
    expectRangeError(
      () => M.reflectPoint({ normal: [0, 0, 1], offset: Infinity }, [0, 0, 0]),
      'reflectPoint',
      /non-finite/,
    );
    expectRangeError(() => M.composeReflections([zero]), 'reflectionMatrix', /zero vector/);
    expectRangeError(() => M.normalizePlane(zero), 'normalizePlane', /zero vector/);
    expectRangeError(() => M.reflectPure([0, 0, 0, 0], [0, 1, 0, 0]), 'reflectPure', /zero quaternion/);
    expectRangeError(() => M.classifyIsometry([2, ...identity(4).slice(1)]), 'classifyIsometry', /first row/);
    expectRangeError(
      () =>
        M.classifyIsometry(
          identity(4)
            .map((x) => 2 * x)
            .map((x, i) => (i === 0 ? 1 : x)),
        ),
      'classifyIsometry',
      /not orthogonal/,
    );
    expectRangeError(() => M.classifyIsometry([1, 0, 0]), 'classifyIsometry', /16 numbers/);
    expectRangeError(
      () => M.classifyIsometry(identity(4).map((x, i) => (i === 4 ? NaN : x))),
      'classifyIsometry',
      /non-finite/,
    );
    expectRangeError(
      () => M.screwOf(M.reflectionMatrix({ normal: [0, 0, 1], offset: 0 })),
      'screwOf',
      /reverses orientation/,
    );
    expectRangeError(() => M.reflectionsOf([1, 0, 0]), 'classifyIsometry', /16 numbers/);
    expectRangeError(
      () => M.screwMatrix({ axisDirection: [0, 0, 0], axisPoint: null, angleRad: 1, slide: 0 }),
      'screwMatrix',
      /zero vector/,
    );
    expectRangeError(
      () => M.screwMatrix({ axisDirection: null, axisPoint: null, angleRad: 1, slide: 0 }),
      'screwMatrix',
      /axisDirection/,
    );
  });
});
