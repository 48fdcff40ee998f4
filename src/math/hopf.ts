/**
 * The Hopf fibration h: S³ → S², h(q) = q i q̄ (= R_q(i), the image of i under the rotation of q;
 * Lecture 2.2's S³, docs/lecture-notes.md §3.11). The fibre over a point b of S² is the great
 * circle {q₀ (cos φ + i sin φ)} of S³ (q₀ any point with h(q₀) = b), which the projection from −1
 * (stereographic.ts, `stereographic`) sends to a circle of ℝ³, or to a line when it passes through
 * −1 (only the fibre over b = i does). Any two fibres are linked once.
 */
import { copy4 } from './copy4';
import { stereographic } from './stereographic';
import type { MutQuat, MutVec3, Quat, Vec3 } from './types';
import * as internal from './quat-internal';
import { shortestTurn } from './turn';
import { hypot3 } from './vec3';

// Module-local bindings of the kernels' helpers: a dev-server or test transform may turn an imported
// binding into a getter call on every use, and these run per point of a frame.
const { scaleByMax, unit3 } = internal;

const _s: MutQuat = [0, 0, 0, 0];
const _v: MutVec3 = [0, 0, 0];
const I_AXIS: Vec3 = [1, 0, 0];

/** A circle of ℝ³ (centre, unit normal, radius) or a line (a point and a unit direction). */
export type SpaceCurve =
  | { readonly kind: 'circle'; readonly centre: MutVec3; readonly normal: MutVec3; readonly radius: number }
  | { readonly kind: 'line'; readonly point: MutVec3; readonly direction: MutVec3 };

/** Above this max Re(q₀ e^{iφ}) a fibre counts as passing through −1's antipode's circle: a line. */
export const FIBRE_LINE_EPS = 1e-12;

/**
 * h(q) = q i q̄ for a unit quaternion q (q is normalised first), a point of S²: written out, the
 * first column of R_q. Lecture 1.2 (10).
 * @throws RangeError for the zero quaternion or a non-finite one.
 */
export function hopf(q: Quat, out: MutVec3 = [0, 0, 0]): MutVec3 {
  scaleByMax('hopf', q, 'is not a point of S³', _s);
  const a0 = _s[0];
  const a1 = _s[1];
  const a2 = _s[2];
  const a3 = _s[3];
  const n2 = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  out[0] = (a0 * a0 + a1 * a1 - a2 * a2 - a3 * a3) / n2;
  out[1] = (2 * (a1 * a2 + a0 * a3)) / n2;
  out[2] = (2 * (a1 * a3 - a0 * a2)) / n2;
  return out;
}

/**
 * A point q₀ of the fibre over b (b normalised first): h(q₀) = b. For b₁ ≥ 0 the shortest turn from
 * i to b (`shortestTurn`), (1 + b₁, (0, −b₃, b₂)) normalised; for b₁ < 0 the same fibre's point (0, (1 + b₁, b₂, b₃))
 * normalised, written through 1 + b₁ = (b₂² + b₃²)/(1 − b₁) to stay accurate near b = −i (j there).
 * @throws RangeError for a zero or non-finite b.
 */
export function hopfLift(b: Vec3, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const u3 = unit3('hopfLift', b, 'point', 'the zero vector is not a point of S²', _v);
  const x = u3[0];
  const y = u3[1];
  const z = u3[2];
  if (x >= 0) return shortestTurn(I_AXIS, u3, null, out);
  const s2 = y * y + z * z;
  if (s2 === 0) return copy4(0, 0, 1, 0, out);
  const a1 = s2 / (1 - x);
  const n = Math.hypot(a1, y, z);
  return copy4(0, a1 / n, y / n, z / n, out);
}

/** The fibre's point q₀ (cos φ + i sin φ) (right multiplication by e^{iφ} keeps h: it commutes with i). */
export function fibrePoint(q0: Quat, phiRad: number, out: MutQuat = [0, 0, 0, 0]): MutQuat {
  const c = Math.cos(phiRad);
  const s = Math.sin(phiRad);
  const a0 = q0[0];
  const a1 = q0[1];
  const a2 = q0[2];
  const a3 = q0[3];
  out[0] = a0 * c - a1 * s;
  out[1] = a1 * c + a0 * s;
  out[2] = a2 * c + a3 * s;
  out[3] = a3 * c - a2 * s;
  return out;
}

const _q0: MutQuat = [1, 0, 0, 0];
const _qa: MutQuat = [1, 0, 0, 0];

/**
 * The fibre over b projected from −1 into ℝ³: a circle (centre, normal along increasing φ by the
 * right-hand rule, radius), or the line through 0 along i for the fibre through −1 (b = i). Computed
 * from three points of the fibre a third of a turn apart, starting at its point nearest 1 (so all
 * three stay at least 1/2 away from −1, and their projections within the ball of radius √3).
 * @throws RangeError as `hopfLift`.
 */
export function fibreCurve(b: Vec3): SpaceCurve {
  const q0 = hopfLift(b, _q0);
  // Re(q₀ e^{iφ}) = a0 cos φ − a1 sin φ is largest at φ* = atan2(−a1, a0), where it is hypot(a0, a1).
  const phi = Math.atan2(-q0[1], q0[0]);
  const top = Math.hypot(q0[0], q0[1]);
  const pts: MutVec3[] = [];
  for (let k = 0; k < 3; k++) {
    fibrePoint(q0, phi + (2 * Math.PI * k) / 3, _qa);
    pts.push(stereographic(_qa) ?? [0, 0, 0]);
  }
  if (top >= 1 - FIBRE_LINE_EPS) {
    const d: MutVec3 = [pts[1][0] - pts[0][0], pts[1][1] - pts[0][1], pts[1][2] - pts[0][2]];
    const l = hypot3(d[0], d[1], d[2]);
    return { kind: 'line', point: pts[0], direction: [d[0] / l, d[1] / l, d[2] / l] };
  }
  return circleThrough(pts[0], pts[1], pts[2]);
}

