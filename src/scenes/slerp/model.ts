/**
 * The `slerp` scene's model, pure (no three.js, no DOM): from the validated state, everything the
 * view, the panel, the derivation and `derived` show, computed with src/math.
 *
 * The path model (everything that does not depend on t: the arc, the speeds, the paths drawn) and the
 * precision experiment depend on the ends only; they are memoised by the ends, so the model of an
 * animation frame (the motion clock's live values) costs one evaluation at t. `sampleAt` evaluates the three
 * interpolations at one t into preallocated buffers: the frame loop calls it and allocates nothing.
 */
import {
  angleBetween,
  fromEuler,
  slerp,
  toEuler,
  type MutQuat,
  type Quat,
  type SlerpOptions,
} from '../../math';
import {
  eulerAngularSpeed,
  greatCircleBasis,
  integrate01,
  nlerpAngularSpeed,
  nlerpSafe,
  planeCoordinates,
  precisionDrift,
  slerpAngularSpeed,
  slerpArc,
  slerpF32,
  slerpWeights,
  type GreatCircleBasis,
  type PrecisionDrift,
  type SlerpArc,
} from '../../math/interpolation';
import type { SceneState, Snapshot } from '../../kit/types';
import { S3_STEPS, type Compare, type Params, type Precision } from './params';

/**
 * This lab's Euler order (the lecture leaves the order open): M = Rz(ψ) Ry(φ) Rx(θ), extrinsic
 * 'xyz', chosen to match the lecture's matrices (docs/lecture-notes.md §0).
 */
export const EULER_ORDER = 'xyz' as const;
/** Samples of the speed plot and of the paths drawn (t = k / (SAMPLES − 1)). */
export const SAMPLES = 121;
/** Frames of the precision experiment: about 28 minutes of animation at 60 frames per second. */
export const PRECISION_FRAMES = 100_000;
/** Checkpoints (log-spaced frames) of the precision experiment. */
const PRECISION_CHECKPOINTS = 26;

export function showsNlerp(c: Compare): boolean {
  return c === 'all' || c === 'nlerp';
}
export function showsEuler(c: Compare): boolean {
  return c === 'all' || c === 'euler';
}

/** Everything about the three paths that does not depend on t. */
export interface PathModel {
  /** Identifies the ends and the arc choice (equal keys, equal models). */
  readonly key: string;
  readonly qs: Quat;
  readonly qf: Quat;
  readonly options: SlerpOptions;
  readonly arc: SlerpArc;
  /** The end the path reaches: qf, or −qf after the short-arc flip. */
  readonly qfEnd: Quat;
  readonly minusQf: Quat;
  /** Rotation angle (rad, [0, π]) between the two orientations: the least a path can turn. */
  readonly rotationBetween: number;
  /** Euler angles [θ, φ, ψ] (rad) of the ends in this lab's order, as toEuler returns them. */
  readonly eulerStart: [number, number, number];
  readonly eulerEnd: [number, number, number];
  readonly eulerLock: boolean;
  /** Total angle (rad) each path turns the body through, ∫|ω| dt. */
  readonly totals: { slerp: number; nlerp: number; euler: number };
  /** t = k/(SAMPLES − 1), and |ω| (rad per pass) there. */
  readonly ts: Float64Array;
  readonly speedSamples: { slerp: Float64Array; nlerp: Float64Array; euler: Float64Array };
  /** The plane of ℝ⁴ through 0, qs and qf, and the paths' coordinates in it. */
  readonly basis: GreatCircleBasis;
  readonly circle: {
    qf: [number, number];
    minusQf: [number, number];
    /** The SLERP path, SAMPLES points (x, y) flat. */
    slerp: Float64Array;
    /** The Euler path's quaternions (sign kept continuous from qs), projected on the plane. */
    euler: Float64Array;
  };
  /** Euler path quaternions (SAMPLES × 4, sign continuous from qs): to pick the marker's sign. */
  readonly eulerQuats: Float64Array;
  /** The SLERP path's quaternions (SAMPLES × 4), for the projected S³. */
  readonly slerpQuats: Float64Array;
  /** The arc not taken (the other shortest-arc choice; SAMPLES × 4), or null when q_s·q_f ≥ 0. */
  readonly otherQuats: Float64Array | null;
}

