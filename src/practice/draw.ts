/**
 * Drawing instances that are never degenerate and, in the `nice` style, computable by hand: unit
 * quaternions whose angle stays away from 0 and 2π, non-parallel plane normals, Euler angles away
 * from the gimbal lock unless it is asked for, components from a small set (0, ±1/2, ±1, ±√2/2,
 * small integers). The `decimal` style draws general values rounded to two decimals, for
 * exercises that want a calculator. All of them take the exercise's seeded Rng.
 */
import { fromAxisAngle } from '../math/quat';
import type { Quat, Vec3 } from '../math/types';
import { vec3Cross, vec3Dot, vec3Length } from '../math/vec3';
import type { Rng } from './rng';

export type DrawStyle = 'nice' | 'decimal';

const H = Math.SQRT1_2;
const T = 1 / Math.sqrt(3);

/** Unit axes with hand-computable components: ±e_i, (±1, ±1, 0)/√2 and its permutations, (±1, ±1, ±1)/√3. */
export const NICE_AXES: readonly Vec3[] = (() => {
  const out: Vec3[] = [];
  for (let i = 0; i < 3; i++)
    for (const s of [1, -1]) {
      const v: [number, number, number] = [0, 0, 0];
      v[i] = s;
      out.push(v);
    }
  for (let i = 0; i < 3; i++)
    for (const s of [1, -1])
      for (const t of [1, -1]) {
        const v: [number, number, number] = [0, 0, 0];
        v[i] = s * H;
        v[(i + 1) % 3] = t * H;
        out.push(v);
      }
  for (const a of [1, -1]) for (const b of [1, -1]) for (const c of [1, -1]) out.push([a * T, b * T, c * T]);
  return out;
})();

/** The coordinate axes ±e_i only. */
export const COORDINATE_AXES: readonly Vec3[] = NICE_AXES.slice(0, 6);

/** Rotation angles (degrees) whose half-angle sines and cosines are nice; none is 0 or 360. */
export const NICE_ANGLES_DEG: readonly number[] = [60, 90, 120, 180, 240, 270, 300];

/** Half-turn-free nice angles (the rotation is not its own inverse). */
export const NICE_ANGLES_NO_HALF_TURN_DEG: readonly number[] = [60, 90, 120, 240, 270, 300];

/** A nice unit axis. */
export function drawAxis(rng: Rng, axes: readonly Vec3[] = NICE_AXES): Vec3 {
  return rng.pick(axes);
}

/** A rotation angle in radians from the list (degrees), never 0 or 2π. */
export function drawAngleRad(rng: Rng, anglesDeg: readonly number[] = NICE_ANGLES_DEG): number {
  return (rng.pick(anglesDeg) * Math.PI) / 180;
}

/** The axis u, the angle θ (radians) and the unit q = (cos θ/2, sin θ/2 u). */
export interface DrawnRotation {
  readonly axis: Vec3;
  readonly angleRad: number;
  readonly q: Quat;
}

/**
 * A unit quaternion with its axis and angle: nice axis and angle (`nice`, the default), or a
 * random axis and an angle in [30°, 330°] to two decimals of a degree (`decimal`). The angle is
 * never near 0 or 2π, so q is never ±1.
 */
export function drawRotation(
  rng: Rng,
  style: DrawStyle = 'nice',
  anglesDeg = NICE_ANGLES_DEG,
  axes: readonly Vec3[] = NICE_AXES,
): DrawnRotation {
  if (style === 'nice') {
    const axis = drawAxis(rng, axes);
    const angleRad = drawAngleRad(rng, anglesDeg);
    return { axis, angleRad, q: round(fromAxisAngle(axis, angleRad)) };
  }
  const axis = randomUnit(rng);
  const angleRad = ((30 + Math.round(rng.next() * 30000) / 100) * Math.PI) / 180;
  return { axis, angleRad, q: fromAxisAngle(axis, angleRad) };
}

