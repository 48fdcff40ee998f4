/**
 * Euler angle rates and angular velocity: the map whose rank drops at the gimbal lock
 * (Lecture 2.1 h; docs/lecture-notes.md W4 and §4.6).
 *
 * An order names the axes in the order the elementary rotations are applied, as `fromEuler` and
 * scipy do: lowercase for fixed (extrinsic) axes, uppercase for moving (intrinsic) axes, e.g. `'xyz'`
 * (this lab's M = Rz(ψ)·Ry(φ)·Rx(θ) with angles [θ, φ, ψ], matching the lecture's matrices) or `'ZXZ'`. Both kinds give one matrix
 * product of three elementary rotations,
 *
 *   M = R_outer(α_outer) · R_middle(α_middle) · R_inner(α_inner),
 *
 * and this product is exactly a physical gimbal: the outer ring turns about a fixed axis, the middle
 * ring is pivoted in the outer one, the inner ring in the middle one, and the body rides the inner
 * ring. For an extrinsic order `abc` with angles [t1, t2, t3], M = R_c(t3) R_b(t2) R_a(t1): the outer
 * ring is the axis applied LAST (c, angle index 2) and the inner ring the axis applied first (a,
 * index 0). For an intrinsic order `ABC`, M = R_A(t1) R_B(t2) R_C(t3): the outer ring is the first
 * letter (index 0). The middle angle is always index 1.
 *
 * Differentiating M(t) gives the angular velocity in the fixed (space) frame,
 *
 *   ω = α̇_outer e_outer + α̇_middle R_outer e_middle + α̇_inner R_outer R_middle e_inner = J α̇.
 *
 * det J = ε(order) cos(α_middle) for Tait–Bryan orders (three distinct axes; ε the sign of the
 * permutation of xyz that the order names) and ±sin(α_middle) for proper Euler orders (first axis =
 * third): the lock is at a middle angle of ±π/2, respectively 0 or π, and only there (docs/lecture-notes.md W4:
 * the lecture's "any of the angles" is an erratum). J's first two columns are always orthogonal, so
 * its rank is 3 or 2, never less.
 *
 * Pure: no three.js, no DOM. Conventions as in types.ts (row-major matrices acting on columns,
 * radians). Functions take an optional `out` last, which they write and return.
 */
import * as quat from './quat';
import { GIMBAL_LOCK_RAD, LOST_AXIS_REL } from './tolerances';
import type { MutMat, MutQuat, MutVec3, Quat, Vec3 } from './types';

// A module-local binding of the product: a dev-server or test transform turns an imported binding
// into a getter call on every use.
const { mul } = quat;

/** 0 = x (i), 1 = y (j), 2 = z (k). */
export type AxisIndex = 0 | 1 | 2;

/** One gimbal of the nesting: which angle of the list drives it, and its axis. */
export interface GimbalAxis {
  /** Index into the angle list [t1, t2, t3]. */
  readonly angleIndex: 0 | 1 | 2;
  readonly axis: AxisIndex;
}

/** An Euler order, parsed. */
export interface EulerSequence {
  readonly order: string;
  /** The axes in the order the elementary rotations are applied (the order's letters). */
  readonly axes: readonly [AxisIndex, AxisIndex, AxisIndex];
  /** Uppercase order: moving axes. */
  readonly intrinsic: boolean;
  /** First axis = third axis (e.g. zxz): lock at a middle angle of 0 or π; else Tait–Bryan, ±π/2. */
  readonly proper: boolean;
  /** +1 or −1: the sign of the permutation (o, m, i) of (x, y, z) for Tait–Bryan orders; 0 for proper ones. */
  readonly parity: -1 | 0 | 1;
  /** The gimbal nesting of M = R_outer · R_middle · R_inner. */
  readonly outer: GimbalAxis;
  readonly middle: GimbalAxis;
  readonly inner: GimbalAxis;
}

const AXIS_OF: Readonly<Record<string, AxisIndex>> = { x: 0, y: 1, z: 2 };
const cache = new Map<string, EulerSequence>();

/**
 * Parses an order name (three letters from xyz, all lowercase or all uppercase, no two adjacent
 * letters equal: the 24 names of EULER_ORDERS).
 * @throws RangeError for anything else.
 */
