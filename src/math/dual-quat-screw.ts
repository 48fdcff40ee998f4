/**
 * The screw of a unit dual quaternion (Chasles, Lecture 2.1 g with docs/lecture-notes.md W5), its
 * powers and ScLERP, and the dual quaternion of an even number of reflections (Lecture 2.1 c, e).
 * Conventions: see dual-quat.ts (σ = a + ε b as [a0..a3, b0..b3], unit: |a| = 1, a·b = 0).
 *
 * The screw in Plücker form: the axis is the line û = u + ε m (u unit, moment m = p × u for any point
 * p of the axis; p = u × m is its point nearest the origin), the dual angle is θ̂ = θ + ε h (h the
 * slide along u), and σ = cos(θ̂/2) + sin(θ̂/2) û, i.e.
 *   a = (cos θ/2, sin θ/2 u),  b = (−(h/2) sin θ/2, (h/2) cos θ/2 u + sin θ/2 m),
 * the motion T(x) = R(x − p) + p + h u. Powers scale the dual angle: σ^τ = cos(τθ̂/2) + sin(τθ̂/2) û,
 * the same axis, τθ and τh.
 */
import { type DualQuat, type MutDualQuat, assertUnitDualQuat, dualQuatConj, dualQuatMul } from './dual-quat';
import { ISOMETRY_EPS } from './tolerances';
import type { MutVec3, Plane, ScrewParams, SlerpOptions } from './types';
import { hypot3 } from './vec3';

/**
 * Chasles' screw of a rigid motion, T(x) = R(x − p) + p + h u (Lecture 2.1 g, docs/lecture-notes.md
 * W5), as `dualQuatToScrew` returns it: every field filled, so it can be written in place.
 * - rotation or screw: `angleRad` θ in (0, π] (u chosen so), `axisDirection` u unit, `axisPoint`
 *   p ⊥ u (the point of the axis nearest the origin), `slide` h signed along u, `pitch` h/θ (length
 *   per radian; 0 for a rotation).
 * - pure translation by t: θ = 0, u = t/|t|, p = the origin (every line along t is an axis; this one
 *   is the nearest), h = |t|, pitch = Infinity.
 * - identity: θ = 0, u = [1, 0, 0] (any axis; as toAxisAngle), p = the origin, h = 0, pitch = 0.
 * Assignable to ScrewParams (screwMatrix takes it); screwOf differs only in the degenerate cases,
 * where it gives null for the point (translation) or for point and direction (identity).
 */
export interface DualQuatScrew {
  angleRad: number;
  axisDirection: MutVec3;
  axisPoint: MutVec3;
  slide: number;
  pitch: number;
}

/**
 * Below this rotation angle θ (radians) `dualQuatToScrew` reports a pure translation, and below this
 * translation length the identity: the value of ISOMETRY_EPS, so that it agrees with screwOf and
 * classifyIsometry (a rotation by 1e-7 rad is still a rotation). Only the report uses it: pow and
 * sclerp do not switch to a translation (they divide by sin(θ/2) only when it is not 0, and the
 * quotient sin(τθ/2)/sin(θ/2) is accurate for small θ, θ coming from atan2).
 */
export const DUAL_QUAT_ZERO_EPS = ISOMETRY_EPS;

/**
 * Below this angle x (radians, 2⁻²⁶), sin x / x rounds to 1 in float64 (x²/6 is under half an ulp
 * of 1). Where the half-angle φ of σ and τφ are both below it, `dualQuatPow` takes the quotient
 * sin(τφ)/sin φ as τ instead of dividing: the same value to rounding, and no loss when φ is so small
 * (subnormal) that sin(τφ) underflows.
 */
export const DUAL_QUAT_SINC_ONE_RAD = 2 ** -26;

const ZERO_EPS = DUAL_QUAT_ZERO_EPS;
const SINC_ONE = DUAL_QUAT_SINC_ONE_RAD;

