import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import {
  antipode,
  BELT_SAMPLE_STRIDE,
  beltCurve,
  beltFrame,
  beltUntwistable,
  cosSinDeg,
  perpendicularTowards,
  polarQuatDeg,
  stereographicParts,
  unitAxis,
} from '../../src/math/double-cover';
import type { MutQuat, Quat, Vec3 } from '../../src/math/types';
import { maxDiff } from './helpers';

const finiteAxis = fc
  .tuple(
    fc.double({ min: -10, max: 10, noNaN: true }),
    fc.double({ min: -10, max: 10, noNaN: true }),
    fc.double({ min: -10, max: 10, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3);

function hamilton(p: Quat, q: Quat): MutQuat {
  const [a0, a1, a2, a3] = p;
  const [b0, b1, b2, b3] = q;
  return [
    a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
    a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
    a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
    a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
  ];
}

describe('cosSinDeg', () => {
  it('is exact at every whole multiple of 90°, with no −0', () => {
    const expected: [number, number][] = [
      [1, 0],
      [0, 1],
      [-1, 0],
      [0, -1],
    ];
    for (let k = -16; k <= 16; k++) {
      const [c, s] = cosSinDeg(90 * k);
      const [ec, es] = expected[((k % 4) + 4) % 4];
      expect(c).toBe(ec);
      expect(s).toBe(es);
      expect(Object.is(c, -0)).toBe(false);
      expect(Object.is(s, -0)).toBe(false);
    }
  });

  it('agrees with Math.cos and Math.sin elsewhere', () => {
    fc.assert(
      fc.property(fc.double({ min: -1000, max: 1000, noNaN: true }), (deg) => {
        const [c, s] = cosSinDeg(deg);
        const rad = (deg * Math.PI) / 180;
        expect(Math.abs(c - Math.cos(rad))).toBeLessThan(1e-12);
        expect(Math.abs(s - Math.sin(rad))).toBeLessThan(1e-12);
        expect(Math.abs(c * c + s * s - 1)).toBeLessThan(4e-16);
      }),
    );
  });

  it('keeps full relative accuracy next to a quarter turn', () => {
    // sin(180° − δ) = sin δ: the naive Math.sin(Math.PI − δ) has relative error ~1e-16/δ.
    // δ = 2⁻³⁰ so that 180 − δ is exactly representable and the oracle sin δ is the true value.
    const delta = 2 ** -30;
    const [, s] = cosSinDeg(180 - delta);
    const exact = Math.sin((delta * Math.PI) / 180);
    expect(Math.abs(s / exact - 1)).toBeLessThan(1e-6);
  });

  it('writes and returns out; rejects a non-finite angle', () => {
    const out: [number, number] = [9, 9];
    expect(cosSinDeg(30, out)).toBe(out);
    expect(() => cosSinDeg(Number.NaN)).toThrow(RangeError);
    expect(() => cosSinDeg(Infinity)).toThrow(RangeError);
  });
});

describe('unitAxis', () => {
  it('normalises, survives tiny and huge axes, and rejects zero', () => {
    expect(unitAxis([0, 0, 2])).toEqual([0, 0, 1]);
    const tiny = unitAxis([1e-200, 1e-200, 0]);
    expect(maxDiff(tiny, [Math.SQRT1_2, Math.SQRT1_2, 0])).toBeLessThan(1e-15);
    const huge = unitAxis([3e300, 4e300, 0]);
    expect(maxDiff(huge, [0.6, 0.8, 0])).toBeLessThan(1e-15);
    expect(() => unitAxis([0, 0, 0])).toThrow(RangeError);
    expect(() => unitAxis([Number.NaN, 0, 1])).toThrow(RangeError);
  });

  it('works when out aliases the input and leaves a separate input unchanged', () => {
    const v: [number, number, number] = [3, 0, 4];
    const copy = [...v];
    const out: [number, number, number] = [0, 0, 0];
    expect(unitAxis(v, out)).toBe(out);
    expect(v).toEqual(copy);
    expect(unitAxis(v, v)).toBe(v);
    expect(maxDiff(v, [0.6, 0, 0.8])).toBeLessThan(1e-15);
  });
});

describe('polarQuatDeg', () => {
  it('gives exact quaternions at whole multiples of 180°', () => {
    const axes: Vec3[] = [
      [0, 0, 1],
      [1, 1, 0],
      [-1, 2, -3],
    ];
    for (const axis of axes) {
      const u = unitAxis(axis);
      expect(polarQuatDeg(axis, 0)).toEqual([1, 0, 0, 0]);
      expect(polarQuatDeg(axis, 720)).toEqual([1, 0, 0, 0]);
      expect(polarQuatDeg(axis, 360)).toEqual([-1, 0, 0, 0]);
      expect(polarQuatDeg(axis, 180)).toEqual([0, u[0], u[1], u[2]]);
      expect(polarQuatDeg(axis, 540)).toEqual([0, -u[0], -u[1], -u[2]].map((x) => x + 0));
      for (const q of [polarQuatDeg(axis, 360), polarQuatDeg(axis, 0), polarQuatDeg(axis, 540)]) {
        for (const x of q) expect(Object.is(x, -0)).toBe(false);
      }
    }
  });

  it('is the unit polar form (cos θ/2, sin θ/2 u)', () => {
    fc.assert(
      fc.property(finiteAxis, fc.double({ min: 0, max: 720, noNaN: true }), (axis, deg) => {
        const q = polarQuatDeg(axis, deg);
        const u = unitAxis(axis);
        const half = (deg * Math.PI) / 360;
        const expected = [Math.cos(half), ...u.map((x) => Math.sin(half) * x)];
        expect(maxDiff(q, expected)).toBeLessThan(1e-12);
        expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
      }),
    );
  });

  it('lands on −1 at 360° and back on 1 at 720° (the double cover)', () => {
    // 360° − δ with δ = 2⁻¹³ (exactly representable): near −1 the vector part is tiny but
    // accurate, |x| = sin(δ/2), where Math.sin(Math.PI − δ/2) would be off by ~1e-16/δ relatively.
    const delta = 2 ** -13;
    const q = polarQuatDeg([0.3, -0.4, 1.2], 360 - delta);
    const x = Math.hypot(q[1], q[2], q[3]);
    expect(Math.abs(x / Math.sin((delta * Math.PI) / 360) - 1)).toBeLessThan(1e-14);
    expect(q[0]).toBeLessThan(0);
  });

  it('rejects a zero axis and writes out', () => {
    expect(() => polarQuatDeg([0, 0, 0], 90)).toThrow(RangeError);
    const out: MutQuat = [0, 0, 0, 0];
    expect(polarQuatDeg([1, 0, 0], 90, out)).toBe(out);
  });
});

describe('antipode', () => {
  it('negates every component, writes out, and aliases', () => {
    const q: MutQuat = [0.5, -0.5, 0.5, -0.5];
    expect(antipode(q)).toEqual([-0.5, 0.5, -0.5, 0.5]);
    expect(q).toEqual([0.5, -0.5, 0.5, -0.5]);
    expect(antipode(q, q)).toBe(q);
    expect(q).toEqual([-0.5, 0.5, -0.5, 0.5]);
    expect(antipode([-1, 0, 0, 0])).toEqual([1, 0, 0, 0]);
    for (const x of antipode([-1, 0, 0, 0])) expect(Object.is(x, -0)).toBe(false);
  });
});

describe('stereographicParts', () => {
  it('gives 1 ± a0 and |x|², with (1 + a0)(1 − a0) = |x|² on S³', () => {
    fc.assert(
      fc.property(finiteAxis, fc.double({ min: 0, max: 720, noNaN: true }), (axis, deg) => {
        const q = polarQuatDeg(axis, deg);
        const parts = stereographicParts(q);
        expect(parts.onePlusA0).toBe(1 + q[0]);
        expect(parts.oneMinusA0).toBe(1 - q[0]);
        expect(Math.abs(parts.onePlusA0 * parts.oneMinusA0 - parts.xNormSq)).toBeLessThan(1e-15);
        expect(parts.useAccurateForm).toBe(q[0] < 0);
      }),
    );
  });
});

describe('perpendicularTowards', () => {
  it('is a unit vector ⊥ u, towards the preferred direction', () => {
    fc.assert(
      fc.property(finiteAxis, finiteAxis, (a, b) => {
        const u = unitAxis(a);
        const w = perpendicularTowards(u, b);
        expect(Math.abs(Math.hypot(...w) - 1)).toBeLessThan(1e-14);
        expect(Math.abs(u[0] * w[0] + u[1] * w[1] + u[2] * w[2])).toBeLessThan(1e-12);
        const pb = unitAxis(b);
        // w·b ≥ 0: it leans towards b (unless b ∥ u, where any perpendicular is fine).
        const along = Math.abs(pb[0] * u[0] + pb[1] * u[1] + pb[2] * u[2]);
        if (along < 0.999) expect(w[0] * pb[0] + w[1] * pb[1] + w[2] * pb[2]).toBeGreaterThan(0);
      }),
    );
  });

  it('falls back to a perpendicular when preferred is parallel to u', () => {
    for (const u of [
      [0, 0, 1],
      [1, 0, 0],
      [0, -1, 0],
    ] as Vec3[]) {
      const w = perpendicularTowards(u, u);
      expect(Math.abs(Math.hypot(...w) - 1)).toBeLessThan(1e-15);
      expect(u[0] * w[0] + u[1] * w[1] + u[2] * w[2]).toBe(0);
    }
  });
});

describe('beltFrame', () => {
  const quatDeg = (axis: Vec3, deg: number): MutQuat => polarQuatDeg(axis, deg);

  it('at τ = 0 is the evenly twisted belt (cos sθ/2, sin sθ/2 u)', () => {
    fc.assert(
      fc.property(
        finiteAxis,
        fc.double({ min: 0, max: 720, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (axis, deg, s) => {
          const u = unitAxis(axis);
          const w = perpendicularTowards(u, [1, 0, 0]);
          const f = beltFrame(u, w, (deg * Math.PI) / 180, 0, s);
          expect(maxDiff(f, quatDeg(u, s * deg))).toBeLessThan(1e-12);
        },
      ),
    );
  });

  it('is the product of two half twists, and a unit quaternion, for every τ', () => {
    fc.assert(
      fc.property(
        finiteAxis,
        fc.double({ min: 0, max: 720, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (axis, deg, tau, s) => {
          const u = unitAxis(axis);
          const w = perpendicularTowards(u, [0, 1, 0]);
          const v: Vec3 = [0, 1, 2].map(
            (i) => Math.cos(Math.PI * tau) * u[i] + Math.sin(Math.PI * tau) * w[i],
          ) as unknown as Vec3;
          const f = beltFrame(u, w, (deg * Math.PI) / 180, tau, s);
          const expected = hamilton(quatDeg(u, (s * deg) / 2), quatDeg(v, (s * deg) / 2));
          expect(maxDiff(f, expected)).toBeLessThan(1e-12);
          expect(Math.abs(Math.hypot(...f) - 1)).toBeLessThan(1e-14);
        },
      ),
    );
  });

  it('keeps both ends fixed during the untwist of the 720° loop, and ends untwisted', () => {
    fc.assert(
      fc.property(finiteAxis, fc.double({ min: 0, max: 1, noNaN: true }), (axis, tau) => {
        const u = unitAxis(axis);
        const w = perpendicularTowards(u, [0, 0, 1]);
        const fourPi = 4 * Math.PI;
        expect(maxDiff(beltFrame(u, w, fourPi, tau, 0), [1, 0, 0, 0])).toBe(0);
        // The body end is 1 (not −1): the loop in S³ is closed at every τ.
        expect(maxDiff(beltFrame(u, w, fourPi, tau, 1), [1, 0, 0, 0])).toBeLessThan(1e-12);
        // At τ = 1 the whole belt is untwisted.
        for (const s of [0.1, 0.25, 0.5, 0.9]) {
          expect(maxDiff(beltFrame(u, w, fourPi, 1, s), [1, 0, 0, 0])).toBeLessThan(1e-12);
        }
      }),
    );
  });

  it('cannot untwist 360° with the body still: the body end moves with τ', () => {
    const u = unitAxis([0, 0, 1]);
    const w = perpendicularTowards(u, [1, 0, 0]);
    const end0 = beltFrame(u, w, 2 * Math.PI, 0, 1);
    const endHalf = beltFrame(u, w, 2 * Math.PI, 0.5, 1);
    expect(maxDiff(end0, [-1, 0, 0, 0])).toBeLessThan(1e-15);
    // (0, u)(0, w) = (0, u × w): a half turn, not the identity.
    expect(Math.abs(endHalf[0])).toBeLessThan(1e-15);
  });

  it('writes and returns out', () => {
    const out: MutQuat = [0, 0, 0, 0];
    expect(beltFrame([0, 0, 1], [1, 0, 0], 1, 0.3, 0.4, out)).toBe(out);
  });
});

describe('beltUntwistable', () => {
  it('is true exactly at whole multiples of 720°', () => {
    expect(beltUntwistable(0)).toBe(true);
    expect(beltUntwistable(720)).toBe(true);
    expect(beltUntwistable(360)).toBe(false);
    expect(beltUntwistable(719.9999)).toBe(false);
    expect(() => beltUntwistable(Number.NaN)).toThrow(RangeError);
  });
});

describe('beltCurve', () => {
  const basis = { along: [0, 0, -1] as Vec3, across: [1, 0, 0] as Vec3 };
  const samples = 48;
  const buf = () => new Float64Array(BELT_SAMPLE_STRIDE * (samples + 1));

  it('starts at the wall and ends at the body, whatever the twist and the untwist', () => {
    fc.assert(
      fc.property(
        finiteAxis,
        fc.double({ min: 0, max: 720, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (axis, deg, tau) => {
          const u = unitAxis(axis);
          const w = perpendicularTowards(u, [0, 1, 0]);
          const out = beltCurve(u, w, (deg * Math.PI) / 180, tau, basis, samples, 0.7, buf());
          expect(maxDiff(out.subarray(0, 3), [0, 0, 0])).toBeLessThan(1e-15);
          const e = BELT_SAMPLE_STRIDE * samples;
          expect(maxDiff(out.subarray(e, e + 3), basis.along)).toBeLessThan(1e-12);
        },
      ),
    );
  });

  it('frames each sample with F(s): across = F w0, normal = F (t0 × w0), both unit and ⊥', () => {
    const u = unitAxis([1, 2, 2]);
    const w = perpendicularTowards(u, [0, 1, 0]);
    const angle = (500 * Math.PI) / 180;
    const out = beltCurve(u, w, angle, 0.4, basis, samples, 1, buf());
    for (const i of [0, 7, 24, 48]) {
      const o = BELT_SAMPLE_STRIDE * i;
      const f = beltFrame(u, w, angle, 0.4, i / samples);
      // R_f applied to w0 = (1, 0, 0) is the first column of the rotation matrix of f.
      const [a, b, c, d] = f;
      const col0 = [a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)];
      expect(maxDiff(out.subarray(o + 3, o + 6), col0)).toBeLessThan(1e-12);
      const across = out.subarray(o + 3, o + 6);
      const normal = out.subarray(o + 6, o + 9);
      expect(Math.abs(Math.hypot(...across) - 1)).toBeLessThan(1e-12);
      expect(Math.abs(Math.hypot(...normal) - 1)).toBeLessThan(1e-12);
      expect(Math.abs(across[0] * normal[0] + across[1] * normal[1] + across[2] * normal[2])).toBeLessThan(
        1e-12,
      );
    }
  });

  it('is beltFrame sample by sample, turned by three.js (its loop writes both out inline)', () => {
    fc.assert(
      fc.property(
        finiteAxis,
        fc.double({ min: -720, max: 720, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 2, noNaN: true }),
        (axis, deg, tau, bend) => {
          const u = unitAxis(axis);
          const w = perpendicularTowards(u, [0, 1, 0]);
          const angle = (deg * Math.PI) / 180;
          const out = beltCurve(u, w, angle, tau, basis, samples, bend, buf());
          const t0 = new THREE.Vector3(...basis.along);
          const w0 = new THREE.Vector3(...basis.across);
          const n0 = t0.clone().cross(w0);
          const g: number[][] = [];
          let sum = new THREE.Vector3();
          let prev = new THREE.Vector3();
          for (let i = 0; i <= samples; i++) {
            const [a, b, c, d] = beltFrame(u, w, angle, tau, i / samples);
            const q = new THREE.Quaternion(b, c, d, a);
            const t = t0.clone().applyQuaternion(q);
            if (i > 0)
              sum = sum.add(
                prev
                  .clone()
                  .add(t)
                  .multiplyScalar(0.5 / samples),
              );
            prev = t;
            g.push(sum.toArray());
            const o = BELT_SAMPLE_STRIDE * i;
            expect(maxDiff(out.subarray(o + 3, o + 6), w0.clone().applyQuaternion(q).toArray())).toBeLessThan(
              1e-12,
            );
            expect(maxDiff(out.subarray(o + 6, o + 9), n0.clone().applyQuaternion(q).toArray())).toBeLessThan(
              1e-12,
            );
          }
          const end = g[samples];
          for (let i = 0; i <= samples; i++) {
            const s = i / samples;
            const want = [0, 1, 2].map((k) => s * basis.along[k] + bend * (g[i][k] - s * end[k]));
            const o = BELT_SAMPLE_STRIDE * i;
            expect(maxDiff(out.subarray(o, o + 3), want)).toBeLessThan(1e-12);
          }
        },
      ),
      { numRuns: 60 },
    );
  });

  it('is straight when the twist is about the belt itself', () => {
    const u = unitAxis([0, 0, 1]);
    const w = perpendicularTowards(u, [1, 0, 0]);
    const out = beltCurve(u, w, 4 * Math.PI, 0, basis, samples, 1, buf());
    for (let i = 0; i <= samples; i++) {
      const o = BELT_SAMPLE_STRIDE * i;
      expect(maxDiff(out.subarray(o, o + 3), [0, 0, -i / samples])).toBeLessThan(1e-12);
    }
    // The across direction has turned twice round at the body end, once at the middle.
    const mid = BELT_SAMPLE_STRIDE * (samples / 2);
    expect(maxDiff(out.subarray(mid + 3, mid + 6), [1, 0, 0])).toBeLessThan(1e-12);
    const quarter = BELT_SAMPLE_STRIDE * (samples / 8);
    expect(maxDiff(out.subarray(quarter + 3, quarter + 6), [0, 1, 0])).toBeLessThan(1e-12);
  });

  it('rejects bad sample counts and short buffers', () => {
    expect(() => beltCurve([0, 0, 1], [1, 0, 0], 1, 0, basis, 0, 1, buf())).toThrow(RangeError);
    expect(() => beltCurve([0, 0, 1], [1, 0, 0], 1, 0, basis, samples, 1, new Float64Array(10))).toThrow(
      RangeError,
    );
  });
});