export function parseEulerOrder(order: string): EulerSequence {
  const hit = cache.get(order);
  if (hit) return hit;
  if (typeof order !== 'string' || !/^(?:[xyz]{3}|[XYZ]{3})$/.test(order))
    throw new RangeError(
      `parseEulerOrder: "${String(order).slice(0, 8)}" is not an Euler order (three letters of xyz, all lowercase or all uppercase)`,
    );
  const lower = order.toLowerCase();
  const axes = [AXIS_OF[lower[0]], AXIS_OF[lower[1]], AXIS_OF[lower[2]]] as [AxisIndex, AxisIndex, AxisIndex];
  if (axes[0] === axes[1] || axes[1] === axes[2])
    throw new RangeError(`parseEulerOrder: "${order}" repeats an axis in adjacent places`);
  const intrinsic = order !== lower;
  const proper = axes[0] === axes[2];
  // Extrinsic abc: M = R_c R_b R_a (outer = last applied). Intrinsic ABC: M = R_A R_B R_C.
  const outer: GimbalAxis = intrinsic ? { angleIndex: 0, axis: axes[0] } : { angleIndex: 2, axis: axes[2] };
  const middle: GimbalAxis = { angleIndex: 1, axis: axes[1] };
  const inner: GimbalAxis = intrinsic ? { angleIndex: 2, axis: axes[2] } : { angleIndex: 0, axis: axes[0] };
  const parity = proper ? 0 : levi(outer.axis, middle.axis, inner.axis);
  const seq: EulerSequence = Object.freeze({ order, axes, intrinsic, proper, parity, outer, middle, inner });
  cache.set(order, seq);
  return seq;
}

/** ε_abc for a permutation of (0, 1, 2). */
function levi(a: number, b: number, c: number): -1 | 1 {
  return (a + 1) % 3 === b && (b + 1) % 3 === c ? 1 : -1;
}

/** v rotated by `angleRad` about coordinate axis `axis` (right-hand rule), written to out. */
function rotateAboutAxis(axis: AxisIndex, angleRad: number, v: Vec3, out: MutVec3): MutVec3 {
  const c = Math.cos(angleRad);
  const s = Math.sin(angleRad);
  const x = v[0],
    y = v[1],
    z = v[2];
  if (axis === 0) {
    out[0] = x;
    out[1] = c * y - s * z;
    out[2] = s * y + c * z;
  } else if (axis === 1) {
    out[0] = c * x + s * z;
    out[1] = y;
    out[2] = -s * x + c * z;
  } else {
    out[0] = c * x - s * y;
    out[1] = s * x + c * y;
    out[2] = z;
  }
  return out;
}

function unit(axis: AxisIndex, out: MutVec3): MutVec3 {
  out[0] = axis === 0 ? 1 : 0;
  out[1] = axis === 1 ? 1 : 0;
  out[2] = axis === 2 ? 1 : 0;
  return out;
}

const _a: MutVec3 = [0, 0, 0];
const _b: MutVec3 = [0, 0, 0];

function checkAngles(fn: string, anglesRad: Vec3): void {
  if (!(Number.isFinite(anglesRad[0]) && Number.isFinite(anglesRad[1]) && Number.isFinite(anglesRad[2])))
    throw new RangeError(`${fn}: the angles must be finite numbers (radians)`);
}

/**
 * The world (space-frame) directions of the three gimbal axes for these angles, as columns of a
 * row-major 3x3 in the ANGLE LIST's order: column j is the axis that angle j turns about, so
 * ω = J α̇ (see the file's comment). Column `outer` is the fixed axis e_outer, column 1 is
 * R_outer e_middle, column `inner` is R_outer R_middle e_inner. Lecture 2.1 h).
 * @throws RangeError for a bad order or non-finite angles.
 */
export function eulerRateMatrix<T extends MutMat = number[]>(
  anglesRad: Vec3,
  order: string = 'xyz',
  out?: T,
): T {
  const seq = parseEulerOrder(order);
  checkAngles('eulerRateMatrix', anglesRad);
  const o = (out ?? [0, 0, 0, 0, 0, 0, 0, 0, 0]) as T;
  const ao = anglesRad[seq.outer.angleIndex];
  const am = anglesRad[1];
  // Outer column: the fixed axis.
  unit(seq.outer.axis, _a);
  setColumn(o, seq.outer.angleIndex, _a);
  // Middle column: R_outer e_middle.
  rotateAboutAxis(seq.outer.axis, ao, unit(seq.middle.axis, _a), _b);
  setColumn(o, 1, _b);
  // Inner column: R_outer R_middle e_inner.
  rotateAboutAxis(seq.middle.axis, am, unit(seq.inner.axis, _a), _b);
  rotateAboutAxis(seq.outer.axis, ao, _b, _a);
  setColumn(o, seq.inner.angleIndex, _a);
  return o;
}