// Scratch (module level, never returned).
const _c: MutDualQuat = [0, 0, 0, 0, 0, 0, 0, 0];
const _e: MutDualQuat = [0, 0, 0, 0, 0, 0, 0, 0];

const newDualQuat = (): MutDualQuat => [0, 0, 0, 0, 0, 0, 0, 0];
const newScrew = (): DualQuatScrew => ({
  angleRad: 0,
  axisDirection: [0, 0, 0],
  axisPoint: [0, 0, 0],
  slide: 0,
  pitch: 0,
});

function set3(o: MutVec3, x: number, y: number, z: number): void {
  o[0] = x;
  o[1] = y;
  o[2] = z;
}

/**
 * The screw of the unit σ (see DualQuatScrew for the fields and the degenerate cases), of the
 * representative with a0 ≥ 0 (σ and −σ are one motion): θ = 2·atan2(|x|, a0) (accurate at every
 * angle, unlike 2·acos a0, which is 0 below θ ≈ 1e-8), u = x/|x|, h = 2(a0 y·u − |x| b0) (no
 * division, accurate near 0 and π), m = y⊥/|x| and p = u × m = (x × y)/|x|², for a = (a0, x),
 * b = (b0, y). θ below DUAL_QUAT_ZERO_EPS is a translation by t = 2 b ā.
 * @throws RangeError unless σ is a finite unit dual quaternion.
 */
export function dualQuatToScrew(s: DualQuat, out: DualQuatScrew = newScrew()): DualQuatScrew {
  assertUnitDualQuat('dualQuatToScrew', s);
  const g = s[0] < 0 ? -1 : 1;
  const a0 = g * s[0];
  const a1 = g * s[1];
  const a2 = g * s[2];
  const a3 = g * s[3];
  const b0 = g * s[4];
  const b1 = g * s[5];
  const b2 = g * s[6];
  const b3 = g * s[7];
  const sn = hypot3(a1, a2, a3);
  const theta = 2 * Math.atan2(sn, a0);
  if (theta <= ZERO_EPS) {
    // t = 2 b ā = 2 (a0 y − b0 x + x × y)
    const t0 = 2 * (a0 * b1 - b0 * a1 + (a2 * b3 - a3 * b2));
    const t1 = 2 * (a0 * b2 - b0 * a2 + (a3 * b1 - a1 * b3));
    const t2 = 2 * (a0 * b3 - b0 * a3 + (a1 * b2 - a2 * b1));
    const tl = hypot3(t0, t1, t2);
    out.angleRad = 0;
    set3(out.axisPoint, 0, 0, 0);
    if (tl <= ZERO_EPS) {
      set3(out.axisDirection, 1, 0, 0);
      out.slide = 0;
      out.pitch = 0;
    } else {
      set3(out.axisDirection, t0 / tl, t1 / tl, t2 / tl);
      out.slide = tl;
      out.pitch = Infinity;
    }
    return out;
  }
  const u0 = a1 / sn;
  const u1 = a2 / sn;
  const u2 = a3 / sn;
  const h = 2 * (a0 * (b1 * u0 + b2 * u1 + b3 * u2) - sn * b0);
  const k = 1 / (sn * sn);
  set3(out.axisDirection, u0, u1, u2);
  set3(out.axisPoint, k * (a2 * b3 - a3 * b2), k * (a3 * b1 - a1 * b3), k * (a1 * b2 - a2 * b1));
  out.angleRad = theta;
  out.slide = h;
  out.pitch = h / theta;
  return out;
}

/**
 * The unit dual quaternion of the screw motion T(x) = R(x − p) + p + h u (θ = `angleRad` about u,
 * right-hand rule, then h = `slide` along u): σ = cos(θ̂/2) + sin(θ̂/2) û with m = p × u, i.e.
 * a = (cos θ/2, sin θ/2 u), b = (−(h/2) sin θ/2, (h/2) cos θ/2 u + sin θ/2 m) (the file's header).
 * Takes a DualQuatScrew or a ScrewParams (screwOf's): a null `axisPoint` is the origin, a null
 * `axisDirection` (with θ = h = 0) the identity; a non-unit direction is normalised; p need not be ⊥ u;
 * `pitch` is not read. The inverse of dualQuatToScrew up to σ ↔ −σ; the dual quaternion of screwMatrix.
 * @throws RangeError for a non-finite field, a zero direction, or a null direction with θ or h ≠ 0.
 */
