/**
 * The double cover S³ → SO(3), q ↦ R_q (lecture 2.2; docs/lecture-notes.md §3.11 and §4.10).
 *
 * Conventions are src/math's (see ./types.ts): scalar-first quaternions, Hamilton's product, active
 * rotation x ↦ q x q⁻¹, q = (cos θ/2, sin θ/2 u) turning by θ counter-clockwise seen from the tip of u.
 *
 * What this module adds to the quaternion core:
 *
 * - `cosSinDeg` and `polarQuatDeg`: the polar form for an angle given in **degrees**, exact where it
 *   can be. Math.cos(Math.PI / 2) is 6.1e-17, not 0, so a 360° rotation computed naively is
 *   q = (−1, 1.2e-16 u), a point that projects to 8e15 u instead of to infinity. Here the half-angle
 *   is reduced to the nearest quarter turn in degrees first (an exact subtraction), so whole
 *   multiples of 180° of θ give exactly 1, −1 or (0, ±u), and angles near them keep full relative
 *   accuracy (x = sin(small) u, not sin(π − small) u).
 * - `antipode`: −q, the other point of S³ over the same rotation (R_−q = R_q, observation (b)).
 * - `stereographicParts`: the numbers of the projection from −1 (for the derivation panel).
 * - `beltFrame`: the framing of Dirac's belt, including a homotopy that untwists the 720° loop.
 *
 * Every function that takes an `out` writes it and returns it; `out` may alias an input.
 */
import type { MutQuat, MutVec3, Quat, Vec3 } from './types';

/** The largest rotation angle the double-cover scene uses: two full turns, 4π, in degrees. */
export const TWO_TURNS_DEG = 720;

/** +0 for −0 (and x otherwise), so that exact results print and compare as the lecture writes them. */
function unsign0(x: number): number {
  return x + 0;
}

/**
 * cos and sin of an angle given in degrees, as [cos, sin]. Exact at whole multiples of 90°
 * (cos 90° is exactly 0, sin 180° exactly 0, with no −0), and accurate to the last bit near them:
 * the angle is first reduced to r = angleDeg − 90k with |r| ≤ 45° (exact in floating point by
 * Sterbenz's lemma), and then turned by k quarter turns by swapping and negating.
 */
export function cosSinDeg(angleDeg: number, out: [number, number] = [0, 0]): [number, number] {
  if (!Number.isFinite(angleDeg))
    throw new RangeError('cosSinDeg: the angle must be a finite number of degrees');
  const k = Math.round(angleDeg / 90);
  const r = angleDeg - 90 * k;
  const rRad = (r * Math.PI) / 180;
  const c0 = r === 0 ? 1 : Math.cos(rRad);
  const s0 = r === 0 ? 0 : Math.sin(rRad);
  let c: number;
  let s: number;
  switch (((k % 4) + 4) % 4) {
    case 0:
      c = c0;
      s = s0;
      break;
    case 1: // cos(90° + r) = −sin r, sin(90° + r) = cos r
      c = -s0;
      s = c0;
      break;
    case 2:
      c = -c0;
      s = -s0;
      break;
    default: // 270° + r
      c = s0;
      s = -c0;
      break;
  }
  out[0] = unsign0(c);
  out[1] = unsign0(s);
  return out;
}

/**
 * The unit vector along `axis`. It divides by max|a_i| first, so that a tiny axis such as
 * (1e-200, 0, 0) neither underflows nor loses its direction; RangeError for the zero vector or a
 * non-finite component (the rotation axis of lecture 2.2 must be a direction).
 */
export function unitAxis(axis: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  // Index access rather than destructuring: this runs per frame, and must not allocate.
  const x = axis[0];
  const y = axis[1];
  const z = axis[2];
  if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
    throw new RangeError('unitAxis: every component of the axis must be a finite number');
  }
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0) throw new RangeError('unitAxis: the zero vector is not an axis; give a nonzero direction');
  const sx = x / m;
  const sy = y / m;
  const sz = z / m;
  const len = Math.sqrt(sx * sx + sy * sy + sz * sz);
  out[0] = unsign0(sx / len);
  out[1] = unsign0(sy / len);
  out[2] = unsign0(sz / len);
  return out;
}