function setColumn(m: MutMat, c: number, v: Vec3): void {
  m[c] = v[0];
  m[3 + c] = v[1];
  m[6 + c] = v[2];
}

/**
 * det J of `eulerRateMatrix`, in closed form: ε(order)·cos(α_middle) for Tait–Bryan orders
 * (cos φ for this lab's 'xyz'), and +sin(α_middle) (extrinsic) or −sin(α_middle) (intrinsic) for
 * proper Euler orders. Zero exactly at the gimbal lock. Lecture 2.1 h), docs/lecture-notes.md W4.
 */
export function eulerRateDeterminant(anglesRad: Vec3, order: string = 'xyz'): number {
  const seq = parseEulerOrder(order);
  checkAngles('eulerRateDeterminant', anglesRad);
  const b = anglesRad[1];
  if (!seq.proper) {
    // ε of the named order: for extrinsic it is (inner, middle, outer), for intrinsic (outer, middle, inner).
    const eps = seq.intrinsic ? seq.parity : -seq.parity;
    return eps * Math.cos(b);
  }
  return seq.intrinsic ? -Math.sin(b) : Math.sin(b);
}

/** The middle angle's singular value nearest to `middleRad`: ±π/2 (+ kπ) for Tait–Bryan, kπ for proper orders. */
export function nearestLockAngle(middleRad: number, order: string = 'xyz'): number {
  const seq = parseEulerOrder(order);
  const shift = seq.proper ? 0 : Math.PI / 2;
  return shift + Math.PI * Math.round((middleRad - shift) / Math.PI);
}

/**
 * How far, in radians, the middle angle is from its nearest singular value (in [0, π/2]). The lock
 * is declared (here and in `toEuler`) when this is at most GIMBAL_LOCK_RAD.
 */
export function lockDistance(middleRad: number, order: string = 'xyz'): number {
  if (!Number.isFinite(middleRad)) throw new RangeError('lockDistance: the middle angle must be finite');
  return Math.abs(middleRad - nearestLockAngle(middleRad, order));
}

/** True when the middle angle is within `tolRad` (default GIMBAL_LOCK_RAD, toEuler's) of its singular value. */
export function isGimbalLock(
  anglesRad: Vec3,
  order: string = 'xyz',
  tolRad: number = GIMBAL_LOCK_RAD,
): boolean {
  checkAngles('isGimbalLock', anglesRad);
  return lockDistance(anglesRad[1], order) <= tolRad;
}

/**
 * The rank of J: 3 away from the lock, 2 at it (within `tolRad` of the singular middle angle, the
 * same test as `isGimbalLock`). It is never below 2: e_outer ⊥ R_outer e_middle always.
 */
export function eulerRateRank(
  anglesRad: Vec3,
  order: string = 'xyz',
  tolRad: number = GIMBAL_LOCK_RAD,
): 2 | 3 {
  return isGimbalLock(anglesRad, order, tolRad) ? 2 : 3;
}

const _m: MutVec3 = [0, 0, 0];
const _n: MutVec3 = [0, 0, 0];
const _l: MutVec3 = [0, 0, 0];

/**
 * The angle rates α̇ (in the angle list's order) with J α̇ = ω, for the angular velocity ω (space
 * frame, rad per unit time). Solved in the orthonormal frame of J's outer column e_o, its middle
 * column m = R_outer e_middle and the lost axis ℓ = e_o × m (`lostAxis`). The inner column
 * n = R_outer R_middle e_inner has no part along m (e_inner ⊥ e_middle), so n = n_o e_o + n_ℓ ℓ with
 * |n_ℓ| = |det J|, and
 *
 *   α̇_inner = (ω·ℓ) / n_ℓ,   α̇_middle = ω·m,   α̇_outer = ω·e_o − n_o α̇_inner.
 *
 * Only ω's component along the lost axis is divided by det J: the rates for a rotation about the
 * outer axis or about the middle ring's axis are finite at every middle angle, the lock included (in
 * this lab's xyz, ω = e_z needs ψ̇ = 1, θ̇ = φ̇ = 0 always), and the middle rate ω·m is always finite.
 * Near the lock the outer and inner rates of the lost component grow like 1/|det J|.
 *
 * At the lock (isGimbalLock) n_ℓ is 0: an ω with no component along ℓ (within LOST_AXIS_REL·|ω|) is
 * reached with α̇_inner = 0, the whole turn about e_o going to the outer ring (the limit of the
 * same formula as the middle angle approaches the lock); for any other ω the outer and inner rates
 * are NaN (unbounded, with a sign that depends on the side the lock is approached from) and the
 * middle rate is ω·m. Lecture 2.1 h), docs/lecture-notes.md W4.
 * @throws RangeError for a bad order or non-finite angles.
 */