export function dualQuatFromScrew(
  screw: ScrewParams | DualQuatScrew,
  out: MutDualQuat = newDualQuat(),
): MutDualQuat {
  const fn = 'dualQuatFromScrew';
  const { angleRad, axisDirection: dir, axisPoint: p, slide } = screw;
  if (!Number.isFinite(angleRad) || !Number.isFinite(slide))
    throw new RangeError(`${fn}: the angle and the slide must be finite`);
  if (dir === null) {
    if (angleRad !== 0 || slide !== 0)
      throw new RangeError(`${fn}: a non-zero angle or slide needs an axisDirection`);
    for (let i = 0; i < 8; i++) out[i] = i === 0 ? 1 : 0;
    return out;
  }
  const l = hypot3(dir[0], dir[1], dir[2]);
  if (!(l > 0 && l < Infinity)) throw new RangeError(`${fn}: axisDirection is the zero vector or not finite`);
  const u0 = dir[0] / l;
  const u1 = dir[1] / l;
  const u2 = dir[2] / l;
  const p0 = p === null ? 0 : p[0];
  const p1 = p === null ? 0 : p[1];
  const p2 = p === null ? 0 : p[2];
  if (!Number.isFinite(p0 + p1 + p2)) throw new RangeError(`${fn}: axisPoint is not finite`);
  const c = Math.cos(0.5 * angleRad);
  const sn = Math.sin(0.5 * angleRad);
  const hh = 0.5 * slide;
  out[0] = c;
  out[1] = sn * u0;
  out[2] = sn * u1;
  out[3] = sn * u2;
  out[4] = -hh * sn;
  out[5] = hh * c * u0 + sn * (p1 * u2 - p2 * u1);
  out[6] = hh * c * u1 + sn * (p2 * u0 - p0 * u2);
  out[7] = hh * c * u2 + sn * (p0 * u1 - p1 * u0);
  return out;
}

/**
 * σ^τ for a unit σ as given (no flip): with φ = θ/2 = atan2(|x|, a0) in [0, π], u = x/|x|,
 * h/2 = a0 y·u − |x| b0 and k = sin(τφ)/sin φ (sin φ = |x|, never 0 here; τ where φ and τφ are
 * below DUAL_QUAT_SINC_ONE_RAD):
 *   a' = (cos τφ, k x),  b' = (−τ(h/2) sin τφ, τ(h/2) cos(τφ) u + k (y − (y·u) u)).
 * |x| = 0 and a0 > 0 (a translation): σ^τ = 1 + ε τ b. |x| = 0 and a0 < 0 (the full turn −1 + ε y,
 * reached only by sclerp without the short way): the turn by 2πτ about u = y/|y| (about [1, 0, 0]
 * for y = 0, slerp's choice of circle), sliding τ h. Reads σ fully before writing `out`.
 */
