/**
 * Shared arbitraries and comparisons for the src/math tests. fast-check runs with a fixed seed and
 * a fixed number of runs, so every run of the suite checks the same inputs.
 */
import fc from 'fast-check';
import { expect } from 'vitest';
import type { Plane, Quat, Vec3 } from '../../src/math';

fc.configureGlobal({ seed: 20261214, numRuns: 100, endOnFailure: true });

export { fc };

/** Scales used to multiply random quaternions and vectors: unit-ish, tiny and huge (docs/lecture-notes.md §4.7). */
export const SCALES = [1, 1e-170, 1e150, 1e-8, 1e8, 0.37, 2.9] as const;
export const scaleArb = fc.oneof(
  { weight: 3, arbitrary: fc.double({ min: 0.25, max: 4, noNaN: true }) },
  { weight: 2, arbitrary: fc.constantFrom(...SCALES) },
);

const coord = fc.double({ min: -1, max: 1, noNaN: true });

/** A quaternion of norm in [0.2, 2] (any direction in ℝ⁴). */
export const quatArb: fc.Arbitrary<Quat> = fc
  .tuple(coord, coord, coord, coord)
  .filter(([a, b, c, d]) => a * a + b * b + c * c + d * d > 0.04);

/** A unit quaternion. */
export const unitQuatArb: fc.Arbitrary<Quat> = quatArb.map(normalize4);

/** A non-zero quaternion at any of the scales (non-unit, tiny and huge included). */
export const anyQuatArb: fc.Arbitrary<Quat> = fc.tuple(quatArb, scaleArb).map(([q, s]) => scale4(q, s));

/** A vector with coordinates in [−10, 10]. */
export const vecArb: fc.Arbitrary<Vec3> = fc.tuple(
  fc.double({ min: -10, max: 10, noNaN: true }),
  fc.double({ min: -10, max: 10, noNaN: true }),
  fc.double({ min: -10, max: 10, noNaN: true }),
);

/** A unit vector. */
export const unitVecArb: fc.Arbitrary<Vec3> = fc
  .tuple(coord, coord, coord)
  .filter(([a, b, c]) => a * a + b * b + c * c > 0.04)
  .map(([a, b, c]) => {
    const l = Math.hypot(a, b, c);
    return [a / l, b / l, c / l] as const;
  });

/** A non-zero vector at any scale (for axes and normals, which are normalised). */
export const axisArb: fc.Arbitrary<Vec3> = fc
  .tuple(unitVecArb, scaleArb)
  .map(([u, s]) => [u[0] * s, u[1] * s, u[2] * s] as const);

/** A plane x·n = d with a non-unit normal (any scale) and offset in [−5, 5]. */
export const planeArb: fc.Arbitrary<Plane> = fc
  .tuple(
    unitVecArb,
    fc.double({ min: 0.2, max: 5, noNaN: true }),
    fc.double({ min: -5, max: 5, noNaN: true }),
  )
  .map(([n, s, d]) => ({ normal: [n[0] * s, n[1] * s, n[2] * s] as const, offset: d * s }));

/** An angle in (−π, π]. */
export const angleArb = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

export function normalize4(q: Quat): Quat {
  const l = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / l, q[1] / l, q[2] / l, q[3] / l];
}
export function scale4(q: Quat, s: number): Quat {
  return [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
}

/** max |a_i − b_i|. */
export function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs(a[i] - b[i]);
    if (!(d <= m)) m = d; // NaN propagates
  }
  return m;
}

/** Asserts max |a_i − b_i| ≤ tol · max(1, max|b_i|) (relative for large values). */
export function expectClose(a: ArrayLike<number>, b: ArrayLike<number>, tol = 1e-12): void {
  let s = 1;
  for (let i = 0; i < b.length; i++) s = Math.max(s, Math.abs(b[i]));
  const d = maxDiff(a, b);
  if (!(d <= tol * s)) {
    throw new Error(`not close (max diff ${d}, tol ${tol * s}):\n  got      ${fmt(a)}\n  expected ${fmt(b)}`);
  }
}

/** Asserts max |a_i − b_i| ≤ tol · max_i |b_i| (purely relative: for tiny and huge values). */
export function expectRelClose(a: ArrayLike<number>, b: ArrayLike<number>, tol = 1e-12): void {
  let s = 0;
  for (let i = 0; i < b.length; i++) s = Math.max(s, Math.abs(b[i]));
  const d = maxDiff(a, b);
  if (!(d <= tol * s)) {
    throw new Error(`not close (max diff ${d}, tol ${tol * s}):\n  got      ${fmt(a)}\n  expected ${fmt(b)}`);
  }
}

function fmt(a: ArrayLike<number>): string {
  return Array.from(a, (x) => x.toPrecision(17)).join(', ');
}

/** Row-major n×n matrix product, written independently of src/math. */
export function matMul(a: ArrayLike<number>, b: ArrayLike<number>, n: number): number[] {
  const o: number[] = [];
  for (let r = 0; r < n; r++)
    for (let c = 0; c < n; c++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += a[r * n + k] * b[k * n + c];
      o.push(s);
    }
  return o;
}

export function matVec(a: ArrayLike<number>, x: ArrayLike<number>, n: number): number[] {
  const o: number[] = [];
  for (let r = 0; r < n; r++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += a[r * n + k] * x[k];
    o.push(s);
  }
  return o;
}

export function transpose(a: ArrayLike<number>, n: number): number[] {
  const o: number[] = [];
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) o.push(a[c * n + r]);
  return o;
}

export function identity(n: number): number[] {
  const o: number[] = [];
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) o.push(r === c ? 1 : 0);
  return o;
}

/** The Hamilton product straight from the lecture's formula (a0b0 − x·y, a0y + b0x + x×y). */
export function hamilton(p: Quat, q: Quat): Quat {
  const [a0, x1, x2, x3] = p;
  const [b0, y1, y2, y3] = q;
  return [
    a0 * b0 - (x1 * y1 + x2 * y2 + x3 * y3),
    a0 * y1 + b0 * x1 + (x2 * y3 - x3 * y2),
    a0 * y2 + b0 * x2 + (x3 * y1 - x1 * y3),
    a0 * y3 + b0 * x3 + (x1 * y2 - x2 * y1),
  ];
}

/** Asserts that f throws a RangeError whose message starts with `fn:` and matches `re`. */
export function expectRangeError(f: () => unknown, fn: string, re?: RegExp): void {
  let err: unknown;
  try {
    f();
  } catch (e) {
    err = e;
  }
  expect(err).toBeInstanceOf(RangeError);
  const msg = (err as Error).message;
  expect(msg.startsWith(`${fn}:`)).toBe(true);
  if (re) expect(msg).toMatch(re);
}
