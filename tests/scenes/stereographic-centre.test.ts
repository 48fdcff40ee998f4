/**
 * Step 4's claim, held as properties (src/scenes/stereographic/model-centre.ts against src/math):
 * a rotation of the plane about any centre c is the projection, from the sphere placed over c, of a
 * turn of that sphere about its vertical axis; the one projection from N gives a rotation of the
 * plane only about 0; moving its pole onto the axis changes the plane's axis, never its centre;
 * the one projection's map fixes c and −1/c̄ and turns by the same α at c. And the ℂ² matrices of
 * the algebra and stereographic scenes: the same product, the sign of w set by the projection.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  fromAxisAngle,
  inverseStereographicS2,
  mobiusApply,
  mobiusOfQuat,
  mobiusOfQuatFromPole,
  rotate,
  stereographicS2,
  toAxisAngle,
  type Complex,
  type Quat,
  type Vec3,
} from '../../src/math';
import {
  centreOf,
  liftToSphereOver,
  projectFromSphereOver,
  rotationAbout,
  turnAt,
  verticalTurn,
} from '../../src/scenes/stereographic/model-centre';
import { unitQuat } from '../arbitraries';

const coord = fc.double({ min: -4, max: 4, noNaN: true });
const point: fc.Arbitrary<Complex> = fc.tuple(coord, coord);
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** Rotations with an axis (not within 10⁻³ of the identity). */
const turning = unitQuat.filter((q) => Math.hypot(q[1], q[2], q[3]) > 1e-3);

function near(a: Complex | null, b: Complex | null, tol: number): void {
  expect(a).not.toBeNull();
  expect(b).not.toBeNull();
  const scale = Math.max(1, Math.hypot(b![0], b![1]));
  expect(Math.hypot(a![0] - b![0], a![1] - b![1]) / scale).toBeLessThan(tol);
}

/** c + e^{iα}(ζ − c), written out. */
function turnedAbout(c: Complex, alpha: number, zeta: Complex): Complex {
  const dx = zeta[0] - c[0];
  const dy = zeta[1] - c[1];
  return [
    c[0] + Math.cos(alpha) * dx - Math.sin(alpha) * dy,
    c[1] + Math.sin(alpha) * dx + Math.cos(alpha) * dy,
  ];
}

describe('with any centre: the sphere over c', () => {
  it('p_c turns the sphere over c by α about its vertical into the rotation of the plane about c by α', () => {
    fc.assert(
      fc.property(point, angle, point, (c, alpha, zeta) => {
        const x = liftToSphereOver(c, zeta);
        // x lies on the unit sphere about ĉ = (Re c, Im c, 0)
        expect(Math.hypot(x[0] - c[0], x[1] - c[1], x[2])).toBeCloseTo(1, 12);
        // the turn about the vertical through ĉ, with src/math's rotation
        const local: Vec3 = [x[0] - c[0], x[1] - c[1], x[2]];
        const y = rotate(fromAxisAngle([0, 0, 1], alpha), local);
        const turned: Vec3 = [y[0] + c[0], y[1] + c[1], y[2]];
        const image = projectFromSphereOver(c, turned);
        near(image, turnedAbout(c, alpha, zeta), 1e-9);
        near(mobiusApply(rotationAbout(c, alpha), zeta), turnedAbout(c, alpha, zeta), 1e-9);
        // the same turn as the quaternion the view draws it with
        const v = rotate(verticalTurn(alpha), local);
        for (let k = 0; k < 3; k++) expect(v[k]).toBeCloseTo(y[k], 12);
      }),
    );
  });

  it('p_c is the projection from the top of the sphere over c, and lift is its inverse', () => {
    fc.assert(
      fc.property(point, point, (c, zeta) => {
        const x = liftToSphereOver(c, zeta);
        near(projectFromSphereOver(c, x), zeta, 1e-9);
        // the top ĉ + N, x and the plane point ζ are on one line
        const top = [c[0], c[1], 1];
        const d1 = [x[0] - top[0], x[1] - top[1], x[2] - top[2]];
        const d2 = [zeta[0] - top[0], zeta[1] - top[1], -1];
        const cross = [
          d1[1] * d2[2] - d1[2] * d2[1],
          d1[2] * d2[0] - d1[0] * d2[2],
          d1[0] * d2[1] - d1[1] * d2[0],
        ];
        expect(Math.hypot(...cross) / Math.max(1, Math.hypot(...d2))).toBeLessThan(1e-9);
      }),
    );
    expect(projectFromSphereOver([0.5, 0], [0.5, 0, 1])).toBeNull();
    expect(liftToSphereOver([0.5, -1], null)).toEqual([0.5, -1, 1]);
  });
});