const _u: MutVec3 = [0, 0, 0];
const _cs: [number, number] = [0, 0];

/**
 * The polar form q = (cos θ/2, sin θ/2 u) for θ = `angleDeg` degrees about `axis` (normalised here).
 * Lecture 1.1 and Theorem 2.1. Exact at whole multiples of 180° of θ: 0° and 720° give exactly 1,
 * 360° exactly −1, 180° exactly (0, u) (see `cosSinDeg`). RangeError for a zero axis.
 */
export function polarQuatDeg(axis: Vec3, angleDeg: number, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const u = unitAxis(axis, _u);
  cosSinDeg(angleDeg / 2, _cs);
  const c = _cs[0];
  const s = _cs[1];
  out[0] = c;
  out[1] = unsign0(s * u[0]);
  out[2] = unsign0(s * u[1]);
  out[3] = unsign0(s * u[2]);
  return out;
}

/** The antipode −q: the other point of S³ over the same rotation, R_−q = R_q (lecture 1.2 (b), 2.2). */
export function antipode(q: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  out[0] = unsign0(-q[0]);
  out[1] = unsign0(-q[1]);
  out[2] = unsign0(-q[2]);
  out[3] = unsign0(-q[3]);
  return out;
}

/** The numbers behind the projection from −1, for a unit quaternion q = (a0, x). */
export interface StereographicParts {
  /** 1 + a0: the denominator of p(q) = x/(1 + a0); it cancels catastrophically near q = −1. */
  readonly onePlusA0: number;
  /** 1 − a0: the numerator's factor in the accurate form x(1 − a0)/|x|². */
  readonly oneMinusA0: number;
  /** |x|² = (1 + a0)(1 − a0) for a unit q, computed from x itself (accurate). */
  readonly xNormSq: number;
  /** True when the accurate form x(1 − a0)/|x|² is the better one (a0 < 0: the southern half). */
  readonly useAccurateForm: boolean;
}

/**
 * The parts of the stereographic projection S³ → ℝ³ from −1 (docs/lecture-notes.md §3.11 and §4.10):
 * p(q) = x/(1 + a0) = x(1 − a0)/|x|², the second form being the accurate one where a0 < 0.
 */
export function stereographicParts(q: Quat): StereographicParts {
  const a0 = q[0],
    x1 = q[1],
    x2 = q[2],
    x3 = q[3];
  return {
    onePlusA0: 1 + a0,
    oneMinusA0: 1 - a0,
    xNormSq: x1 * x1 + x2 * x2 + x3 * x3,
    useAccurateForm: a0 < 0,
  };
}

/**
 * Below this sine of the angle between `preferred` and u, `perpendicularTowards` treats them as
 * parallel and picks a perpendicular of its own (the direction of the small remainder is noise).
 */
const PARALLEL_SIN = 1e-3;

/**
 * A unit vector perpendicular to the unit vector `u`, as close as possible to `preferred`
 * (its component orthogonal to u, normalised). When `preferred` is (nearly) parallel to u, it falls
 * back to u × e, e the basis vector least aligned with u. Used for the belt trick's tilt direction.
 */
