/**
 * Euler and Tait–Bryan angles (Lecture 2.1 h; docs/lecture-notes.md W4, W6, §3.7, §4.6).
 *
 * The 12 sequences, named as in scipy: the letters name the axes in the order the elementary
 * rotations are applied. Lowercase = extrinsic (fixed axes), uppercase = intrinsic (moving axes).
 * - Tait–Bryan (three distinct axes): xyz, xzy, yxz, yzx, zxy, zyx.
 * - proper Euler (first axis = last): xyx, xzx, yxy, yzy, zxz, zyz.
 * Extrinsic 'abc' with [α, β, γ] is M = R_c(γ) R_b(β) R_a(α); intrinsic 'ABC' is
 * M = R_A(α) R_B(β) R_C(γ), i.e. intrinsic 'ABC' [α, β, γ] = extrinsic 'cba' [γ, β, α].
 * The default 'xyz' with [θ, φ, ψ] is M = roll(ψ)·pitch(φ)·yaw(θ) = Rz(ψ)Ry(φ)Rx(θ): this lab's
 * convention (the lecture leaves the order open; this one matches its matrices), yaw about x applied
 * first (the lecture's names, docs/lecture-notes.md W6). Each R_axis(α) is R_q of
 * q = (cos α/2, sin α/2 e_axis), counterclockwise by the right-hand rule.
 */
import { EULER_ORDERS } from './euler-orders';
import { mat3Mul } from './mat';
import { mul } from './quat';
import { GIMBAL_LOCK_RAD } from './tolerances';
import type { EulerAngles, EulerOrder, EulerResult, MutMat, MutQuat, Quat } from './types';

export { EULER_ORDERS };

interface Parsed {
  /** Axis indices (0 = x, 1 = y, 2 = z) in the order the letters name them. */
  readonly axes: readonly [number, number, number];
  readonly intrinsic: boolean;
}
const PARSED = new Map<string, Parsed>();
for (const o of EULER_ORDERS) {
  const l = o.toLowerCase();
  PARSED.set(o, {
    axes: [l.charCodeAt(0) - 120, l.charCodeAt(1) - 120, l.charCodeAt(2) - 120],
    intrinsic: o !== l,
  });
}

function parse(fn: string, order: string): Parsed {
  const p = PARSED.get(order);
  if (p === undefined)
    throw new RangeError(`${fn}: unknown Euler order ${JSON.stringify(order)}; use one of EULER_ORDERS`);
  return p;
}

function checkAngles(fn: string, angles: EulerAngles): void {
  if (!Number.isFinite(angles[0]) || !Number.isFinite(angles[1]) || !Number.isFinite(angles[2]))
    throw new RangeError(`${fn}: the angles must be finite numbers`);
}

const _e1: MutQuat = [0, 0, 0, 0];
const _e2: MutQuat = [0, 0, 0, 0];
const _e3: MutQuat = [0, 0, 0, 0];
function axisQuat(axis: number, angleRad: number, out: MutQuat): MutQuat {
  const h = 0.5 * angleRad;
  out[0] = Math.cos(h);
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[1 + axis] = Math.sin(h);
  return out;
}

const _m1 = new Float64Array(9);
const _m2 = new Float64Array(9);
const _m3 = new Float64Array(9);
/** The lecture's yaw/pitch/roll matrices Rx, Ry, Rz (Lecture 2.1 h). */
function axisMatrix(axis: number, angleRad: number, out: Float64Array): Float64Array {
  const c = Math.cos(angleRad);
  const s = Math.sin(angleRad);
  out.fill(0);
  const i = (axis + 1) % 3;
  const j = (axis + 2) % 3;
  out[axis * 4] = 1;
  out[i * 4] = c;
  out[j * 4] = c;
  out[j * 3 + i] = s;
  out[i * 3 + j] = -s;
  return out;
}

/**
 * The rotation matrix (3x3, row-major) of the Euler angles in `order` (default 'xyz'):
 * extrinsic 'abc' gives R_c(γ) R_b(β) R_a(α), intrinsic 'ABC' gives R_A(α) R_B(β) R_C(γ), with the
 * lecture's elementary matrices yaw = Rx, pitch = Ry, roll = Rz (Lecture 2.1 h). Default 'xyz' with
 * [θ, φ, ψ]: M = Rz(ψ) Ry(φ) Rx(θ).
 * @throws RangeError for an unknown order or non-finite angles.
 */
export function eulerMatrix3(angles: EulerAngles, order?: EulerOrder): number[];
export function eulerMatrix3<T extends MutMat>(angles: EulerAngles, order: EulerOrder | undefined, out: T): T;
export function eulerMatrix3<T extends MutMat>(angles: EulerAngles, order: EulerOrder = 'xyz', out?: T): T {
  const { axes, intrinsic } = parse('eulerMatrix3', order);
  checkAngles('eulerMatrix3', angles);
  axisMatrix(axes[0], angles[0], _m1);
  axisMatrix(axes[1], angles[1], _m2);
  axisMatrix(axes[2], angles[2], _m3);
  const o = (out ?? [0, 0, 0, 0, 0, 0, 0, 0, 0]) as T;
  if (intrinsic) {
    mat3Mul(_m2, _m3, _m2);
    mat3Mul(_m1, _m2, o);
  } else {
    mat3Mul(_m2, _m1, _m1);
    mat3Mul(_m3, _m1, o);
  }
  return o;
}

