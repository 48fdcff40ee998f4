/**
 * Step 6 of the `screw` scene, pure (no three.js, no DOM): a bar skinned to two bones, blended two
 * ways. The bar lies along x from the root (the origin) to 2L, a tube of RING points round each of
 * STATIONS cross-sections, closed by two caps. Bone 1 (the root's half) does not move; bone 2 turns
 * by the `twist` about the bar's axis and then bends by BEND_DEG about the y axis through the joint
 * J = (L, 0, 0): M₂ x = R₂ (x − J) + J, i.e. σ₂ = q₂ + ε ½ (J − R₂ J) q₂ (a dual part, since J is off
 * the origin). Each point has the weight w of bone 2 (0 near the root, 1 near the tip, ½ at the joint,
 * a smoothstep between) and is moved by
 *   linear blend skinning (LBS):      x' = ((1 − w) M₁ + w M₂) x   (M₁ = I), an average of matrices;
 *   dual-quaternion skinning (DQS):   x' = σ(x), σ = ((1 − w) σ₁ + w σ₂) / ‖(1 − w) σ₁ + w σ₂‖,
 * Kavan et al. 2007. At twist 180° the LBS cross-section at the joint is ½ (x + R₂ x): the points
 * (L, y, z) all land on one line, its area 0 (the "candy wrapper"); DQS moves each cross-section
 * rigidly (one σ per station), so its area stays the rest area exactly.
 *
 * `blendAt` writes both deformed bars into preallocated buffers (the frame loop calls it); the measures
 * (each cross-section's area, the volume of the closed mesh) are in `blendModel`, memoised by twist.
 */
import {
  dualQuatFromRotationTranslation,
  dualQuatNormalize,
  dualQuatTransformPoint,
  fromAxisAngle,
  mul,
  rotate,
  type DualQuat,
  type MutDualQuat,
  type MutQuat,
  type MutVec3,
  type Quat,
  type Vec3,
} from '../../math';
import { memo } from './model-path';

/** Half the bar's length (the joint's x) and its radius, in world units. */
export const BAR_HALF = 1.5;
export const BAR_RADIUS = 0.36;
/** Cross-sections along the bar (odd: the middle one is at the joint) and points round each. */
export const STATIONS = 41;
export const RING = 32;
/** The fixed bend of bone 2 about the y axis through the joint, in degrees (the tip rises). */
export const BEND_DEG = 30;
/** Half the width of the blend zone round the joint (the weight goes 0 → 1 over 2 · this). */
const BLEND_HALF = 0.55 * BAR_HALF;
/** Ring points per stripe (the bar's 4 dark stripes show the twist). */
const STRIPE = RING / 8;

export const JOINT: Vec3 = [BAR_HALF, 0, 0];
const JOINT_STATION = (STATIONS - 1) / 2;

/** The bar's rest mesh: what both blends deform. */
export interface BarRig {
  /** Vertices: STATIONS rings of RING points, then the two caps' centres (root, tip). */
  readonly vertexCount: number;
  readonly rest: Float32Array;
  /** Bone 2's weight of each vertex. */
  readonly weights: Float64Array;
  /** Triangles, outward faces counter-clockwise; those from `stripeStart` on are the stripes. */
  readonly index: Uint16Array;
  readonly stripeStart: number;
  /** The rest cross-section's area (the regular RING-gon) and the rest volume of the closed mesh. */
  readonly restArea: number;
  readonly restVolume: number;
}

function weightAt(x: number): number {
  const u = Math.min(1, Math.max(0, (x - (BAR_HALF - BLEND_HALF)) / (2 * BLEND_HALF)));
  return u * u * (3 - 2 * u);
}

function vertex(i: number, j: number): number {
  return i * RING + (j % RING);
}

