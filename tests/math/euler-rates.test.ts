/**
 * Tests of src/math/euler-rates.ts against an independent oracle: three.js's Matrix4 and Quaternion
 * (elementary rotations and products), with angular velocities obtained by finite differences.
 */
import * as THREE from 'three';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  eulerRateDeterminant,
  eulerRateMatrix,
  eulerRateRank,
  eulerRatesAlongMiddle,
  eulerRatesFor,
  isGimbalLock,
  lockCombination,
  lockDistance,
  lostAxis,
  nearestLockAngle,
  parseEulerOrder,
  quaternionRate,
  type AxisIndex,
} from '../../src/math/euler-rates';
import { equivalentEulerAngles, nearestEulerAngles, wrapAngle } from '../../src/math/euler-equivalent';
import { GIMBAL_LOCK_RAD } from '../../src/math/tolerances';
import { maxDiff } from './helpers';

type V3 = [number, number, number];

/** The 24 order names: 12 sequences, extrinsic (lowercase) and intrinsic (uppercase). */
const ORDERS: string[] = [];
for (const a of 'xyz')
  for (const b of 'xyz')
    for (const c of 'xyz') if (a !== b && b !== c) ORDERS.push(a + b + c, (a + b + c).toUpperCase());

const AXES = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];

/** The oracle: the orientation matrix of an order and angles, built from three.js rotations. */
function oracleMatrix(angles: readonly number[], order: string): THREE.Matrix4 {
  const lower = order.toLowerCase();
  const axis = (ch: string): THREE.Vector3 => AXES['xyz'.indexOf(ch)];
  const r = (k: number): THREE.Matrix4 => new THREE.Matrix4().makeRotationAxis(axis(lower[k]), angles[k]);
  // Extrinsic abc: R_c R_b R_a. Intrinsic ABC: R_A R_B R_C.
  return order === lower ? r(2).multiply(r(1)).multiply(r(0)) : r(0).multiply(r(1)).multiply(r(2));
}

/** ω from dM/dα_j by central differences: [ω]× = (dM/dα) Mᵀ. */
function oracleColumn(angles: readonly number[], order: string, j: number): V3 {
  const h = 1e-6;
  const plus = [...angles];
  const minus = [...angles];
  plus[j] += h;
  minus[j] -= h;
  const a = oracleMatrix(plus, order).elements;
  const b = oracleMatrix(minus, order).elements;
  const mt = oracleMatrix(angles, order).transpose().elements;
  const d = a.map((x, k) => (x - b[k]) / (2 * h));
  const dm = new THREE.Matrix4().fromArray(d);
  const w = dm.multiply(new THREE.Matrix4().fromArray(mt)).elements;
  // Column-major: element (r, c) at c*4 + r. [ω]× = [[0,-wz,wy],[wz,0,-wx],[-wy,wx,0]].
  return [w[1 * 4 + 2], w[2 * 4 + 0], w[0 * 4 + 1]];
}

function det3(m: ArrayLike<number>): number {
  return (
    m[0] * (m[4] * m[8] - m[5] * m[7]) -
    m[1] * (m[3] * m[8] - m[5] * m[6]) +
    m[2] * (m[3] * m[7] - m[4] * m[6])
  );
}

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const triple = fc.tuple(angle, angle, angle);
const orderArb = fc.constantFrom(...ORDERS);

