/**
 * The `screw` scene's model, pure (no three.js, no DOM): from the validated state, everything the
 * view, the panel, the derivation and `derived` show, computed with src/math. The motion from A to B
 * (model-path.ts) and the blended bars (model-blend.ts) are memoised by what they depend on, so the
 * model of an animation frame costs one evaluation at t.
 *
 * Steps: 1 pose A as σ_A and its 4x4; 2 the products σ_Bσ_A and σ_Aσ_B (σ₁ = σ_A, σ₂ = σ_B);
 * 3 the screw of Δ = σ_B σ̄_A and the same motion from reflections; 4 ScLERP against SLERP + LERP;
 * 5 σ_B and −σ_B; 6 the bar blended by LBS and by DQS.
 */
import {
  dualQuatMul,
  dualQuatToMatrix4,
  dualQuatToRotationTranslation,
  reflectionsOf,
  sameMotion,
  type DualQuat,
  type Plane,
  type RotationTranslation,
  type Vec3,
} from '../../math';
import type { SceneState, Snapshot } from '../../kit/types';
import { blendModel, type BlendMeasure, type BlendModel } from './model-blend';
import {
  BODY_RADIUS,
  createSample,
  helixCoordinates,
  memo,
  pathModel,
  sampleAt,
  speedsAt,
  MARKER,
  type HelixCoordinates,
  type PathModel,
  type Sample,
} from './model-path';
import type { Params } from './params';

/** The reflections scene's bound on a plane's offset d (its `d1` … `d4` parameters). */
const REFLECTIONS_MAX_OFFSET = 5;

/** The two products of step 2, with σ₁ = σ_A and σ₂ = σ_B. */
export interface ComposeModel {
  /** σ₂σ₁: first A's motion, then B's. */
  readonly ba: DualQuat;
  /** σ₁σ₂: first B's, then A's. */
  readonly ab: DualQuat;
  readonly baPose: RotationTranslation;
  readonly abPose: RotationTranslation;
  /** Whether the two products are one motion (they commute). */
  readonly commute: boolean;
  /** How far apart the two products put the body's origin. */
  readonly gap: number;
}

/** The same motion from reflections, and the query that opens the reflections scene at it. */
export interface ReflectionsModel {
  /** The planes x·n = d, the first acting first (none for the identity, 2 or 4). */
  readonly planes: readonly Plane[];
  /** `?scene=reflections&…`, or null when there are no planes or an offset is past that scene's ±5. */
  readonly query: string | null;
}

export interface PosesModel {
  /** The 4x4s of σ_A and σ_B (lecture layout [[1, 0], [t, R]]), row-major. */
  readonly matA: readonly number[];
  readonly matB: readonly number[];
  readonly compose: ComposeModel;
  readonly reflections: ReflectionsModel;
}

/** The scene's model: what every part shows at one state. */
export interface Model {
  readonly path: PathModel;
  readonly poses: PosesModel;
  /** The three motions at the state's t. */
  readonly sample: Sample;
  /** The ScLERP marked point's place on the helix at t. */
  readonly helix: HelixCoordinates;
  /** The marked point's speed at t (world units per pass). */
  readonly speeds: { readonly sclerp: number; readonly lerp: number };
  readonly blend: BlendModel;
}

export type ScrewSnapshot = Snapshot<Params, Model>;

/** A number as the reflections scene's URL reads it: short, six significant digits. */
function urlNumber(x: number): string {
  const r = Number(x.toPrecision(6));
  return r === 0 ? '0' : String(r);
}

/** The reflections scene's step for a motion of this many planes (4: the screw; 2: rotation or translation). */
function reflectionsStep(planes: readonly Plane[], angleRad: number): number {
  return planes.length === 4 ? 5 : angleRad > 0 ? 2 : 4;
}

function reflectionsModel(p: PathModel): ReflectionsModel {
  const planes = reflectionsOf(dualQuatToMatrix4(p.delta));
  const far = planes.some((pl) => !(Math.abs(pl.offset) <= REFLECTIONS_MAX_OFFSET));
  if (planes.length === 0 || far) return { planes, query: null };
  const parts = [`scene=reflections`, `count=${planes.length}`];
  planes.forEach((pl, i) => {
    parts.push(`n${i + 1}=${pl.normal.map(urlNumber).join(',')}`, `d${i + 1}=${urlNumber(pl.offset)}`);
  });
  parts.push('t=1', `step=${reflectionsStep(planes, p.screw.angleRad)}`);
  return { planes, query: `?${parts.join('&')}` };
}