export function perpendicularTowards(u: Vec3, preferred: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const pl = Math.sqrt(preferred[0] ** 2 + preferred[1] ** 2 + preferred[2] ** 2);
  let x = 0;
  let y = 0;
  let z = 0;
  let len = 0;
  if (pl > 0 && Number.isFinite(pl)) {
    x = preferred[0] / pl;
    y = preferred[1] / pl;
    z = preferred[2] / pl;
    // Gram–Schmidt twice ("twice is enough"): one pass loses orthogonality when preferred is near u.
    for (let pass = 0; pass < 2; pass++) {
      const d = u[0] * x + u[1] * y + u[2] * z;
      x -= d * u[0];
      y -= d * u[1];
      z -= d * u[2];
    }
    len = Math.sqrt(x * x + y * y + z * z);
  }
  if (!(len > PARALLEL_SIN)) {
    const ax = Math.abs(u[0]);
    const ay = Math.abs(u[1]);
    const az = Math.abs(u[2]);
    // u × e for the basis vector e with the smallest |u·e|.
    if (ax <= ay && ax <= az) {
      x = 0;
      y = u[2];
      z = -u[1];
    } else if (ay <= az) {
      x = -u[2];
      y = 0;
      z = u[0];
    } else {
      x = u[1];
      y = -u[0];
      z = 0;
    }
    len = Math.sqrt(x * x + y * y + z * z);
  }
  out[0] = unsign0(x / len);
  out[1] = unsign0(y / len);
  out[2] = unsign0(z / len);
  return out;
}

const _t = new Float64Array(7);
/** beltCurve's frame vectors at the wall (t0, w0, n0) and as turned at one sample. */
const _f0 = new Float64Array(9);
const _r = new Float64Array(9);

/**
 * What beltFrame's product needs of the untwist at τ, v(τ) = cos(πτ) u + sin(πτ) w: out = [u·v,
 * u × v (3), u + v (3)], since (c, sn u)(c, sn v) = (c² − sn² u·v, c sn (u + v) + sn² u × v).
 */
function untwistTerms(u: Vec3, w: Vec3, tau: number, out: Float64Array): Float64Array {
  const ct = Math.cos(Math.PI * tau);
  const st = Math.sin(Math.PI * tau);
  const v0 = ct * u[0] + st * w[0];
  const v1 = ct * u[1] + st * w[1];
  const v2 = ct * u[2] + st * w[2];
  out[0] = u[0] * v0 + u[1] * v1 + u[2] * v2;
  out[1] = u[1] * v2 - u[2] * v1;
  out[2] = u[2] * v0 - u[0] * v2;
  out[3] = u[0] * v1 - u[1] * v0;
  out[4] = u[0] + v0;
  out[5] = u[1] + v1;
  out[6] = u[2] + v2;
  return out;
}

/**
 * The belt's framing at parameter s ∈ [0, 1] (0 at the wall, 1 at the body), as a unit quaternion.
 *
 * The belt trick (Dirac) in the language of lecture 2.2: a belt fixed to a wall at one end and to a
 * body at the other is, up to bending, a path s ↦ F(s) in SO(3) from the identity (the wall) to the
 * body's rotation R. Turning the body by θ about u twists the belt: F(s) = R(sθ about u), the twist
 * spread evenly. Whether the twist can be undone with the wall and the body held still is whether
 * that path can be deformed into the constant path with its ends fixed. Lifting to S³ the answer
 * is visible: the lift of F starts at 1 and ends at q = (cos θ/2, sin θ/2 u). After 2π it ends at −1
 * (the body looks untouched, but the lift cannot be moved off −1 continuously: stuck); after 4π it
 * ends at 1 again, and the loop can be contracted.
 *
 * The contraction used here: write the 4π twist as a product of two 2π twists,
 *   F(s) = R(2πs about u) · R(2πs about v),   v = v(τ) = cos(πτ) u + sin(πτ) w,
 * with w a unit vector ⊥ u, and let the second axis v swing from u (τ = 0: the 720° twist) through
 * w to −u (τ = 1: R(2πs about u) R(−2πs about u) = I, no twist at all). At every τ the ends stay
 * put: F(0) = I and F(1) = R(2π about u) R(2π about v) = I. In quaternions
 *   f(τ, s) = (cos πs, sin πs u)(cos πs, sin πs v),  and f(τ, 1) = (−1)(−1) = 1.
 *
 * For any rotation angle θ this function returns
 *   f(τ, s) = (cos(sθ/4), sin(sθ/4) u)(cos(sθ/4), sin(sθ/4) v(τ)),
 * which at τ = 0 is the evenly twisted belt (cos(sθ/2), sin(sθ/2) u) and at θ = 4π is the homotopy
 * above. For θ not a multiple of 4π the body end f(τ, 1) moves with τ: the twist cannot be undone
 * with the body held still.
 *
 * `u` and `w` must be unit vectors with u ⊥ w (see `unitAxis`, `perpendicularTowards`); θ in radians.
 */