/** A random unit vector (uniform on S²). */
export function randomUnit(rng: Rng): Vec3 {
  const z = 2 * rng.next() - 1;
  const phi = 2 * Math.PI * rng.next();
  const r = Math.sqrt(1 - z * z);
  return [r * Math.cos(phi), r * Math.sin(phi), z];
}

/** Components a student can multiply by hand. */
export const NICE_COMPONENTS: readonly number[] = [0, 0.5, -0.5, 1, -1, H, -H];
/** Small integers, for quaternions that need not be unit. */
export const SMALL_INTEGERS: readonly number[] = [-2, -1, 0, 1, 2];

/**
 * A quaternion with components from `set` (small integers by default), at least `nonZero` of them
 * non-zero (so never the zero quaternion), and never real when `notReal` (a vector part ≠ 0).
 */
export function drawQuat(
  rng: Rng,
  set: readonly number[] = SMALL_INTEGERS,
  { nonZero = 2, notReal = true }: { nonZero?: number; notReal?: boolean } = {},
): Quat {
  for (;;) {
    const q: Quat = [rng.pick(set), rng.pick(set), rng.pick(set), rng.pick(set)];
    const nz = q.filter((x) => x !== 0).length;
    if (nz >= nonZero && (!notReal || q[1] !== 0 || q[2] !== 0 || q[3] !== 0)) return q;
  }
}

/** A non-zero vector with components from `set` (small integers by default). */
export function drawVector(rng: Rng, set: readonly number[] = SMALL_INTEGERS, nonZero = 1): Vec3 {
  for (;;) {
    const v: Vec3 = [rng.pick(set), rng.pick(set), rng.pick(set)];
    if (v.filter((x) => x !== 0).length >= nonZero) return v;
  }
}

/** The angle between two directions is at least this (radians) for `drawNormals`: 15°. */
export const MIN_PLANE_ANGLE_RAD = (15 * Math.PI) / 180;

/** Whether two normals are parallel within `MIN_PLANE_ANGLE_RAD` (either orientation). */
export function nearlyParallel(a: Vec3, b: Vec3, minRad = MIN_PLANE_ANGLE_RAD): boolean {
  return vec3Length(vec3Cross(a, b)) < Math.sin(minRad) * vec3Length(a) * vec3Length(b);
}

/** Two nice unit normals that are not parallel (their planes meet in a line). */
export function drawNormals(rng: Rng, axes: readonly Vec3[] = NICE_AXES): [Vec3, Vec3] {
  for (;;) {
    const a = rng.pick(axes);
    const b = rng.pick(axes);
    if (!nearlyParallel(a, b)) return [a, b];
  }
}

/** Euler angles (degrees) that are multiples of `stepDeg` in (−180, 180]. */
export function drawEulerDeg(
  rng: Rng,
  {
    lock = false,
    stepDeg = 15,
    marginDeg = 20,
  }: { lock?: boolean; stepDeg?: number; marginDeg?: number } = {},
): [number, number, number] {
  const angle = (): number => stepDeg * rng.int(Math.floor(-180 / stepDeg) + 1, Math.floor(180 / stepDeg));
  const theta = angle();
  const psi = angle();
  if (lock) return [theta, rng.sign() * 90, psi];
  for (;;) {
    const phi = angle();
    if (Math.abs(Math.abs(phi) - 90) >= marginDeg) return [theta, phi, psi];
  }
}

/** Components within 1e-15 of a nice value are snapped to it, so that statements show exact numbers. */
function round(q: Quat): Quat {
  return q.map((x) => {
    for (const c of [0, 0.5, 1, H, Math.sqrt(3) / 2]) {
      if (Math.abs(Math.abs(x) - c) < 1e-12) return Math.sign(x) * c;
    }
    return x;
  }) as unknown as Quat;
}

/** |a·b| for unit vectors: 1 when parallel. */
export function absCos(a: Vec3, b: Vec3): number {
  return Math.abs(vec3Dot(a, b)) / (vec3Length(a) * vec3Length(b));
}
