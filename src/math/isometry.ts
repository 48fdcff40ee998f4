/**
 * Isometries of ℝ³ (Lecture 2.1): reflections in planes, their compositions, and the classification
 * of an isometry matrix (Chasles' screw theorem, Cartan–Dieudonné's "at most four reflections").
 *
 * Conventions (types.ts, docs/lecture-notes.md §0): the plane (n, d) is x·n = d, a non-unit n is normalised and
 * (n, d), (−n, −d) are one plane; an isometry's 4x4 is [[1, 0], [v, A]] (homogeneous coordinate
 * first, row-major), T(x) = A x + v; compositions read right to left, so S2∘S1 applies plane 1 first.
 */
import { mat3Det, mat4Mul } from './mat';
import { fromRotationMatrix3, rotationMatrix3 } from './quat-matrix';
import { hypot3 } from './vec3';
import { ISOMETRY_EPS, ISOMETRY_ORTHO_EPS } from './tolerances';
import type {
  IsometryInfo,
  MatLike,
  MutMat,
  MutQuat,
  MutVec3,
  Plane,
  Quat,
  ScrewParams,
  Vec3,
} from './types';

function newMat(n: number): number[] {
  const a = new Array<number>(n);
  for (let i = 0; i < n; i++) a[i] = 0;
  return a;
}

// Scratch (module level, never returned).
const _n: MutVec3 = [0, 0, 0];
const _q: MutQuat = [0, 0, 0, 0];
const _a = new Float64Array(9);
const _s = new Float64Array(16);
const _acc = new Float64Array(16);

/** Writes the unit normal of `plane` into _n and returns the matching offset d/|n|. */
function unitPlane(fn: string, plane: Plane): number {
  const n = plane.normal;
  const x = n[0];
  const y = n[1];
  const z = n[2];
  const d = plane.offset;
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(m < Infinity) || !Number.isFinite(d))
    throw new RangeError(`${fn}: the plane has a non-finite normal or offset`);
  if (m === 0) throw new RangeError(`${fn}: the plane's normal is the zero vector`);
  const a = x / m;
  const b = y / m;
  const c = z / m;
  const l = Math.sqrt(a * a + b * b + c * c);
  _n[0] = a / l;
  _n[1] = b / l;
  _n[2] = c / l;
  return d / (m * l);
}

/**
 * The same plane with a unit normal: (n/|n|, d/|n|) (Lecture 2.1 d needs n unit).
 * @throws RangeError for a zero normal or non-finite data.
 */
export function normalizePlane(plane: Plane): Plane {
  const d = unitPlane('normalizePlane', plane);
  return { normal: [_n[0], _n[1], _n[2]], offset: d };
}

/**
 * The reflection in the plane x·n = d: S(x) = x + 2(d − x·n) n, n unit (Lecture 2.1 d, corrected:
 * the print drops the minus sign, docs/lecture-notes.md W1). A non-unit normal is normalised.
 * @throws RangeError for a zero normal or non-finite plane data.
 */
export function reflectPoint(plane: Plane, x: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const d = unitPlane('reflectPoint', plane);
  const n0 = _n[0];
  const n1 = _n[1];
  const n2 = _n[2];
  const x0 = x[0];
  const x1 = x[1];
  const x2 = x[2];
  const k = 2 * (d - (x0 * n0 + x1 * n1 + x2 * n2));
  out[0] = x0 + k * n0;
  out[1] = x1 + k * n1;
  out[2] = x2 + k * n2;
  return out;
}

/**
 * The 4x4 matrix of the reflection in x·n = d, in the lecture's layout: [[1, 0], [2dn, Â]] with
 * Â = I − 2nnᵀ (det Â = −1, ÂÂᵀ = I, Â = Âᵀ). Lecture 2.1 d (corrected sign, docs/lecture-notes.md W1).
 * @throws RangeError for a zero normal or non-finite plane data.
 */
export function reflectionMatrix(plane: Plane): number[];
export function reflectionMatrix<T extends MutMat>(plane: Plane, out: T): T;
export function reflectionMatrix<T extends MutMat>(plane: Plane, out?: T): T {
  const o = (out ?? newMat(16)) as T;
  const d = unitPlane('reflectionMatrix', plane);
  const n0 = _n[0];
  const n1 = _n[1];
  const n2 = _n[2];
  const d2 = 2 * d;
  o[0] = 1;
  o[1] = 0;
  o[2] = 0;
  o[3] = 0;
  o[4] = d2 * n0;
  o[5] = 1 - 2 * n0 * n0;
  o[6] = -2 * n0 * n1;
  o[7] = -2 * n0 * n2;
  o[8] = d2 * n1;
  o[9] = -2 * n1 * n0;
  o[10] = 1 - 2 * n1 * n1;
  o[11] = -2 * n1 * n2;
  o[12] = d2 * n2;
  o[13] = -2 * n2 * n0;
  o[14] = -2 * n2 * n1;
  o[15] = 1 - 2 * n2 * n2;
  return o;
}