function powOf(s: DualQuat, tau: number, out: MutDualQuat): MutDualQuat {
  const a0 = s[0];
  const a1 = s[1];
  const a2 = s[2];
  const a3 = s[3];
  const b0 = s[4];
  const b1 = s[5];
  const b2 = s[6];
  const b3 = s[7];
  const sn = hypot3(a1, a2, a3);
  const phi = Math.atan2(sn, a0);
  const tp = tau * phi;
  const ct = Math.cos(tp);
  const st = Math.sin(tp);
  if (sn === 0 && a0 > 0) {
    out[0] = 1;
    out[1] = 0;
    out[2] = 0;
    out[3] = 0;
    out[4] = tau * b0;
    out[5] = tau * b1;
    out[6] = tau * b2;
    out[7] = tau * b3;
    return out;
  }
  let u0: number;
  let u1: number;
  let u2: number;
  let k: number;
  if (sn === 0) {
    const yl = hypot3(b1, b2, b3);
    u0 = yl === 0 ? 1 : b1 / yl;
    u1 = yl === 0 ? 0 : b2 / yl;
    u2 = yl === 0 ? 0 : b3 / yl;
    k = 0; // y ∥ u: the k terms vanish
  } else {
    u0 = a1 / sn;
    u1 = a2 / sn;
    u2 = a3 / sn;
    k = phi < SINC_ONE && Math.abs(tp) < SINC_ONE ? tau : st / sn;
  }
  const yu = b1 * u0 + b2 * u1 + b3 * u2;
  const th = tau * (a0 * yu - sn * b0); // τ h/2
  out[0] = ct;
  out[1] = st * u0;
  out[2] = st * u1;
  out[3] = st * u2;
  out[4] = -th * st;
  out[5] = th * ct * u0 + k * (b1 - yu * u0);
  out[6] = th * ct * u1 + k * (b2 - yu * u1);
  out[7] = th * ct * u2 + k * (b3 - yu * u2);
  return out;
}

/**
 * σ^τ, the motion σ done τ times: the same screw axis, τ times the angle and τ times the slide
 * (σ^τ = cos(τθ̂/2) + sin(τθ̂/2) û, the file's header), on the short way: σ is first replaced by −σ
 * when a0 < 0 (one motion, θ in [0, π]; not on the tie a0 = 0). No division by sin(θ/2) when it is 0
 * (a pure translation, σ^τ = 1 + ε τ b) and no Taylor branch; θ from atan2. τ outside [0, 1]
 * extrapolates along the screw.
 * @throws RangeError unless σ is a finite unit dual quaternion and τ is finite.
 */
export function dualQuatPow(s: DualQuat, tau: number, out: MutDualQuat = newDualQuat()): MutDualQuat {
  assertUnitDualQuat('dualQuatPow', s);
  if (!Number.isFinite(tau)) throw new RangeError(`dualQuatPow: the exponent is not finite (${tau})`);
  const g = s[0] < 0 ? -1 : 1;
  for (let i = 0; i < 8; i++) _e[i] = g * s[i];
  return powOf(_e, tau, out);
}

/**
 * Screw linear interpolation: σ_t = σ0 (σ̄0 σ1)^t, the motion from σ0 to σ1 along one screw axis at
 * constant speed (angle and slide linear in t; the world-frame step σ_t σ̄0 = (σ1 σ̄0)^t). With no
 * translation it is SLERP (Lecture 2.2); Kavan et al. 2007.
 * - `shortestArc` (default true): σ1 is replaced by −σ1 when a0·a1 < 0 (real parts, ℝ⁴ dot; not on
 *   the tie), so the relative turn is at most π (σ and −σ are one motion), as slerp does for q.
 * - Exact ends: t = 0 returns a copy of σ0, t = 1 of the (possibly flipped) σ1.
 * - Equal rotations (a pure translation between the ends) divide by nothing: the path is the
 *   straight line; σ1 = −σ0 gives the constant σ0; without the short way, σ1 = −σ0 turns once
 *   about the body's [1, 0, 0] (slerp's circle through qs·i) and −σ0 + ε y about y.
 * @throws RangeError unless both ends are finite unit dual quaternions and t is finite.
 */