export function eulerRatesFor(
  omega: Vec3,
  anglesRad: Vec3,
  order: string = 'xyz',
  out: MutVec3 = [0, 0, 0],
): MutVec3 {
  const seq = parseEulerOrder(order);
  checkAngles('eulerRatesFor', anglesRad);
  const ao = anglesRad[seq.outer.angleIndex];
  // m = R_outer e_middle, n = R_outer R_middle e_inner, ℓ = e_o × m.
  rotateAboutAxis(seq.outer.axis, ao, unit(seq.middle.axis, _a), _m);
  rotateAboutAxis(seq.middle.axis, anglesRad[1], unit(seq.inner.axis, _a), _b);
  rotateAboutAxis(seq.outer.axis, ao, _b, _n);
  lostAxis(anglesRad, order, _l);
  const wx = omega[0],
    wy = omega[1],
    wz = omega[2];
  const wo = omega[seq.outer.axis];
  const wm = wx * _m[0] + wy * _m[1] + wz * _m[2];
  const wl = wx * _l[0] + wy * _l[1] + wz * _l[2];
  const no = _n[seq.outer.axis];
  const nl = _n[0] * _l[0] + _n[1] * _l[1] + _n[2] * _l[2];
  let inner: number;
  if (!isGimbalLock(anglesRad, order)) inner = wl / nl;
  else inner = Math.abs(wl) <= LOST_AXIS_REL * Math.hypot(wx, wy, wz) ? 0 : NaN;
  out[seq.inner.angleIndex] = inner;
  out[1] = wm;
  out[seq.outer.angleIndex] = wo - no * inner;
  return out;
}

const _A: MutVec3 = [0, 0, 0];
const _B: MutVec3 = [0, 0, 0];
const _ang: MutVec3 = [0, 0, 0];

/**
 * `eulerRatesFor` at `count` middle angles, the outer and inner angles those of `anglesRad` (its
 * middle angle is not read): the rates for `middleRad[s]` at out[3s], out[3s + 1], out[3s + 2], in the
 * angle list's order. The same numbers, for a curve of many samples (the gimbal scene's rate plot):
 * what does not depend on the middle angle (e_o, m, ℓ and the two vectors n is made of) is found
 * once, and the loop calls no function, so an engine that has not optimised it yet boxes no number.
 * With e_inner ⊥ e_middle, n(α_m) = R_outer R_middle(α_m) e_inner = cos α_m · R_outer e_inner +
 * sin α_m · R_outer (e_middle × e_inner) (Rodrigues' formula).
 * @throws RangeError for a bad order, non-finite angles, or a `count` the arrays do not hold.
 */
export function eulerRatesAlongMiddle(
  omega: Vec3,
  anglesRad: Vec3,
  order: string,
  middleRad: ArrayLike<number>,
  count: number,
  out: Float64Array,
): Float64Array {
  const seq = parseEulerOrder(order);
  const oi = seq.outer.angleIndex;
  const ii = seq.inner.angleIndex;
  if (!(Number.isFinite(anglesRad[oi]) && Number.isFinite(anglesRad[ii])))
    throw new RangeError(
      'eulerRatesAlongMiddle: the outer and inner angles must be finite numbers (radians)',
    );
  if (!Number.isInteger(count) || count < 0 || count > middleRad.length || out.length < 3 * count)
    throw new RangeError('eulerRatesAlongMiddle: count must be a whole number the arrays hold');
  const oa = seq.outer.axis;
  const ao = anglesRad[oi];
  // ℓ depends on the outer angle alone (lostAxis reads no other).
  _ang[0] = anglesRad[0];
  _ang[1] = 0;
  _ang[2] = anglesRad[2];
  lostAxis(_ang, order, _l);
  const lx = _l[0];
  const ly = _l[1];
  const lz = _l[2];
  rotateAboutAxis(oa, ao, unit(seq.middle.axis, _a), _m);
  rotateAboutAxis(oa, ao, unit(seq.inner.axis, _a), _A);
  unit(seq.middle.axis, _a);
  unit(seq.inner.axis, _b);
  _n[0] = _a[1] * _b[2] - _a[2] * _b[1];
  _n[1] = _a[2] * _b[0] - _a[0] * _b[2];
  _n[2] = _a[0] * _b[1] - _a[1] * _b[0];
  rotateAboutAxis(oa, ao, _n, _B);
  const wx = omega[0];
  const wy = omega[1];
  const wz = omega[2];
  const wo = omega[oa];
  const wm = wx * _m[0] + wy * _m[1] + wz * _m[2];
  const wl = wx * lx + wy * ly + wz * lz;
  const lostAtLock = Math.abs(wl) <= LOST_AXIS_REL * Math.hypot(wx, wy, wz) ? 0 : NaN;
  const al = _A[0] * lx + _A[1] * ly + _A[2] * lz;
  const bl = _B[0] * lx + _B[1] * ly + _B[2] * lz;
  const ao_ = _A[oa];
  const bo = _B[oa];
  const shift = seq.proper ? 0 : Math.PI / 2;
  for (let s = 0; s < count; s++) {
    const am = middleRad[s];
    if (!Number.isFinite(am))
      throw new RangeError('eulerRatesAlongMiddle: the middle angles must be finite numbers (radians)');
    const c = Math.cos(am);
    const sn = Math.sin(am);
    // isGimbalLock: within GIMBAL_LOCK_RAD of the nearest singular middle angle (nearestLockAngle).
    const lock = shift + Math.PI * Math.round((am - shift) / Math.PI);
    const inner = Math.abs(am - lock) <= GIMBAL_LOCK_RAD ? lostAtLock : wl / (c * al + sn * bl);
    out[3 * s + ii] = inner;
    out[3 * s + 1] = wm;
    out[3 * s + oi] = wo - (c * ao_ + sn * bo) * inner;
  }
  return out;
}

