/**
 * The gimbal scene's model, pure (no three.js, no DOM): from the validated state to every number the
 * view, the panel, the derivation and `derived` show. All mathematics comes from src/math. The
 * angles arrive in degrees (URL, controls); they become radians here, once.
 */
import type { SceneState, Snapshot } from '../../kit/types';
import {
  angleBetween,
  eulerMatrix3,
  eulerRateDeterminant,
  eulerRateMatrix,
  eulerRateRank,
  eulerRatesFor,
  fromEuler,
  isGimbalLock,
  lockCombination,
  lockDistance,
  LOST_AXIS_REL,
  lostAxis,
  nearestLockAngle,
  parseEulerOrder,
  rotationMatrix3,
  toEuler,
  type EulerOrder,
  type EulerResult,
  type EulerSequence,
  type MutQuat,
} from '../../math';
import type { Params } from './params';

export const DEG = Math.PI / 180;

/**
 * The panel's "approaching the lock" warning starts when the middle angle is this close to its
 * singular value. A teaching threshold of this scene only (the lock itself is src/math's
 * GIMBAL_LOCK_RAD); it is not a figure from any spacecraft.
 */
export const NEAR_LOCK_DEG = 10;

/** The angle list's symbols by position (the lecture's letters: θ first, φ middle, ψ third). */
export const ANGLE_SYMBOLS = ['θ', 'φ', 'ψ'] as const;
export const ANGLE_TEX = ['\\theta', '\\varphi', '\\psi'] as const;
export const AXIS_NAMES = ['x', 'y', 'z'] as const;
/** The URL parameter of each angle of the list. */
export const ANGLE_PARAMS = ['yaw', 'pitch', 'roll'] as const;

export type Angles = [number, number, number];
export type AxisRates = Record<'x' | 'y' | 'z', number[] | null>;

/**
 * How a unit rotation rate about one world axis is made of the gimbal's three directions: its part
 * along the outer axis, along the middle ring's axis and along the lost axis. None depends on the
 * middle angle, so they hold at the lock too.
 */
export interface RateParts {
  readonly outer: number;
  readonly middle: number;
  readonly lost: number;
  /** No part along the lost axis: finite rates at every middle angle, the lock included. */
  readonly reachable: boolean;
  /** The angle rates (angle-list order), `null` where out of reach (only at the lock). */
  readonly rates: readonly (number | null)[];
}

export interface GimbalModel {
  readonly order: EulerOrder;
  readonly seq: EulerSequence;
  readonly anglesDeg: Angles;
  readonly anglesRad: Angles;
  /** fromEuler(anglesRad, order), as returned (scalar first). */
  readonly quaternion: MutQuat;
  /** eulerMatrix3(anglesRad, order), row-major. */
  readonly matrix3: number[];
  /** R_q's 3x3 block from the quaternion (equal to matrix3). */
  readonly rq: number[];
  /** Middle angle within GIMBAL_LOCK_RAD of its singular value (the same test as toEuler's flag). */
  readonly gimbalLock: boolean;
  readonly rank: 2 | 3;
  readonly determinant: number;
  readonly lockAngleDeg: number;
  readonly lockDistanceDeg: number;
  /** Within NEAR_LOCK_DEG of the lock (the panel's warning). */
  readonly nearLock: boolean;
  readonly lock: { sign: 1 | -1; combinationRad: number };
  /** The lock combination at the nearest lock (the same as `lock` when locked). */
  readonly lockAtNearest: { sign: 1 | -1; combinationRad: number };
  /** toEuler(quaternion, order): the angles recovered from the quaternion. */
  readonly recovered: EulerResult;
  /** The angular-velocity map J (row-major), ω = J α̇. */
  readonly rateMatrix: number[];
  /** The angle rates for a unit rotation rate about x, y and z (null where out of reach). */
  readonly ratesPerAxis: AxisRates;
  /** The same, part by part: which rates stay finite, for x, y and z. */
  readonly rateParts: readonly [RateParts, RateParts, RateParts];
  /** The lost axis ℓ = e_outer × (middle ring's axis), unit, world: lost at the lock (lostAxis). */
  readonly lostAxis: Angles;
  /** The middle ring's axis in the world, R_outer e_middle (J's middle column). */
  readonly middleAxis: Angles;
  /** The same angles in the other kind of the same letters (fixed ↔ moving axes): the reversed product. */
  readonly ghostOrder: EulerOrder;
  readonly ghostQuaternion: MutQuat;
  /** Rotation angle between the orientation and the ghost's. */
  readonly ghostAngleRad: number;
}

/** The order with the case swapped: 'xyz' ↔ 'XYZ'. The same angle list then multiplies in reverse. */
export function otherKind(order: EulerOrder): EulerOrder {
  const swapped = order === order.toLowerCase() ? order.toUpperCase() : order.toLowerCase();
  return swapped as EulerOrder;
}