const OPT_SHORT: SlerpOptions = Object.freeze({ shortestArc: true });
const OPT_LONG: SlerpOptions = Object.freeze({ shortestArc: false });

function keyOf(qs: Quat, qf: Quat, shortest: boolean): string {
  return `${qs.join(',')}|${qf.join(',')}|${shortest ? 1 : 0}`;
}

function buildPath(key: string, qs: Quat, qf: Quat, shortest: boolean): PathModel {
  const options = shortest ? OPT_SHORT : OPT_LONG;
  const arc = slerpArc(qs, qf, options);
  const sg = arc.flipped ? -1 : 1;
  const qfEnd: Quat = [sg * qf[0], sg * qf[1], sg * qf[2], sg * qf[3]];
  const minusQf: Quat = [-qf[0], -qf[1], -qf[2], -qf[3]];
  const es = toEuler(qs, EULER_ORDER);
  const ef = toEuler(qf, EULER_ORDER);
  const eulerStart = es.angles;
  const eulerEnd = ef.angles;
  const ts = new Float64Array(SAMPLES);
  const sp = {
    slerp: new Float64Array(SAMPLES),
    nlerp: new Float64Array(SAMPLES),
    euler: new Float64Array(SAMPLES),
  };
  for (let k = 0; k < SAMPLES; k++) {
    const t = k / (SAMPLES - 1);
    ts[k] = t;
    sp.slerp[k] = slerpAngularSpeed(qs, qf, t, options);
    sp.nlerp[k] = nlerpAngularSpeed(qs, qf, t, options);
    sp.euler[k] = eulerAngularSpeed(eulerStart, eulerEnd, t, EULER_ORDER);
  }
  const totals = {
    slerp: integrate01((t) => slerpAngularSpeed(qs, qf, t, options), 256),
    nlerp: integrate01((t) => nlerpAngularSpeed(qs, qf, t, options), 256),
    euler: integrate01((t) => eulerAngularSpeed(eulerStart, eulerEnd, t, EULER_ORDER), 256),
  };
  const basis = greatCircleBasis(qs, qf);
  const slerpXY = new Float64Array(SAMPLES * 2);
  const eulerXY = new Float64Array(SAMPLES * 2);
  const eulerQuats = new Float64Array(SAMPLES * 4);
  const slerpQuats = new Float64Array(SAMPLES * 4);
  const otherQuats = arc.dot < 0 ? new Float64Array(SAMPLES * 4) : null;
  const other = shortest ? OPT_LONG : OPT_SHORT;
  const q: MutQuat = [0, 0, 0, 0];
  const prev: MutQuat = [qs[0], qs[1], qs[2], qs[3]];
  const xy: [number, number] = [0, 0];
  const ang: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < SAMPLES; k++) {
    const t = ts[k];
    slerp(qs, qf, t, options, q);
    for (let i = 0; i < 4; i++) slerpQuats[4 * k + i] = q[i];
    planeCoordinates(basis, q, xy);
    slerpXY[2 * k] = xy[0];
    slerpXY[2 * k + 1] = xy[1];
    if (otherQuats) {
      slerp(qs, qf, t, other, q);
      for (let i = 0; i < 4; i++) otherQuats[4 * k + i] = q[i];
    }
    for (let i = 0; i < 3; i++) ang[i] = eulerStart[i] + t * (eulerEnd[i] - eulerStart[i]);
    fromEuler(ang, EULER_ORDER, q);
    // Keep the sign continuous along the path (q and −q are one rotation).
    const flip = q[0] * prev[0] + q[1] * prev[1] + q[2] * prev[2] + q[3] * prev[3] < 0 ? -1 : 1;
    for (let i = 0; i < 4; i++) {
      q[i] *= flip;
      eulerQuats[4 * k + i] = q[i];
      prev[i] = q[i];
    }
    planeCoordinates(basis, q, xy);
    eulerXY[2 * k] = xy[0];
    eulerXY[2 * k + 1] = xy[1];
  }
  return {
    key,
    qs,
    qf,
    options,
    arc,
    qfEnd,
    minusQf,
    rotationBetween: angleBetween(qs, qf),
    eulerStart,
    eulerEnd,
    eulerLock: es.gimbalLock || ef.gimbalLock,
    totals,
    ts,
    speedSamples: sp,
    basis,
    circle: {
      qf: planeCoordinates(basis, qf),
      minusQf: planeCoordinates(basis, minusQf),
      slerp: slerpXY,
      euler: eulerXY,
    },
    eulerQuats,
    slerpQuats,
    otherQuats,
  };
}

