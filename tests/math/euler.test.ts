/**
 * Euler and Tait–Bryan angles (Lecture 2.1 h; docs/lecture-notes.md W4, W6, §3.7, §4.6): all 24 order names
 * against products of the lecture's printed yaw/pitch/roll matrices, round trips, the lock and
 * accuracy near it, three.js Euler as an oracle for the orders it supports.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { EulerAngles, EulerOrder, Quat } from '../../src/math';
import {
  angleArb,
  anyQuatArb,
  expectClose,
  expectRangeError,
  fc,
  identity,
  matMul,
  unitQuatArb,
} from './helpers';

/** The lecture's printed matrices: yaw about x, pitch about y, roll about z. */
const yaw = (t: number) => [1, 0, 0, 0, Math.cos(t), -Math.sin(t), 0, Math.sin(t), Math.cos(t)];
const pitch = (p: number) => [Math.cos(p), 0, Math.sin(p), 0, 1, 0, -Math.sin(p), 0, Math.cos(p)];
const roll = (s: number) => [Math.cos(s), -Math.sin(s), 0, Math.sin(s), Math.cos(s), 0, 0, 0, 1];
const elem = (axis: string, a: number) => (axis === 'x' ? yaw(a) : axis === 'y' ? pitch(a) : roll(a));

/** Composition of elementary rotations, independent of src/math. */
function composed(angles: EulerAngles, order: string): number[] {
  const l = order.toLowerCase();
  const [A, B, C] = [elem(l[0], angles[0]), elem(l[1], angles[1]), elem(l[2], angles[2])];
  return order === l ? matMul(C, matMul(B, A, 3), 3) : matMul(A, matMul(B, C, 3), 3);
}

const isProper = (o: string) => o[0].toLowerCase() === o[2].toLowerCase();
const orderArb = fc.constantFrom(...M.EULER_ORDERS);
const wrapDiff = (a: number, b: number) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

describe('EULER_ORDERS', () => {
  it('holds the 12 sequences extrinsic (lowercase) and intrinsic (uppercase), 24 distinct names', () => {
    expect(M.EULER_ORDERS).toHaveLength(24);
    expect(new Set(M.EULER_ORDERS).size).toBe(24);
    const lower = M.EULER_ORDERS.filter((o) => o === o.toLowerCase());
    expect(lower.sort()).toEqual([
      'xyx',
      'xyz',
      'xzx',
      'xzy',
      'yxy',
      'yxz',
      'yzx',
      'yzy',
      'zxy',
      'zxz',
      'zyx',
      'zyz',
    ]);
    for (const o of lower) expect(M.EULER_ORDERS).toContain(o.toUpperCase());
    expect(Object.isFrozen(M.EULER_ORDERS)).toBe(true);
  });
});

describe('eulerMatrix3 and fromEuler', () => {
  it('the default xyz [θ, φ, ψ] is the lecture M = roll(ψ)·pitch(φ)·yaw(θ) = Rz(ψ)Ry(φ)Rx(θ)', () => {
    fc.assert(
      fc.property(angleArb, angleArb, angleArb, (t, p, s) => {
        const m = matMul(roll(s), matMul(pitch(p), yaw(t), 3), 3);
        expectClose(M.eulerMatrix3([t, p, s]), m, 1e-15);
        expectClose(M.rotationMatrix3(M.fromEuler([t, p, s])), m, 1e-15);
        // the quaternion is q_z(ψ) q_y(φ) q_x(θ)
        const q = M.mul(
          M.fromAxisAngle([0, 0, 1], s),
          M.mul(M.fromAxisAngle([0, 1, 0], p), M.fromAxisAngle([1, 0, 0], t)),
        );
        expectClose(M.fromEuler([t, p, s]), q, 1e-15);
      }),
    );
    // the printed matrices are rotations about i, j, k (each is R_q of (cos/2, sin/2·axis))
    expectClose(yaw(0.4), M.rotationMatrix3(M.fromAxisAngle([1, 0, 0], 0.4)), 1e-16);
    expectClose(pitch(0.4), M.rotationMatrix3(M.fromAxisAngle([0, 1, 0], 0.4)), 1e-16);
    expectClose(roll(0.4), M.rotationMatrix3(M.fromAxisAngle([0, 0, 1], 0.4)), 1e-16);
  });

  it('all 24 orders equal the composition of elementary rotations; R_{fromEuler} = eulerMatrix3', () => {
    fc.assert(
      fc.property(orderArb, angleArb, angleArb, angleArb, (o, a, b, c) => {
        const m = composed([a, b, c], o);
        expectClose(M.eulerMatrix3([a, b, c], o), m, 1e-15);
        expectClose(M.rotationMatrix3(M.fromEuler([a, b, c], o)), m, 1e-15);
      }),
    );
  });

  it('intrinsic ABC [α, β, γ] = extrinsic cba [γ, β, α]', () => {
    fc.assert(
      fc.property(orderArb, angleArb, angleArb, angleArb, (o, a, b, c) => {
        fc.pre(o === o.toUpperCase());
        const ext = o.toLowerCase().split('').reverse().join('') as EulerOrder;
        expectClose(M.fromEuler([a, b, c], o), M.fromEuler([c, b, a], ext), 1e-15);
      }),
    );
  });
});