function createRig(): BarRig {
  const vertexCount = STATIONS * RING + 2;
  const rest = new Float32Array(3 * vertexCount);
  const weights = new Float64Array(vertexCount);
  for (let i = 0; i < STATIONS; i++) {
    const x = (2 * BAR_HALF * i) / (STATIONS - 1);
    for (let j = 0; j < RING; j++) {
      const phi = (2 * Math.PI * j) / RING;
      const v = vertex(i, j);
      rest[3 * v] = x;
      rest[3 * v + 1] = BAR_RADIUS * Math.cos(phi);
      rest[3 * v + 2] = BAR_RADIUS * Math.sin(phi);
      weights[v] = weightAt(x);
    }
  }
  const c0 = STATIONS * RING;
  const c1 = c0 + 1;
  rest[3 * c1] = 2 * BAR_HALF;
  weights[c0] = 0;
  weights[c1] = 1;
  const plain: number[] = [];
  const stripes: number[] = [];
  for (let i = 0; i + 1 < STATIONS; i++)
    for (let j = 0; j < RING; j++) {
      const a = vertex(i, j);
      const b = vertex(i + 1, j);
      const c = vertex(i + 1, j + 1);
      const d = vertex(i, j + 1);
      (Math.floor(j / STRIPE) % 2 === 1 ? stripes : plain).push(a, d, c, a, c, b);
    }
  for (let j = 0; j < RING; j++) {
    plain.push(c0, vertex(0, j + 1), vertex(0, j));
    plain.push(c1, vertex(STATIONS - 1, j), vertex(STATIONS - 1, j + 1));
  }
  const index = Uint16Array.from([...plain, ...stripes]);
  const rig = {
    vertexCount,
    rest,
    weights,
    index,
    stripeStart: plain.length,
    restArea: 0,
    restVolume: 0,
  };
  rig.restArea = ringArea(rest, JOINT_STATION);
  rig.restVolume = meshVolume(rig, rest);
  return rig;
}

/** The area of cross-section i of a deformed bar: |½ Σ p_j × p_{j+1}| (exact for a planar ring). */
export function ringArea(xyz: ArrayLike<number>, i: number): number {
  let ax = 0;
  let ay = 0;
  let az = 0;
  for (let j = 0; j < RING; j++) {
    const p = 3 * vertex(i, j);
    const q = 3 * vertex(i, j + 1);
    ax += xyz[p + 1] * xyz[q + 2] - xyz[p + 2] * xyz[q + 1];
    ay += xyz[p + 2] * xyz[q] - xyz[p] * xyz[q + 2];
    az += xyz[p] * xyz[q + 1] - xyz[p + 1] * xyz[q];
  }
  return 0.5 * Math.hypot(ax, ay, az);
}

/** The volume of the closed mesh, Σ a·(b × c)/6 over its outward triangles. */
export function meshVolume(rig: Pick<BarRig, 'index'>, xyz: ArrayLike<number>): number {
  let v = 0;
  const ix = rig.index;
  for (let k = 0; k < ix.length; k += 3) {
    const a = 3 * ix[k];
    const b = 3 * ix[k + 1];
    const c = 3 * ix[k + 2];
    v +=
      xyz[a] * (xyz[b + 1] * xyz[c + 2] - xyz[b + 2] * xyz[c + 1]) +
      xyz[a + 1] * (xyz[b + 2] * xyz[c] - xyz[b] * xyz[c + 2]) +
      xyz[a + 2] * (xyz[b] * xyz[c + 1] - xyz[b + 1] * xyz[c]);
  }
  return v / 6;
}

/** The bar, made once (plain data). */
export const RIG: BarRig = createRig();

/** What `blendAt` writes: bone 2's motion and both deformed bars (flat x, y, z per vertex). */
export interface BlendFrame {
  readonly bone2: MutDualQuat;
  readonly lbs: Float32Array;
  readonly dqs: Float32Array;
}

export function createBlendFrame(): BlendFrame {
  return {
    bone2: [1, 0, 0, 0, 0, 0, 0, 0],
    lbs: new Float32Array(3 * RIG.vertexCount),
    dqs: new Float32Array(3 * RIG.vertexCount),
  };
}

const BEND_AXIS: Vec3 = [0, -1, 0];
const TWIST_AXIS: Vec3 = [1, 0, 0];
const _qt: MutQuat = [1, 0, 0, 0];
const _qb: MutQuat = [1, 0, 0, 0];
const _q2: MutQuat = [1, 0, 0, 0];
const _t2: MutVec3 = [0, 0, 0];
const _s: MutDualQuat = [1, 0, 0, 0, 0, 0, 0, 0];
const _x: MutVec3 = [0, 0, 0];
const _y: MutVec3 = [0, 0, 0];

/** Bone 2's rotation q₂ = q_bend q_twist (twist first) and its dual quaternion, into `out`. */
export function bone2At(twistRad: number, out: MutDualQuat): MutDualQuat {
  fromAxisAngle(TWIST_AXIS, twistRad, _qt);
  fromAxisAngle(BEND_AXIS, (BEND_DEG * Math.PI) / 180, _qb);
  mul(_qb, _qt, _q2);
  // M₂ x = R₂ (x − J) + J: the translation J − R₂ J.
  rotate(_q2, JOINT, _t2);
  for (let i = 0; i < 3; i++) _t2[i] = JOINT[i] - _t2[i];
  return dualQuatFromRotationTranslation(_q2, _t2, out);
}