/**
 * S_n(x) = n x n = −n x n̄ for a pure unit quaternion n = (0, n) and a pure x = (0, x): the
 * reflection in the plane x·n = 0 (Lecture 2.1 e), computed as the two Hamilton products. Both are
 * given and returned as Quat; e.g. S_i(j) = iji = ki = j, S_i(k) = k, S_i(i) = −i. A non-unit pure n
 * is allowed: the result is divided by |n|² (n x n/|n|² = −n x n⁻¹), so n need not be normalised.
 * The scalar parts are used as given (for pure inputs the result is pure).
 * @throws RangeError when n is zero or non-finite.
 */
export function reflectPure(n: Quat, x: Quat, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const a0 = n[0];
  const a1 = n[1];
  const a2 = n[2];
  const a3 = n[3];
  const n2 = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  if (!(n2 > 0 && n2 < Infinity)) {
    throw new RangeError(
      n2 === 0 ? 'reflectPure: the zero quaternion is not a plane normal' : 'reflectPure: n is not finite',
    );
  }
  const b0 = x[0];
  const b1 = x[1];
  const b2 = x[2];
  const b3 = x[3];
  // t = n x
  const t0 = a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3;
  const t1 = a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2;
  const t2 = a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1;
  const t3 = a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0;
  // (t n)/|n|²
  const k = 1 / n2;
  out[0] = (t0 * a0 - t1 * a1 - t2 * a2 - t3 * a3) * k;
  out[1] = (t0 * a1 + t1 * a0 + t2 * a3 - t3 * a2) * k;
  out[2] = (t0 * a2 - t1 * a3 + t2 * a0 + t3 * a1) * k;
  out[3] = (t0 * a3 + t1 * a2 - t2 * a1 + t3 * a0) * k;
  return out;
}

/**
 * S_last ∘ … ∘ S_first as a 4x4 in the lecture's layout: the first plane acts first (Lecture 2.1 c,
 * f, g; docs/lecture-notes.md §0 "T = S2∘S1"). No planes give the identity.
 * @throws RangeError for a plane with a zero normal or non-finite data.
 */
export function composeReflections(planes: readonly Plane[]): number[];
export function composeReflections<T extends MutMat>(planes: readonly Plane[], out: T): T;
export function composeReflections<T extends MutMat>(planes: readonly Plane[], out?: T): T {
  const o = (out ?? newMat(16)) as T;
  _acc.fill(0);
  _acc[0] = 1;
  _acc[5] = 1;
  _acc[10] = 1;
  _acc[15] = 1;
  for (let i = 0; i < planes.length; i++) {
    reflectionMatrix(planes[i], _s);
    mat4Mul(_s, _acc, _acc);
  }
  for (let i = 0; i < 16; i++) o[i] = _acc[i];
  return o;
}

/** Reads the linear block A of m into _a; throws unless m is a finite isometry matrix. */
function readIsometry(fn: string, m: MatLike): void {
  if (m.length < 16) throw new RangeError(`${fn}: a 4x4 matrix needs 16 numbers, got ${m.length}`);
  for (let i = 0; i < 16; i++) {
    if (!Number.isFinite(m[i])) throw new RangeError(`${fn}: the matrix has a non-finite entry at ${i}`);
  }
  if (Math.abs(m[0] - 1) + Math.abs(m[1]) + Math.abs(m[2]) + Math.abs(m[3]) > ISOMETRY_ORTHO_EPS)
    throw new RangeError(`${fn}: the first row of an isometry matrix must be (1, 0, 0, 0) (lecture layout)`);
  _a[0] = m[5];
  _a[1] = m[6];
  _a[2] = m[7];
  _a[3] = m[9];
  _a[4] = m[10];
  _a[5] = m[11];
  _a[6] = m[13];
  _a[7] = m[14];
  _a[8] = m[15];
  // AᵀA = I within ISOMETRY_ORTHO_EPS
  for (let r = 0; r < 3; r++) {
    for (let c = r; c < 3; c++) {
      const g = _a[r] * _a[c] + _a[3 + r] * _a[3 + c] + _a[6 + r] * _a[6 + c];
      if (Math.abs(g - (r === c ? 1 : 0)) > ISOMETRY_ORTHO_EPS)
        throw new RangeError(
          `${fn}: the linear block A is not orthogonal (AᵀA ≠ I), so this is not an isometry`,
        );
    }
  }
}