describe('toEuler', () => {
  it('round-trips every order for random q (any scale), within the documented ranges', () => {
    fc.assert(
      fc.property(orderArb, anyQuatArb, (o, q) => {
        const { angles, gimbalLock } = M.toEuler(q, o);
        expect(M.sameRotation(M.fromEuler(angles, o), q, 1e-12)).toBe(true);
        for (const a of angles) {
          expect(a).toBeGreaterThanOrEqual(-Math.PI);
          expect(a).toBeLessThanOrEqual(Math.PI);
        }
        if (isProper(o)) {
          expect(angles[1]).toBeGreaterThanOrEqual(0);
        } else {
          expect(Math.abs(angles[1])).toBeLessThanOrEqual(Math.PI / 2);
        }
        if (!gimbalLock) expectClose(M.eulerMatrix3(angles, o), M.rotationMatrix3(q), 1e-12);
      }),
    );
  });

  it('recovers the angles themselves away from the lock (mod 2π)', () => {
    fc.assert(
      fc.property(
        orderArb,
        angleArb,
        fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true }),
        angleArb,
        (o, a, b, c) => {
          const mid = isProper(o) ? b : b - Math.PI / 2;
          const { angles, gimbalLock } = M.toEuler(M.fromEuler([a, mid, c], o), o);
          expect(gimbalLock).toBe(false);
          expect(wrapDiff(angles[0], a)).toBeLessThan(1e-12);
          expect(wrapDiff(angles[1], mid)).toBeLessThan(1e-12);
          expect(wrapDiff(angles[2], c)).toBeLessThan(1e-12);
        },
      ),
    );
  });

  it('W4: only the middle angle locks; xyz with θ = ±π/2 or ψ = ±π/2 is regular', () => {
    for (const [t, p, s] of [
      [Math.PI / 2, 0.3, 0.2],
      [0.1, 0.3, -Math.PI / 2],
      [-Math.PI / 2, -0.4, Math.PI / 2],
    ]) {
      const r = M.toEuler(M.fromEuler([t, p, s]));
      expect(r.gimbalLock).toBe(false);
      expectClose(r.angles, [t, p, s], 1e-14);
    }
  });

  it('at the lock (middle within 1e-7 rad of singular): gimbalLock, first angle 0, the surviving combination kept', () => {
    fc.assert(
      fc.property(
        orderArb,
        angleArb,
        angleArb,
        fc.constantFrom(0, 5e-8, -9e-8),
        fc.boolean(),
        (o, a, c, e, hi) => {
          const mid = isProper(o)
            ? hi
              ? Math.PI - Math.abs(e)
              : Math.abs(e)
            : (hi ? 1 : -1) * (Math.PI / 2 - Math.abs(e));
          const q = M.fromEuler([a, mid, c], o);
          const r = M.toEuler(q, o);
          expect(r.gimbalLock).toBe(true);
          expect(r.angles[0]).toBe(0);
          // the rotation is kept up to O(e)
          expect(M.angleBetween(M.fromEuler(r.angles, o), q)).toBeLessThan(1e-6);
        },
      ),
    );
    // xyz at φ = +π/2: M = Rz(ψ − θ)Ry(π/2); θ = 0 and ψ = atan2(−M01, M11) (docs/lecture-notes.md §3.7)
    const q = M.fromEuler([0.3, Math.PI / 2, 1.1]);
    const m = M.rotationMatrix3(q);
    const r = M.toEuler(q);
    expect(r.gimbalLock).toBe(true);
    expectClose(r.angles, [0, Math.PI / 2, 0.8], 1e-12);
    expect(r.angles[2]).toBeCloseTo(Math.atan2(-m[1], m[4]), 12);
    // at φ = −π/2 only ψ + θ survives
    const r2 = M.toEuler(M.fromEuler([0.3, -Math.PI / 2, 1.1]));
    expectClose(r2.angles, [0, -Math.PI / 2, 1.4], 1e-12);
    // just outside the threshold it is not a lock
    expect(M.toEuler(M.fromEuler([0.3, Math.PI / 2 - 2e-7, 1.1])).gimbalLock).toBe(false);
  });

  it('4.6: the middle angle stays accurate near the lock, where asin(−M20) loses half the digits', () => {
    for (const d of [1e-3, 1e-5, 1e-6, 1e-8, 1e-10]) {
      const phi = Math.PI / 2 - d;
      const q = M.fromEuler([0.2, phi, -0.7]);
      const r = M.toEuler(q);
      expect(Math.abs(Math.PI / 2 - r.angles[1] - d) / d).toBeLessThan(1e-6);
      if (d > 1e-7) {
        expect(r.gimbalLock).toBe(false);
        // ψ − θ is what survives: it is accurate even when θ and ψ alone are not
        expect(wrapDiff(r.angles[2] - r.angles[0], -0.9)).toBeLessThan(1e-9);
      }
    }
    // the naive asin form at δ = 1e-8: relative error ~1 (it cannot see δ at all)
    const d = 1e-8;
    const m = M.rotationMatrix3(M.fromEuler([0.2, Math.PI / 2 - d, -0.7]));
    const naive = Math.PI / 2 - Math.asin(Math.max(-1, Math.min(1, -m[6])));
    expect(Math.abs(naive - d) / d).toBeGreaterThan(0.01);
  });

  it('q and −q give the same angles', () => {
    fc.assert(
      fc.property(orderArb, unitQuatArb, (o, q) => {
        const a = M.toEuler(q, o).angles;
        const b = M.toEuler([-q[0], -q[1], -q[2], -q[3]], o).angles;
        for (let i = 0; i < 3; i++) expect(wrapDiff(a[i], b[i])).toBeLessThan(1e-12);
      }),
    );
  });
});

