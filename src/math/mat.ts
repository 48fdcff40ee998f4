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

/**
 * The 3x3 product a·b (b acts first on a column vector): (ab)_rc = Σ_k a_rk b_kc. Unrolled on
 * purpose, as mat4Mul: a loop over r, c, k (through a scratch, since out may alias a or b) measured
 * 3x slower.
 */
export function mat3Mul(a: MatLike, b: MatLike): number[];
export function mat3Mul<T extends MutMat>(a: MatLike, b: MatLike, out: T): T;
export function mat3Mul<T extends MutMat>(a: MatLike, b: MatLike, out?: T): T {
  const o = (out ?? newMat(9)) as T;
  const a00 = a[0],
    a01 = a[1],
    a02 = a[2],
    a10 = a[3],
    a11 = a[4],
    a12 = a[5],
    a20 = a[6],
    a21 = a[7],
    a22 = a[8];
  const b00 = b[0],
    b01 = b[1],
    b02 = b[2],
    b10 = b[3],
    b11 = b[4],
    b12 = b[5],
    b20 = b[6],
    b21 = b[7],
    b22 = b[8];
  o[0] = a00 * b00 + a01 * b10 + a02 * b20;
  o[1] = a00 * b01 + a01 * b11 + a02 * b21;
  o[2] = a00 * b02 + a01 * b12 + a02 * b22;
  o[3] = a10 * b00 + a11 * b10 + a12 * b20;
  o[4] = a10 * b01 + a11 * b11 + a12 * b21;
  o[5] = a10 * b02 + a11 * b12 + a12 * b22;
  o[6] = a20 * b00 + a21 * b10 + a22 * b20;
  o[7] = a20 * b01 + a21 * b11 + a22 * b21;
  o[8] = a20 * b02 + a21 * b12 + a22 * b22;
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
 * Unrolled on purpose (every entry loaded once, so out may alias a or b): a loop measured 3.5x slower.
 */
export function mat4Mul(a: MatLike, b: MatLike): number[];
export function mat4Mul<T extends MutMat>(a: MatLike, b: MatLike, out: T): T;
export function mat4Mul<T extends MutMat>(a: MatLike, b: MatLike, out?: T): T {
  const o = (out ?? newMat(16)) as T;
  const a00 = a[0],
    a01 = a[1],
    a02 = a[2],
    a03 = a[3];
  const a10 = a[4],
    a11 = a[5],
    a12 = a[6],
    a13 = a[7];
  const a20 = a[8],
    a21 = a[9],
    a22 = a[10],
    a23 = a[11];
  const a30 = a[12],
    a31 = a[13],
    a32 = a[14],
    a33 = a[15];
  const b00 = b[0],
    b01 = b[1],
    b02 = b[2],
    b03 = b[3];
  const b10 = b[4],
    b11 = b[5],
    b12 = b[6],
    b13 = b[7];
  const b20 = b[8],
    b21 = b[9],
    b22 = b[10],
    b23 = b[11];
  const b30 = b[12],
    b31 = b[13],
    b32 = b[14],
    b33 = b[15];
  o[0] = a00 * b00 + a01 * b10 + a02 * b20 + a03 * b30;
  o[1] = a00 * b01 + a01 * b11 + a02 * b21 + a03 * b31;
  o[2] = a00 * b02 + a01 * b12 + a02 * b22 + a03 * b32;
  o[3] = a00 * b03 + a01 * b13 + a02 * b23 + a03 * b33;
  o[4] = a10 * b00 + a11 * b10 + a12 * b20 + a13 * b30;
  o[5] = a10 * b01 + a11 * b11 + a12 * b21 + a13 * b31;
  o[6] = a10 * b02 + a11 * b12 + a12 * b22 + a13 * b32;
  o[7] = a10 * b03 + a11 * b13 + a12 * b23 + a13 * b33;
  o[8] = a20 * b00 + a21 * b10 + a22 * b20 + a23 * b30;
  o[9] = a20 * b01 + a21 * b11 + a22 * b21 + a23 * b31;
  o[10] = a20 * b02 + a21 * b12 + a22 * b22 + a23 * b32;
  o[11] = a20 * b03 + a21 * b13 + a22 * b23 + a23 * b33;
  o[12] = a30 * b00 + a31 * b10 + a32 * b20 + a33 * b30;
  o[13] = a30 * b01 + a31 * b11 + a32 * b21 + a33 * b31;
  o[14] = a30 * b02 + a31 * b12 + a32 * b22 + a33 * b32;
  o[15] = a30 * b03 + a31 * b13 + a32 * b23 + a33 * b33;
  return o;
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