function composeModel(p: PathModel): ComposeModel {
  const ba = dualQuatMul(p.sigmaB, p.sigmaA);
  const ab = dualQuatMul(p.sigmaA, p.sigmaB);
  const baPose = dualQuatToRotationTranslation(ba);
  const abPose = dualQuatToRotationTranslation(ab);
  const x = baPose.translation;
  const y = abPose.translation;
  return {
    ba,
    ab,
    baPose,
    abPose,
    commute: sameMotion(ba, ab, 1e-9),
    gap: Math.hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]),
  };
}

const posesMemo = memo<PosesModel>(16);

function posesModel(p: PathModel): PosesModel {
  return posesMemo(p.key, () => ({
    matA: dualQuatToMatrix4(p.sigmaA),
    matB: dualQuatToMatrix4(p.sigmaB),
    compose: composeModel(p),
    reflections: reflectionsModel(p),
  }));
}

export function model(state: SceneState<Params>): Model {
  const { qa, ta, qb, tb, t, twist } = state.params;
  const path = pathModel(qa, ta, qb, tb);
  const sample = sampleAt(path, t, createSample());
  return {
    path,
    poses: posesModel(path),
    sample,
    helix: helixCoordinates(path, sample.point),
    speeds: speedsAt(path, t, { sclerp: 0, lerp: 0 }),
    blend: blendModel(twist),
  };
}

/** Where the view's i, j, k axes end and are named (step 1). */
const AXIS_TIPS: readonly Vec3[] = [
  [1.3, 0, 0],
  [0, 1.3, 0],
  [0, 0, 1.3],
];

/** A box round what the camera frames (the cube round the sphere that holds it). */
export interface Box {
  readonly min: [number, number, number];
  readonly max: [number, number, number];
}

/**
 * What the camera frames at a step: the bodies and paths that step shows (pure, from the model), as
 * the cube whose bounding sphere is the points' sphere (centre: the middle of their box; radius: the
 * farthest point plus its pad), so that the framing fits the figure and not its box's diagonal.
 */
export function extentOf(m: Model, step: number): Box {
  const p = m.path;
  const pts: number[] = [];
  const pads: number[] = [];
  const add = (x: ArrayLike<number>, pad: number): void => {
    pts.push(x[0], x[1], x[2]);
    pads.push(pad);
  };
  const pad = BODY_RADIUS;
  // The poses' names stand above their bodies: a little more room round A and B.
  add(p.ta, pad + 0.3);
  if (step === 1) {
    add([0, 0, 0], pad);
    // The i, j, k axes and their names at the origin.
    for (const tip of AXIS_TIPS) add(tip, 0.25);
  }
  if (step === 2) {
    add(p.tb, pad + 0.3);
    add(m.poses.compose.baPose.translation, pad);
    add(m.poses.compose.abPose.translation, pad);
  }
  if (step >= 3) {
    add(p.tb, pad + 0.3);
    // The marked point is on the body: its trail, grown by the body's size, holds the body on its way.
    const trails = step === 5 ? [p.trails.sclerp, p.trails.long] : [p.trails.sclerp, p.trails.lerp];
    for (const tr of trails) for (let k = 0; k < tr.length; k += 3) add(tr.subarray(k, k + 3), 0.75 * pad);
  }
  if (step === 3) {
    const w = p.trails.whole;
    for (let k = 0; k < w.length; k += 3) add(w.subarray(k, k + 3), 0.1);
    add(p.axisFrom, 0.2);
    add(p.axisTo, 0.2);
  }
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < pads.length; k++)
    for (let i = 0; i < 3; i++) {
      lo[i] = Math.min(lo[i], pts[3 * k + i] - pads[k]);
      hi[i] = Math.max(hi[i], pts[3 * k + i] + pads[k]);
    }
  const c = [0, 1, 2].map((i) => (lo[i] + hi[i]) / 2);
  let r = 0;
  for (let k = 0; k < pads.length; k++)
    r = Math.max(r, Math.hypot(pts[3 * k] - c[0], pts[3 * k + 1] - c[1], pts[3 * k + 2] - c[2]) + pads[k]);
  const half = r / Math.sqrt(3);
  return { min: [c[0] - half, c[1] - half, c[2] - half], max: [c[0] + half, c[1] + half, c[2] + half] };
}

/** The direction the camera looks from at steps 1 and 2: the front (+y, the F's face), right and above. */
const FRONT_DIR: readonly [number, number, number] = [0.45, 1, 0.5];

/**
 * The direction the camera looks from at a step (towards the framed box's centre), pure. Where the
 * motion is a screw (steps 3–5): from the side of the helix's middle, raised along the axis by about
 * 40°, so that the helix reads as a helix (its ends left and right, the climb upwards) and not edge-on.
 */