/**
 * The lost axis: the unit world direction e_outer × R_outer e_middle, perpendicular to J's outer and
 * middle columns (which are always orthogonal unit vectors). At the lock the inner column is ±e_outer,
 * so this is the direction about which no rate of the three angles can turn the body; away from it,
 * the only direction whose rates grow like 1/|det J| (`eulerRatesFor`). Lecture 2.1 h), docs/lecture-notes.md W4.
 */
export function lostAxis(anglesRad: Vec3, order: string = 'xyz', out: MutVec3 = [0, 0, 0]): MutVec3 {
  const seq = parseEulerOrder(order);
  checkAngles('lostAxis', anglesRad);
  rotateAboutAxis(seq.outer.axis, anglesRad[seq.outer.angleIndex], unit(seq.middle.axis, _a), _b);
  unit(seq.outer.axis, _a);
  const x = _a[1] * _b[2] - _a[2] * _b[1];
  const y = _a[2] * _b[0] - _a[0] * _b[2];
  const z = _a[0] * _b[1] - _a[1] * _b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/**
 * At the lock only one combination of the outer and inner angles matters:
 * M = R_outer(α_outer + s·α_inner) R_middle(α_middle), with s = e_outer · R_middle e_inner = ±1.
 * For this lab's 'xyz' at φ = +π/2, s = −1 (only ψ − θ matters); at φ = −π/2, s = +1 (ψ + θ).
 * Away from the lock `sign` is still the sign of e_outer · R_middle e_inner (1 when it is 0) and
 * `combinationRad` is α_outer + sign·α_inner, but the orientation then depends on both angles.
 * Lecture 2.1 h), docs/lecture-notes.md W4.
 */
export function lockCombination(
  anglesRad: Vec3,
  order: string = 'xyz',
): { sign: 1 | -1; combinationRad: number } {
  const seq = parseEulerOrder(order);
  checkAngles('lockCombination', anglesRad);
  rotateAboutAxis(seq.middle.axis, anglesRad[1], unit(seq.inner.axis, _a), _b);
  const d = _b[seq.outer.axis];
  const sign: 1 | -1 = d < 0 ? -1 : 1;
  return {
    sign,
    combinationRad: anglesRad[seq.outer.angleIndex] + sign * anglesRad[seq.inner.angleIndex],
  };
}

/**
 * The quaternion's rate for the angular velocity ω (space frame): q̇ = ½ (0, ω) q. Its length is
 * ½|ω||q| whatever the orientation: the quaternion has no lock. Lecture 2.2.
 */
export function quaternionRate(omega: Vec3, q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  // ½ (0, ω) q = (0, ω/2) q: halving is exact.
  _w[1] = 0.5 * omega[0];
  _w[2] = 0.5 * omega[1];
  _w[3] = 0.5 * omega[2];
  return mul(_w, q, out);
}
/** (0, ω/2) for quaternionRate (allocation-free). */
const _w: MutQuat = [0, 0, 0, 0];