describe('parseEulerOrder', () => {
  it('accepts the 24 names and nests the gimbals as M = R_outer R_middle R_inner', () => {
    expect(ORDERS).toHaveLength(24);
    for (const o of ORDERS) {
      const s = parseEulerOrder(o);
      expect(s.order).toBe(o);
      expect(s.intrinsic).toBe(o !== o.toLowerCase());
      expect(s.proper).toBe(o[0].toLowerCase() === o[2].toLowerCase());
      const letters = o.toLowerCase();
      const axisOf = (k: number): AxisIndex => 'xyz'.indexOf(letters[k]) as AxisIndex;
      // Extrinsic: the axis applied last is the outer ring; intrinsic: the first letter.
      expect(s.outer.axis).toBe(s.intrinsic ? axisOf(0) : axisOf(2));
      expect(s.inner.axis).toBe(s.intrinsic ? axisOf(2) : axisOf(0));
      expect(s.middle).toEqual({ angleIndex: 1, axis: axisOf(1) });
    }
    const def = parseEulerOrder('xyz');
    expect(def.outer).toEqual({ angleIndex: 2, axis: 2 }); // roll ψ about z turns the outer ring
    expect(def.inner).toEqual({ angleIndex: 0, axis: 0 }); // yaw θ about x turns the inner ring
  });

  it('refuses anything else with a RangeError that names the function', () => {
    for (const bad of ['', 'xy', 'xxy', 'xyy', 'xyZ', 'abc', 'xyzx', 'XXZ', ' xyz'])
      expect(() => parseEulerOrder(bad), bad).toThrow(/parseEulerOrder/);
    expect(() => parseEulerOrder('xxy')).toThrow(RangeError);
  });
});

describe('eulerRateMatrix', () => {
  it('matches the angular velocity of the oracle matrices, column by column, in every order', () => {
    fc.assert(
      fc.property(triple, orderArb, (t, order) => {
        const j = eulerRateMatrix(t, order);
        for (let c = 0; c < 3; c++) {
          const w = oracleColumn(t, order, c);
          expect(maxDiff([j[c], j[3 + c], j[6 + c]], w)).toBeLessThan(1e-7);
        }
      }),
      { numRuns: 120 },
    );
  });

  it('writes and returns out, and leaves its input alone', () => {
    const t: V3 = [0.3, -0.4, 1.2];
    const copy = [...t];
    const out = new Float64Array(9);
    expect(eulerRateMatrix(t, 'ZXZ', out)).toBe(out);
    expect(t).toEqual(copy);
    expect(maxDiff(out, eulerRateMatrix(t, 'ZXZ'))).toBe(0);
  });

  it('refuses non-finite angles', () => {
    expect(() => eulerRateMatrix([NaN, 0, 0], 'xyz')).toThrow(/eulerRateMatrix: the angles must be finite/);
    expect(() => eulerRateMatrix([0, Infinity, 0], 'xyz')).toThrow(RangeError);
  });
});

describe('eulerRateDeterminant', () => {
  it('equals det J in every order', () => {
    fc.assert(
      fc.property(triple, orderArb, (t, order) => {
        expect(eulerRateDeterminant(t, order)).toBeCloseTo(det3(eulerRateMatrix(t, order)), 12);
      }),
      { numRuns: 200 },
    );
  });

  it('is cos φ in the lecture order xyz, and depends on the middle angle only', () => {
    fc.assert(
      fc.property(triple, (t) => {
        expect(eulerRateDeterminant(t, 'xyz')).toBeCloseTo(Math.cos(t[1]), 14);
        expect(eulerRateDeterminant([0, t[1], 0], 'xyz')).toBeCloseTo(Math.cos(t[1]), 14);
      }),
    );
    // The intrinsic twin ZYX of the lecture's product has the reversed angle list: det −cos.
    expect(eulerRateDeterminant([0, 0.5, 0], 'ZYX')).toBeCloseTo(-Math.cos(0.5), 14);
  });

  it('vanishes at ±π/2 for Tait–Bryan and at 0, π for proper Euler orders, and nowhere else (W4)', () => {
    for (const order of ORDERS) {
      const proper = parseEulerOrder(order).proper;
      const locks = proper ? [0, Math.PI, -Math.PI] : [Math.PI / 2, -Math.PI / 2];
      for (const b of locks)
        expect(Math.abs(eulerRateDeterminant([0.7, b, -1.1], order))).toBeLessThan(1e-15);
      // The first and third angles at ±π/2 are regular (the lecture's "any of the angles" is W4).
      const regular = proper ? 1.0 : 0.3;
      expect(Math.abs(eulerRateDeterminant([Math.PI / 2, regular, Math.PI / 2], order))).toBeGreaterThan(0.2);
    }
  });
});

