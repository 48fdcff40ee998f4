/**
 * The scene's state read into numbers: pure (no three.js, no DOM). Every number the view, the panel,
 * the derivation and `derive` show comes from here, and everything here comes from src/math.
 */
import type { SceneState, Snapshot } from '../../kit/types';
import {
  circleImageS2,
  fibreCurve,
  isEuclideanRotation,
  mobiusApply,
  mobiusFixedPoints,
  mobiusOfQuat,
  stereographicS1,
  stereographicS2,
  toAxisAngle,
  type Mobius,
  type MutComplex,
  type MutVec3,
  type PlaneCurve,
  type SpaceCurve,
  type Vec3,
} from '../../math';
import { centreOf, rotationAbout, turnAt } from './model-centre';
import type { Params } from './params';

export type StereoSnapshot = Snapshot<Params, StereoModel>;

export interface StereoModel {
  /** Step 1: the point x = (cos φ, sin φ) of S¹ and its image x₁/(1 − x₂) (null at N). */
  readonly s1: { readonly angleRad: number; readonly x: [number, number]; readonly image: number | null };
  /** Step 2: the circle n·x = d on S² and its image in ℂ. */
  readonly circle: { readonly normal: MutVec3; readonly offset: number; readonly image: PlaneCurve };
  /** q (unit, as the shell normalised it), its axis u and angle θ (θ = 0: u is arbitrary). */
  readonly q: readonly [number, number, number, number];
  readonly axis: MutVec3;
  readonly angleRad: number;
  /** M_q as [Re a, Im a, Re b, Im b, Re c, Im c, Re d, Im d]. */
  readonly mobius: Mobius;
  /** p(u) and p(−u) (null for ∞), or null for the identity. */
  readonly fixedPoints: [MutComplex | null, MutComplex | null] | null;
  readonly euclidean: boolean;
  /** Where the axis' ends go under p: p(u), p(−u) (null at ∞). */
  readonly axisImages: [MutComplex | null, MutComplex | null];
  /**
   * Step 4: the centre c (model-centre.ts `centreOf`: p of the axis's lower end, 0 for q = ±1), the
   * other fixed point −1/c̄ (null when c = 0: ∞), the turn α of M_q at c, and where M_q sends ∞
   * (null: ∞ itself, the map a rotation of the plane about 0).
   */
  readonly centre: MutComplex;
  readonly antiCentre: MutComplex | null;
  readonly centreTurnRad: number;
  readonly infinityImage: MutComplex | null;
  /** Step 5: the base points (unit) and their projected fibres. */
  readonly base: MutVec3[];
  readonly fibres: SpaceCurve[];
}

/** The circle of step 2 as a plane n·x = d: a latitude, a tilted great circle, or a circle through N. */
export function circlePlane(kind: Params['circle'], placeDeg: number): { normal: MutVec3; offset: number } {
  const t = (placeDeg * Math.PI) / 180;
  if (kind === 'latitude') return { normal: [0, 0, 1], offset: Math.sin(t) };
  if (kind === 'great') return { normal: [Math.sin(t), 0, Math.cos(t)], offset: 0 };
  // Through N and A = (cos t, 0, sin t), containing the direction j: n ∝ (1 − sin t, 0, cos t).
  const nx = 1 - Math.sin(t);
  const nz = Math.cos(t);
  const l = Math.hypot(nx, nz);
  return { normal: [nx / l, 0, nz / l], offset: nz / l };
}

/**
 * The parts of the last model that depend on the circle or the base points alone, kept for the next:
 * during an animation the shell builds a model every frame with only q (or the angle) changed, and
 * the fibres of the base points were most of what that allocated. Shared between models, like every
 * model's arrays they are read, never written.
 */
let lastCircle: { kind: Params['circle']; place: number; value: StereoModel['circle'] } | null = null;
let lastBase: { values: readonly number[]; base: MutVec3[]; fibres: SpaceCurve[] } | null = null;