export function sclerp(
  s0: DualQuat,
  s1: DualQuat,
  t: number,
  options?: SlerpOptions,
  out: MutDualQuat = newDualQuat(),
): MutDualQuat {
  assertUnitDualQuat('sclerp', s0, 'the first end');
  assertUnitDualQuat('sclerp', s1, 'the second end');
  if (!Number.isFinite(t)) throw new RangeError(`sclerp: t is not finite (${t})`);
  const flip =
    (options === undefined || options.shortestArc !== false) &&
    s0[0] * s1[0] + s0[1] * s1[1] + s0[2] * s1[2] + s0[3] * s1[3] < 0;
  const g = flip ? -1 : 1;
  for (let i = 0; i < 8; i++) _e[i] = g * s1[i];
  if (t === 0) {
    for (let i = 0; i < 8; i++) out[i] = s0[i];
    return out;
  }
  if (t === 1) {
    for (let i = 0; i < 8; i++) out[i] = _e[i];
    return out;
  }
  dualQuatMul(dualQuatConj(s0, _c), _e, _c);
  powOf(_c, t, _c);
  return dualQuatMul(s0, _c, out);
}

/**
 * The dual quaternion of S_k ∘ … ∘ S_1 for an even number of planes (the first plane acts first, as
 * composeReflections): each plane x·n = d is π = n + ε d (n the unit normal as a pure quaternion, d
 * the offset as a dual scalar). For x̂ = 1 + ε x, π x̂ π = −1 + ε (2dn + n x n) = −(1 + ε S(x))°, with
 * n x n the reflection in x·n = 0 (Lecture 2.1 e) and ° the dual conjugate; so S(x̂) = −(π x̂ π)°, two
 * reflections are x̂ ↦ (π2° π1) x̂ (π1 π2°) and σ = π2° π1 (π° = n − ε d), four σ = π4° π3 π2° π1:
 * every second plane enters conjugated. Two planes give a rotation about their line (or a translation
 * if parallel), four a screw (Lecture 2.1 g). A non-unit normal is normalised; no planes give the
 * identity.
 * @throws RangeError for an odd count (that reverses orientation: no unit dual quaternion), a zero
 * normal or non-finite plane data.
 */
export function dualQuatFromReflections(
  planes: readonly Plane[],
  out: MutDualQuat = newDualQuat(),
): MutDualQuat {
  const fn = 'dualQuatFromReflections';
  if (planes.length % 2 !== 0)
    throw new RangeError(
      `${fn}: ${planes.length} reflections reverse orientation; a rigid motion needs an even number`,
    );
  let a0 = 1;
  let a1 = 0;
  let a2 = 0;
  let a3 = 0;
  let b0 = 0;
  let b1 = 0;
  let b2 = 0;
  let b3 = 0;
  for (let i = 0; i < planes.length; i++) {
    const plane = planes[i];
    const nx = plane.normal[0];
    const ny = plane.normal[1];
    const nz = plane.normal[2];
    const l = hypot3(nx, ny, nz);
    if (!(l < Infinity) || !Number.isFinite(plane.offset))
      throw new RangeError(`${fn}: a plane has a non-finite normal or offset`);
    if (l === 0) throw new RangeError(`${fn}: a plane's normal is the zero vector`);
    const n1 = nx / l;
    const n2 = ny / l;
    const n3 = nz / l;
    const d = i % 2 === 0 ? plane.offset / l : -plane.offset / l; // π or π° = n − ε d
    // (n + ε d)(a + ε b) = n a + ε (n b + d a), n = (0, n1, n2, n3)
    const r0 = -(n1 * a1 + n2 * a2 + n3 * a3);
    const r1 = n1 * a0 + (n2 * a3 - n3 * a2);
    const r2 = n2 * a0 + (n3 * a1 - n1 * a3);
    const r3 = n3 * a0 + (n1 * a2 - n2 * a1);
    const e0 = -(n1 * b1 + n2 * b2 + n3 * b3) + d * a0;
    const e1 = n1 * b0 + (n2 * b3 - n3 * b2) + d * a1;
    const e2 = n2 * b0 + (n3 * b1 - n1 * b3) + d * a2;
    const e3 = n3 * b0 + (n1 * b2 - n2 * b1) + d * a3;
    a0 = r0;
    a1 = r1;
    a2 = r2;
    a3 = r3;
    b0 = e0;
    b1 = e1;
    b2 = e2;
    b3 = e3;
  }
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = b0;
  out[5] = b1;
  out[6] = b2;
  out[7] = b3;
  return out;
}
