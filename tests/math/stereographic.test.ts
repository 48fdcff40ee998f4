/** Stereographic projection S³ → ℝ³ from −1 (docs/lecture-notes.md §3.11, §4.10). */
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { Quat } from '../../src/math';
import {
  anyQuatArb,
  expectClose,
  expectRangeError,
  expectRelClose,
  fc,
  unitQuatArb,
  unitVecArb,
  vecArb,
} from './helpers';

const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];

describe('stereographic', () => {
  it('p(q) = x/(1 + a0) = tan(θ/4) u, the modified Rodrigues parameters', () => {
    fc.assert(
      fc.property(unitVecArb, fc.double({ min: 0, max: 2 * Math.PI - 1e-3, noNaN: true }), (u, t) => {
        const q = M.fromAxisAngle(u, t);
        expectClose(M.stereographic(q)!, M.vec3Scale(u, Math.tan(t / 4)), 1e-12);
        if (q[0] > -0.5)
          expectClose(M.stereographic(q)!, M.vec3Scale([q[1], q[2], q[3]], 1 / (1 + q[0])), 1e-15);
      }),
    );
    expect(M.stereographic([1, 0, 0, 0])).toEqual([0, 0, 0]);
    expectClose(M.stereographic([0, 1, 0, 0])!, [1, 0, 0], 1e-16); // the equator S² goes to itself
  });

  it('p(−q) = −p(q)/|p(q)|² and |p(q)|·|p(−q)| = 1; a non-unit q projects like q/|q|', () => {
    fc.assert(
      fc.property(anyQuatArb, (q) => {
        const p = M.stereographic(q);
        const pm = M.stereographic(neg(q));
        fc.pre(p !== null && pm !== null && M.vec3Length(p) > 1e-6 && M.vec3Length(pm) > 1e-6);
        const l2 = M.vec3Dot(p!, p!);
        expectRelClose(pm!, M.vec3Scale(p!, -1 / l2), 1e-12);
        expect(M.vec3Length(p!) * M.vec3Length(pm!)).toBeCloseTo(1, 12);
        expectClose(p!, M.stereographic(M.normalize(q))!, 1e-12);
      }),
    );
  });

  it('4.10: accurate near the pole (rotation 2π − 1e-6, −1e-8), where x/(1 + a0) loses digits; null exactly at −1', () => {
    for (const e of [1e-4, 1e-6, 1e-8, 1e-10]) {
      const u: [number, number, number] = [0, 0.6, 0.8];
      // the rotation by 2π − e, written without rounding 2π − e: (cos(π − e/2), sin(π − e/2) u)
      const q: Quat = [
        -Math.cos(e / 2),
        Math.sin(e / 2) * u[0],
        Math.sin(e / 2) * u[1],
        Math.sin(e / 2) * u[2],
      ];
      const exact = M.vec3Scale(u, 1 / Math.tan(e / 4)); // tan(π/2 − e/4) = cot(e/4)
      expectRelClose(M.stereographic(q)!, exact, 1e-14);
      const naive = M.vec3Scale([q[1], q[2], q[3]], 1 / (1 + q[0]));
      if (e <= 1e-6)
        expect(!Number.isFinite(naive[2]) || Math.abs(naive[2] / exact[2] - 1) > 1e-6).toBe(true);
    }
    expect(M.stereographic([-1, 0, 0, 0])).toBeNull();
    expect(M.stereographic([-3, 0, 0, 0])).toBeNull();
    expect(M.stereographic([-1, 1e-300, 0, 0])).not.toBeNull();
  });

  it('inverseStereographic inverts it both ways, null ↔ −1, huge |p| without overflow', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const p = M.stereographic(q);
        fc.pre(p !== null);
        expectClose(M.inverseStereographic(p), q, 1e-12);
      }),
    );
    fc.assert(
      fc.property(vecArb, fc.constantFrom(1, 1e-170, 1e150, 1e300), (v, s) => {
        const p = M.vec3Scale(v, s);
        const q = M.inverseStereographic(p);
        expect(M.norm(q)).toBeCloseTo(1, 14);
        const back = M.stereographic(q);
        if (back !== null && M.vec3Length(p) > 1e-300) expectRelClose(back, p, 1e-12);
      }),
    );
    expect(M.inverseStereographic(null)).toEqual([-1, 0, 0, 0]);
    expect(M.inverseStereographic([Infinity, 0, 0])).toEqual([-1, 0, 0, 0]);
    expect(M.inverseStereographic([0, 0, 0])).toEqual([1, 0, 0, 0]);
  });

  it('bad input: RangeError', () => {
    expectRangeError(() => M.stereographic([0, 0, 0, 0]), 'stereographic', /zero quaternion/);
    expectRangeError(() => M.stereographic([NaN, 0, 0, 0]), 'stereographic', /non-finite/);
    expectRangeError(() => M.inverseStereographic([NaN, 0, 0]), 'inverseStereographic', /NaN/);
  });
});