/** Whether two lists of numbers are equal, entry by entry. */
export function sameNumbers(a: readonly number[], b: readonly number[]): boolean {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

function circleOf(kind: Params['circle'], place: number): StereoModel['circle'] {
  if (lastCircle && lastCircle.kind === kind && lastCircle.place === place) return lastCircle.value;
  const plane = circlePlane(kind, place);
  const value = { ...plane, image: circleImageS2(plane.normal, plane.offset) };
  lastCircle = { kind, place, value };
  return value;
}

function baseOf(values: readonly number[]): { base: MutVec3[]; fibres: SpaceCurve[] } {
  if (lastBase && sameNumbers(lastBase.values, values)) return lastBase;
  const base: MutVec3[] = [];
  for (let i = 0; i + 2 < values.length; i += 3) base.push([values[i], values[i + 1], values[i + 2]]);
  lastBase = { values: [...values], base, fibres: base.map((b) => fibreCurve(b)) };
  return lastBase;
}

/** Builds the model, once per state (the shell calls it). */
export function model(state: SceneState<Params>): StereoModel {
  const p = state.params;
  const angleRad = (p.angle * Math.PI) / 180;
  const x: [number, number] = [Math.cos(angleRad), Math.sin(angleRad)];
  // At ±90° the cosine is 6e-17, not 0: N itself is the point at infinity.
  const atN = Math.abs(p.angle - 90) < 1e-9;
  const s1 = { angleRad, x, image: atN ? null : stereographicS1(x[0], x[1]) };

  const circle = circleOf(p.circle, p.place);

  const q = p.q;
  const aa = toAxisAngle(q);
  const axis = aa.axis;
  const mobius = mobiusOfQuat(q);
  const fixedPoints = mobiusFixedPoints(mobius);
  const euclidean = isEuclideanRotation(mobius);

  const centre = centreOf(q) ?? [0, 0];
  const r2 = centre[0] * centre[0] + centre[1] * centre[1];
  const antiCentre: MutComplex | null = r2 > 0 ? [-centre[0] / r2, -centre[1] / r2] : null;
  const atInfinity = mobiusApply(mobius, null);
  const infinityImage =
    atInfinity && Number.isFinite(atInfinity[0]) && Number.isFinite(atInfinity[1]) ? atInfinity : null;
  const axisImages: [MutComplex | null, MutComplex | null] = [
    stereographicS2(axis),
    stereographicS2([-axis[0], -axis[1], -axis[2]]),
  ];

  const { base, fibres } = baseOf(p.base);

  return {
    s1,
    circle,
    q,
    axis,
    angleRad: aa.angleRad,
    mobius,
    fixedPoints,
    euclidean,
    axisImages,
    centre,
    antiCentre,
    centreTurnRad: fixedPoints === null ? 0 : turnAt(mobius, centre),
    infinityImage,
    base,
    fibres,
  };
}

function c(m: ArrayLike<number>, i: number): [number, number] {
  return [m[2 * i], m[2 * i + 1]];
}

function mobiusJson(m: ArrayLike<number>): Record<string, [number, number]> {
  return { a: c(m, 0), b: c(m, 1), c: c(m, 2), d: c(m, 3) };
}

function curveJson(k: PlaneCurve | SpaceCurve): Record<string, unknown> {
  return k.kind === 'circle'
    ? {
        kind: 'circle',
        centre: [...k.centre],
        ...('normal' in k ? { normal: [...k.normal] } : {}),
        radius: k.radius,
      }
    : { kind: 'line', point: [...k.point], direction: [...k.direction] };
}

/** The plain-JSON values of `qlab:state`'s `derived`. */
export function derive(snap: StereoSnapshot): Record<string, unknown> {
  const m = snap.model;
  const fp = (z: MutComplex | null): [number, number] | null => (z ? [z[0], z[1]] : null);
  return {
    quaternion: [...m.q],
    axis: [...m.axis],
    angleDeg: (m.angleRad * 180) / Math.PI,
    s1: { point: [...m.s1.x], image: m.s1.image },
    circle: { normal: [...m.circle.normal], offset: m.circle.offset, image: curveJson(m.circle.image) },
    mobius: mobiusJson(m.mobius),
    fixedPoints: m.fixedPoints ? [fp(m.fixedPoints[0]), fp(m.fixedPoints[1])] : [],
    identity: m.fixedPoints === null,
    euclidean: m.euclidean,
    centre: [...m.centre],
    antiCentre: m.antiCentre ? [...m.antiCentre] : null,
    centreTurnDeg: (m.centreTurnRad * 180) / Math.PI,
    infinityImage: m.infinityImage ? [...m.infinityImage] : null,
    centreMobius: mobiusJson(rotationAbout(m.centre, m.centreTurnRad)),
    base: m.base.map((b) => [...b]),
    fibres: m.fibres.map(curveJson),
  };
}

/** x rounded to `digits` decimals (the values the scene commits to the URL). */
export function round(x: number, digits: number): number {
  const k = 10 ** digits;
  return Math.round(x * k) / k;
}

/** The `place` of the circle of the given kind that passes through the point x of S² (degrees, clamped). */
export function placeFor(kind: Params['circle'], x: Vec3): number {
  let deg: number;
  if (kind === 'latitude') deg = (Math.asin(Math.max(-1, Math.min(1, x[2]))) * 180) / Math.PI;
  else if (kind === 'great') {
    // n = (sin t, 0, cos t) with n·x = 0.
    deg = (Math.atan2(-x[2], x[0]) * 180) / Math.PI;
    if (deg > 90) deg -= 180;
    if (deg < -90) deg += 180;
  } else {
    // The image is the line Re z = s with s = Re p(x); t is the angle of p⁻¹(s) on the meridian.
    const s = x[2] < 1 ? x[0] / (1 - x[2]) : 1e9;
    deg = (Math.atan2(s * s - 1, 2 * s) * 180) / Math.PI;
  }
  return round(Math.max(-80, Math.min(80, deg)), 1);
}