const UNIT_OMEGA: readonly Angles[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

function rateParts(anglesRad: Angles, order: EulerOrder, seq: EulerSequence, m: Angles, l: Angles) {
  return UNIT_OMEGA.map((w, k): RateParts => {
    const rates = eulerRatesFor(w, anglesRad, order);
    const lost = l[k];
    return {
      outer: k === seq.outer.axis ? 1 : 0,
      middle: m[k],
      lost,
      reachable: Math.abs(lost) <= LOST_AXIS_REL,
      rates: rates.map((r) => (Number.isFinite(r) ? r : null)),
    };
  }) as [RateParts, RateParts, RateParts];
}

/** Everything the scene shows, built once per state by the shell. */
export function model(state: SceneState<Params>): GimbalModel {
  const { yaw, pitch, roll, order } = state.params;
  const seq = parseEulerOrder(order);
  const anglesDeg: Angles = [yaw, pitch, roll];
  const anglesRad: Angles = [yaw * DEG, pitch * DEG, roll * DEG];
  const quaternion = fromEuler(anglesRad, order);
  const ghostOrder = otherKind(order);
  const ghostQuaternion = fromEuler(anglesRad, ghostOrder);
  const lockAngleRad = nearestLockAngle(anglesRad[1], order);
  const lockDistanceDeg = lockDistance(anglesRad[1], order) / DEG;
  const gimbalLock = isGimbalLock(anglesRad, order);
  const lock = lockCombination(anglesRad, order);
  const rateMatrix = eulerRateMatrix(anglesRad, order);
  const middleAxis: Angles = [rateMatrix[1], rateMatrix[4], rateMatrix[7]];
  const lost = lostAxis(anglesRad, order) as Angles;
  const parts = rateParts(anglesRad, order, seq, middleAxis, lost);
  const ratesPerAxis = {} as AxisRates;
  AXIS_NAMES.forEach((name, k) => {
    const r = parts[k].rates;
    ratesPerAxis[name] = r.every((v) => v !== null) ? (r as number[]) : null;
  });
  return {
    order,
    seq,
    anglesDeg,
    anglesRad,
    quaternion,
    matrix3: eulerMatrix3(anglesRad, order),
    rq: rotationMatrix3(quaternion),
    gimbalLock,
    rank: eulerRateRank(anglesRad, order),
    determinant: eulerRateDeterminant(anglesRad, order),
    lockAngleDeg: lockAngleRad / DEG,
    lockDistanceDeg,
    nearLock: lockDistanceDeg <= NEAR_LOCK_DEG,
    lock,
    lockAtNearest: gimbalLock ? lock : lockCombination([anglesRad[0], lockAngleRad, anglesRad[2]], order),
    recovered: toEuler(quaternion, order),
    rateMatrix,
    ratesPerAxis,
    rateParts: parts,
    lostAxis: lost,
    middleAxis,
    ghostOrder,
    ghostQuaternion,
    ghostAngleRad: angleBetween(quaternion, ghostQuaternion),
  };
}

/** 'ψ − θ' or 'ψ + θ': the one combination of the outer and inner angles that matters at the lock. */
export function lockExpression(
  m: GimbalModel,
  lock: { sign: 1 | -1 } = m.lockAtNearest,
  tex = false,
): string {
  const sym = tex ? ANGLE_TEX : ANGLE_SYMBOLS;
  const o = sym[m.seq.outer.angleIndex];
  const i = sym[m.seq.inner.angleIndex];
  const op = lock.sign < 0 ? (tex ? '-' : '−') : '+';
  return `${o} ${op} ${i}`;
}

/** What `qlab:state` reports as `derived` (plain JSON). */
export function derive(snap: Snapshot<Params, GimbalModel>): Record<string, unknown> {
  const m = snap.model;
  const ring = (g: { angleIndex: 0 | 1 | 2; axis: number }) => ({
    axis: AXIS_NAMES[g.axis],
    angle: ANGLE_SYMBOLS[g.angleIndex],
    param: ANGLE_PARAMS[g.angleIndex],
  });
  return {
    order: m.order,
    intrinsic: m.seq.intrinsic,
    proper: m.seq.proper,
    anglesDeg: m.anglesDeg,
    anglesRad: m.anglesRad,
    quaternion: [...m.quaternion],
    matrix3: [...m.matrix3],
    gimbalLock: m.gimbalLock,
    rank: m.rank,
    determinant: m.determinant,
    lockAngleDeg: m.lockAngleDeg,
    lockDistanceDeg: m.lockDistanceDeg,
    nearLock: m.nearLock,
    lockCombination: {
      expression: lockExpression(m, m.lock),
      sign: m.lock.sign,
      valueDeg: m.lock.combinationRad / DEG,
    },
    recovered: {
      anglesDeg: m.recovered.angles.map((a) => a / DEG),
      anglesRad: [...m.recovered.angles],
      gimbalLock: m.recovered.gimbalLock,
    },
    rateMatrix: [...m.rateMatrix],
    ratesPerUnitOmega: m.ratesPerAxis,
    rateParts: { x: m.rateParts[0], y: m.rateParts[1], z: m.rateParts[2] },
    lostAxis: m.lostAxis,
    gimbals: { outer: ring(m.seq.outer), middle: ring(m.seq.middle), inner: ring(m.seq.inner) },
    ghost: {
      order: m.ghostOrder,
      quaternion: [...m.ghostQuaternion],
      angleBetweenDeg: m.ghostAngleRad / DEG,
    },
  };
}
