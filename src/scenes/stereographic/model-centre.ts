/**
 * Step 4's reading of the lecture's "we recover all rotations in 2D (with any centre!!)", pure (no
 * three.js): a rotation of the plane about a centre c is the projection, from the sphere placed over
 * c, of a turn of that sphere about its vertical axis. The sphere over c has its centre at
 * ĉ = (Re c, Im c, 0) and projects from its own top ĉ + N onto the plane x₃ = 0:
 *
 *   p_c(x) = c + p(x − ĉ),   p_c⁻¹(ζ) = ĉ + p⁻¹(ζ − c),
 *
 * the one projection p (from N, src/math `stereographicS2`) conjugated by the translation ζ ↦ ζ + c.
 * Turning that sphere by α about its vertical axis moves the plane by ζ ↦ c + e^{iα}(ζ − c).
 *
 * With the one projection from N, a rotation of S² moves the plane by its Möbius map M_q, which
 * fixes p(u) and p(−u) = −1/p̄(u) (u its axis) and turns by e^{iα} = M_q′ at each: the centre c of
 * the figure is the fixed point in the closed unit disc, the image of the axis's lower end. All
 * functions allocate nothing when given `out`.
 */
import { inverseStereographicS2, stereographicS2, type Complex, type Mobius } from '../../math';
import type { MutComplex, MutMobius, MutQuat, MutVec3, Quat, Vec3 } from '../../math';

/** Below this length q's vector part counts as 0: q = ±1 has no axis. */
const NO_AXIS = 1e-12;

const _x: MutVec3 = [0, 0, 0];
const _z: MutComplex = [0, 0];

/**
 * The centre c for the rotation q: p(u) for the end u of q's axis with u₃ ≤ 0 (the lower one), a
 * fixed point of M_q in the closed unit disc (|c| ≤ 1); null for q = ±1, which has no axis.
 * @throws RangeError for a non-finite q.
 */
export function centreOf(q: Quat, out: MutComplex = [0, 0]): MutComplex | null {
  if (!(Number.isFinite(q[0]) && Number.isFinite(q[1]) && Number.isFinite(q[2]) && Number.isFinite(q[3])))
    throw new RangeError('centreOf: the quaternion is not finite');
  const n = Math.hypot(q[1], q[2], q[3]);
  if (n < NO_AXIS * Math.max(1, Math.abs(q[0]))) return null;
  const s = q[3] > 0 ? -1 / n : 1 / n;
  _x[0] = s * q[1];
  _x[1] = s * q[2];
  _x[2] = s * q[3];
  return stereographicS2(_x, out);
}

/**
 * The turn of a Möbius map m = (aζ + b)/(γζ + δ) at a point c it fixes: the angle α with
 * m′(c) = e^{iα}|m′(c)|, m′(c) = (aδ − bγ)/(γc + δ)², in (−π, π]. At a fixed point of a rotation's
 * map |m′(c)| = 1: the map turns the plane about c by α, to first order.
 * @throws RangeError when m is not defined at c (γc + δ = 0).
 */
export function turnAt(m: Mobius, c: Complex): number {
  const gr = m[4] * c[0] - m[5] * c[1] + m[6];
  const gi = m[4] * c[1] + m[5] * c[0] + m[7];
  if (gr === 0 && gi === 0) throw new RangeError('turnAt: the map sends this point to infinity');
  const detR = m[0] * m[6] - m[1] * m[7] - (m[2] * m[4] - m[3] * m[5]);
  const detI = m[0] * m[7] + m[1] * m[6] - (m[2] * m[5] + m[3] * m[4]);
  const a = Math.atan2(detI, detR) - 2 * Math.atan2(gi, gr);
  // Into (−π, π].
  return a - 2 * Math.PI * Math.ceil((a - Math.PI) / (2 * Math.PI));
}

/**
 * The rotation of the plane about c by α as a Möbius map of determinant 1:
 * ζ ↦ c + e^{iα}(ζ − c) = (e^{iα/2} ζ − 2i sin(α/2) c)/e^{−iα/2}, flat as `mobiusApply` reads it.
 */
export function rotationAbout(
  c: Complex,
  alphaRad: number,
  out: MutMobius = [0, 0, 0, 0, 0, 0, 0, 0],
): MutMobius {
  const ch = Math.cos(alphaRad / 2);
  const sh = Math.sin(alphaRad / 2);
  out[0] = ch;
  out[1] = sh;
  // b = −2i sin(α/2) c
  out[2] = 2 * sh * c[1];
  out[3] = -2 * sh * c[0];
  out[4] = 0;
  out[5] = 0;
  out[6] = ch;
  out[7] = -sh;
  return out;
}

/** The turn of the sphere over c about its vertical axis by α: the unit quaternion (cos α/2, sin α/2 k). */
export function verticalTurn(alphaRad: number, out: MutQuat = [1, 0, 0, 0]): MutQuat {
  out[0] = Math.cos(alphaRad / 2);
  out[1] = 0;
  out[2] = 0;
  out[3] = Math.sin(alphaRad / 2);
  return out;
}

/**
 * The projection from the sphere over c: p_c(x) = c + p(x − ĉ), for x on that sphere; null at its
 * top ĉ + N (the point at infinity).
 * @throws RangeError for x = ĉ (the sphere's centre is not a point of it) or a non-finite x.
 */
export function projectFromSphereOver(c: Complex, x: Vec3, out: MutComplex = [0, 0]): MutComplex | null {
  _x[0] = x[0] - c[0];
  _x[1] = x[1] - c[1];
  _x[2] = x[2];
  const z = stereographicS2(_x, _z);
  if (z === null) return null;
  out[0] = c[0] + z[0];
  out[1] = c[1] + z[1];
  return out;
}

/** The inverse: p_c⁻¹(ζ) = ĉ + p⁻¹(ζ − c), a point of the sphere over c (its top for ζ = ∞, null). */
export function liftToSphereOver(c: Complex, zeta: Complex | null, out: MutVec3 = [0, 0, 0]): MutVec3 {
  if (zeta === null) inverseStereographicS2(null, out);
  else {
    _z[0] = zeta[0] - c[0];
    _z[1] = zeta[1] - c[1];
    inverseStereographicS2(_z, out);
  }
  out[0] += c[0];
  out[1] += c[1];
  return out;
}