function perpUnit(u0: number, u1: number, u2: number, out: MutVec3): MutVec3 {
  // u × e_k for the coordinate axis e_k least aligned with u, normalised.
  const x = Math.abs(u0);
  const y = Math.abs(u1);
  const z = Math.abs(u2);
  let a: number;
  let b: number;
  let c: number;
  if (x <= y && x <= z) {
    a = 0;
    b = u2;
    c = -u1;
  } else if (y <= z) {
    a = -u2;
    b = 0;
    c = u0;
  } else {
    a = u1;
    b = -u0;
    c = 0;
  }
  const l = Math.sqrt(a * a + b * b + c * c);
  out[0] = a / l;
  out[1] = b / l;
  out[2] = c / l;
  return out;
}

/**
 * Classifies the isometry m = [[1, 0], [v, A]] (Lecture 2.1 b, c, g; docs/lecture-notes.md W5 and the
 * "exactly 4 reflections" remark): identity, translation, rotation, screw (det A = +1) or
 * reflection, glide-reflection, rotoreflection (det A = −1), with the fields listed at
 * `IsometryInfo`. An angle (radians) or a length (relative to max(1, |v|)) below ISOMETRY_EPS = 1e-10
 * counts as zero: a rotation by 1e-7 rad is still a rotation, two coincident planes compose to the
 * identity. Axes come from Shepperd's method (stable at π); the axis point p ⊥ u solves
 * (I − R)p = v − h u: p = ½(v⊥ + cot(θ/2) u×v⊥). For nearly parallel planes that point is far away
 * (|d2 − d1|/δ, docs/lecture-notes.md §4.8) and ill-conditioned, but finite.
 * @throws RangeError when m is not a finite isometry matrix (first row (1, 0, 0, 0), A orthogonal).
 */
export function classifyIsometry(m: MatLike): IsometryInfo {
  readIsometry('classifyIsometry', m);
  const v0 = m[4];
  const v1 = m[8];
  const v2 = m[12];
  const vl = Math.sqrt(v0 * v0 + v1 * v1 + v2 * v2);
  const lenEps = ISOMETRY_EPS * Math.max(1, vl);
  const det = mat3Det(_a);
  if (det > 0) {
    fromRotationMatrix3(_a, _q);
    const s = Math.sqrt(_q[1] * _q[1] + _q[2] * _q[2] + _q[3] * _q[3]);
    const theta = 2 * Math.atan2(s, _q[0]);
    if (theta <= ISOMETRY_EPS) {
      if (vl <= lenEps) return { type: 'identity' };
      return {
        type: 'translation',
        translation: [v0, v1, v2],
        axisDirection: [v0 / vl, v1 / vl, v2 / vl],
        slide: vl,
      };
    }
    const u0 = _q[1] / s;
    const u1 = _q[2] / s;
    const u2 = _q[3] / s;
    const h = v0 * u0 + v1 * u1 + v2 * u2;
    const p = axisPoint(v0, v1, v2, u0, u1, u2, h, _q[0] / s);
    if (Math.abs(h) <= lenEps)
      return { type: 'rotation', axisPoint: p, axisDirection: [u0, u1, u2], angleRad: theta };
    return {
      type: 'screw',
      axisPoint: p,
      axisDirection: [u0, u1, u2],
      angleRad: theta,
      slide: h,
      translation: [h * u0, h * u1, h * u2],
    };
  }
  // det A = −1: −A is the rotation by β about w, and A = R_u(π − β) S_u with u = −w.
  for (let i = 0; i < 9; i++) _a[i] = -_a[i];
  fromRotationMatrix3(_a, _q);
  const s = Math.sqrt(_q[1] * _q[1] + _q[2] * _q[2] + _q[3] * _q[3]);
  const theta = 2 * Math.atan2(_q[0], s); // = π − β, in [0, π]
  if (theta <= ISOMETRY_EPS) {
    // A = I − 2nnᵀ: a reflection, perhaps followed by a glide g ⟂ n.
    const n0 = _q[1] / s;
    const n1 = _q[2] / s;
    const n2 = _q[3] / s;
    const h = v0 * n0 + v1 * n1 + v2 * n2;
    const plane: Plane = { normal: [n0, n1, n2], offset: h / 2 };
    const g0 = v0 - h * n0;
    const g1 = v1 - h * n1;
    const g2 = v2 - h * n2;
    const gl = Math.sqrt(g0 * g0 + g1 * g1 + g2 * g2);
    if (gl <= lenEps) return { type: 'reflection', plane };
    return {
      type: 'glide-reflection',
      plane,
      translation: [g0, g1, g2],
      axisDirection: [g0 / gl, g1 / gl, g2 / gl],
      slide: gl,
    };
  }
  let u0: number;
  let u1: number;
  let u2: number;
  let cot: number; // cot(θ/2)
  let angle = theta;
  if (Math.PI - theta <= ISOMETRY_EPS || s === 0) {
    // A = −I: the point reflection; the axis is arbitrary.
    u0 = 0;
    u1 = 0;
    u2 = 1;
    cot = 0;
    angle = Math.PI;
  } else {
    u0 = -_q[1] / s;
    u1 = -_q[2] / s;
    u2 = -_q[3] / s;
    cot = s / _q[0];
  }
  const h = v0 * u0 + v1 * u1 + v2 * u2;
  const c = axisPoint(v0, v1, v2, u0, u1, u2, h, cot) as MutVec3;
  c[0] += 0.5 * h * u0;
  c[1] += 0.5 * h * u1;
  c[2] += 0.5 * h * u2;
  return {
    type: 'rotoreflection',
    axisPoint: c,
    axisDirection: [u0, u1, u2],
    angleRad: angle,
    plane: { normal: [u0, u1, u2], offset: c[0] * u0 + c[1] * u1 + c[2] * u2 },
  };
}