/** A small memo: the last few results by key (a slider drag or a live animation reuses them). */
function memo<T>(size: number): (key: string, build: () => T) => T {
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
const driftMemo = memo<PrecisionDrift>(8);

/** The path model for these ends (memoised by the ends). */
export function pathModel(qs: Quat, qf: Quat, shortest: boolean): PathModel {
  const key = keyOf(qs, qf, shortest);
  return pathMemo(key, () => buildPath(key, qs, qf, shortest));
}

/** The precision experiment for these ends (memoised: 100,000 frames take a while). */
export function precisionModel(qs: Quat, qf: Quat, shortest: boolean): PrecisionDrift {
  return driftMemo(keyOf(qs, qf, shortest), () =>
    precisionDrift(qs, qf, PRECISION_FRAMES, shortest ? OPT_SHORT : OPT_LONG, PRECISION_CHECKPOINTS),
  );
}

/** Buffers that `sampleAt` fills: the three orientations at one t. */
export interface Sample {
  /** SLERP in float64 (src/math slerp). */
  readonly slerp: MutQuat;
  /** SLERP in the chosen arithmetic (float32 emulated when precision is '32'): what the body shows. */
  readonly body: MutQuat;
  readonly nlerp: MutQuat;
  readonly euler: MutQuat;
  readonly eulerAngles: [number, number, number];
}

export function createSample(): Sample {
  return {
    slerp: [1, 0, 0, 0],
    body: [1, 0, 0, 0],
    nlerp: [1, 0, 0, 0],
    euler: [1, 0, 0, 0],
    eulerAngles: [0, 0, 0],
  };
}

/** Evaluates the three interpolations at t into `out`. Allocation-free (the frame loop calls it). */
export function sampleAt(m: PathModel, t: number, precision: Precision, out: Sample): Sample {
  slerp(m.qs, m.qf, t, m.options, out.slerp);
  if (precision === '32') slerpF32(m.qs, m.qf, t, m.options, out.body);
  else for (let i = 0; i < 4; i++) out.body[i] = out.slerp[i];
  nlerpSafe(m.qs, m.qf, t, m.options, out.nlerp);
  const a = out.eulerAngles;
  for (let i = 0; i < 3; i++) a[i] = m.eulerStart[i] + t * (m.eulerEnd[i] - m.eulerStart[i]);
  fromEuler(a, EULER_ORDER, out.euler);
  // The sign nearest the precomputed continuous path (for the great-circle figure).
  const k = Math.round(t * (SAMPLES - 1));
  const e = m.eulerQuats;
  const q = out.euler;
  if (q[0] * e[4 * k] + q[1] * e[4 * k + 1] + q[2] * e[4 * k + 2] + q[3] * e[4 * k + 3] < 0)
    for (let i = 0; i < 4; i++) q[i] = -q[i];
  return out;
}

/** The scene's model: what every part shows at one state. */
export interface Model {
  readonly path: PathModel;
  readonly drift: PrecisionDrift;
  /** The three interpolations at the state's t. */
  readonly sample: Sample;
  readonly alpha: number;
  readonly mu: number;
  /** |q_t| of the float64 SLERP. */
  readonly norm: number;
  /** The lecture's identity |q_t|² = α cos(tθ) + μ cos((1 − t)θ) (general regime). */
  readonly normIdentity: number;
  readonly speeds: { slerp: number; nlerp: number; euler: number };
}

export type SlerpSnapshot = Snapshot<Params, Model>;

export function model(state: SceneState<Params>): Model {
  const { qs, qf, shortest, t, precision } = state.params;
  const path = pathModel(qs, qf, shortest);
  const sample = sampleAt(path, t, precision, createSample());
  const [alpha, mu] = slerpWeights(path.arc, t);
  const q = sample.slerp;
  const th = path.arc.theta;
  return {
    path,
    drift: precisionModel(qs, qf, shortest),
    sample,
    alpha,
    mu,
    norm: Math.hypot(q[0], q[1], q[2], q[3]),
    normIdentity:
      path.arc.regime === 'antipodal'
        ? alpha * alpha + mu * mu
        : alpha * Math.cos(t * th) + mu * Math.cos((1 - t) * th),
    speeds: {
      slerp: slerpAngularSpeed(qs, qf, t, path.options),
      nlerp: nlerpAngularSpeed(qs, qf, t, path.options),
      euler: eulerAngularSpeed(path.eulerStart, path.eulerEnd, t, EULER_ORDER),
    },
  };
}

function arr(q: ArrayLike<number>): number[] {
  return Array.from(q, (x) => (x === 0 ? 0 : x));
}

function last(a: readonly number[]): number {
  return a[a.length - 1];
}

/** The largest of a list (a loop: no spread of a long array into arguments). */
export function maxOf(a: ArrayLike<number>): number {
  let m = -Infinity;
  for (let i = 0; i < a.length; i++) if (a[i] > m) m = a[i];
  return m;
}

/** The panel's figure for a step (shown first, at the top of the panel), or 'none'. */
export function chartOf(step: number): 'speed' | 'circle' | 'precision' | 'none' {
  return step === 3 ? 'speed' : step === 5 ? 'precision' : S3_STEPS.includes(step) ? 'circle' : 'none';
}

/** `derived` for `qlab:state`: plain JSON, every number finite. */
export function derive(snap: SlerpSnapshot): Record<string, unknown> {
  const m = snap.model;
  const { path, drift } = m;
  return {
    quaternion: arr(m.sample.slerp),
    bodyQuaternion: arr(m.sample.body),
    nlerpQuaternion: arr(m.sample.nlerp),
    eulerQuaternion: arr(m.sample.euler),
    eulerAngles: arr(m.sample.eulerAngles),
    eulerStart: arr(path.eulerStart),
    eulerEnd: arr(path.eulerEnd),
    eulerLock: path.eulerLock,
    t: snap.params.t,
    dot: path.arc.dot,
    flipped: path.arc.flipped,
    qfEnd: arr(path.qfEnd),
    minusQf: arr(path.minusQf),
    theta: path.arc.theta,
    regime: path.arc.regime,
    alpha: m.alpha,
    mu: m.mu,
    norm: m.norm,
    normIdentity: m.normIdentity,
    /** The angle the SLERP turns the body through, 2θ (rad); > π on the long arc. */
    turnAngle: 2 * path.arc.theta,
    rotationBetween: path.rotationBetween,
    longWay: 2 * path.arc.theta > Math.PI + 1e-12,
    speeds: { ...m.speeds },
    totals: { ...path.totals },
    /** What the step's figure shows: the S³ panel of the view, and the chart on top of the panel. */
    s3Panel: S3_STEPS.includes(snap.step),
    chart: chartOf(snap.step),
    precision: {
      arithmetic: snap.params.precision,
      frames: PRECISION_FRAMES,
      direct32Max: maxOf(drift.direct32),
      accumulated32: last(drift.accumulated32),
      accumulated64: last(drift.accumulated64),
      norm32: last(drift.norm32),
      norm64: last(drift.norm64),
    },
  };
}