describe('with one projection, from N', () => {
  it('M_q fixes c = p(lower end of the axis) and −1/c̄, with |c| ≤ 1, and turns by α at c with |M_q′(c)| = 1', () => {
    fc.assert(
      fc.property(turning, (q) => {
        const m = mobiusOfQuat(q);
        const c = centreOf(q)!;
        expect(Math.hypot(c[0], c[1])).toBeLessThanOrEqual(1 + 1e-12);
        near(mobiusApply(m, c), c, 1e-9);
        const r2 = c[0] * c[0] + c[1] * c[1];
        if (r2 > 1e-6) {
          const anti: Complex = [-c[0] / r2, -c[1] / r2];
          near(mobiusApply(m, anti), anti, 1e-8);
        }
        // c is the image of an end of the axis
        const u = toAxisAngle(q).axis;
        const ends = [stereographicS2(u), stereographicS2([-u[0], -u[1], -u[2]])];
        expect(ends.some((e) => e !== null && Math.hypot(e[0] - c[0], e[1] - c[1]) < 1e-9)).toBe(true);
        // M_q′(c) = e^{iα}: a small step h from c is turned by α, its length kept
        const alpha = turnAt(m, c);
        const h = 1e-6;
        const moved = mobiusApply(m, [c[0] + h, c[1]])!;
        expect(Math.hypot(moved[0] - c[0], moved[1] - c[1]) / h).toBeCloseTo(1, 4);
        const got = Math.atan2(moved[1] - c[1], moved[0] - c[0]);
        expect(Math.abs(Math.atan2(Math.sin(got - alpha), Math.cos(got - alpha)))).toBeLessThan(1e-4);
      }),
    );
  });

  it('is a rotation of the plane (it fixes ∞) only when c = 0: a rotation about 0', () => {
    fc.assert(
      fc.property(turning, (q) => {
        const m = mobiusOfQuat(q);
        const c = centreOf(q)!;
        const atInfinity = mobiusApply(m, null);
        const c0 = Math.hypot(c[0], c[1]);
        // c ≠ 0: ∞ is moved to a point of the plane, so M_q is no rotation of the plane
        if (c0 > 1e-6) expect(atInfinity).not.toBeNull();
        // ∞ kept (to rounding): then c = 0 and the map is about 0
        if (atInfinity === null || Math.hypot(...atInfinity) > 1e8) {
          expect(c0).toBeLessThan(1e-6);
          expect(Math.hypot(...mobiusApply(m, [0, 0])!)).toBeLessThan(1e-6);
        }
      }),
    );
    // the polar axis: w = 0, c = 0, ζ ↦ e^{iθ}ζ
    fc.assert(
      fc.property(angle, point, (theta, zeta) => {
        const q = fromAxisAngle([0, 0, 1], theta);
        const c = centreOf(q) ?? [0, 0];
        expect(Math.hypot(c[0], c[1])).toBe(0);
        near(mobiusApply(mobiusOfQuat(q), zeta), turnedAbout([0, 0], theta, zeta), 1e-9);
      }),
    );
  });

  it('moving the pole onto the axis gives ζ ↦ e^{iθ}ζ, a rotation about the origin of the plane ⊥ P, never about c ≠ 0', () => {
    fc.assert(
      fc.property(turning, point, (q, zeta) => {
        const { axis, angleRad } = toAxisAngle(q);
        const m = mobiusOfQuatFromPole(q, axis);
        near(mobiusApply(m, [0, 0]), [0, 0], 1e-9);
        near(mobiusApply(m, zeta), turnedAbout([0, 0], angleRad, zeta), 1e-8);
      }),
    );
  });

  it('centreOf: no axis for q = ±1, a RangeError for a non-finite q', () => {
    expect(centreOf([1, 0, 0, 0])).toBeNull();
    expect(centreOf([-1, 0, 0, 0])).toBeNull();
    expect(() => centreOf([Number.NaN, 0, 0, 1])).toThrow(RangeError);
    expect(() => turnAt([1, 0, 0, 0, 1, 0, 0, 0], [0, 0])).toThrow(RangeError);
    const out: [number, number] = [9, 9];
    expect(centreOf([Math.SQRT1_2, 0.8 * Math.SQRT1_2, 0, -0.6 * Math.SQRT1_2], out)).toBe(out);
    expect(out[0]).toBeCloseTo(0.5, 12);
    expect(out[1]).toBeCloseTo(0, 12);
  });
});

describe('ℍ as ℂ²: the algebra scene’s matrix and this scene’s', () => {
  /** z, w of q with the complex unit k (k read as i): z = a₀ + a₃k, w = a₂ − a₁k. */
  const parts = (q: Quat): [Complex, Complex] => [
    [q[0], q[3]],
    [q[2], -q[1]],
  ];
  const div = (a: Complex, b: Complex): Complex => {
    const d = b[0] * b[0] + b[1] * b[1];
    return [(a[0] * b[0] + a[1] * b[1]) / d, (a[1] * b[0] - a[0] * b[1]) / d];
  };
  const mul = (a: Complex, b: Complex): Complex => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];

  it('[[z, −w], [w̄, z̄]] is M_q through p; [[z, w], [−w̄, z̄]] is the same rotation through −p', () => {
    fc.assert(
      fc.property(unitQuat, point, (q, zeta) => {
        const [z, w] = parts(q);
        const x = inverseStereographicS2(zeta);
        const y = rotate(q, x);
        const want = stereographicS2(y);
        if (want === null || Math.hypot(...want) > 1e4) return;
        // (zζ − w)/(w̄ζ + z̄)
        const zz = mul(z, zeta);
        const num1: Complex = [zz[0] - w[0], zz[1] - w[1]];
        const wz = mul([w[0], -w[1]], zeta);
        const den1: Complex = [wz[0] + z[0], wz[1] - z[1]];
        if (Math.hypot(...den1) < 1e-6) return;
        near(div(num1, den1), want, 1e-7);
        // (zζ′ + w)/(−w̄ζ′ + z̄) at ζ′ = −p(x) is −p(R_q x)
        const zeta2: Complex = [-zeta[0], -zeta[1]];
        const zz2 = mul(z, zeta2);
        const num2: Complex = [zz2[0] + w[0], zz2[1] + w[1]];
        const wz2 = mul([w[0], -w[1]], zeta2);
        const den2: Complex = [-wz2[0] + z[0], -wz2[1] - z[1]];
        near(div(num2, den2), [-want[0], -want[1]], 1e-7);
      }),
    );
  });
});
