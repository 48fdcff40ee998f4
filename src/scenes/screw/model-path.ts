/**
 * The `screw` scene's motion from pose A to pose B, pure (no three.js, no DOM): the two poses as unit
 * dual quaternions, the relative motion Δ = σ_B σ̄_A and its screw (Chasles), the paths of a marked
 * point of the body under ScLERP, under SLERP of the rotation with LERP of the translation, and along
 * the long way (to −σ_B), and the marked point's speed along the first two. Everything here depends on
 * the poses only and is memoised by them; `sampleAt` evaluates the three motions at one t into
 * preallocated buffers, so the frame loop allocates nothing.
 *
 * Conventions as in src/math/dual-quat.ts: σ = q + ε ½ t q moves the body by x ↦ R_q x + t; στ is τ
 * first, then σ. ScLERP σ(t) = σ_A (σ̄_A σ_B)^t = Δ^t σ_A: the body at A moved by a part of Δ's screw.
 */
import {
  dualQuatConj,
  dualQuatFromRotationTranslation,
  dualQuatMul,
  dualQuatToRotationTranslation,
  dualQuatToScrew,
  dualQuatTransformPoint,
  normalize,
  rotate,
  sclerp,
  slerp,
  type DualQuat,
  type DualQuatScrew,
  type MutDualQuat,
  type MutQuat,
  type MutVec3,
  type Quat,
  type RotationTranslation,
  type Vec3,
} from '../../math';

/** The chiral body's size in world units (the F is this tall). */
export const BODY_SCALE = 1.1;
/** A sphere round the body's origin that holds the F (its boxes and nose). */
export const BODY_RADIUS = 0.62 * BODY_SCALE;
/**
 * The marked point in the body's own frame: the tip of the F's top bar, the reflections scene's
 * traced point (`chiralBodyMarkers(BODY_SCALE).barTip`, src/render/chiral-body.ts; a unit test holds
 * the two equal, and the model stays free of three.js).
 */
export const MARKER: Vec3 = [0.3 * BODY_SCALE, 0, 0.4 * BODY_SCALE];
/** Samples of the trails and of the speed chart (t = k / (SAMPLES − 1)). */
export const SAMPLES = 121;
/** The whole helix drawn at step 3: the screw continued before A and after B, s ∈ [WHOLE_FROM, WHOLE_TO]. */
export const WHOLE_FROM = -0.8;
export const WHOLE_TO = 1.8;
export const WHOLE_SAMPLES = 241;
/** Step of the central differences that measure the marked point's speed. */
const DIFF_T = 1e-5;

/** The motions' three paths, as flat x, y, z arrays of SAMPLES points each. */
export interface Trails {
  /** ScLERP: a helix about Δ's screw axis. */
  readonly sclerp: Float64Array;
  /** SLERP of the rotation, LERP of the translation. */
  readonly lerp: Float64Array;
  /** ScLERP to the other sign of σ_B: the same axis, turning the other way round. */
  readonly long: Float64Array;
  /** The ScLERP path continued both ways (WHOLE_SAMPLES points, s from WHOLE_FROM to WHOLE_TO). */
  readonly whole: Float64Array;
}