export function beltFrame(
  u: Vec3,
  w: Vec3,
  angleRad: number,
  tau: number,
  s: number,
  out: MutQuat = [0, 0, 0, 0],
): MutQuat {
  const half = (s * angleRad) / 4;
  const c = Math.cos(half);
  const sn = Math.sin(half);
  // (c, sn u)(c, sn v) = (c² − sn² u·v, c sn (u + v) + sn² u × v)   (Hamilton's product, lecture 1.1)
  const t = untwistTerms(u, w, tau, _t);
  const ss = sn * sn;
  const cs = c * sn;
  out[0] = c * c - ss * t[0];
  out[1] = cs * t[4] + ss * t[1];
  out[2] = cs * t[5] + ss * t[2];
  out[3] = cs * t[6] + ss * t[3];
  return out;
}

/**
 * Whether the belt twisted by `angleDeg` about a fixed axis can be untwisted with the wall and the
 * body held still: exactly when the lift q = (cos θ/2, sin θ/2 u) is back at 1, i.e. θ is a whole
 * multiple of 720° (π₁(SO(3)) = ℤ/2). At 360° the body is back, but q = −1: it cannot.
 */
export function beltUntwistable(angleDeg: number): boolean {
  if (!Number.isFinite(angleDeg))
    throw new RangeError('beltUntwistable: the angle must be a finite number of degrees');
  return angleDeg % TWO_TURNS_DEG === 0;
}

/** The wall's frame vectors of a belt: its direction t0 (from the wall to the body) and width w0. */
export interface BeltBasis {
  /** Unit direction of the straight, untwisted belt, from the wall (s = 0) to the body (s = 1). */
  readonly along: Vec3;
  /** Unit vector across the belt, ⊥ `along`. */
  readonly across: Vec3;
}

/** Floats per sample that `beltCurve` writes: centre (3), across (3), normal (3). */
export const BELT_SAMPLE_STRIDE = 9;

/**
 * Samples the belt for drawing: `samples + 1` points s = 0, 1/samples, ..., 1, each with its centre,
 * its across direction F(s) w0 and its normal F(s)(t0 × w0), F(s) the framing of `beltFrame`.
 *
 * The centre line is the belt's length-1 chord from the wall (at the origin) to the body (at t0),
 * bent the way its frames point: c(s) = s t0 + bend·(G(s) − s G(1)), G(s) = ∫₀ˢ F(σ) t0 dσ
 * (trapezoid rule). A belt whose frames all point along t0 stays straight; the correction −s G(1)
 * keeps both ends where they are. The topology (what can be untwisted) lives in the framing alone;
 * the bending only makes the motion readable, the way a real belt swings round during the trick.
 *
 * `out` must hold at least BELT_SAMPLE_STRIDE × (samples + 1) numbers; it is returned.
 */
