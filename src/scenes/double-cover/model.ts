/**
 * The scene's model: the validated state read into numbers, pure (no three.js, no DOM), built once
 * per state by the shell. Every number the view, the panel, the derivation and `derive` show comes
 * from here, and everything here comes from src/math.
 */
import type { SceneState, Snapshot } from '../../kit/types';
import { rotationMatrix3, stereographic, type MutQuat, type MutVec3, type Vec3 } from '../../math';
import {
  antipode,
  beltUntwistable,
  polarQuatDeg,
  stereographicParts,
  TWO_TURNS_DEG,
  unitAxis,
  type StereographicParts,
} from '../../math/double-cover';
import { PARAMS, type Params } from './params';

export interface DoubleCoverModel {
  /** The unit vector u along the axis. */
  readonly u: MutVec3;
  /** True when the axis could not be used (unitAxis refused it) and the default was taken. */
  readonly axisFellBack: boolean;
  readonly angleDeg: number;
  readonly angleRad: number;
  /** q = (cos θ/2, sin θ/2 u), exact at whole multiples of 180°. */
  readonly q: MutQuat;
  /** −q. */
  readonly minusQ: MutQuat;
  /** p(q) = x/(1 + a0), null at infinity (q = −1). */
  readonly p: MutVec3 | null;
  /** p(−q), null at infinity (q = 1). */
  readonly pMinus: MutVec3 | null;
  readonly pNorm: number | null;
  readonly pMinusNorm: number | null;
  /** |p(q)|·|p(−q)| (1 for every q ≠ ±1), null when one of them is at infinity. */
  readonly normProduct: number | null;
  /** R_q and R_−q, 3x3 row-major, each computed from its own quaternion. */
  readonly R: number[];
  readonly RMinus: number[];
  /** max |R_q − R_−q| entry (0 up to rounding). */
  readonly matrixDiff: number;
  readonly partsQ: StereographicParts;
  /** Whether the belt can be untwisted with the body still: θ a whole multiple of 720° (0 or 720). */
  readonly untwistable: boolean;
  /** The belt trick's progress τ ∈ [0, 1] in effect (0 unless θ = 720°). */
  readonly untwist: number;
}

export type DoubleCoverSnapshot = Snapshot<Params, DoubleCoverModel>;

/**
 * A projected point, or null when it is not finite. Within ~1e-154 of the pole, |x|² underflows in
 * src/math's accurate form and the point comes back as ±Infinity or NaN: that is "at infinity" too.
 */
function finiteOrNull(p: MutVec3 | null): MutVec3 | null {
  return p && Number.isFinite(p[0]) && Number.isFinite(p[1]) && Number.isFinite(p[2]) ? p : null;
}

function norm3(v: Vec3): number {
  return Math.hypot(v[0], v[1], v[2]);
}

/** u for the axis; the default axis (with `fellBack`) when unitAxis refuses it (a RangeError). */
function axisOf(axis: Vec3): { u: MutVec3; fellBack: boolean } {
  try {
    return { u: unitAxis(axis), fellBack: false };
  } catch (err) {
    if (!(err instanceof RangeError)) throw err;
    return { u: unitAxis(PARAMS.axis.default), fellBack: true };
  }
}

/** The model of a state (the shell calls it once per state). */
export function model(state: SceneState<Params>): DoubleCoverModel {
  const { axis, angle: angleDeg } = state.params;
  const { u, fellBack } = axisOf(axis);
  const q = polarQuatDeg(u, angleDeg);
  const minusQ = antipode(q);
  const p = finiteOrNull(stereographic(q));
  const pMinus = finiteOrNull(stereographic(minusQ));
  const pNorm = p ? norm3(p) : null;
  const pMinusNorm = pMinus ? norm3(pMinus) : null;
  const R = rotationMatrix3(q);
  const RMinus = rotationMatrix3(minusQ);
  let matrixDiff = 0;
  for (let i = 0; i < 9; i++) matrixDiff = Math.max(matrixDiff, Math.abs(R[i] - RMinus[i]));
  return {
    u,
    axisFellBack: fellBack,
    angleDeg,
    angleRad: (angleDeg * Math.PI) / 180,
    q,
    minusQ,
    p,
    pMinus,
    pNorm,
    pMinusNorm,
    normProduct: pNorm !== null && pMinusNorm !== null ? pNorm * pMinusNorm : null,
    R,
    RMinus,
    matrixDiff,
    partsQ: stereographicParts(q),
    untwistable: beltUntwistable(angleDeg),
    // At 0° there is no twist to undo; at 720° the belt trick's progress is a state of its own.
    untwist: angleDeg === TWO_TURNS_DEG ? state.params.untwist : 0,
  };
}

/**
 * The angle that makes −q the current quaternion: θ ± 360° (the same rotation, the other lift),
 * kept in [0, 720]: "use −q" moves the belt's twist by a full turn and leaves the body where it is.
 */
export function antipodeAngleDeg(angleDeg: number): number {
  const half = TWO_TURNS_DEG / 2;
  return angleDeg < half ? angleDeg + half : angleDeg - half;
}

/** Which of the two points is at infinity, if either. */
export function atInfinity(m: DoubleCoverModel): 'q' | '-q' | null {
  if (m.p === null) return 'q';
  if (m.pMinus === null) return '-q';
  return null;
}

/** The plain-JSON values of `qlab:state`'s `derived`. */
export function derive(snap: DoubleCoverSnapshot): Record<string, unknown> {
  const m = snap.model;
  return {
    quaternion: [...m.q],
    antipode: [...m.minusQ],
    projected: m.p ? [...m.p] : null,
    projectedAntipode: m.pMinus ? [...m.pMinus] : null,
    axis: [...m.u],
    axisFellBack: m.axisFellBack,
    angleDeg: m.angleDeg,
    angleRad: m.angleRad,
    rotationMatrix: [...m.R],
    rotationMatrixAntipode: [...m.RMinus],
    normProduct: m.normProduct,
    atInfinity: atInfinity(m),
    beltUntwistable: m.untwistable,
    untwist: m.untwist,
  };
}
