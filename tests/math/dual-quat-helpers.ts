/**
 * Arbitraries and comparisons shared by the dual-quaternion tests: rigid motions built from a
 * rotation and a translation (the generic case and the degenerate ones), their 4x4 matrices built
 * with src/math's isometry functions only (an independent path from the dual quaternion), the
 * gl-matrix conversion (scalar last in both halves) and a screw comparison.
 */
import { expect } from 'vitest';
import * as M from '../../src/math';
import type { DualQuat, DualQuatScrew, Quat, ScrewParams, Vec3 } from '../../src/math';
import { expectClose, fc, unitQuatArb, unitVecArb, vecArb } from './helpers';

export const ZERO8: DualQuat = [0, 0, 0, 0, 0, 0, 0, 0];

/** −σ. */
export const negDual = (s: DualQuat): DualQuat => s.map((x) => -x) as unknown as DualQuat;

/** A rotation q (unit) and a translation t, and the motion's matrix [[1, 0], [t, R_q]]. */
export interface Pose {
  q: Quat;
  t: Vec3;
}
export const poseMatrix = (p: Pose): number[] => M.isometryMatrix(M.rotationMatrix3(p.q), p.t);

/** Generic poses, and the ones that trip implementations up: no rotation, no translation, a half turn. */
export const poseArb: fc.Arbitrary<Pose> = fc.oneof(
  { weight: 6, arbitrary: fc.record({ q: unitQuatArb, t: vecArb }) },
  { weight: 1, arbitrary: fc.record({ q: fc.constant<Quat>([1, 0, 0, 0]), t: vecArb }) },
  { weight: 1, arbitrary: fc.record({ q: unitQuatArb, t: fc.constant<Vec3>([0, 0, 0]) }) },
  {
    weight: 1,
    arbitrary: fc.record({ q: unitVecArb.map((u): Quat => [0, u[0], u[1], u[2]]), t: vecArb }),
  },
);

export const dualOf = (p: Pose) => M.dualQuatFromRotationTranslation(p.q, p.t);
/** A unit dual quaternion, either sign. */
export const dualArb: fc.Arbitrary<DualQuat> = fc
  .tuple(poseArb, fc.boolean())
  .map(([p, neg]) => (neg ? negDual(dualOf(p)) : dualOf(p)));

/** A screw with θ in [0.05, π − 0.05] (its axis well defined), any point (not ⊥ u), any slide. */
export const screwArb: fc.Arbitrary<ScrewParams> = fc.record({
  angleRad: fc.double({ min: 0.05, max: Math.PI - 0.05, noNaN: true }),
  axisDirection: unitVecArb,
  axisPoint: vecArb,
  slide: fc.double({ min: -5, max: 5, noNaN: true }),
});

/** gl-matrix's quat2 layout [x, y, z, w, dx, dy, dz, dw], as a plain (float64) array. */
export const toGl = (s: DualQuat): number[] => [s[1], s[2], s[3], s[0], s[5], s[6], s[7], s[4]];
export const fromGl = (g: ArrayLike<number>): DualQuat => [g[3], g[0], g[1], g[2], g[7], g[4], g[5], g[6]];

/** x − p projected off u: the point of the line (p, u) nearest the origin. */
export function nearestPoint(p: Vec3, u: Vec3): Vec3 {
  const k = M.vec3Dot(p, u);
  return [p[0] - k * u[0], p[1] - k * u[1], p[2] - k * u[2]];
}

/**
 * Asserts that two screws are the same motion's: the same angle; for θ > 0 the same axis line and
 * slide, where at θ = π (u, h) and (−u, −h) are one screw; for θ = 0 the same translation h u.
 * `a` may be a ScrewParams with screwOf's nulls.
 */
export function expectSameScrew(a: ScrewParams | DualQuatScrew, b: DualQuatScrew, tol: number): void {
  expect(Math.abs(a.angleRad - b.angleRad)).toBeLessThanOrEqual(tol);
  const u = a.axisDirection ?? [1, 0, 0];
  if (b.angleRad === 0) {
    expectClose(M.vec3Scale(u, a.slide), M.vec3Scale(b.axisDirection, b.slide), tol);
    return;
  }
  const sg = Math.PI - b.angleRad < 1e-6 && M.vec3Dot(u, b.axisDirection) < 0 ? -1 : 1;
  expectClose(M.vec3Scale(u, sg), b.axisDirection, tol);
  expectClose(a.axisPoint ?? [0, 0, 0], b.axisPoint, tol);
  expect(Math.abs(sg * a.slide - b.slide)).toBeLessThanOrEqual(tol * Math.max(1, Math.abs(b.slide)));
}