export function beltCurve(
  u: Vec3,
  w: Vec3,
  angleRad: number,
  tau: number,
  basis: BeltBasis,
  samples: number,
  bend: number,
  out: Float64Array,
): Float64Array {
  if (!Number.isInteger(samples) || samples < 1)
    throw new RangeError('beltCurve: samples must be a whole number ≥ 1');
  if (out.length < BELT_SAMPLE_STRIDE * (samples + 1)) {
    throw new RangeError('beltCurve: out is too short for the number of samples');
  }
  // The wall's frame t0, w0, n0 = t0 × w0, each sample turned by F(s) into _r (see the loop).
  const t0 = basis.along;
  const w0 = basis.across;
  _f0[0] = t0[0];
  _f0[1] = t0[1];
  _f0[2] = t0[2];
  _f0[3] = w0[0];
  _f0[4] = w0[1];
  _f0[5] = w0[2];
  _f0[6] = t0[1] * w0[2] - t0[2] * w0[1];
  _f0[7] = t0[2] * w0[0] - t0[0] * w0[2];
  _f0[8] = t0[0] * w0[1] - t0[1] * w0[0];
  // beltFrame's terms of the untwist are the same for every s.
  const terms = untwistTerms(u, w, tau, _t);
  const dot = terms[0];
  const k0 = terms[1];
  const k1 = terms[2];
  const k2 = terms[3];
  const p0 = terms[4];
  const p1 = terms[5];
  const p2 = terms[6];
  // First pass: frames, and G(s) accumulated into the centre slots. Everything is written out here,
  // beltFrame and the rotation by F (quat.ts `rotate`, for a unit F) inline: the loop runs every
  // frame of the belt trick, and calls that take numbers box them where the engine does not inline
  // them (about 8 kB a frame).
  let gx = 0;
  let gy = 0;
  let gz = 0;
  let px = 0;
  let py = 0;
  let pz = 0;
  const ds = 1 / samples;
  for (let i = 0; i <= samples; i++) {
    const o = BELT_SAMPLE_STRIDE * i;
    // F(s) = beltFrame(u, w, angleRad, tau, s) = (c, sn u)(c, sn v), half = s θ / 4.
    const half = (i * ds * angleRad) / 4;
    const c = Math.cos(half);
    const sn = Math.sin(half);
    const ss = sn * sn;
    const cs = c * sn;
    const a0 = c * c - ss * dot;
    const x1 = cs * p0 + ss * k0;
    const x2 = cs * p1 + ss * k1;
    const x3 = cs * p2 + ss * k2;
    // R_F t0, R_F w0, R_F n0 (v + 2 a0 (x × v) + 2 x × (x × v), F unit).
    for (let k = 0; k < 9; k += 3) {
      const vx = _f0[k];
      const vy = _f0[k + 1];
      const vz = _f0[k + 2];
      const c1 = x2 * vz - x3 * vy;
      const c2 = x3 * vx - x1 * vz;
      const c3 = x1 * vy - x2 * vx;
      _r[k] = vx + 2 * (a0 * c1 + x2 * c3 - x3 * c2);
      _r[k + 1] = vy + 2 * (a0 * c2 + x3 * c1 - x1 * c3);
      _r[k + 2] = vz + 2 * (a0 * c3 + x1 * c2 - x2 * c1);
    }
    const tx = _r[0];
    const ty = _r[1];
    const tz = _r[2];
    // across = F w0, normal = F n0.
    for (let j = 3; j < 9; j++) out[o + j] = _r[j];
    if (i > 0) {
      gx += 0.5 * ds * (px + tx);
      gy += 0.5 * ds * (py + ty);
      gz += 0.5 * ds * (pz + tz);
    }
    px = tx;
    py = ty;
    pz = tz;
    out[o] = gx;
    out[o + 1] = gy;
    out[o + 2] = gz;
  }
  // Second pass: c(s) = s t0 + bend (G(s) − s G(1)).
  for (let i = 0; i <= samples; i++) {
    const o = BELT_SAMPLE_STRIDE * i;
    const s = i * ds;
    out[o] = s * t0[0] + bend * (out[o] - s * gx);
    out[o + 1] = s * t0[1] + bend * (out[o + 1] - s * gy);
    out[o + 2] = s * t0[2] + bend * (out[o + 2] - s * gz);
  }
  return out;
}