describe('lock detection', () => {
  it('nearestLockAngle and lockDistance', () => {
    expect(nearestLockAngle(1.4, 'xyz')).toBeCloseTo(Math.PI / 2, 15);
    expect(nearestLockAngle(-1.4, 'xyz')).toBeCloseTo(-Math.PI / 2, 15);
    expect(nearestLockAngle(2.0, 'zxz')).toBeCloseTo(Math.PI, 15);
    expect(nearestLockAngle(0.2, 'ZXZ')).toBe(0);
    expect(lockDistance(Math.PI / 3, 'xyz')).toBeCloseTo(Math.PI / 6, 15);
    expect(lockDistance((2 * Math.PI) / 3, 'xyz')).toBeCloseTo(Math.PI / 6, 15);
    expect(() => lockDistance(NaN, 'xyz')).toThrow(RangeError);
  });

  it('declares the lock within GIMBAL_LOCK_RAD, with rank 2; rank 3 elsewhere', () => {
    const lock = Math.PI / 2;
    expect(isGimbalLock([0.2, lock, 0.3], 'xyz')).toBe(true);
    expect(isGimbalLock([0.2, -lock, 0.3], 'xyz')).toBe(true);
    expect(isGimbalLock([0.2, lock - 0.5 * GIMBAL_LOCK_RAD, 0.3], 'xyz')).toBe(true);
    expect(isGimbalLock([0.2, lock - 3 * GIMBAL_LOCK_RAD, 0.3], 'xyz')).toBe(false);
    expect(isGimbalLock([0.2, Math.PI / 3, 0.3], 'xyz')).toBe(false);
    expect(isGimbalLock([Math.PI / 2, 0.1, Math.PI / 2], 'xyz')).toBe(false);
    expect(eulerRateRank([0, lock, 0], 'xyz')).toBe(2);
    expect(eulerRateRank([0, 1.0, 0], 'xyz')).toBe(3);
    expect(eulerRateRank([0, 0, 0], 'zxz')).toBe(2);
  });

  it('at the lock two columns of J are parallel (the lost degree of freedom)', () => {
    for (const order of ORDERS) {
      const seq = parseEulerOrder(order);
      const b = seq.proper ? 0 : Math.PI / 2;
      const j = eulerRateMatrix([0.4, b, -0.9], order);
      const col = (c: number) => new THREE.Vector3(j[c], j[3 + c], j[6 + c]);
      const cross = col(seq.outer.angleIndex).cross(col(seq.inner.angleIndex));
      expect(cross.length()).toBeLessThan(1e-15);
    }
  });
});

describe('lostAxis', () => {
  it('is a unit vector perpendicular to every column of J at the lock, and to the outer and middle ones always', () => {
    fc.assert(
      fc.property(triple, orderArb, fc.boolean(), (t, order, locked) => {
        const seq = parseEulerOrder(order);
        const a: V3 = [t[0], t[1], t[2]];
        if (locked) a[1] = seq.proper ? 0 : Math.PI / 2;
        const n = lostAxis(a, order);
        const j = eulerRateMatrix(a, order);
        expect(Math.hypot(...n)).toBeCloseTo(1, 14);
        const dots = [0, 1, 2].map((c) => n[0] * j[c] + n[1] * j[3 + c] + n[2] * j[6 + c]);
        expect(Math.abs(dots[seq.outer.angleIndex])).toBeLessThan(1e-14);
        expect(Math.abs(dots[1])).toBeLessThan(1e-14);
        if (locked) expect(Math.abs(dots[seq.inner.angleIndex])).toBeLessThan(1e-14);
      }),
      { numRuns: 150 },
    );
    // xyz at φ = 90° with ψ = 0: the lost axis is x.
    const n = lostAxis([0.3, Math.PI / 2, 0], 'xyz');
    expect(Math.abs(n[0])).toBeCloseTo(1, 14);
  });
});