describe('the ladder: S¹ → ℝ and S² → ℂ from the north pole', () => {
  it('S¹: p(x) = x₁/(1 − x₂), its inverse, N ↦ ∞', () => {
    fc.assert(
      fc.property(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), (t) => {
        const x1 = Math.cos(t);
        const x2 = Math.sin(t);
        const p = M.stereographicS1(x1, x2);
        fc.pre(p !== null && Math.abs(p) < 1e8);
        if (x2 < 0.5) expect(p!).toBeCloseTo(x1 / (1 - x2), 12);
        const back = M.inverseStereographicS1(p);
        expect(back[0]).toBeCloseTo(x1, 9);
        expect(back[1]).toBeCloseTo(x2, 9);
      }),
    );
    expect(M.stereographicS1(0, 1)).toBeNull();
    expect(M.stereographicS1(0, -1)).toBe(0);
    expect(M.inverseStereographicS1(null)).toEqual([0, 1]);
    expectRangeError(() => M.stereographicS1(0, 0), 'stereographicS1');
  });

  it('S²: z = (x₁ + i x₂)/(1 − x₃), its inverse, N ↦ ∞, the equator to the unit circle', () => {
    fc.assert(
      fc.property(unitVecArb, (x) => {
        const z = M.stereographicS2(x);
        fc.pre(z !== null);
        if (x[2] < 0.5) {
          expect(z![0]).toBeCloseTo(x[0] / (1 - x[2]), 12);
          expect(z![1]).toBeCloseTo(x[1] / (1 - x[2]), 12);
        }
        expectClose(M.inverseStereographicS2(z), x, 1e-12);
      }),
    );
    expect(M.stereographicS2([0, 0, 1])).toBeNull();
    expect(M.inverseStereographicS2(null)).toEqual([0, 0, 1]);
    const e = M.stereographicS2([Math.SQRT1_2, Math.SQRT1_2, 0])!;
    expect(Math.hypot(e[0], e[1])).toBeCloseTo(1, 15);
    expectClose(M.inverseStereographicS2([1e300, 0]), [0, 0, 1], 1e-15);
    expectRangeError(() => M.stereographicS2([0, 0, 0]), 'stereographicS2');
    expectRangeError(() => M.inverseStereographicS2([NaN, 0]), 'inverseStereographicS2');
  });

  it('circles go to circles (or lines, through N): every point of the circle lands on its image', () => {
    fc.assert(
      fc.property(
        unitVecArb,
        fc.double({ min: -0.95, max: 0.95, noNaN: true }),
        fc.double({ min: 0, max: 6.28, noNaN: true }),
        (n, d, t) => {
          const img = M.circleImageS2(n, d);
          // a point of the circle n·x = d on S²
          const a = Math.abs(n[0]) < 0.9 ? ([1, 0, 0] as const) : ([0, 1, 0] as const);
          const e1 = M.vec3Normalize(M.vec3Cross(n, a));
          const e2 = M.vec3Cross(n, e1);
          const r = Math.sqrt(1 - d * d);
          const x = M.vec3Add(
            M.vec3Scale(n, d),
            M.vec3Add(M.vec3Scale(e1, r * Math.cos(t)), M.vec3Scale(e2, r * Math.sin(t))),
          );
          const z = M.stereographicS2(x);
          fc.pre(z !== null && Math.hypot(...z) < 1e4);
          if (img.kind === 'circle') {
            const dist = Math.hypot(z![0] - img.centre[0], z![1] - img.centre[1]);
            expect(Math.abs(dist - img.radius) / Math.max(1, img.radius)).toBeLessThan(1e-8);
          } else {
            const off =
              (z![0] - img.point[0]) * -img.direction[1] + (z![1] - img.point[1]) * img.direction[0];
            expect(Math.abs(off)).toBeLessThan(1e-8);
          }
        },
      ),
    );
    // a circle through N is a line; a circle of latitude a circle about 0
    expect(M.circleImageS2([1, 0, 1], 1).kind).toBe('line');
    const lat = M.circleImageS2([0, 0, 1], 0.5);
    expect(lat.kind === 'circle' && Math.abs(lat.radius - Math.sqrt(3)) < 1e-12).toBe(true);
    expectRangeError(() => M.circleImageS2([0, 0, 1], 1), 'circleImageS2');
  });

  it('poleFrame carries N to the pole; the projection from a pole is p after turning the pole to N', () => {
    fc.assert(
      fc.property(unitVecArb, (pole) => {
        const r = M.poleFrame(pole);
        expect(M.norm(r)).toBeCloseTo(1, 14);
        expectClose(M.rotate(r, [0, 0, 1]), pole, 1e-12);
        const z = M.stereographicFromPole(r, pole);
        expect(z === null || Math.hypot(z[0], z[1]) > 1e10).toBe(true);
      }),
    );
    expectClose(M.rotate(M.poleFrame([0, 0, -1]), [0, 0, 1]), [0, 0, -1], 1e-15);
    expectClose(M.rotate(M.poleFrame([1e-300, 0, -1]), [0, 0, 1]), [0, 0, -1], 1e-15);
    expectRangeError(() => M.poleFrame([0, 0, 0]), 'poleFrame');
  });
});