/**
 * The unit quaternion of the Euler angles in `order` (default 'xyz'): extrinsic 'abc' gives
 * q_c(γ) q_b(β) q_a(α), intrinsic 'ABC' gives q_A(α) q_B(β) q_C(γ), with q_e(α) = (cos α/2, sin α/2 e).
 * Default 'xyz' [θ, φ, ψ]: q = q_z(ψ) q_y(φ) q_x(θ) (docs/lecture-notes.md §0, "Euler angles"). Lecture 2.1 h,
 * Theorem 2.1; R_q = eulerMatrix3(angles, order).
 * @throws RangeError for an unknown order or non-finite angles.
 */
export function fromEuler(
  angles: EulerAngles,
  order: EulerOrder = 'xyz',
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  const { axes, intrinsic } = parse('fromEuler', order);
  checkAngles('fromEuler', angles);
  axisQuat(axes[0], angles[0], _e1);
  axisQuat(axes[1], angles[1], _e2);
  axisQuat(axes[2], angles[2], _e3);
  if (intrinsic) {
    mul(_e2, _e3, _e2);
    return mul(_e1, _e2, out);
  }
  mul(_e2, _e1, _e1);
  return mul(_e3, _e1, out);
}

function wrap(a: number): number {
  if (a < -Math.PI) return a + 2 * Math.PI;
  if (a > Math.PI) return a - 2 * Math.PI;
  return a;
}

/**
 * The Euler angles of the rotation R_q (any non-zero q; q and −q give the same) in `order`
 * (default 'xyz': [θ, φ, ψ] with R_q = Rz(ψ) Ry(φ) Rx(θ)). Direct from the quaternion, by the method of
 * Bernardes & Viollet (2022) that scipy uses: every angle is an atan2, so it stays accurate near the
 * lock (docs/lecture-notes.md §4.6: asin loses half the digits there). Ranges: the middle angle in [−π/2, π/2]
 * (Tait–Bryan) or [0, π] (proper Euler), the others in [−π, π].
 *
 * `gimbalLock` is true when the middle angle is within GIMBAL_LOCK_RAD = 1e-7 rad of its singular
 * value (±π/2 for Tait–Bryan, 0 or π for proper Euler; Lecture 2.1 h corrected, docs/lecture-notes.md W4): only a
 * sum or difference of the outer angles is then determined, and the FIRST angle is set to 0
 * (for 'xyz' at φ = ±π/2: θ = 0 and ψ carries ψ ∓ θ, ψ = atan2(−M01, M11)).
 * @throws RangeError for an unknown order, or a zero or non-finite q.
 */
export function toEuler(
  q: Quat,
  order: EulerOrder = 'xyz',
  out: EulerResult = { angles: [0, 0, 0], gimbalLock: false },
): EulerResult {
  const { axes, intrinsic } = parse('toEuler', order);
  const w = q[0];
  if (!(Number.isFinite(w) && Number.isFinite(q[1]) && Number.isFinite(q[2]) && Number.isFinite(q[3])))
    throw new RangeError('toEuler: the quaternion has a non-finite component');
  if (w === 0 && q[1] === 0 && q[2] === 0 && q[3] === 0)
    throw new RangeError('toEuler: the zero quaternion is not a rotation');
  // The method is written for extrinsic sequences; an intrinsic one is the reversed extrinsic one.
  const i = intrinsic ? axes[2] : axes[0];
  const j = axes[1];
  let k = intrinsic ? axes[0] : axes[2];
  const proper = i === k;
  if (proper) k = 3 - i - j;
  const sign = ((i - j) * (j - k) * (k - i)) / 2; // +1 for an even permutation, −1 for odd
  const qi = q[1 + i];
  const qj = q[1 + j];
  const qk = q[1 + k] * sign;
  let a: number, b: number, c: number, d: number;
  if (proper) {
    a = w;
    b = qi;
    c = qj;
    d = qk;
  } else {
    a = w - qj;
    b = qi + qk;
    c = qj + w;
    d = qk - qi;
  }
  let e1 = 2 * Math.atan2(Math.hypot(c, d), Math.hypot(a, b));
  const lockLow = Math.abs(e1) <= GIMBAL_LOCK_RAD;
  const lockHigh = Math.abs(e1 - Math.PI) <= GIMBAL_LOCK_RAD;
  const hs = Math.atan2(b, a);
  const hd = Math.atan2(d, c);
  const s2 = proper ? 1 : sign;
  let e0: number;
  let e2: number;
  if (lockLow) {
    // only e0 + s2·e2 = 2·hs is determined
    if (intrinsic) {
      e2 = 0;
      e0 = 2 * hs;
    } else {
      e0 = 0;
      e2 = 2 * hs * s2;
    }
  } else if (lockHigh) {
    // only s2·e2 − e0 = 2·hd is determined
    if (intrinsic) {
      e2 = 0;
      e0 = -2 * hd;
    } else {
      e0 = 0;
      e2 = 2 * hd * s2;
    }
  } else {
    e0 = hs - hd;
    e2 = (hs + hd) * s2;
  }
  if (!proper) e1 -= Math.PI / 2;
  e0 = wrap(e0);
  e1 = wrap(e1);
  e2 = wrap(e2);
  const r = out.angles;
  if (intrinsic) {
    r[0] = e2;
    r[1] = e1;
    r[2] = e0;
  } else {
    r[0] = e0;
    r[1] = e1;
    r[2] = e2;
  }
  out.gimbalLock = lockLow || lockHigh;
  return out;
}
