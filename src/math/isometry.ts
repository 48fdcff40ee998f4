/**
 * Isometries of ℝ³ (Lecture 2.1): the classification of an isometry matrix (Chasles' screw theorem, Cartan–Dieudonné's "at most four reflections"); the reflections
 * themselves are in reflection.ts.
 *
 * Conventions (types.ts, docs/lecture-notes.md §0): the plane (n, d) is x·n = d, a non-unit n is normalised and
 * (n, d), (−n, −d) are one plane; an isometry's 4x4 is [[1, 0], [v, A]] (homogeneous coordinate
 * first, row-major), T(x) = A x + v; compositions read right to left, so S2∘S1 applies plane 1 first.
 */
import { mat3Det } from './mat';
import { newMat } from './quat-internal';
import { fromRotationMatrix3, rotationMatrix3 } from './quat-matrix';
import { ISOMETRY_EPS, ISOMETRY_ORTHO_EPS } from './tolerances';
import type { IsometryInfo, MatLike, MutMat, MutQuat, MutVec3, Plane, ScrewParams } from './types';
import { hypot3 } from './vec3';

// Scratch (module level, never returned).
const _q: MutQuat = [0, 0, 0, 0];
const _a = new Float64Array(9);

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
