/**
 * The one home of src/math's numerical thresholds (house style point 5). Every threshold is named,
 * documented with its unit and the reason for its value, and imported where it is used: no bare
 * 0.99999 repeated across files.
 */

/**
 * Default largest rotation angle, in radians, between two orientations that `sameRotation` still
 * calls one rotation. Lecture 2.2 (a rotation is a class {q, −q}).
 */
export const EPS_ANGLE = 1e-9;

/**
 * Gimbal-lock threshold of `toEuler`, in radians: the lock is declared when the middle angle is
 * within this distance of its singular value (±π/2 for Tait–Bryan, 0 or π for proper Euler
 * sequences). scipy's threshold. Lecture 2.1 h), docs/lecture-notes.md W4 and §4.6.
 */
export const GIMBAL_LOCK_RAD = 1e-7;

/**
 * At the gimbal lock, `eulerRatesFor` calls an angular velocity reachable when its component along
 * the lost axis is at most this share of its length (the rest is rounding: ω built from unit vectors
 * has components of ~1e-16 where exact arithmetic has 0). Lecture 2.1 h), docs/lecture-notes.md W4.
 */
export const LOST_AXIS_REL = 1e-12;

/**
 * Zero threshold of `classifyIsometry`, `screwOf` and `reflectionsOf`: an angle (radians) or a
 * length (relative to max(1, |v|), v the isometry's translation part) below it counts as zero. Small
 * enough that a rotation by 1e-7 rad is still a rotation, large enough that two coincident planes
 * compose to the identity. Lecture 2.1 c), g); docs/lecture-notes.md §4.8.
 */
export const ISOMETRY_EPS = 1e-10;

/**
 * How far from orthogonal (max |AᵀA − I| entry) the linear block of a matrix may be for
 * `classifyIsometry`, `screwOf` and `reflectionsOf` to accept it as an isometry.
 */
export const ISOMETRY_ORTHO_EPS = 1e-6;

/**
 * The ℝ⁴ dot qs·qf above which nlerp deviates from slerp by at most about 1e-6 rad
 * (docs/lecture-notes.md §4.2). Libraries that switch to nlerp near θ = 0 use a threshold like this
 * one; our `slerp` needs no switch and no Taylor series (it evaluates the half-angle form, which has no
 * 0/0, see slerp.ts), but scenes that compare the two can show where the switch would happen.
 */
export const SLERP_NLERP_DOT = 0.9995;

/**
 * Below this S³ angle θ (radians) the lecture's weights α = sin((1 − t)θ)/sin θ and μ = sin(tθ)/sin θ
 * are taken from their Taylor series s(1 + (1 − s²)θ²/6 + O(θ⁴)) (error ≈ 1e-24) instead of dividing
 * two tiny sines (docs/lecture-notes.md §4.2): `slerpWeights` and `slerpAngularSpeed` do this, to show
 * α and μ. `slerp` itself never divides by sin θ and has no Taylor branch (see its doc).
 */
export const SLERP_TAYLOR_THETA = 1e-5;

/**
 * When sin θ (θ the S³ angle between the ends, after the short-arc flip) is below this value, the
 * ends are antipodal to machine precision (qf ≈ −qs, only possible with `shortestArc: false`) and the
 * great circle between them is not unique: `slerp` then follows the circle through the perpendicular
 * quaternion qs·i, a choice of this lab (docs/lecture-notes.md §4.3 is about the short arc, where
 * qf = −qs is the same rotation and the path is the constant qs). There sin θ ≈ |qs + qf|. Between
 * this value and SLERP_RENORMALIZE_SIN it renormalises its result.
 */
export const SLERP_ANTIPODAL_SIN = 1e-13;

/**
 * Below this sin θ the slerp weights sin((1 − t)θ)/sin θ and sin(tθ)/sin θ are large and cancel, and
 * sin θ itself carries a relative error of about 1e-16/sin θ: `slerp` then renormalises q_t so that
 * |q_t| = 1 to rounding (the ends t = 0, 1 are exact copies anyway).
 */
export const SLERP_RENORMALIZE_SIN = 1e-8;

/**
 * Squared norms inside [TINY_SQ, HUGE_SQ] are safe to use directly; outside it (|q| below about
 * 1e-145 or above 1e145) the kernels first divide by max|a_i| so that |q|² neither underflows nor
 * overflows (docs/lecture-notes.md §4.7).
 */
export const TINY_SQ = 1e-290;
export const HUGE_SQ = 1e290;

/**
 * For |qs·qf| below this, `slerp` takes θ = arccos(qs·qf) and sin θ = √(1 − cos²θ) directly: arccos
 * is well-conditioned there (slope ≤ 1/√(1 − 0.7²) < 1.5) and sin θ ≥ 0.71, so the lecture's formula
 * as printed is both accurate and the cheapest. Outside it (θ near 0 or π) the half-angle form is used.
 */
export const SLERP_ACOS_SAFE_DOT = 0.7;
