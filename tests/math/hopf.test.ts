/** The Hopf fibration (src/math/hopf.ts): h(q) = q i q̄, its fibres, projected from −1, and their linking. */
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { Vec3 } from '../../src/math';
import { expectClose, expectRangeError, fc, unitQuatArb, unitVecArb } from './helpers';

/** The projected fibre over b as a closed polygon of n points (flat xyz). */
function fibrePolygon(b: Vec3, n: number): number[] {
  const q0 = M.hopfLift(b);
  const out: number[] = [];
  for (let k = 0; k < n; k++) out.push(...M.stereographic(M.fibrePoint(q0, (2 * Math.PI * k) / n))!);
  return out;
}

const awayFromI = unitVecArb.filter((b) => b[0] < 0.9);

describe('hopf', () => {
  it('h(q) = q i q̄ = R_q(i), a unit vector', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const h = M.hopf(q);
        expectClose(h, M.rotate(q, [1, 0, 0]), 1e-14);
        expect(M.vec3Length(h)).toBeCloseTo(1, 14);
      }),
    );
    expect(M.hopf([1, 0, 0, 0])).toEqual([1, 0, 0]);
    expectRangeError(() => M.hopf([0, 0, 0, 0]), 'hopf', /zero/);
  });

  it('a fibre’s points map to its base point, near −i and i too', () => {
    const specials: Vec3[] = [
      [-1, 0, 0],
      [-1, 1e-9, 0],
      [1, 0, 0],
      [0, 0, 1],
      [-0.6, 0, 0.8],
    ];
    for (const b of specials)
      for (let k = 0; k < 12; k++) {
        const l = Math.hypot(...b);
        expectClose(M.hopf(M.fibrePoint(M.hopfLift(b), k)), [b[0] / l, b[1] / l, b[2] / l], 1e-12);
      }
    fc.assert(
      fc.property(unitVecArb, fc.double({ min: -10, max: 10, noNaN: true }), (b, phi) => {
        const q = M.fibrePoint(M.hopfLift(b), phi);
        expect(M.norm(q)).toBeCloseTo(1, 14);
        expectClose(M.hopf(q), b, 1e-12);
      }),
    );
  });

  it('the projected fibre is the circle fibreCurve gives; lifted back, each of its points maps to b', () => {
    fc.assert(
      fc.property(awayFromI, fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), (b, phi) => {
        const c = M.fibreCurve(b);
        expect(c.kind).toBe('circle');
        if (c.kind !== 'circle') return;
        const p = M.stereographic(M.fibrePoint(M.hopfLift(b), phi))!;
        const d = M.vec3Sub(p, c.centre);
        expect(M.vec3Length(d)).toBeCloseTo(c.radius, 9);
        expect(M.vec3Dot(d, c.normal)).toBeCloseTo(0, 9);
        // a point of the circle, lifted by the inverse projection, maps to b
        const e1 = M.vec3Normalize(d);
        const e2 = M.vec3Cross(c.normal, e1);
        const y = M.vec3Add(
          c.centre,
          M.vec3Add(M.vec3Scale(e1, c.radius * Math.cos(1.3)), M.vec3Scale(e2, c.radius * Math.sin(1.3))),
        );
        expectClose(M.hopf(M.inverseStereographic(y)), b, 1e-9);
      }),
    );
  });

  it('the fibre over i passes through −1 and projects to the i axis', () => {
    const c = M.fibreCurve([1, 0, 0]);
    expect(c.kind).toBe('line');
    if (c.kind !== 'line') return;
    expectClose(c.point, [0, 0, 0], 1e-15);
    expectClose(c.direction, [1, 0, 0], 1e-15);
  });

  it('two fibres are linked once: the Gauss integral of the projected circles is −1 for fibres oriented by increasing φ', () => {
    fc.assert(
      fc.property(awayFromI, awayFromI, (b1, b2) => {
        fc.pre(M.vec3Dot(b1, b2) < 0.95);
        const lk = M.linkingNumber(fibrePolygon(b1, 160), fibrePolygon(b2, 160));
        expect(lk).toBeCloseTo(-1, 2);
      }),
      { numRuns: 20 },
    );
    // two unlinked circles: 0
    const ring = (cx: number): number[] => {
      const out: number[] = [];
      for (let k = 0; k < 64; k++)
        out.push(cx + Math.cos((2 * Math.PI * k) / 64), Math.sin((2 * Math.PI * k) / 64), 0);
      return out;
    };
    expect(M.linkingNumber(ring(0), ring(5))).toBeCloseTo(0, 9);
  });

  it('circleThrough: a circle through its three points; collinear points are a RangeError', () => {
    const c = M.circleThrough([1, 0, 0], [0, 1, 0], [-1, 0, 0]);
    expect(c.kind).toBe('circle');
    if (c.kind === 'circle') {
      expectClose(c.centre, [0, 0, 0], 1e-15);
      expect(c.radius).toBeCloseTo(1, 15);
      expectClose(c.normal, [0, 0, 1], 1e-15);
    }
    expectRangeError(() => M.circleThrough([0, 0, 0], [1, 1, 1], [2, 2, 2]), 'circleThrough');
  });
});