/** Everything about the motion from A to B that does not depend on t. */
export interface PathModel {
  /** Identifies the poses (equal keys, equal models). */
  readonly key: string;
  /** The rotations as normalised (the stored sign kept) and the translations. */
  readonly qa: Quat;
  readonly qb: Quat;
  readonly ta: Vec3;
  readonly tb: Vec3;
  /** σ_A = q_A + ε ½ t_A q_A and σ_B, with the signs of q_A and q_B as given. */
  readonly sigmaA: DualQuat;
  readonly sigmaB: DualQuat;
  /** −σ_B: the same motion as σ_B. */
  readonly minusB: DualQuat;
  /** a_A · a_B, the ℝ⁴ dot of the real parts: negative means σ_B is the long way. */
  readonly dot: number;
  /** Whether ScLERP goes to −σ_B (dot < 0; not on the tie dot = 0). */
  readonly flipped: boolean;
  /** The end ScLERP reaches (σ_B or −σ_B) and the other one. */
  readonly end: DualQuat;
  readonly other: DualQuat;
  /** Δ = σ_end σ̄_A, the motion that takes the body at A to B (a0 ≥ 0 unless on the tie). */
  readonly delta: DualQuat;
  /** Δ's screw: axis (point nearest the origin, direction), angle θ ∈ [0, π], slide, pitch. */
  readonly screw: DualQuatScrew;
  /** The long way's angle about the same axis, the other way round: 2π − θ. */
  readonly longAngleRad: number;
  /** The marked point at A and at B (world). */
  readonly markerA: Vec3;
  readonly markerB: Vec3;
  /** Its distance from the screw axis, and the helix's speed √((rθ)² + h²) (per unit of t). */
  readonly radius: number;
  readonly helixSpeed: number;
  /** The drawn part of the screw axis: from, to (world), spanning the whole helix with a margin. */
  readonly axisFrom: Vec3;
  readonly axisTo: Vec3;
  readonly ts: Float64Array;
  readonly trails: Trails;
  /** The marked point's speed |dx/dt| (world units per pass) along ScLERP and SLERP + LERP. */
  readonly speeds: { readonly sclerp: Float64Array; readonly lerp: Float64Array };
  readonly speedRange: {
    readonly sclerp: readonly [number, number];
    readonly lerp: readonly [number, number];
  };
}

/** Buffers that `sampleAt` fills: the three motions at one t. */
export interface Sample {
  /** ScLERP's σ(t), its rotation and translation, the marked point. */
  readonly sigma: MutDualQuat;
  readonly pose: RotationTranslation;
  readonly point: MutVec3;
  /** SLERP + LERP: the rotation, the translation, the marked point. */
  readonly lerpRotation: MutQuat;
  readonly lerpTranslation: MutVec3;
  readonly lerpPoint: MutVec3;
  /** The long way: σ, the pose, the marked point. */
  readonly longSigma: MutDualQuat;
  readonly longPose: RotationTranslation;
  readonly longPoint: MutVec3;
}

export function createSample(): Sample {
  return {
    sigma: [1, 0, 0, 0, 0, 0, 0, 0],
    pose: { rotation: [1, 0, 0, 0], translation: [0, 0, 0] },
    point: [0, 0, 0],
    lerpRotation: [1, 0, 0, 0],
    lerpTranslation: [0, 0, 0],
    lerpPoint: [0, 0, 0],
    longSigma: [1, 0, 0, 0, 0, 0, 0, 0],
    longPose: { rotation: [1, 0, 0, 0], translation: [0, 0, 0] },
    longPoint: [0, 0, 0],
  };
}

const LONG = Object.freeze({ shortestArc: false });

// Scratch for the speeds (module level, never returned).
const _sc: MutDualQuat = [1, 0, 0, 0, 0, 0, 0, 0];
const _a: MutVec3 = [0, 0, 0];
const _b: MutVec3 = [0, 0, 0];
const _q: MutQuat = [1, 0, 0, 0];
const _tr: MutVec3 = [0, 0, 0];

/** The ScLERP marked point at t (scratch `s`), written to `out`. */
function sclerpPoint(m: PathModel, t: number, s: MutDualQuat, out: MutVec3): MutVec3 {
  sclerp(m.sigmaA, m.end, t, undefined, s);
  return dualQuatTransformPoint(s, MARKER, out);
}

/** The SLERP + LERP marked point at t: R(slerp) x + lerp(t_A, t_B). */
function lerpPoint(m: PathModel, t: number, q: MutQuat, tr: MutVec3, out: MutVec3): MutVec3 {
  slerp(m.qa, m.qb, t, undefined, q);
  for (let i = 0; i < 3; i++) tr[i] = m.ta[i] + t * (m.tb[i] - m.ta[i]);
  rotate(q, MARKER, out);
  for (let i = 0; i < 3; i++) out[i] += tr[i];
  return out;
}