/**
 * The circle through three points of ℝ³ (its normal by the right-hand rule from p₁ → p₂ → p₃).
 * @throws RangeError when the points are (nearly) collinear.
 */
export function circleThrough(p1: Vec3, p2: Vec3, p3: Vec3): SpaceCurve {
  const ax = p2[0] - p1[0];
  const ay = p2[1] - p1[1];
  const az = p2[2] - p1[2];
  const bx = p3[0] - p1[0];
  const by = p3[1] - p1[1];
  const bz = p3[2] - p1[2];
  const nx = ay * bz - az * by;
  const ny = az * bx - ax * bz;
  const nz = ax * by - ay * bx;
  const n2 = nx * nx + ny * ny + nz * nz;
  const a2 = ax * ax + ay * ay + az * az;
  const b2 = bx * bx + by * by + bz * bz;
  if (!(n2 > 1e-24 * a2 * b2)) throw new RangeError('circleThrough: the three points are collinear');
  // centre − p1 = (|a|² (b × n) + |b|² (n × a)) / (2 |n|²), n = a × b
  const bnx = by * nz - bz * ny;
  const bny = bz * nx - bx * nz;
  const bnz = bx * ny - by * nx;
  const nax = ny * az - nz * ay;
  const nay = nz * ax - nx * az;
  const naz = nx * ay - ny * ax;
  const k = 1 / (2 * n2);
  const cx = (a2 * bnx + b2 * nax) * k;
  const cy = (a2 * bny + b2 * nay) * k;
  const cz = (a2 * bnz + b2 * naz) * k;
  const nl = Math.sqrt(n2);
  return {
    kind: 'circle',
    centre: [p1[0] + cx, p1[1] + cy, p1[2] + cz],
    normal: [nx / nl, ny / nl, nz / nl],
    radius: hypot3(cx, cy, cz),
  };
}

/**
 * The Gauss linking integral of two closed polygons (flat x, y, z, ...; the last point joins the
 * first): Lk = (1/4π) Σ over segment pairs of the solid angle they subtend, by the exact formula
 * for two straight segments (Klenin and Langowski's), so the sum is an integer up to rounding for
 * polygons that do not meet. Two Hopf fibres give ±1.
 * @throws RangeError for a polygon with fewer than 3 points.
 */
export function linkingNumber(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const na = Math.floor(a.length / 3);
  const nb = Math.floor(b.length / 3);
  if (na < 3 || nb < 3) throw new RangeError('linkingNumber: each polygon needs at least 3 points');
  let total = 0;
  for (let i = 0; i < na; i++) {
    const i2 = (i + 1) % na;
    for (let j = 0; j < nb; j++) {
      const j2 = (j + 1) % nb;
      total += segmentPairSolidAngle(a, i, i2, b, j, j2);
    }
  }
  return total / (4 * Math.PI);
}

/** The signed solid angle Ω of segments (a_i a_i2, b_j b_j2): the quadrilateral of the four vectors. */
function segmentPairSolidAngle(
  a: ArrayLike<number>,
  i: number,
  i2: number,
  b: ArrayLike<number>,
  j: number,
  j2: number,
): number {
  // r_ij = b_j − a_i etc.
  const r13 = [b[3 * j] - a[3 * i], b[3 * j + 1] - a[3 * i + 1], b[3 * j + 2] - a[3 * i + 2]];
  const r14 = [b[3 * j2] - a[3 * i], b[3 * j2 + 1] - a[3 * i + 1], b[3 * j2 + 2] - a[3 * i + 2]];
  const r23 = [b[3 * j] - a[3 * i2], b[3 * j + 1] - a[3 * i2 + 1], b[3 * j + 2] - a[3 * i2 + 2]];
  const r24 = [b[3 * j2] - a[3 * i2], b[3 * j2 + 1] - a[3 * i2 + 1], b[3 * j2 + 2] - a[3 * i2 + 2]];
  const n1 = unitCross(r13, r14);
  const n2 = unitCross(r14, r24);
  const n3 = unitCross(r24, r23);
  const n4 = unitCross(r23, r13);
  if (!n1 || !n2 || !n3 || !n4) return 0;
  const omega =
    Math.asin(clamp(dot(n1, n2))) +
    Math.asin(clamp(dot(n2, n3))) +
    Math.asin(clamp(dot(n3, n4))) +
    Math.asin(clamp(dot(n4, n1)));
  const s1 = [a[3 * i2] - a[3 * i], a[3 * i2 + 1] - a[3 * i + 1], a[3 * i2 + 2] - a[3 * i + 2]];
  const s2 = [b[3 * j2] - b[3 * j], b[3 * j2 + 1] - b[3 * j + 1], b[3 * j2 + 2] - b[3 * j + 2]];
  const c = [s2[1] * s1[2] - s2[2] * s1[1], s2[2] * s1[0] - s2[0] * s1[2], s2[0] * s1[1] - s2[1] * s1[0]];
  return dot(c, r13) > 0 ? omega : -omega;
}

function unitCross(u: number[], v: number[]): number[] | null {
  const x = u[1] * v[2] - u[2] * v[1];
  const y = u[2] * v[0] - u[0] * v[2];
  const z = u[0] * v[1] - u[1] * v[0];
  const l = Math.hypot(x, y, z);
  return l > 0 ? [x / l, y / l, z / l] : null;
}

function dot(u: number[], v: number[]): number {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

function clamp(x: number): number {
  return Math.max(-1, Math.min(1, x));
}
