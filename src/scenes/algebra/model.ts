/**
 * The algebra scene's numbers: everything the view, the panel, the derivation and `derive` show,
 * computed by src/math from the state (one source of truth; nothing here is mathematics of its own).
 * Pure. Naming, the same in every step: p = (p₀, x), q = (q₀, y).
 */
import {
  add,
  conj,
  inverse,
  leftMatrix,
  mat3Det,
  mul,
  norm,
  normalize,
  rightMatrix,
  rotate,
  rotationMatrix4,
  scale,
  toAxisAngle,
  vec3Cross,
  vec3Dot,
} from '../../math';
import type { AxisAngle, MutQuat, MutVec3, Quat, Vec3 } from '../../math/types';
import type { SceneState, Snapshot } from '../../kit/types';
import type { Params, UNITS } from './params';

export type Unit = (typeof UNITS)[number];

export const UNIT_QUAT: Readonly<Record<Unit, Quat>> = {
  '1': [1, 0, 0, 0],
  i: [0, 1, 0, 0],
  j: [0, 0, 1, 0],
  k: [0, 0, 0, 1],
};

/**
 * What the view draws for one pair p, q: filled in place by `fillFrame` (no allocation), so that an
 * animation from one pair to another can draw every frame from its own numbers.
 */
export interface Frame {
  readonly p: MutQuat;
  readonly q: MutQuat;
  /** The vector parts x of p and y of q, x×y, and the vector parts of pq, qp and p + q. */
  readonly x: MutVec3;
  readonly y: MutVec3;
  readonly cross: MutVec3;
  readonly pq: MutQuat;
  readonly qp: MutQuat;
  readonly sum: MutQuat;
  /** q/|q| as a rotation: axis n, angle θ in [0, 2π] (the polar form), and R_q(x) = q x q⁻¹. */
  readonly turn: AxisAngle;
  readonly rx: MutVec3;
}

export function newFrame(): Frame {
  return {
    p: [1, 0, 0, 0],
    q: [1, 0, 0, 0],
    x: [0, 0, 0],
    y: [0, 0, 0],
    cross: [0, 0, 0],
    pq: [1, 0, 0, 0],
    qp: [1, 0, 0, 0],
    sum: [2, 0, 0, 0],
    turn: { axis: [1, 0, 0], angleRad: 0 },
    rx: [0, 0, 0],
  };
}

/** Fills `out` for the pair p, q (q ≠ 0), allocating nothing. */
export function fillFrame(p: Quat, q: Quat, out: Frame): Frame {
  for (let c = 0; c < 4; c++) {
    out.p[c] = p[c];
    out.q[c] = q[c];
  }
  for (let c = 0; c < 3; c++) {
    out.x[c] = p[c + 1];
    out.y[c] = q[c + 1];
  }
  vec3Cross(out.x, out.y, out.cross);
  mul(p, q, out.pq);
  mul(q, p, out.qp);
  add(p, q, out.sum);
  toAxisAngle(q, out.turn);
  rotate(q, out.x, out.rx);
  return out;
}

export interface Model {
  /** The view's numbers (x, y, x×y, pq, qp, p + q, the polar form, R_q(x)). */
  frame: Frame;
  p: Quat;
  q: Quat;
  /** Vector parts: x of p, y of q. */
  x: Vec3;
  y: Vec3;
  pq: Quat;
  qp: Quat;
  /** p + q and 2p (ℍ as the real vector space ℝ⁴). */
  sum: Quat;
  twoP: Quat;
  /** pq − qp = (0, 2 x×y). */
  diff: Quat;
  cross: Vec3;
  dotXY: number;
  normP: number;
  normQ: number;
  normPQ: number;
  qBar: Quat;
  qqBar: Quat;
  qInv: Quat;
  /** q̄ p̄ (= conj(pq)). */
  qBarpBar: Quat;
  qSq: Quat;
  /** q/|q| and its polar form (angle in [0, 2π]). */
  qUnit: Quat;
  axis: Vec3;
  angleRad: number;
  /** L_q, D_q, R_q (with its 1/|q|²), row-major 4x4; Â the lower-right 3x3 block of R_q. */
  Lq: number[];
  Dq: number[];
  Rq: number[];
  Ahat: number[];
  detA: number;
  /** R_q applied to the pure part of p: q x q⁻¹. */
  Rx: Vec3;
  /** The pure quaternions (0, x), (0, y) and their products (property 6). */
  xy: Quat;
  yx: Quat;
  u1: Unit;
  u2: Unit;
  unitProduct: Quat;
}

export type AlgebraSnapshot = Snapshot<Params, Model>;

export function model(state: SceneState<Params>): Model {
  const { p, q, u1, u2 } = state.params;
  const frame = fillFrame(p, q, newFrame());
  const { x, y, pq, qp } = frame;
  const qBar = conj(q);
  const Rq = rotationMatrix4(q);
  const Ahat = [Rq[5], Rq[6], Rq[7], Rq[9], Rq[10], Rq[11], Rq[13], Rq[14], Rq[15]];
  const px: Quat = [0, x[0], x[1], x[2]];
  const qy: Quat = [0, y[0], y[1], y[2]];
  return {
    frame,
    p,
    q,
    x,
    y,
    pq,
    qp,
    sum: frame.sum,
    twoP: scale(p, 2),
    diff: add(pq, scale(qp, -1)),
    cross: frame.cross,
    dotXY: vec3Dot(x, y),
    normP: norm(p),
    normQ: norm(q),
    normPQ: norm(pq),
    qBar,
    qqBar: mul(q, qBar),
    qInv: inverse(q),
    qBarpBar: mul(qBar, conj(p)),
    qSq: mul(q, q),
    qUnit: normalize(q),
    axis: frame.turn.axis,
    angleRad: frame.turn.angleRad,
    Lq: leftMatrix(q),
    Dq: rightMatrix(q),
    Rq,
    Ahat,
    detA: mat3Det(Ahat),
    Rx: frame.rx,
    xy: mul(px, qy),
    yx: mul(qy, px),
    u1,
    u2,
    unitProduct: mul(UNIT_QUAT[u1], UNIT_QUAT[u2]),
  };
}

/** A unit quaternion ±1, ±i, ±j, ±k as text (for the table, the view and the readout). */
export function unitName(u: Quat): string {
  const names = ['1', 'i', 'j', 'k'];
  for (let c = 0; c < 4; c++) {
    if (u[c] === 1) return names[c];
    if (u[c] === -1) return `−${names[c]}`;
  }
  return '?';
}

/** The values `qlab:state` reports as `derived`. */
export function derive(snap: AlgebraSnapshot): Record<string, unknown> {
  const m = snap.model;
  return {
    quaternion: [...m.qUnit],
    p: [...m.p],
    q: [...m.q],
    pq: [...m.pq],
    qp: [...m.qp],
    pqMinusQp: [...m.diff],
    norms: { p: m.normP, q: m.normQ, pq: m.normPQ },
    qConjugate: [...m.qBar],
    qInverse: [...m.qInv],
    Lq: [...m.Lq],
    Dq: [...m.Dq],
    Rq: [...m.Rq],
    axis: [...m.axis],
    angleDeg: (m.angleRad * 180) / Math.PI,
    cross: [...m.cross],
    minusDot: -m.dotXY,
    unitProduct: { u1: m.u1, u2: m.u2, product: unitName(m.unitProduct) },
  };
}