/** Evaluates the three motions at t into `out`. Allocation-free (the frame loop calls it). */
export function sampleAt(m: PathModel, t: number, out: Sample): Sample {
  sclerpPoint(m, t, out.sigma, out.point);
  dualQuatToRotationTranslation(out.sigma, out.pose);
  lerpPoint(m, t, out.lerpRotation, out.lerpTranslation, out.lerpPoint);
  sclerp(m.sigmaA, m.other, t, LONG, out.longSigma);
  dualQuatToRotationTranslation(out.longSigma, out.longPose);
  dualQuatTransformPoint(out.longSigma, MARKER, out.longPoint);
  return out;
}

function neg8(s: DualQuat): MutDualQuat {
  return s.map((x) => -x) as unknown as MutDualQuat;
}

function rangeOf(a: Float64Array): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  for (const x of a) {
    if (x < lo) lo = x;
    if (x > hi) hi = x;
  }
  return [lo, hi];
}

function buildPath(key: string, qaIn: Quat, ta: Vec3, qbIn: Quat, tb: Vec3): PathModel {
  const qa = normalize(qaIn);
  const qb = normalize(qbIn);
  const sigmaA = dualQuatFromRotationTranslation(qa, ta);
  const sigmaB = dualQuatFromRotationTranslation(qb, tb);
  const minusB = neg8(sigmaB);
  const dot = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
  const flipped = dot < 0;
  const end = flipped ? minusB : sigmaB;
  const other = flipped ? sigmaB : minusB;
  const delta = dualQuatMul(end, dualQuatConj(sigmaA));
  const screw = dualQuatToScrew(delta);
  const markerA = dualQuatTransformPoint(sigmaA, MARKER);
  const markerB = dualQuatTransformPoint(sigmaB, MARKER);
  const u = screw.axisDirection;
  const p = screw.axisPoint;
  const rel = [markerA[0] - p[0], markerA[1] - p[1], markerA[2] - p[2]];
  const along = rel[0] * u[0] + rel[1] * u[1] + rel[2] * u[2];
  const radius = Math.hypot(rel[0] - along * u[0], rel[1] - along * u[1], rel[2] - along * u[2]);
  const theta = screw.angleRad;
  const model = {
    key,
    qa,
    qb,
    ta,
    tb,
    sigmaA,
    sigmaB,
    minusB,
    dot,
    flipped,
    end,
    other,
    delta,
    screw,
    longAngleRad: 2 * Math.PI - theta,
    markerA,
    markerB,
    radius,
    helixSpeed: theta > 0 ? Math.hypot(radius * theta, screw.slide) : Math.abs(screw.slide),
  };
  const ts = new Float64Array(SAMPLES);
  const trails = {
    sclerp: new Float64Array(3 * SAMPLES),
    lerp: new Float64Array(3 * SAMPLES),
    long: new Float64Array(3 * SAMPLES),
    whole: new Float64Array(3 * WHOLE_SAMPLES),
  };
  const speeds = { sclerp: new Float64Array(SAMPLES), lerp: new Float64Array(SAMPLES) };
  const partial = model as unknown as PathModel;
  const s = createSample();
  const v = { sclerp: 0, lerp: 0 };
  let lo = Infinity;
  let hi = -Infinity;
  for (let k = 0; k < SAMPLES; k++) {
    const t = k / (SAMPLES - 1);
    ts[k] = t;
    sampleAt(partial, t, s);
    for (let i = 0; i < 3; i++) {
      trails.sclerp[3 * k + i] = s.point[i];
      trails.lerp[3 * k + i] = s.lerpPoint[i];
      trails.long[3 * k + i] = s.longPoint[i];
    }
    const h = (s.point[0] - p[0]) * u[0] + (s.point[1] - p[1]) * u[1] + (s.point[2] - p[2]) * u[2];
    lo = Math.min(lo, h);
    hi = Math.max(hi, h);
    speedsAt(partial, t, v);
    speeds.sclerp[k] = v.sclerp;
    speeds.lerp[k] = v.lerp;
  }
  const sc = s.sigma;
  const x: MutVec3 = [0, 0, 0];
  for (let k = 0; k < WHOLE_SAMPLES; k++) {
    const t = WHOLE_FROM + ((WHOLE_TO - WHOLE_FROM) * k) / (WHOLE_SAMPLES - 1);
    sclerpPoint(partial, t, sc, x);
    for (let i = 0; i < 3; i++) trails.whole[3 * k + i] = x[i];
    const h = (x[0] - p[0]) * u[0] + (x[1] - p[1]) * u[1] + (x[2] - p[2]) * u[2];
    lo = Math.min(lo, h);
    hi = Math.max(hi, h);
  }
  const margin = 0.3;
  const axisFrom: Vec3 = [
    p[0] + (lo - margin) * u[0],
    p[1] + (lo - margin) * u[1],
    p[2] + (lo - margin) * u[2],
  ];
  const axisTo: Vec3 = [
    p[0] + (hi + margin) * u[0],
    p[1] + (hi + margin) * u[1],
    p[2] + (hi + margin) * u[2],
  ];
  return {
    ...model,
    axisFrom,
    axisTo,
    ts,
    trails,
    speeds,
    speedRange: { sclerp: rangeOf(speeds.sclerp), lerp: rangeOf(speeds.lerp) },
  };
}