describe('three.js Euler as an oracle (three orders are intrinsic: our uppercase names)', () => {
  const orders = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'] as const;
  it('fromEuler = setFromEuler, eulerMatrix3 = makeRotationFromEuler, toEuler ≈ setFromQuaternion', () => {
    fc.assert(
      fc.property(fc.constantFrom(...orders), angleArb, angleArb, angleArb, (o, a, b, c) => {
        const e = new THREE.Euler(a, b, c, o);
        // three's Euler(x, y, z) holds the angle about each axis; ours lists them in the order's sequence
        const byAxis = { X: a, Y: b, Z: c };
        const ours: EulerAngles = [byAxis[o[0] as 'X'], byAxis[o[1] as 'X'], byAxis[o[2] as 'X']];
        const tq = new THREE.Quaternion().setFromEuler(e);
        const tQ: Quat = [tq.w, tq.x, tq.y, tq.z];
        expectClose(M.fromEuler(ours, o), tQ, 1e-15);
        const el = new THREE.Matrix4().makeRotationFromEuler(e).elements;
        expectClose(
          M.eulerMatrix3(ours, o),
          [el[0], el[4], el[8], el[1], el[5], el[9], el[2], el[6], el[10]],
          1e-15,
        );
        const back = new THREE.Euler().setFromQuaternion(tq, o);
        const r = M.toEuler(tQ, o);
        if (!r.gimbalLock && Math.abs(Math.cos(ours[1])) > 1e-3) {
          const tb = { X: back.x, Y: back.y, Z: back.z };
          for (let i = 0; i < 3; i++) expect(wrapDiff(r.angles[i], tb[o[i] as 'X'])).toBeLessThan(1e-9);
        }
      }),
    );
  });
});

describe('bad input', () => {
  it('unknown order, non-finite angles, zero or non-finite quaternion: RangeError', () => {
    expectRangeError(() => M.fromEuler([0, 0, 0], 'xyw' as EulerOrder), 'fromEuler', /unknown Euler order/);
    expectRangeError(
      () => M.eulerMatrix3([0, 0, 0], 'XYz' as EulerOrder),
      'eulerMatrix3',
      /unknown Euler order/,
    );
    expectRangeError(() => M.toEuler([1, 0, 0, 0], 'abc' as EulerOrder), 'toEuler', /unknown Euler order/);
    expectRangeError(() => M.fromEuler([NaN, 0, 0]), 'fromEuler', /finite/);
    expectRangeError(() => M.eulerMatrix3([0, Infinity, 0]), 'eulerMatrix3', /finite/);
    expectRangeError(() => M.toEuler([0, 0, 0, 0]), 'toEuler', /zero quaternion/);
    expectRangeError(() => M.toEuler([NaN, 0, 0, 0]), 'toEuler', /non-finite/);
    expect(M.eulerMatrix3([0, 0, 0], 'ZYZ')).toEqual(identity(3));
  });
});