/** p = ½(v⊥ + cot(θ/2) u × v⊥), v⊥ = v − h u (docs/lecture-notes.md W5). */
function axisPoint(
  v0: number,
  v1: number,
  v2: number,
  u0: number,
  u1: number,
  u2: number,
  h: number,
  cot: number,
): MutVec3 {
  const w0 = v0 - h * u0;
  const w1 = v1 - h * u1;
  const w2 = v2 - h * u2;
  return [
    0.5 * (w0 + cot * (u1 * w2 - u2 * w1)),
    0.5 * (w1 + cot * (u2 * w0 - u0 * w2)),
    0.5 * (w2 + cot * (u0 * w1 - u1 * w0)),
  ];
}

/**
 * Chasles' screw parameters of an orientation-preserving isometry m = [[1, 0], [v, R]]:
 * T(x) = R(x − p) + p + h u with R u = u, angle θ in [0, π] (u flipped to make it so), h = v·u and
 * p ⊥ u, p = ½(v⊥ + cot(θ/2) u×v⊥) (Lecture 2.1 g, corrected: docs/lecture-notes.md W5). A pure translation has
 * θ = 0, u = v/|v|, p = null, h = |v|; the identity has u = p = null and θ = h = 0. Zero thresholds as
 * in `classifyIsometry`.
 * @throws RangeError when m is not an isometry or reverses orientation (det A = −1).
 */
export function screwOf(m: MatLike): ScrewParams {
  readIsometry('screwOf', m);
  if (mat3Det(_a) < 0)
    throw new RangeError('screwOf: the isometry reverses orientation (det A = −1); use classifyIsometry');
  const info = classifyIsometry(m);
  switch (info.type) {
    case 'identity':
      return { angleRad: 0, axisDirection: null, axisPoint: null, slide: 0 };
    case 'translation':
      return { angleRad: 0, axisDirection: info.axisDirection!, axisPoint: null, slide: info.slide! };
    case 'rotation':
      return {
        angleRad: info.angleRad!,
        axisDirection: info.axisDirection!,
        axisPoint: info.axisPoint!,
        slide: 0,
      };
    default:
      return {
        angleRad: info.angleRad!,
        axisDirection: info.axisDirection!,
        axisPoint: info.axisPoint!,
        slide: info.slide!,
      };
  }
}

/**
 * The 4x4 (lecture layout) of the screw motion T(x) = R(x − p) + p + h u, R the rotation by
 * `angleRad` about the unit u (Theorem 2.1, right-hand rule): [[1, 0], [p − R p + h u, R]]
 * (docs/lecture-notes.md W5). `axisPoint` null means the origin; `axisDirection` null (with angle and slide 0)
 * gives the identity. A non-unit direction is normalised. Inverse of `screwOf`.
 * @throws RangeError for a zero direction, or a null direction with a non-zero angle or slide.
 */