/** A small memo: the last few results by key (a slider drag or a live animation reuses them). */
export function memo<T>(size: number): (key: string, build: () => T) => T {
  const cache = new Map<string, T>();
  return (key, build) => {
    const hit = cache.get(key);
    if (hit) return hit;
    const value = build();
    if (cache.size >= size) cache.delete(cache.keys().next().value as string);
    cache.set(key, value);
    return value;
  };
}

const pathMemo = memo<PathModel>(16);

/** The motion from A to B (memoised by the poses). */
export function pathModel(qa: Quat, ta: Vec3, qb: Quat, tb: Vec3): PathModel {
  const key = `${qa.join(',')}|${ta.join(',')}|${qb.join(',')}|${tb.join(',')}`;
  return pathMemo(key, () => buildPath(key, qa, ta, qb, tb));
}

/** Where a point stands on the helix: distance from the axis, height along it, angle about it. */
export interface HelixCoordinates {
  distance: number;
  height: number;
  /** The angle about u from the marked point at A (rad, in (−π, π]). */
  angleRad: number;
}

/** The helix coordinates of `x` about the screw axis of `m`, measured from the marked point at A. */
export function helixCoordinates(m: PathModel, x: Vec3): HelixCoordinates {
  const u = m.screw.axisDirection;
  const p = m.screw.axisPoint;
  const perp = (y: Vec3): [number, number, number, number] => {
    const r0 = y[0] - p[0];
    const r1 = y[1] - p[1];
    const r2 = y[2] - p[2];
    const h = r0 * u[0] + r1 * u[1] + r2 * u[2];
    return [r0 - h * u[0], r1 - h * u[1], r2 - h * u[2], h];
  };
  const e = perp(m.markerA);
  const w = perp(x);
  const cross = [e[1] * w[2] - e[2] * w[1], e[2] * w[0] - e[0] * w[2], e[0] * w[1] - e[1] * w[0]];
  const sin = cross[0] * u[0] + cross[1] * u[1] + cross[2] * u[2];
  const cos = e[0] * w[0] + e[1] * w[1] + e[2] * w[2];
  return {
    distance: Math.hypot(w[0], w[1], w[2]),
    height: w[3] - e[3],
    angleRad: Math.atan2(sin, cos),
  };
}

/** The marked point's speed at t along ScLERP and SLERP + LERP (central differences), into `out`. */
export function speedsAt(m: PathModel, t: number, out: { sclerp: number; lerp: number }): typeof out {
  sclerpPoint(m, t + DIFF_T, _sc, _a);
  sclerpPoint(m, t - DIFF_T, _sc, _b);
  out.sclerp = Math.hypot(_a[0] - _b[0], _a[1] - _b[1], _a[2] - _b[2]) / (2 * DIFF_T);
  lerpPoint(m, t + DIFF_T, _q, _tr, _a);
  lerpPoint(m, t - DIFF_T, _q, _tr, _b);
  out.lerp = Math.hypot(_a[0] - _b[0], _a[1] - _b[1], _a[2] - _b[2]) / (2 * DIFF_T);
  return out;
}
