/**
 * Lecture 1.1–1.2 (properties (1)–(10), observations (a)–(d)), Theorem 2.1 and SO(3) ≅ S³/{±1},
 * as properties over random quaternions (unit, non-unit, tiny 1e-170 and huge 1e150), plus the
 * pitfalls of docs/lecture-notes.md §4.5, 4.7, 4.9 and three.js as an independent oracle.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { Quat, Vec3 } from '../../src/math';
import {
  angleArb,
  anyQuatArb,
  axisArb,
  expectClose,
  expectRangeError,
  expectRelClose,
  fc,
  hamilton,
  identity,
  matMul,
  matVec,
  maxDiff,
  quatArb,
  scale4,
  scaleArb,
  transpose,
  unitQuatArb,
  unitVecArb,
  vecArb,
} from './helpers';

const ONE: Quat = [1, 0, 0, 0];
const I: Quat = [0, 1, 0, 0];
const J: Quat = [0, 0, 1, 0];
const K: Quat = [0, 0, 0, 1];
const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];
const n4 = (q: Quat) => Math.hypot(q[0], q[1], q[2], q[3]);

describe('1.1 ℍ as ℝ⁴, the product, norm and conjugate', () => {
  it('add, scale and dot are those of ℝ⁴', () => {
    fc.assert(
      fc.property(quatArb, quatArb, fc.double({ min: -5, max: 5, noNaN: true }), (p, q, s) => {
        expect(M.add(p, q)).toEqual([p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]]);
        expect(M.scale(q, s)).toEqual([q[0] * s, q[1] * s, q[2] * s, q[3] * s]);
        expect(M.dot(p, q)).toBeCloseTo(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3], 14);
      }),
    );
  });

  it('the product is the lecture formula (a0b0 − x·y, a0y + b0x + x×y), associative and bilinear', () => {
    fc.assert(
      fc.property(quatArb, quatArb, quatArb, (p, q, r) => {
        expectClose(M.mul(p, q), hamilton(p, q), 1e-15);
        expectClose(M.mul(M.mul(p, q), r), M.mul(p, M.mul(q, r)), 1e-14);
        expectClose(M.mul(p, M.add(q, r)), M.add(M.mul(p, q), M.mul(p, r)), 1e-14);
        expectClose(M.mul(M.add(p, q), r), M.add(M.mul(p, r), M.mul(q, r)), 1e-14);
      }),
    );
  });

  it('|pq| = |p||q| and the conjugate of pq is q̄ p̄', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        expect(M.norm(M.mul(p, q))).toBeCloseTo(M.norm(p) * M.norm(q), 14);
        expectClose(M.conj(M.mul(p, q)), M.mul(M.conj(q), M.conj(p)), 1e-15);
      }),
    );
  });

  it('|q̄| = |q|, and only 0 has norm 0; norm is exact in scale for tiny and huge q (docs/lecture-notes.md §4.7)', () => {
    fc.assert(
      fc.property(quatArb, scaleArb, (q, s) => {
        const sq = scale4(q, s);
        expect(M.norm(M.conj(sq))).toBe(M.norm(sq));
        expect(M.norm(sq) / s).toBeCloseTo(n4(q), 13);
        expect(M.norm(sq)).toBeGreaterThan(0);
      }),
    );
    expect(M.norm([0, 0, 0, 0])).toBe(0);
    expect(M.normSq([1, 2, 3, 4])).toBe(30);
    // the naive √(Σa²) underflows to 0 and overflows to ∞; norm does not
    expect(M.normSq(scale4([1, 2, 3, 4], 1e-170))).toBe(0);
    expect(M.norm(scale4([1, 2, 3, 4], 1e-170)) / 1e-170).toBeCloseTo(Math.sqrt(30), 13);
    expect(M.norm(scale4([1, 2, 3, 4], 1e160)) / 1e160).toBeCloseTo(Math.sqrt(30), 13);
  });

  it('(1) q q̄ = q̄ q = (|q|², 0)', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        expectClose(M.mul(q, M.conj(q)), [n2, 0, 0, 0], 1e-15);
        expectClose(M.mul(M.conj(q), q), [n2, 0, 0, 0], 1e-15);
      }),
    );
  });

  it('(2) q⁻¹ = q̄/|q|² is a two-sided inverse, at every scale', () => {
    fc.assert(
      fc.property(anyQuatArb, (q) => {
        const inv = M.inverse(q);
        expectClose(M.mul(M.normalize(q), M.scale(inv, M.norm(q))), ONE, 1e-14);
        expectClose(M.mul(M.scale(inv, M.norm(q)), M.normalize(q)), ONE, 1e-14);
        const n = M.norm(q);
        expectRelClose(inv, M.scale(M.scale(M.conj(q), 1 / n), 1 / n), 1e-14);
      }),
    );
  });

  it('(3) |q| = 1 ⇒ q⁻¹ = q̄', () => {
    fc.assert(fc.property(unitQuatArb, (q) => expectClose(M.inverse(q), M.conj(q), 1e-15)));
  });

  it('(4) S³ is closed under the product and the inverse', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (p, q) => {
        expect(M.norm(M.mul(p, q))).toBeCloseTo(1, 15);
        expect(M.norm(M.inverse(q))).toBeCloseTo(1, 15);
        expectClose(M.mul(M.mul(p, q), M.inverse(M.mul(p, q))), ONE, 1e-15);
      }),
    );
  });

  it('(5) q is pure ⇔ q² = −a² for a real a (then a = |x|)', () => {
    // coordinates on a grid of 0.01 so that q² cannot underflow to a spurious 0
    const c = fc.integer({ min: -300, max: 300 }).map((n) => n / 100);
    const nz = c.filter((x) => x !== 0);
    const pureOrNot = fc.oneof(
      fc
        .tuple(c, c, c)
        .filter(([a, b, d]) => a !== 0 || b !== 0 || d !== 0)
        .map(([a, b, d]): Quat => [0, a, b, d]),
      fc.tuple(nz, c, c, c),
      nz.map((a): Quat => [a, 0, 0, 0]),
    );
    fc.assert(
      fc.property(pureOrNot, (q) => {
        const q2 = M.mul(q, q);
        const isPure = q[0] === 0;
        const isMinusSquare = q2[1] === 0 && q2[2] === 0 && q2[3] === 0 && q2[0] <= 0;
        expect(isMinusSquare).toBe(isPure);
        if (isPure) expect(Math.sqrt(-q2[0])).toBeCloseTo(Math.hypot(q[1], q[2], q[3]), 14);
        // q² = (a0² − |x|², 2 a0 x) in general
        expectClose(
          q2,
          [
            q[0] ** 2 - (q[1] ** 2 + q[2] ** 2 + q[3] ** 2),
            2 * q[0] * q[1],
            2 * q[0] * q[2],
            2 * q[0] * q[3],
          ],
          1e-15,
        );
      }),
    );
  });

  it('(6) pure x, y: xy = (−x·y, x×y) and yx = (−x·y, −x×y)', () => {
    fc.assert(
      fc.property(vecArb, vecArb, (x, y) => {
        const xq: Quat = [0, ...x];
        const yq: Quat = [0, ...y];
        const d = M.vec3Dot(x, y);
        const c = M.vec3Cross(x, y);
        expectClose(M.mul(xq, yq), [-d, c[0], c[1], c[2]], 1e-13);
        expectClose(M.mul(yq, xq), [-d, -c[0], -c[1], -c[2]], 1e-13);
      }),
    );
  });

  it('(7) i² = j² = k² = −1, ij = k, jk = i, ki = j, ji = −k, kj = −i, ik = −j, ijk = −1 (golden)', () => {
    const m1: Quat = [-1, 0, 0, 0];
    const eq = (x: Quat, y: Quat) => expect(maxDiff(x, y)).toBe(0); // 0 and −0 alike
    eq(M.mul(I, I), m1);
    eq(M.mul(J, J), m1);
    eq(M.mul(K, K), m1);
    eq(M.mul(I, J), K);
    eq(M.mul(J, K), I);
    eq(M.mul(K, I), J);
    eq(M.mul(J, I), neg(K));
    eq(M.mul(K, J), neg(I));
    eq(M.mul(I, K), neg(J));
    eq(M.mul(M.mul(I, J), K), m1);
  });
});

describe('1.2 (8)–(10): the matrices L_q, D_q, R_q', () => {
  it('(8) L_q p = q p, the printed matrix, and L_qᵀ L_q = |q|² I', () => {
    const q: Quat = [1, 2, 3, 4];
    // prettier-ignore
    expect(M.leftMatrix(q)).toEqual([1, -2, -3, -4, 2, 1, -4, 3, 3, 4, 1, -2, 4, -3, 2, 1]);
    fc.assert(
      fc.property(quatArb, quatArb, (q, p) => {
        const L = M.leftMatrix(q);
        expectClose(matVec(L, p, 4), M.mul(q, p), 1e-15);
        expectClose(
          matMul(transpose(L, 4), L, 4),
          identity(4).map((x) => x * M.normSq(q)),
          1e-14,
        );
      }),
    );
  });

  it('(9) D_q p = p q and the printed matrix', () => {
    // prettier-ignore
    expect(M.rightMatrix([1, 2, 3, 4])).toEqual([1, -2, -3, -4, 2, 1, 4, -3, 3, -4, 1, 2, 4, 3, -2, 1]);
    fc.assert(
      fc.property(quatArb, quatArb, (q, p) => {
        expectClose(matVec(M.rightMatrix(q), p, 4), M.mul(p, q), 1e-15);
      }),
    );
  });

  it('(10) R_q p = q p q⁻¹ for every p ∈ ℍ and every non-zero q, and R_q = L_q D_{q⁻¹}', () => {
    fc.assert(
      fc.property(anyQuatArb, quatArb, (q, p) => {
        const R = M.rotationMatrix4(q);
        const qn = M.normalize(q);
        expectClose(matVec(R, p, 4), M.mul(M.mul(qn, p), M.inverse(qn)), 1e-14);
        expectClose(R, matMul(M.leftMatrix(qn), M.rightMatrix(M.inverse(qn)), 4), 1e-14);
        for (const x of R) expect(Number.isFinite(x)).toBe(true);
      }),
    );
  });

  it('(10) matches the printed entries with their 1/|q|² factors for a non-unit q', () => {
    const [a0, a1, a2, a3] = [0.5, -1, 2, 0.25];
    const n2 = a0 ** 2 + a1 ** 2 + a2 ** 2 + a3 ** 2;
    // prettier-ignore
    const printed = [
      1, 0, 0, 0,
      0, (a0 ** 2 + a1 ** 2 - a2 ** 2 - a3 ** 2) / n2, (2 * a1 * a2 - 2 * a0 * a3) / n2, (2 * a1 * a3 + 2 * a0 * a2) / n2,
      0, (2 * a1 * a2 + 2 * a0 * a3) / n2, (a0 ** 2 - a1 ** 2 + a2 ** 2 - a3 ** 2) / n2, (2 * a2 * a3 - 2 * a0 * a1) / n2,
      0, (2 * a1 * a3 - 2 * a0 * a2) / n2, (2 * a0 * a1 + 2 * a2 * a3) / n2, (a0 ** 2 - a1 ** 2 - a2 ** 2 + a3 ** 2) / n2,
    ];
    expectClose(M.rotationMatrix4([a0, a1, a2, a3]), printed, 1e-15);
  });

  it('(a) R_q fixes the scalar axis and takes pure quaternions to pure ones: its first row and column are e0', () => {
    fc.assert(
      fc.property(anyQuatArb, vecArb, (q, x) => {
        const R = M.rotationMatrix4(q);
        expect([R[0], R[1], R[2], R[3]]).toEqual([1, 0, 0, 0]);
        expect([R[4], R[8], R[12]]).toEqual([0, 0, 0]);
        const y = matVec(R, [0, ...x], 4);
        expect(y[0]).toBe(0);
        // Re(q x q⁻¹) = Re(x): the product formula agrees
        const qn = M.normalize(q);
        expect(Math.abs(M.mul(M.mul(qn, [0, ...x]), M.inverse(qn))[0])).toBeLessThan(1e-13);
      }),
    );
  });

  it('(b) R_{λq} = R_q for every real λ ≠ 0, and R_q = I only for real q', () => {
    const lambda = fc.oneof(
      scaleArb,
      scaleArb.map((s) => -s),
    );
    fc.assert(
      fc.property(quatArb, lambda, (q, l) => {
        expectClose(M.rotationMatrix3(scale4(q, l)), M.rotationMatrix3(q), 1e-14);
        const imag = Math.hypot(q[1], q[2], q[3]) / n4(q);
        if (imag > 1e-3) expect(maxDiff(M.rotationMatrix3(q), identity(3))).toBeGreaterThan(1e-6);
      }),
    );
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }).filter((a) => a !== 0),
        (a) => {
          expect(M.rotationMatrix3([a, 0, 0, 0])).toEqual(identity(3));
        },
      ),
    );
  });

  it('(c) restricting to S³ loses nothing: R_q = R_{q/|q|}', () => {
    fc.assert(
      fc.property(anyQuatArb, (q) =>
        expectClose(M.rotationMatrix3(q), M.rotationMatrix3(M.normalize(q)), 1e-14),
      ),
    );
  });

  it('(d) Â is orthogonal with det Â = 1, at every scale (tiny 1e-170 and huge 1e150 too)', () => {
    fc.assert(
      fc.property(anyQuatArb, (q) => {
        const A = M.rotationMatrix3(q);
        expectClose(matMul(transpose(A, 3), A, 3), identity(3), 1e-14);
        expect(M.mat3Det(A)).toBeCloseTo(1, 14);
      }),
    );
  });
});

describe('Theorem 2.1 and the polar form', () => {
  it('R_q for q = (cos θ/2, sin θ/2 u) is I + sin θ [u]× + (1 − cos θ)[u]×² (counterclockwise from the tip of u)', () => {
    fc.assert(
      fc.property(axisArb, angleArb, (axis, t) => {
        const q = M.fromAxisAngle(axis, t);
        const u = M.vec3Normalize(axis);
        expect(M.norm(q)).toBeCloseTo(1, 15);
        // prettier-ignore
        const ux = [0, -u[2], u[1], u[2], 0, -u[0], -u[1], u[0], 0];
        const ux2 = matMul(ux, ux, 3);
        const rod = identity(3).map((v, i) => v + Math.sin(t) * ux[i] + (1 - Math.cos(t)) * ux2[i]);
        expectClose(M.rotationMatrix3(q), rod, 1e-14);
        // a vector w ⟂ u goes to cos θ w + sin θ u × w
        const w = M.vec3Normalize(M.vec3Cross(u, Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
        const expected = M.vec3Add(M.vec3Scale(w, Math.cos(t)), M.vec3Scale(M.vec3Cross(u, w), Math.sin(t)));
        expectClose(M.rotate(q, w), expected, 1e-14);
        expectClose(M.rotate(q, u), u, 1e-14);
      }),
    );
  });

  it('golden: q = (cos θ/2, 0, 0, sin θ/2) sends e1 to (cos θ, sin θ, 0) and R_q = roll(θ) (docs/lecture-notes.md W3)', () => {
    for (const t of [0.3, Math.PI / 2, 2, -1.2]) {
      const q: Quat = [Math.cos(t / 2), 0, 0, Math.sin(t / 2)];
      expectClose(M.rotate(q, [1, 0, 0]), [Math.cos(t), Math.sin(t), 0], 1e-15);
      // the lecture's roll(ψ), printed
      const roll = [Math.cos(t), -Math.sin(t), 0, Math.sin(t), Math.cos(t), 0, 0, 0, 1];
      expectClose(M.rotationMatrix3(q), roll, 1e-15);
      expectClose(M.fromAxisAngle([0, 0, 5], t), q, 1e-16);
    }
    // e1 → e2 by +90° about k: counterclockwise seen from the tip of k
    expectClose(M.rotate(M.fromAxisAngle([0, 0, 1], Math.PI / 2), [1, 0, 0]), [0, 1, 0], 4e-16);
  });

  it('toAxisAngle inverts fromAxisAngle, angle in [0, 2π], the axis of ±1 is [1, 0, 0]', () => {
    fc.assert(
      fc.property(
        unitVecArb,
        fc.double({ min: 1e-6, max: 2 * Math.PI - 1e-6, noNaN: true }),
        scaleArb,
        (u, t, s) => {
          const q = scale4(M.fromAxisAngle(u, t), s);
          const { axis, angleRad } = M.toAxisAngle(q);
          expect(angleRad).toBeGreaterThanOrEqual(0);
          expect(angleRad).toBeLessThanOrEqual(2 * Math.PI);
          expect(angleRad).toBeCloseTo(t, 9);
          expectClose(axis, u, 1e-9);
        },
      ),
    );
    expect(M.toAxisAngle([1, 0, 0, 0])).toEqual({ axis: [1, 0, 0], angleRad: 0 });
    expect(M.toAxisAngle([-1, 0, 0, 0])).toEqual({ axis: [1, 0, 0], angleRad: 2 * Math.PI });
    // −q: angle 2π − θ about the same axis vector direction flipped (docs/lecture-notes.md §1.1)
    const q = M.fromAxisAngle([0, 1, 0], 1);
    const r = M.toAxisAngle(neg(q));
    expect(r.angleRad).toBeCloseTo(2 * Math.PI - 1, 14);
    expectClose(r.axis, [0, -1, 0], 1e-15);
  });

  it('rotate(q, v) = q v q⁻¹ for any non-zero q, robust to tiny and huge |q|', () => {
    fc.assert(
      fc.property(anyQuatArb, vecArb, (q, v) => {
        const qn = M.normalize(q);
        const r = M.mul(M.mul(qn, [0, ...v]), M.conj(qn));
        expectClose(M.rotate(q, v), [r[1], r[2], r[3]], 1e-13);
        expect(M.vec3Length(M.rotate(q, v))).toBeCloseTo(M.vec3Length(v), 12);
      }),
    );
  });

  it('pitfall 4.5: with |q| = 1 + 1e-3, q v q̄ stretches by (1+δ)² but rotate and R_q do not', () => {
    const q = scale4(M.fromAxisAngle([1, 2, 3], 0.8), 1 + 1e-3);
    const v: Vec3 = [1, 0, 0];
    const naive = M.mul(M.mul(q, [0, ...v]), M.conj(q));
    expect(Math.hypot(naive[1], naive[2], naive[3])).toBeCloseTo(1.002001, 12);
    expect(M.vec3Length(M.rotate(q, v))).toBeCloseTo(1, 15);
    expect(M.vec3Length(M.mat3MulVec(M.rotationMatrix3(q), v))).toBeCloseTo(1, 15);
  });

  it('pitfall 4.7: q = 1e-170·(1, 2, 3, 4) and 1e160·(…) give the R_q of (1, 2, 3, 4); the naive |q|² gives NaN', () => {
    const q: Quat = [1, 2, 3, 4];
    for (const s of [1e-170, 1e-300, 1e160, 1e300]) {
      const sq = scale4(q, s);
      expectClose(M.rotationMatrix3(sq), M.rotationMatrix3(q), 1e-15);
      expectClose(M.rotationMatrix4(sq), M.rotationMatrix4(q), 1e-15);
      expectClose(M.rotate(sq, [1, 2, 3]), M.rotate(q, [1, 2, 3]), 1e-14);
      expectRelClose(M.inverse(sq), M.scale(M.inverse(q), 1 / s), 1e-14);
      expectClose(M.normalize(sq), M.normalize(q), 1e-15);
    }
    // what the naive formula does
    const sq = scale4(q, 1e-170);
    const n2 = sq[0] ** 2 + sq[1] ** 2 + sq[2] ** 2 + sq[3] ** 2;
    expect(Number.isNaN((sq[0] ** 2 + sq[1] ** 2 - sq[2] ** 2 - sq[3] ** 2) / n2)).toBe(true);
  });
});

describe('fromRotationMatrix3 (Shepperd), rotationAngle, angleBetween, sameRotation', () => {
  it('recovers the rotation with a0 ≥ 0 and |q| = 1', () => {
    fc.assert(
      fc.property(anyQuatArb, (q) => {
        const r = M.fromRotationMatrix3(M.rotationMatrix3(q));
        expect(r[0]).toBeGreaterThanOrEqual(0);
        expect(M.norm(r)).toBeCloseTo(1, 15);
        expect(M.sameRotation(r, q, 1e-13)).toBe(true);
      }),
    );
  });

  it('pitfall 4.9: stable at angle π and π − 1e-8, where the naive trace formula gives |q| = 0.949 and NaN', () => {
    fc.assert(
      fc.property(unitVecArb, fc.constantFrom(Math.PI, Math.PI - 1e-8, Math.PI - 1e-12), (u, t) => {
        const q = M.fromAxisAngle(u, t);
        const R = M.rotationMatrix3(q);
        const r = M.fromRotationMatrix3(R);
        expect(Math.abs(M.norm(r) - 1)).toBeLessThan(1e-15);
        expectClose(M.rotationMatrix3(r), R, 1e-15);
        expect(M.angleBetween(r, q)).toBeLessThan(1e-14);
      }),
    );
    // the naive a0 = √(1 + tr)/2, x = (M21 − M12)/(4 a0) at exactly π
    const R = M.rotationMatrix3(M.fromAxisAngle([1, 0, 0], Math.PI));
    const a0 = Math.sqrt(1 + R[0] + R[4] + R[8]) / 2;
    const naive = [a0, (R[7] - R[5]) / (4 * a0), (R[2] - R[6]) / (4 * a0), (R[3] - R[1]) / (4 * a0)];
    expect(naive.some((x) => !Number.isFinite(x)) || Math.abs(Math.hypot(...naive) - 1) > 1e-3).toBe(true);
    expectClose(M.fromRotationMatrix3(R), [0, 1, 0, 0], 1e-16);
  });

  it('rotationAngle is in [0, π], q and −q alike, accurate near 0 and π', () => {
    fc.assert(
      fc.property(unitVecArb, fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), scaleArb, (u, t, s) => {
        const q = scale4(M.fromAxisAngle(u, t), s);
        const a = M.rotationAngle(q);
        expect(a).toBeGreaterThanOrEqual(0);
        expect(a).toBeLessThanOrEqual(Math.PI);
        expect(a).toBeCloseTo(t <= Math.PI ? t : 2 * Math.PI - t, 12);
        expect(M.rotationAngle(neg(q))).toBe(a);
      }),
    );
    expect(M.rotationAngle(M.fromAxisAngle([1, 2, 3], 1e-12)) / 1e-12).toBeCloseTo(1, 12);
  });

  it('angleBetween is the relative rotation angle, accurate near 0 where 2·acos|p·q| returns 0', () => {
    fc.assert(
      fc.property(
        unitQuatArb,
        unitVecArb,
        fc.constantFrom(1e-12, 1e-9, 1e-6, 0.1, 1, 3),
        scaleArb,
        (p, u, d, s) => {
          const q = M.mul(p, M.fromAxisAngle(u, d));
          expect(M.angleBetween(p, scale4(q, s)) / d).toBeCloseTo(1, d < 1e-8 ? 3 : 9);
          expect(M.angleBetween(p, scale4(q, -s)) / d).toBeCloseTo(1, d < 1e-8 ? 3 : 9);
        },
      ),
    );
    const p = M.normalize([1, 2, 3, 4]);
    const q = M.mul(p, M.fromAxisAngle([0, 0, 1], 1e-10));
    expect(Math.abs(2 * Math.acos(Math.min(1, Math.abs(M.dot(p, q)))) - 1e-10)).toBeGreaterThan(1e-9); // the naive form is far off
    expect(M.angleBetween(p, q) / 1e-10).toBeCloseTo(1, 4);
  });

  it('sameRotation: q and −q are one rotation; a 1e-6 rad difference is not; eps is an angle in radians', () => {
    fc.assert(
      fc.property(anyQuatArb, scaleArb, (q, s) => {
        expect(M.sameRotation(q, scale4(q, -s))).toBe(true);
        expect(M.sameRotation(q, M.mul(q, M.fromAxisAngle([1, 0, 0], 1e-6)))).toBe(false);
        expect(M.sameRotation(q, M.mul(q, M.fromAxisAngle([1, 0, 0], 1e-6)), 2e-6)).toBe(true);
      }),
    );
  });
});

describe('SO(3) ≅ S³/{±1} (Lecture 2.2, end)', () => {
  it('q ↦ R_q is a homomorphism: R_{pq} = R_p R_q', () => {
    fc.assert(
      fc.property(anyQuatArb, anyQuatArb, (p, q) => {
        expectClose(
          M.rotationMatrix3(M.mul(M.normalize(p), M.normalize(q))),
          matMul(M.rotationMatrix3(p), M.rotationMatrix3(q), 3),
          1e-14,
        );
      }),
    );
  });

  it('its kernel is {±1}: R_p = R_q ⇔ p = ±q for unit p, q', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (p, q) => {
        const same = maxDiff(M.rotationMatrix3(p), M.rotationMatrix3(q)) < 1e-12;
        const pm = Math.min(maxDiff(p, q), maxDiff(p, neg(q))) < 1e-12;
        expect(same).toBe(pm);
        expect(maxDiff(M.rotationMatrix3(p), M.rotationMatrix3(neg(p)))).toBe(0);
      }),
    );
  });

  it('it is onto: every rotation matrix (here: from Gram–Schmidt of random vectors) is an R_q', () => {
    fc.assert(
      fc.property(unitVecArb, unitVecArb, (a, b) => {
        fc.pre(M.vec3Length(M.vec3Cross(a, b)) > 0.1);
        const c1 = a;
        const c2 = M.vec3Normalize(M.vec3Sub(b, M.vec3Scale(a, M.vec3Dot(a, b))));
        const c3 = M.vec3Cross(c1, c2);
        const R = [c1[0], c2[0], c3[0], c1[1], c2[1], c3[1], c1[2], c2[2], c3[2]];
        expectClose(M.rotationMatrix3(M.fromRotationMatrix3(R)), R, 1e-14);
      }),
    );
  });
});

describe('rotatePoints (the frame workload)', () => {
  it('equals rotate point by point, in place too, into Float32Array, for count < all', () => {
    fc.assert(
      fc.property(anyQuatArb, fc.array(vecArb, { minLength: 1, maxLength: 20 }), (q, pts) => {
        const src = new Float64Array(pts.flat());
        const dst = new Float64Array(src.length);
        expect(M.rotatePoints(q, src, dst)).toBe(dst);
        for (let i = 0; i < pts.length; i++)
          expectClose(dst.subarray(3 * i, 3 * i + 3), M.rotate(q, pts[i]), 1e-13);
        const copy = Float64Array.from(src);
        M.rotatePoints(q, copy, copy);
        expect(maxDiff(copy, dst)).toBe(0);
        const f32 = new Float32Array(src.length);
        M.rotatePoints(q, src, f32);
        expectClose(f32, dst, 1e-5);
        const part = new Float64Array(src.length);
        M.rotatePoints(q, src, part, 1);
        expect(maxDiff(part.subarray(0, 3), dst.subarray(0, 3))).toBe(0);
        expect(Array.from(part.subarray(3))).toEqual(new Array(src.length - 3).fill(0));
      }),
    );
    expectRangeError(() => M.rotatePoints(ONE, new Float64Array(6), new Float64Array(3)), 'rotatePoints');
  });
});

describe('three.js as an independent oracle (scalar last: THREE.Quaternion(x, y, z, w))', () => {
  const toT = (q: Quat) => new THREE.Quaternion(q[1], q[2], q[3], q[0]);
  const fromT = (t: THREE.Quaternion): Quat => [t.w, t.x, t.y, t.z];

  it('mul = multiplyQuaternions, rotate = applyQuaternion, rotationMatrix3 = makeRotationFromQuaternion', () => {
    fc.assert(
      fc.property(quatArb, quatArb, unitQuatArb, vecArb, (p, q, u, v) => {
        expectClose(M.mul(p, q), fromT(new THREE.Quaternion().multiplyQuaternions(toT(p), toT(q))), 1e-15);
        expectClose(M.rotate(u, v), new THREE.Vector3(...v).applyQuaternion(toT(u)).toArray(), 1e-13);
        // three's Matrix4 is column-major [[A, v], [0, 1]]; elements[c * 4 + r]
        const e = new THREE.Matrix4().makeRotationFromQuaternion(toT(u)).elements;
        const A = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
        expectClose(M.rotationMatrix3(u), A, 1e-15);
        expectClose(M.conj(u), fromT(toT(u).conjugate()), 0);
        expectClose(M.inverse(u), fromT(toT(u).invert()), 1e-15);
      }),
    );
  });

  it('fromRotationMatrix3 = setFromRotationMatrix up to sign; angleBetween = angleTo', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (u, w) => {
        const A = M.rotationMatrix3(u);
        const m4 = new THREE.Matrix4().set(
          A[0],
          A[1],
          A[2],
          0,
          A[3],
          A[4],
          A[5],
          0,
          A[6],
          A[7],
          A[8],
          0,
          0,
          0,
          0,
          1,
        );
        const t = fromT(new THREE.Quaternion().setFromRotationMatrix(m4));
        const r = M.fromRotationMatrix3(A);
        expect(M.angleBetween(r, t)).toBeLessThan(1e-13);
        if (r[0] > 1e-3) expectClose(r, t[0] < 0 ? neg(t) : t, 1e-14);
        // three's angleTo is 2·acos|p·q|: fine away from 0
        const a = toT(u).angleTo(toT(w));
        if (a > 1e-4) expect(M.angleBetween(u, w)).toBeCloseTo(a, 7);
      }),
    );
  });
});

describe('bad input: RangeError naming the function and the problem', () => {
  it('inverse, normalize, fromAxisAngle, toAxisAngle, rotate, rotationMatrix3/4, angleBetween', () => {
    const zero: Quat = [0, 0, 0, 0];
    const nan: Quat = [NaN, 0, 0, 1];
    const inf: Quat = [Infinity, 0, 0, 1];
    expectRangeError(() => M.inverse(zero), 'inverse', /zero quaternion has no inverse/);
    expectRangeError(() => M.inverse(nan), 'inverse', /non-finite/);
    expectRangeError(() => M.inverse(inf), 'inverse', /non-finite/);
    expectRangeError(() => M.normalize(zero), 'normalize', /zero quaternion/);
    expectRangeError(() => M.normalize(nan), 'normalize', /non-finite/);
    expectRangeError(() => M.fromAxisAngle([0, 0, 0], 1), 'fromAxisAngle', /zero vector/);
    expectRangeError(() => M.fromAxisAngle([NaN, 0, 1], 1), 'fromAxisAngle', /non-finite/);
    expectRangeError(() => M.fromAxisAngle([0, 0, 1], NaN), 'fromAxisAngle', /angle is not finite/);
    expectRangeError(() => M.fromAxisAngle([0, 0, 1], Infinity), 'fromAxisAngle', /angle is not finite/);
    expectRangeError(() => M.toAxisAngle(zero), 'toAxisAngle', /zero quaternion/);
    expectRangeError(() => M.toAxisAngle(inf), 'toAxisAngle', /non-finite/);
    expectRangeError(() => M.rotate(zero, [1, 0, 0]), 'rotate', /zero quaternion/);
    expectRangeError(() => M.rotate(nan, [1, 0, 0]), 'rotate', /non-finite/);
    expectRangeError(() => M.rotationMatrix3(zero), 'rotationMatrix3', /zero quaternion/);
    expectRangeError(() => M.rotationMatrix4(zero), 'rotationMatrix3', /zero quaternion/);
    expectRangeError(() => M.angleBetween(zero, ONE), 'angleBetween', /zero quaternion/);
    expectRangeError(() => M.sameRotation(ONE, inf), 'angleBetween', /non-finite/);
    expectRangeError(() => M.rotatePoints(zero, [1, 2, 3], [0, 0, 0]), 'rotationMatrix3', /zero quaternion/);
  });
});
