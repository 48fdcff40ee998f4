/**
 * Types of the quaternion module. Conventions, said once for all of src/math:
 *
 * - A quaternion is scalar first, `[a0, a1, a2, a3]`, as the lecture writes q = (a0, (a1, a2, a3)).
 * - The product is Hamilton's (ij = k): (a0, x)(b0, y) = (a0 b0 − x·y, a0 y + b0 x + x × y).
 * - Rotations are active: a vector x is carried to q x q⁻¹.
 * - Matrices act on column vectors and are stored row-major, as the lecture prints them:
 *   entry (r, c) of an n×n matrix is m[r * n + c].
 * - An isometry's 4x4 matrix is in the lecture's layout, homogeneous coordinate first:
 *   [[1, 0], [v, A]] acting on (1, x1, x2, x3); the translation sits in the first column.
 * - Angles are in radians (names end in `Rad`).
 */

/** A quaternion, scalar first: q = (a0, (a1, a2, a3)). */
export type Quat = readonly [number, number, number, number];
/** A vector of ℝ³. */
export type Vec3 = readonly [number, number, number];
/** A 3x3 matrix, 9 numbers, row-major. */
export type Mat3 = readonly number[];
/** A 4x4 matrix, 16 numbers, row-major; an isometry's is [[1, 0], [v, A]]. */
export type Mat4 = readonly number[];

/** A writable quaternion, for `out` arguments (and what functions return). */
export type MutQuat = [number, number, number, number];
/** A writable vector, for `out` arguments (and what functions return). */
export type MutVec3 = [number, number, number];
/** A writable matrix store (9 or 16 numbers), for `out` arguments of the matrix functions. */
export type MutMat = number[] | Float64Array | Float32Array;

/** The plane x·n = d. A non-unit normal is normalised; (n, d) and (−n, −d) are the same plane. */
export interface Plane {
  readonly normal: Vec3;
  readonly offset: number;
}

/** Any 9 or 16 numbers read as a matrix input (a plain array, a Mat3/Mat4, or a typed array). */
export type MatLike = ArrayLike<number>;

/** The axis–angle form of a rotation: q = (cos θ/2, sin θ/2 u), θ in [0, 2π] (Lecture 1.1). */
export interface AxisAngle {
  axis: MutVec3;
  angleRad: number;
}

/** Options of `slerp` and `nlerp`. */
export interface SlerpOptions {
  /** Replace qf by −qf when qs·qf < 0 (not on the tie qs·qf = 0). Default true (docs/lecture-notes.md §0). */
  readonly shortestArc?: boolean;
}

/** The seven kinds of isometry of ℝ³ (Lecture 2.1, docs/lecture-notes.md W5). */
export type IsometryType =
  'identity' | 'reflection' | 'rotation' | 'translation' | 'screw' | 'glide-reflection' | 'rotoreflection';

/**
 * What `classifyIsometry` found. Which fields each type fills (all vectors fresh, directions unit):
 *
 * - `identity`: only `type`.
 * - `translation`: `translation` (the vector v), `axisDirection` = v/|v|, `slide` = |v| > 0.
 * - `rotation`: `axisPoint` (the point of the axis nearest the origin, p ⊥ u), `axisDirection` u,
 *   `angleRad` in (0, π] (u is chosen so that the angle is not negative).
 * - `screw`: as `rotation`, plus `slide` h (signed, along `axisDirection`: T(x) = R(x − p) + p + h u)
 *   and `translation` = h u.
 * - `reflection`: `plane` (unit normal n, offset d: the plane x·n = d).
 * - `glide-reflection`: `plane`, `translation` g (the glide vector, parallel to the plane; T is the
 *   reflection followed by x ↦ x + g), `axisDirection` = g/|g|, `slide` = |g| > 0.
 * - `rotoreflection`: `axisPoint` c (the one fixed point), `axisDirection` u, `angleRad` in (0, π]
 *   and `plane` (normal u, through c): T is the reflection in that plane followed by the rotation by
 *   `angleRad` about the axis through c along u (the two commute). The point reflection x ↦ 2c − x
 *   is the rotoreflection by π, whose axis is arbitrary: u is then [0, 0, 1].
 */
export interface IsometryInfo {
  type: IsometryType;
  plane?: Plane;
  axisPoint?: Vec3;
  axisDirection?: Vec3;
  angleRad?: number;
  translation?: Vec3;
  slide?: number;
}

/**
 * Chasles' screw parameters of an orientation-preserving isometry, T(x) = R(x − p) + p + h u
 * (docs/lecture-notes.md W5): angle in [0, π], u unit, p ⊥ u, h = v·u. For a pure translation angle = 0, u is
 * the translation's direction, `axisPoint` is null and `slide` its length; for the identity both
 * direction and point are null and angle and slide are 0.
 */
export interface ScrewParams {
  angleRad: number;
  axisDirection: Vec3 | null;
  axisPoint: Vec3 | null;
  slide: number;
}

/**
 * The 12 Euler/Tait–Bryan sequences, in scipy's notation: lowercase = extrinsic (fixed axes),
 * uppercase = intrinsic (moving axes); the letters name the axes in the order the elementary
 * rotations are applied (Lecture 2.1 h).
 */
// prettier-ignore
export type EulerOrder =
  | 'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx'
  | 'xyx' | 'xzx' | 'yxy' | 'yzy' | 'zxz' | 'zyz'
  | 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'
  | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

/** Three angles in radians, in the order of the sequence's letters. */
export type EulerAngles = readonly [number, number, number];

/** What `toEuler` returns. */
export interface EulerResult {
  angles: [number, number, number];
  /** True when the middle angle is within GIMBAL_LOCK_RAD of its singular value; then angles[0] = 0. */
  gimbalLock: boolean;
}