export function screwMatrix(params: ScrewParams): number[];
export function screwMatrix<T extends MutMat>(params: ScrewParams, out: T): T;
export function screwMatrix<T extends MutMat>(params: ScrewParams, out?: T): T {
  const o = (out ?? newMat(16)) as T;
  const { angleRad, axisDirection, axisPoint: p, slide } = params;
  if (axisDirection === null) {
    if (angleRad !== 0 || slide !== 0)
      throw new RangeError('screwMatrix: a non-zero angle or slide needs an axisDirection');
    for (let i = 0; i < 16; i++) o[i] = i % 5 === 0 ? 1 : 0;
    return o;
  }
  if (!Number.isFinite(angleRad) || !Number.isFinite(slide))
    throw new RangeError('screwMatrix: the angle and the slide must be finite');
  const l = hypot3(axisDirection[0], axisDirection[1], axisDirection[2]);
  if (!(l > 0 && l < Infinity))
    throw new RangeError('screwMatrix: axisDirection is the zero vector or not finite');
  const u0 = axisDirection[0] / l;
  const u1 = axisDirection[1] / l;
  const u2 = axisDirection[2] / l;
  const sh = Math.sin(0.5 * angleRad);
  _q[0] = Math.cos(0.5 * angleRad);
  _q[1] = sh * u0;
  _q[2] = sh * u1;
  _q[3] = sh * u2;
  rotationMatrix3(_q, _a);
  const p0 = p === null ? 0 : p[0];
  const p1 = p === null ? 0 : p[1];
  const p2 = p === null ? 0 : p[2];
  o[0] = 1;
  o[1] = 0;
  o[2] = 0;
  o[3] = 0;
  o[4] = p0 - (_a[0] * p0 + _a[1] * p1 + _a[2] * p2) + slide * u0;
  o[8] = p1 - (_a[3] * p0 + _a[4] * p1 + _a[5] * p2) + slide * u1;
  o[12] = p2 - (_a[6] * p0 + _a[7] * p1 + _a[8] * p2) + slide * u2;
  o[5] = _a[0];
  o[6] = _a[1];
  o[7] = _a[2];
  o[9] = _a[3];
  o[10] = _a[4];
  o[11] = _a[5];
  o[13] = _a[6];
  o[14] = _a[7];
  o[15] = _a[8];
  return o;
}

/**
 * At most four planes whose reflections compose (`composeReflections`, first plane first) to the
 * isometry m (Lecture 2.1 c, Cartan–Dieudonné; constructive):
 * identity → []; translation v → two planes ⟂ v, |v|/2 apart; rotation (p, u, θ) → two planes
 * through the axis with n1 ⟂ u and n2 = n1 turned by θ/2 about u (so n1·n2 = cos θ/2,
 * n1×n2 = sin θ/2 u: the corrected Theorem 2.1, docs/lecture-notes.md W2); screw → those two, then two planes ⟂ u,
 * h/2 apart; reflection → its plane; glide-reflection → its plane, then two planes ⟂ g;
 * rotoreflection → its plane, then the two rotation planes. Exactly four are needed iff the motion
 * is a screw with angle ≠ 0 and slide ≠ 0.
 * @throws RangeError when m is not an isometry.
 */
export function reflectionsOf(m: MatLike): Plane[] {
  const info = classifyIsometry(m);
  switch (info.type) {
    case 'identity':
      return [];
    case 'translation':
    case 'glide-reflection': {
      const g = info.axisDirection!;
      const pair: Plane[] = [
        { normal: [g[0], g[1], g[2]], offset: 0 },
        { normal: [g[0], g[1], g[2]], offset: info.slide! / 2 },
      ];
      return info.type === 'translation' ? pair : [info.plane!, ...pair];
    }
    case 'reflection':
      return [info.plane!];
    default: {
      const u = info.axisDirection!;
      const p = info.axisPoint!;
      const half = info.angleRad! / 2;
      const n1 = perpUnit(u[0], u[1], u[2], [0, 0, 0]);
      const c = Math.cos(half);
      const s = Math.sin(half);
      const n2: MutVec3 = [
        c * n1[0] + s * (u[1] * n1[2] - u[2] * n1[1]),
        c * n1[1] + s * (u[2] * n1[0] - u[0] * n1[2]),
        c * n1[2] + s * (u[0] * n1[1] - u[1] * n1[0]),
      ];
      const rot: Plane[] = [
        { normal: n1, offset: n1[0] * p[0] + n1[1] * p[1] + n1[2] * p[2] },
        { normal: n2, offset: n2[0] * p[0] + n2[1] * p[1] + n2[2] * p[2] },
      ];
      if (info.type === 'rotation') return rot;
      if (info.type === 'rotoreflection') return [info.plane!, ...rot];
      const h = info.slide!;
      return [
        ...rot,
        { normal: [u[0], u[1], u[2]], offset: 0 },
        { normal: [u[0], u[1], u[2]], offset: h / 2 },
      ];
    }
  }
}