export function viewDirectionOf(m: Model, step: number): readonly [number, number, number] {
  const p = m.path;
  if (step < 3 || p.screw.angleRad < 0.05) return FRONT_DIR;
  const u = p.screw.axisDirection;
  const c = p.screw.axisPoint;
  const k = 3 * Math.floor(p.ts.length / 2);
  const x = p.trails.sclerp;
  const r = [x[k] - c[0], x[k + 1] - c[1], x[k + 2] - c[2]];
  const h = r[0] * u[0] + r[1] * u[1] + r[2] * u[2];
  const w = [r[0] - h * u[0], r[1] - h * u[1], r[2] - h * u[2]];
  const l = Math.hypot(w[0], w[1], w[2]);
  if (!(l > 1e-6)) return FRONT_DIR;
  // The axis upwards on screen: u or −u, whichever points up (+z).
  const up = u[2] < 0 ? -0.85 : 0.85;
  const d: [number, number, number] = [w[0] / l + up * u[0], w[1] / l + up * u[1], w[2] / l + up * u[2]];
  // Not straight down or up the z axis (the camera's up).
  return Math.abs(d[2]) / Math.hypot(d[0], d[1], d[2]) > 0.95 ? FRONT_DIR : d;
}

function arr(q: ArrayLike<number>): number[] {
  return Array.from(q, (x) => (x === 0 ? 0 : x));
}

function measureOf(b: BlendMeasure): Record<string, number> {
  return { jointArea: b.jointArea, minArea: b.minArea, minAreaX: b.minAreaX, volume: b.volume };
}

/** `derived` for `qlab:state`: plain JSON, every number finite (an infinite pitch is null). */
export function derive(snap: ScrewSnapshot): Record<string, unknown> {
  const m = snap.model;
  const { path: p, sample: s, poses } = m;
  const sc = p.screw;
  const kind =
    sc.angleRad > 0 ? (sc.slide !== 0 ? 'screw' : 'rotation') : sc.slide !== 0 ? 'translation' : 'identity';
  const c = poses.compose;
  return {
    quaternion: arr(s.pose.rotation),
    dualQuaternion: arr(s.sigma),
    poses: {
      a: { dualQuaternion: arr(p.sigmaA), matrix: arr(poses.matA) },
      b: { dualQuaternion: arr(p.sigmaB), matrix: arr(poses.matB) },
    },
    screw: {
      kind,
      delta: arr(p.delta),
      axisPoint: arr(sc.axisPoint),
      axisDirection: arr(sc.axisDirection),
      angleRad: sc.angleRad,
      angleDeg: (sc.angleRad * 180) / Math.PI,
      slide: sc.slide,
      pitch: Number.isFinite(sc.pitch) ? sc.pitch : null,
      planes: poses.reflections.planes.map((pl) => ({ normal: arr(pl.normal), offset: pl.offset })),
      reflectionsQuery: poses.reflections.query,
    },
    poseAt: {
      t: snap.params.t,
      rotation: arr(s.pose.rotation),
      translation: arr(s.pose.translation),
      dualQuaternion: arr(s.sigma),
      lerp: { rotation: arr(s.lerpRotation), translation: arr(s.lerpTranslation) },
      long: { rotation: arr(s.longPose.rotation), translation: arr(s.longPose.translation) },
    },
    path: {
      marker: arr(MARKER),
      point: arr(s.point),
      lerpPoint: arr(s.lerpPoint),
      longPoint: arr(s.longPoint),
      distanceToAxis: m.helix.distance,
      height: m.helix.height,
      angleRad: m.helix.angleRad,
      radius: p.radius,
      helixSpeed: p.helixSpeed,
      speed: { ...m.speeds },
      speedRange: { sclerp: arr(p.speedRange.sclerp), lerp: arr(p.speedRange.lerp) },
    },
    compose: {
      ba: arr(c.ba),
      ab: arr(c.ab),
      baTranslation: arr(c.baPose.translation),
      abTranslation: arr(c.abPose.translation),
      commute: c.commute,
      gap: c.gap,
    },
    sign: {
      dot: p.dot,
      flipped: p.flipped,
      minusB: arr(p.minusB),
      sameMotion: sameMotion(p.sigmaB, p.minusB),
      shortAngleRad: sc.angleRad,
      longAngleRad: p.longAngleRad,
    },
    blend: {
      twistDeg: m.blend.twistDeg,
      bone2: arr(m.blend.frame.bone2),
      jointSigma: arr(m.blend.jointSigma),
      lbs: measureOf(m.blend.lbs),
      dqs: measureOf(m.blend.dqs),
    },
  };
}
