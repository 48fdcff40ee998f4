/** The shortest turn from one direction to another (src/math/turn.ts). */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';
import type { Vec3 } from '../../src/math';
import { expectClose, expectRangeError, fc, unitVecArb } from './helpers';

const unit = (v: Vec3): Vec3 => {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
};
const angle = (a: Vec3, b: Vec3): number =>
  Math.atan2(M.vec3Length(M.vec3Cross(a, b)), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);

describe('shortestTurn', () => {
  it('is a unit quaternion that carries a onto b, turning by the angle between them about a × b', () => {
    fc.assert(
      fc.property(unitVecArb, unitVecArb, fc.double({ min: 0.1, max: 10, noNaN: true }), (a, b, k) => {
        const r = M.shortestTurn([a[0] * k, a[1] * k, a[2] * k], b);
        expect(M.norm(r)).toBeCloseTo(1, 14);
        expectClose(M.rotate(r, a), b, 1e-12);
        expect(2 * Math.atan2(Math.hypot(r[1], r[2], r[3]), Math.abs(r[0]))).toBeCloseTo(angle(a, b), 9);
        const c = M.vec3Cross(a, b);
        // The axis is a × b (where it is defined): the vector part is parallel to it.
        if (M.vec3Length(c) > 1e-6)
          expect(M.vec3Length(M.vec3Cross(unit(c), [r[1], r[2], r[3]]))).toBeLessThan(1e-9);
      }),
    );
  });

  it('agrees with three.js’s setFromUnitVectors (the independent oracle), up to the sign of q', () => {
    fc.assert(
      fc.property(unitVecArb, unitVecArb, (a, b) => {
        fc.pre(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] > -0.999);
        const t = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(...a), new THREE.Vector3(...b));
        const r = M.shortestTurn(a, b);
        expect(M.sameRotation(r, [t.w, t.x, t.y, t.z], 1e-10)).toBe(true);
      }),
    );
  });

  it('stays exact near opposite directions (no cancellation in 1 + a·b)', () => {
    for (const e of [1e-3, 1e-6, 1e-9, 1e-12]) {
      const a: Vec3 = [0, 0, 1];
      const b = unit([e, 0, -1]);
      const r = M.shortestTurn(a, b);
      expectClose(M.rotate(r, a), b, 1e-15);
      expect(M.norm(r)).toBeCloseTo(1, 15);
    }
  });

  it('opposite directions: a half turn about the axis asked for, else about one ⊥ a', () => {
    expect(M.shortestTurn([0, 0, 1], [0, 0, -1], [1, 0, 0])).toEqual([0, 1, 0, 0]);
    for (const a of [[0, 0, 1], [1, 0, 0], [0, 1, 0], unit([1, 2, -3]), unit([-5, 0.1, 0.2])] as Vec3[]) {
      const r = M.shortestTurn(a, [-a[0], -a[1], -a[2]]);
      expect(r[0]).toBe(0);
      expect(M.norm(r)).toBeCloseTo(1, 15);
      expect(Math.abs(r[1] * a[0] + r[2] * a[1] + r[3] * a[2])).toBeLessThan(1e-15);
      expectClose(M.rotate(r, a), [-a[0], -a[1], -a[2]], 1e-15);
    }
  });

  it('the same direction gives the identity', () => {
    expect(M.shortestTurn([0, 2, 0], [0, 5, 0])).toEqual([1, 0, 0, 0]);
  });

  it('refuses a zero or non-finite direction with a RangeError that says so', () => {
    expectRangeError(() => M.shortestTurn([0, 0, 0], [1, 0, 0]), 'shortestTurn', /zero/);
    expectRangeError(() => M.shortestTurn([1, 0, 0], [0, 0, 0]), 'shortestTurn', /zero/);
    expectRangeError(() => M.shortestTurn([NaN, 0, 0], [1, 0, 0]), 'shortestTurn', /./);
    expectRangeError(() => M.shortestTurn([1, 0, 0], [Infinity, 0, 0]), 'shortestTurn', /./);
  });
});