describe('eulerRatesFor', () => {
  it('solves J α̇ = ω', () => {
    fc.assert(
      fc.property(triple, orderArb, fc.tuple(angle, angle, angle), (t, order, w) => {
        fc.pre(Math.abs(eulerRateDeterminant(t, order)) > 1e-3);
        const r = eulerRatesFor(w, t, order);
        const j = eulerRateMatrix(t, order);
        const back = [0, 1, 2].map(
          (row) => j[row * 3] * r[0] + j[row * 3 + 1] * r[1] + j[row * 3 + 2] * r[2],
        );
        const scale = 1 + Math.max(...r.map(Math.abs));
        expect(maxDiff(back, w) / scale).toBeLessThan(1e-12);
      }),
      { numRuns: 200 },
    );
  });

  it('grows like 1/cos φ near the lock in xyz, for a rotation about x', () => {
    const ratio = (phi: number): number => {
      const r = eulerRatesFor([1, 0, 0], [0, phi, 0], 'xyz');
      return Math.max(...r.map(Math.abs));
    };
    expect(ratio(0)).toBeCloseTo(1, 12);
    for (const d of [1e-1, 1e-2, 1e-3, 1e-4]) expect(ratio(Math.PI / 2 - d) * Math.sin(d)).toBeCloseTo(1, 6);
    // A rotation about z never needs more than a unit rate (ψ alone does it).
    expect(maxDiff(eulerRatesFor([0, 0, 1], [0, 1.5, 0], 'xyz'), [0, 0, 1])).toBeLessThan(1e-12);
    // At the lock, ω = e_x is the lost axis (θ = ψ = 0): the outer and inner rates are out of reach;
    // the middle rate stays finite (φ̇ = ω·R_z(ψ)e_y = 0, its value at every φ).
    const atLock = eulerRatesFor([1, 0, 0], [0, Math.PI / 2, 0], 'xyz');
    expect(Number.isNaN(atLock[0]) && Number.isNaN(atLock[2])).toBe(true);
    expect(atLock[1]).toBe(0);
  });
});

describe('eulerRatesAlongMiddle', () => {
  it('is eulerRatesFor at each middle angle, the lock and its neighbourhood included', () => {
    fc.assert(
      fc.property(
        triple,
        orderArb,
        fc.tuple(angle, angle, angle),
        fc.array(
          fc.oneof(angle, fc.constantFrom(0, Math.PI / 2, -Math.PI / 2, Math.PI, Math.PI / 2 + 1e-7)),
          {
            minLength: 1,
            maxLength: 12,
          },
        ),
        (t, order, w, mids) => {
          const out = eulerRatesAlongMiddle(
            w,
            t,
            order,
            mids,
            mids.length,
            new Float64Array(3 * mids.length),
          );
          mids.forEach((am, s) => {
            const want = eulerRatesFor(w, [t[0], am, t[2]], order);
            const got = [...out.subarray(3 * s, 3 * s + 3)];
            for (let k = 0; k < 3; k++) {
              if (Number.isNaN(want[k])) expect(got[k]).toBeNaN();
              // Near the lock the rates are 1/det J: compared relatively, as eulerRatesFor's own error is.
              else expect(Math.abs(got[k] - want[k])).toBeLessThan(1e-9 * (1 + Math.abs(want[k])) ** 2);
            }
          });
        },
      ),
      { numRuns: 300 },
    );
  });

  it('rejects bad angles and counts the arrays do not hold', () => {
    expect(() => eulerRatesAlongMiddle([1, 0, 0], [NaN, 0, 0], 'xyz', [0], 1, new Float64Array(3))).toThrow(
      RangeError,
    );
    expect(() =>
      eulerRatesAlongMiddle([1, 0, 0], [0, 0, 0], 'xyz', [Infinity], 1, new Float64Array(3)),
    ).toThrow(RangeError);
    expect(() => eulerRatesAlongMiddle([1, 0, 0], [0, 0, 0], 'xyz', [0, 1], 2, new Float64Array(3))).toThrow(
      RangeError,
    );
    expect(() => eulerRatesAlongMiddle([1, 0, 0], [0, 0, 0], 'xyz', [0], 2, new Float64Array(6))).toThrow(
      RangeError,
    );
  });
});

