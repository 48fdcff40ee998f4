/**
 * Complex numbers as small pure functions, for the plane ℂ of the stereographic projection from
 * N = (0, 0, 1) onto x₃ = 0 (z = x₁ + i x₂; Lecture 2.1, docs/lecture-notes.md, claim table item
 * 2.1) and the Möbius maps of mobius.ts. A complex number is `[re, im]`. Every function returns a
 * fresh value or writes and returns an optional `out`, its last argument, which may alias an input.
 */

/** A complex number z = re + i·im, as `[re, im]`. */
export type Complex = readonly [number, number];
/** A writable complex number, for `out` arguments (and what functions return). */
export type MutComplex = [number, number];

/** z + w. */
export function cAdd(z: Complex, w: Complex, out: MutComplex = [0, 0]): MutComplex {
  out[0] = z[0] + w[0];
  out[1] = z[1] + w[1];
  return out;
}

/** z − w. */
export function cSub(z: Complex, w: Complex, out: MutComplex = [0, 0]): MutComplex {
  out[0] = z[0] - w[0];
  out[1] = z[1] - w[1];
  return out;
}

/** z·w = (x u − y v) + i (x v + y u). */
export function cMul(z: Complex, w: Complex, out: MutComplex = [0, 0]): MutComplex {
  const re = z[0] * w[0] - z[1] * w[1];
  const im = z[0] * w[1] + z[1] * w[0];
  out[0] = re;
  out[1] = im;
  return out;
}

/** s·z for a real s. */
export function cScale(z: Complex, s: number, out: MutComplex = [0, 0]): MutComplex {
  out[0] = z[0] * s;
  out[1] = z[1] * s;
  return out;
}

/** The conjugate z̄ = x − i y. */
export function cConj(z: Complex, out: MutComplex = [0, 0]): MutComplex {
  out[0] = z[0];
  out[1] = -z[1];
  return out;
}

/** |z|, without overflow or underflow. */
export function cAbs(z: Complex): number {
  return Math.hypot(z[0], z[1]);
}

/**
 * z / w, by Smith's method (no overflow for large or small w).
 * @throws RangeError when w = 0 (the quotient is ∞: callers that mean ∞ test for it first).
 */
export function cDiv(z: Complex, w: Complex, out: MutComplex = [0, 0]): MutComplex {
  const c = w[0];
  const d = w[1];
  if (c === 0 && d === 0) throw new RangeError('cDiv: division by the complex number 0');
  const a = z[0];
  const b = z[1];
  let re: number;
  let im: number;
  if (Math.abs(c) >= Math.abs(d)) {
    const r = d / c;
    const t = 1 / (c + d * r);
    re = (a + b * r) * t;
    im = (b - a * r) * t;
  } else {
    const r = c / d;
    const t = 1 / (c * r + d);
    re = (a * r + b) * t;
    im = (b * r - a) * t;
  }
  out[0] = re;
  out[1] = im;
  return out;
}

/** The principal square root √z (re ≥ 0), computed without cancellation. */
export function cSqrt(z: Complex, out: MutComplex = [0, 0]): MutComplex {
  const x = z[0];
  const y = z[1];
  const r = Math.hypot(x, y);
  if (r === 0) {
    out[0] = 0;
    out[1] = 0;
    return out;
  }
  const t = Math.sqrt((r + Math.abs(x)) / 2);
  if (x >= 0) {
    out[0] = t;
    out[1] = y / (2 * t);
  } else {
    out[0] = Math.abs(y) / (2 * t);
    out[1] = y < 0 ? -t : t;
  }
  return out;
}
