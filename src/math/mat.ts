/**
 * 3x3 and 4x4 matrices, row-major as the lecture prints them (entry (r, c) is m[r * n + c]), acting
 * on column vectors. An isometry's 4x4 matrix is in the lecture's layout, homogeneous coordinate
 * first: [[1, 0], [v, A]] acting on (1, x1, x2, x3) (Lecture 2.1 a, b; docs/lecture-notes.md §0).
 * Every function returns a fresh value or writes and returns `out` (its last argument), which may
 * alias an input.
 */
import type { MatLike, MutMat, MutVec3, Vec3 } from './types';

function newMat(n: number): number[] {
  const a = new Array<number>(n);
  for (let i = 0; i < n; i++) a[i] = 0;
  return a;
}

/** The 3x3 product a·b (b acts first on a column vector): (ab)_rc = Σ_k a_rk b_kc. */
export function mat3Mul(a: MatLike, b: MatLike): number[];
export function mat3Mul<T extends MutMat>(a: MatLike, b: MatLike, out: T): T;
export function mat3Mul<T extends MutMat>(a: MatLike, b: MatLike, out?: T): T {
  return matMul(3, a, b, (out ?? newMat(9)) as T);
}

const _prod = new Float64Array(16);

/**
 * The n×n product a·b (n = 3 or 4) into o: (ab)_rc = Σ_k a_rk b_kc, summed from k = 0 up. Written
 * through a scratch, so that o may alias a or b; allocation-free.
 */
function matMul<T extends MutMat>(n: number, a: MatLike, b: MatLike, o: T): T {
  const p = _prod;
  for (let r = 0; r < n; r++) {
    const row = r * n;
    for (let c = 0; c < n; c++) {
      let s = a[row] * b[c];
      for (let k = 1; k < n; k++) s += a[row + k] * b[k * n + c];
      p[row + c] = s;
    }
  }
  for (let i = 0; i < n * n; i++) o[i] = p[i];
  return o;
}

/** The transpose Aᵀ of a 3x3 matrix (for an orthogonal A, its inverse: observation (d)). */
export function mat3Transpose(a: MatLike): number[];
export function mat3Transpose<T extends MutMat>(a: MatLike, out: T): T;
export function mat3Transpose<T extends MutMat>(a: MatLike, out?: T): T {
  const o = (out ?? newMat(9)) as T;
  const a01 = a[1],
    a02 = a[2],
    a10 = a[3],
    a12 = a[5],
    a20 = a[6],
    a21 = a[7];
  o[0] = a[0];
  o[1] = a10;
  o[2] = a20;
  o[3] = a01;
  o[4] = a[4];
  o[5] = a21;
  o[6] = a02;
  o[7] = a12;
  o[8] = a[8];
  return o;
}

/** det A of a 3x3 matrix (rule of Sarrus): +1 for a rotation, −1 for a reflection (Lecture (d), 2.1 d). */
export function mat3Det(a: MatLike): number {
  return (
    a[0] * (a[4] * a[8] - a[5] * a[7]) -
    a[1] * (a[3] * a[8] - a[5] * a[6]) +
    a[2] * (a[3] * a[7] - a[4] * a[6])
  );
}

/** A x for a 3x3 matrix A and a column vector x. */
export function mat3MulVec(a: MatLike, x: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const x0 = x[0];
  const x1 = x[1];
  const x2 = x[2];
  out[0] = a[0] * x0 + a[1] * x1 + a[2] * x2;
  out[1] = a[3] * x0 + a[4] * x1 + a[5] * x2;
  out[2] = a[6] * x0 + a[7] * x1 + a[8] * x2;
  return out;
}

/**
 * The 4x4 product a·b = a∘b: b acts first (Lecture 2.1 b: composition of isometries is M2·M1;
 * docs/lecture-notes.md §3.5). Works for any 4x4 matrices, isometries in the lecture's layout included.
 */
export function mat4Mul(a: MatLike, b: MatLike): number[];
export function mat4Mul<T extends MutMat>(a: MatLike, b: MatLike, out: T): T;
export function mat4Mul<T extends MutMat>(a: MatLike, b: MatLike, out?: T): T {
  return matMul(4, a, b, (out ?? newMat(16)) as T);
}

/**
 * T(x) = A x + v for an isometry matrix m = [[1, 0], [v, A]] in the lecture's layout (Lecture 2.1 b),
 * returned as a Vec3: row r = 1..3 of m is (v_r, A_r1, A_r2, A_r3). The first row of m is assumed to
 * be (1, 0, 0, 0) (an affine map), so no division by a homogeneous coordinate is made.
 */
export function mat4MulPoint(m: MatLike, x: Vec3, out: MutVec3 = [0, 0, 0]): MutVec3 {
  const x0 = x[0];
  const x1 = x[1];
  const x2 = x[2];
  out[0] = m[4] + m[5] * x0 + m[6] * x1 + m[7] * x2;
  out[1] = m[8] + m[9] * x0 + m[10] * x1 + m[11] * x2;
  out[2] = m[12] + m[13] * x0 + m[14] * x1 + m[15] * x2;
  return out;
}

/** The translation T_v(x) = x + v as the 4x4 [[1, 0], [v, I]] (Lecture 2.1 a). */
export function translationMatrix(v: Vec3): number[];
export function translationMatrix<T extends MutMat>(v: Vec3, out: T): T;
export function translationMatrix<T extends MutMat>(v: Vec3, out?: T): T {
  return isometryMatrix(IDENTITY3, v, (out ?? newMat(16)) as T);
}
const IDENTITY3: readonly number[] = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * The isometry T(x) = A x + v as the 4x4 [[1, 0], [v, A]] (Lecture 2.1 b), for a 3x3 row-major A
 * (orthogonal for an isometry; not checked).
 */
export function isometryMatrix(a3: MatLike, v: Vec3): number[];
export function isometryMatrix<T extends MutMat>(a3: MatLike, v: Vec3, out: T): T;
export function isometryMatrix<T extends MutMat>(a3: MatLike, v: Vec3, out?: T): T {
  const o = (out ?? newMat(16)) as T;
  o[0] = 1;
  o[1] = 0;
  o[2] = 0;
  o[3] = 0;
  // row r + 1 = (v_r, A_r0, A_r1, A_r2)
  for (let r = 0; r < 3; r++) {
    o[4 + 4 * r] = v[r];
    for (let c = 0; c < 3; c++) o[5 + 4 * r + c] = a3[3 * r + c];
  }
  return o;
}