describe('eulerRatesFor at and near the lock: only the lost direction is out of reach', () => {
  /** The lock's middle angle for an order: ±π/2 (Tait–Bryan) or 0, π (proper Euler). */
  const lockOf = (order: string, which: number): number =>
    parseEulerOrder(order).proper
      ? [0, Math.PI, -Math.PI][which % 3]
      : [Math.PI / 2, -Math.PI / 2][which % 2];
  const J = (t: V3, order: string, r: ArrayLike<number>): V3 => {
    const j = eulerRateMatrix(t, order);
    return [0, 1, 2].map((row) => j[row * 3] * r[0] + j[row * 3 + 1] * r[1] + j[row * 3 + 2] * r[2]) as V3;
  };
  const outerAxis = (order: string): V3 => {
    const e: V3 = [0, 0, 0];
    e[parseEulerOrder(order).outer.axis] = 1;
    return e;
  };
  const middleColumn = (t: V3, order: string): V3 => {
    const j = eulerRateMatrix(t, order);
    return [j[1], j[4], j[7]];
  };

  it('in xyz a rotation rate about z needs ψ̇ = 1, θ̇ = φ̇ = 0 at every φ, the lock included', () => {
    fc.assert(
      fc.property(angle, angle, fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), (th, ps, phi) => {
        for (const p of [phi, Math.PI / 2, -Math.PI / 2]) {
          const r = eulerRatesFor([0, 0, 1], [th, p, ps], 'xyz');
          expect(Math.abs(r[0])).toBe(0);
          expect(Math.abs(r[1])).toBe(0);
          expect(r[2]).toBe(1);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('at the lock the rates for a rotation about the outer axis are finite, in every order; the lost direction’s are not', () => {
    fc.assert(
      fc.property(angle, angle, orderArb, fc.nat(5), (ao, ai, order, which) => {
        const seq = parseEulerOrder(order);
        const t: V3 = [0, 0, 0];
        t[seq.outer.angleIndex] = ao;
        t[seq.inner.angleIndex] = ai;
        t[1] = lockOf(order, which);
        expect(isGimbalLock(t, order)).toBe(true);
        // About the outer axis: the outer ring alone, at unit rate.
        const r = eulerRatesFor(outerAxis(order), t, order);
        expect(r.every(Number.isFinite)).toBe(true);
        expect(r[seq.outer.angleIndex]).toBe(1);
        expect(Math.abs(r[seq.inner.angleIndex])).toBe(0);
        expect(Math.abs(r[1])).toBeLessThan(1e-15);
        // About the middle ring's axis: the middle ring alone.
        const rm = eulerRatesFor(middleColumn(t, order), t, order);
        expect(
          maxDiff(
            rm,
            t.map((_, k) => (k === 1 ? 1 : 0)),
          ),
        ).toBeLessThan(1e-15);
        // About the lost axis: the outer and inner rates are out of reach, the middle one is finite (0).
        const rl = eulerRatesFor(lostAxis(t, order), t, order);
        expect(Number.isFinite(rl[seq.outer.angleIndex])).toBe(false);
        expect(Number.isFinite(rl[seq.inner.angleIndex])).toBe(false);
        expect(Math.abs(rl[1])).toBeLessThan(1e-15);
      }),
      { numRuns: 300 },
    );
  });

  it('at the lock every ω in the plane of the outer and middle axes is reached exactly (J α̇ = ω)', () => {
    fc.assert(
      fc.property(triple, orderArb, fc.nat(5), angle, angle, (t0, order, which, a, b) => {
        const t: V3 = [t0[0], lockOf(order, which), t0[2]];
        const e = outerAxis(order);
        const m = middleColumn(t, order);
        const w: V3 = [a * e[0] + b * m[0], a * e[1] + b * m[1], a * e[2] + b * m[2]];
        const r = eulerRatesFor(w, t, order);
        expect(r.every(Number.isFinite)).toBe(true);
        expect(maxDiff(J(t, order, r), w)).toBeLessThan(1e-12);
      }),
      { numRuns: 300 },
    );
  });

  it('near the lock: reachable ω keep bounded rates that tend to the lock’s, the lost component grows like 1/|det J|', () => {
    fc.assert(
      fc.property(
        triple,
        orderArb,
        fc.nat(5),
        fc.double({ min: 1e-6, max: 1e-2, noNaN: true }),
        angle,
        angle,
        (t0, order, which, d, a, b) => {
          const lock = lockOf(order, which);
          const t: V3 = [t0[0], lock + d, t0[2]];
          const atLock: V3 = [t0[0], lock, t0[2]];
          const e = outerAxis(order);
          // The middle column does not depend on the middle angle: the same plane at and near the lock.
          const m = middleColumn(t, order);
          const w: V3 = [a * e[0] + b * m[0], a * e[1] + b * m[1], a * e[2] + b * m[2]];
          const near = eulerRatesFor(w, t, order);
          expect(maxDiff(near, eulerRatesFor(w, atLock, order))).toBeLessThan(1e-12);
          expect(maxDiff(J(t, order, near), w)).toBeLessThan(1e-12);
          const lost = eulerRatesFor(lostAxis(t, order), t, order);
          const det = Math.abs(eulerRateDeterminant(t, order));
          expect(Math.abs(lost[parseEulerOrder(order).inner.angleIndex]) * det).toBeCloseTo(1, 9);
          expect(Math.abs(lost[1])).toBeLessThan(1e-12);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('returns out, accepts out aliasing ω, and throws a RangeError for non-finite angles', () => {
    const w: V3 = [0.2, -0.3, 0.9];
    const expected = eulerRatesFor(w, [0.1, 0.4, -0.2], 'zxz');
    const out = eulerRatesFor(w, [0.1, 0.4, -0.2], 'zxz', w);
    expect(out).toBe(w);
    expect(maxDiff(out, expected)).toBe(0);
    expect(() => eulerRatesFor([1, 0, 0], [0, NaN, 0], 'xyz')).toThrow(
      /eulerRatesFor: the angles must be finite/,
    );
  });
});

describe('lockCombination', () => {
  it('is ψ − θ at φ = +90° and ψ + θ at φ = −90° in xyz (W4)', () => {
    expect(lockCombination([0.3, Math.PI / 2, 0.8], 'xyz')).toEqual({ sign: -1, combinationRad: 0.8 - 0.3 });
    const m = lockCombination([0.3, -Math.PI / 2, 0.8], 'xyz');
    expect(m.sign).toBe(1);
    expect(m.combinationRad).toBeCloseTo(1.1, 15);
  });

  it('at the lock, moving the outer angle by t and the inner by −sign·t leaves M unchanged, in every order', () => {
    fc.assert(
      fc.property(triple, orderArb, angle, fc.boolean(), (t, order, dt, other) => {
        const seq = parseEulerOrder(order);
        const b = seq.proper ? (other ? Math.PI : 0) : other ? -Math.PI / 2 : Math.PI / 2;
        const a: V3 = [t[0], b, t[2]];
        const { sign, combinationRad } = lockCombination(a, order);
        const moved: V3 = [...a];
        moved[seq.outer.angleIndex] += dt;
        moved[seq.inner.angleIndex] -= sign * dt;
        expect(lockCombination(moved, order).combinationRad).toBeCloseTo(combinationRad, 12);
        expect(maxDiff(oracleMatrix(moved, order).elements, oracleMatrix(a, order).elements)).toBeLessThan(
          1e-12,
        );
        // ...and it is NOT unchanged if the inner angle goes the other way (the sign matters).
        const wrong: V3 = [...a];
        wrong[seq.outer.angleIndex] += 0.5;
        wrong[seq.inner.angleIndex] += sign * 0.5;
        expect(maxDiff(oracleMatrix(wrong, order).elements, oracleMatrix(a, order).elements)).toBeGreaterThan(
          0.1,
        );
      }),
      { numRuns: 150 },
    );
  });
});

describe('equivalent and nearest triples', () => {
  it('wrapAngle maps into (−π, π]', () => {
    expect(wrapAngle(Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
    expect(wrapAngle(3 * Math.PI)).toBeCloseTo(Math.PI, 12);
    expect(wrapAngle(-0.5)).toBe(-0.5);
    fc.assert(
      fc.property(fc.double({ min: -100, max: 100, noNaN: true }), (x) => {
        const y = wrapAngle(x);
        expect(y).toBeGreaterThan(-Math.PI);
        expect(y).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(Math.sin(y) - Math.sin(x)) + Math.abs(Math.cos(y) - Math.cos(x))).toBeLessThan(1e-12);
      }),
    );
  });

  it('equivalentEulerAngles gives the same orientation, and a different triple', () => {
    fc.assert(
      fc.property(triple, orderArb, (t, order) => {
        const e = equivalentEulerAngles(t, order);
        expect(maxDiff(oracleMatrix(e, order).elements, oracleMatrix(t, order).elements)).toBeLessThan(1e-12);
      }),
      { numRuns: 150 },
    );
    const e = equivalentEulerAngles([0.1, 0.2, 0.3], 'xyz');
    expect(e[1]).toBeCloseTo(Math.PI - 0.2, 15);
  });

  it('nearestEulerAngles keeps the orientation and lands near the reference', () => {
    fc.assert(
      fc.property(triple, orderArb, fc.tuple(angle, angle, angle), (t, order, noise) => {
        // A reference 2π-shifted from the other triple, slightly off: the result should be that triple.
        const e = equivalentEulerAngles(t, order);
        const ref: V3 = [e[0] + 2 * Math.PI + noise[0] * 0.01, e[1] - 2 * Math.PI, e[2] + noise[2] * 0.01];
        const n = nearestEulerAngles(t, ref, order);
        expect(maxDiff(oracleMatrix(n, order).elements, oracleMatrix(t, order).elements)).toBeLessThan(1e-12);
        expect(maxDiff(n, [e[0] + 2 * Math.PI, e[1] - 2 * Math.PI, e[2]])).toBeLessThan(0.05);
      }),
      { numRuns: 150 },
    );
  });
});

describe('quaternionRate', () => {
  it('is ½ (0, ω) q: the derivative of q_axis(t) q at t = 0, with length |ω|/2', () => {
    fc.assert(
      fc.property(fc.tuple(angle, angle, angle), triple, (w, t) => {
        const q3 = new THREE.Quaternion().setFromEuler(new THREE.Euler(t[0], t[1], t[2], 'XYZ'));
        const q = [q3.w, q3.x, q3.y, q3.z] as const;
        const rate = quaternionRate(w, q);
        const wn = Math.hypot(...w);
        expect(Math.hypot(...rate)).toBeCloseTo(wn / 2, 12);
        if (wn < 1e-6) return;
        const h = 1e-6;
        const step = new THREE.Quaternion().setFromAxisAngle(
          new THREE.Vector3(w[0] / wn, w[1] / wn, w[2] / wn),
          wn * h,
        );
        const q1 = step.multiply(q3);
        const fd = [(q1.w - q[0]) / h, (q1.x - q[1]) / h, (q1.y - q[2]) / h, (q1.z - q[3]) / h];
        expect(maxDiff(fd, rate)).toBeLessThan(1e-5);
      }),
      { numRuns: 100 },
    );
  });
});