/** The DQS blend of identity and σ₂ with weight w, normalised, into `out` (σ₂ with a0 ≥ 0). */
export function dqsBlend(bone2: DualQuat, w: number, out: MutDualQuat): MutDualQuat {
  const g = bone2[0] < 0 ? -w : w;
  for (let i = 0; i < 8; i++) out[i] = g * bone2[i] + (i === 0 ? 1 - w : 0);
  return dualQuatNormalize(out, out);
}

/** Both blends of the bar at this twist (radians), into `out`. Allocation-free. */
export function blendAt(twistRad: number, out: BlendFrame): BlendFrame {
  const s2 = bone2At(twistRad, out.bone2);
  const rest = RIG.rest;
  let lastW = NaN;
  for (let v = 0; v < RIG.vertexCount; v++) {
    const w = RIG.weights[v];
    if (w !== lastW) {
      dqsBlend(s2, w, _s);
      lastW = w;
    }
    _x[0] = rest[3 * v];
    _x[1] = rest[3 * v + 1];
    _x[2] = rest[3 * v + 2];
    dualQuatTransformPoint(s2, _x, _y);
    for (let i = 0; i < 3; i++) out.lbs[3 * v + i] = (1 - w) * _x[i] + w * _y[i];
    dualQuatTransformPoint(_s, _x, _y);
    for (let i = 0; i < 3; i++) out.dqs[3 * v + i] = _y[i];
  }
  return out;
}

/** How one blend keeps the bar: cross-section areas and the volume, as shares of the rest bar's. */
export interface BlendMeasure {
  /** The area at the joint (w = ½) over the rest area. */
  readonly jointArea: number;
  /** The smallest cross-section's area over the rest area, and where it is (x along the rest bar). */
  readonly minArea: number;
  readonly minAreaX: number;
  /** The volume of the closed mesh over the rest volume. */
  readonly volume: number;
  /** Each station's area over the rest area (STATIONS values, root to tip). */
  readonly areas: Float64Array;
}

export interface BlendModel {
  readonly twistDeg: number;
  /** The state's bars (what the view shows when nothing moves). */
  readonly frame: BlendFrame;
  /** Bone 2's matrix part: the rotation q₂ and the translation J − R₂ J. */
  readonly bone2Rotation: Quat;
  readonly bone2Translation: Vec3;
  /** The DQS blend at the joint, w = ½. */
  readonly jointSigma: DualQuat;
  readonly lbs: BlendMeasure;
  readonly dqs: BlendMeasure;
}

function measure(xyz: Float32Array): BlendMeasure {
  const areas = new Float64Array(STATIONS);
  let minArea = Infinity;
  let minAreaX = 0;
  for (let i = 0; i < STATIONS; i++) {
    areas[i] = ringArea(xyz, i) / RIG.restArea;
    if (areas[i] < minArea) {
      minArea = areas[i];
      minAreaX = RIG.rest[3 * vertex(i, 0)];
    }
  }
  return {
    jointArea: areas[JOINT_STATION],
    minArea,
    minAreaX,
    volume: meshVolume(RIG, xyz) / RIG.restVolume,
    areas,
  };
}

function buildBlend(twistDeg: number): BlendModel {
  const frame = blendAt((twistDeg * Math.PI) / 180, createBlendFrame());
  const s2 = frame.bone2;
  const jointSigma = dqsBlend(s2, 0.5, [1, 0, 0, 0, 0, 0, 0, 0]);
  const q2: Quat = [s2[0], s2[1], s2[2], s2[3]];
  const t2 = rotate(q2, JOINT);
  return {
    twistDeg,
    frame,
    bone2Rotation: q2,
    bone2Translation: [JOINT[0] - t2[0], JOINT[1] - t2[1], JOINT[2] - t2[2]],
    jointSigma,
    lbs: measure(frame.lbs),
    dqs: measure(frame.dqs),
  };
}

const blendMemo = memo<BlendModel>(8);

/** The blends at this twist, in degrees (memoised: a drag or a live tick reuses them). */
export function blendModel(twistDeg: number): BlendModel {
  return blendMemo(String(twistDeg), () => buildBlend(twistDeg));
}
