/**
 * Rotations of S² as Möbius maps of ℂ (Lecture 2.1's remark on the stereographic projection;
 * docs/lecture-notes.md, claim table item 2.1). With p the projection from N = (0, 0, 1) onto x₃ = 0
 * (stereographic.ts), a unit quaternion q = (a0, a1, a2, a3) gives the map
 *
 *   M_q(z) = (a z + b)/(c z + d),  a = a0 + a3 i,  b = −a2 + a1 i,  c = −b̄,  d = ā,
 *
 * with ad − bc = |q|² = 1 and M_q(p(x)) = p(R_q x) for every x on S² (R_q x = q x q⁻¹, active).
 * In the ℂ² form of ℍ with k as the complex unit (the axis through N), q = z + w j with
 * z = a0 + a3 k and w = a2 − a1 k, and the matrix of M_q is [[z, −w], [w̄, z̄]] (k read as i).
 * M_q is a Euclidean rotation of the plane (z ↦ a² z) exactly when b = 0: q turns about the polar
 * axis. q and −q give the same map; M_pq = M_p ∘ M_q.
 *
 * A map is stored flat as [Re a, Im a, Re b, Im b, Re c, Im c, Re d, Im d]. Every function returns a
 * fresh value or writes and returns an optional `out`, its last argument, which may alias an input.
 */
import { cDiv, cSqrt, type Complex, type MutComplex } from './complex';
import * as quat from './quat';
import * as internal from './quat-internal';
import type { MutQuat, Quat, Vec3 } from './types';
import { poleFrame } from './stereographic';

// Module-local bindings of the kernels' helpers: a dev-server or test transform may turn an imported
// binding into a getter call on every use, and these run per point of a frame.
const { conj, mul } = quat;
const { unitByMax } = internal;
const divide = cDiv;

/** A Möbius map z ↦ (az + b)/(cz + d), flat: [Re a, Im a, Re b, Im b, Re c, Im c, Re d, Im d]. */
export type Mobius = ArrayLike<number>;
/** A writable Möbius map store (8 numbers). */
export type MutMobius = number[] | Float64Array;

/**
 * Below this size (relative to the map's largest coefficient) a coefficient counts as 0: b = c = 0
 * makes M a Euclidean rotation about 0, and b = c = 0 with a = d the identity.
 */
export const MOBIUS_EPS = 1e-12;

function newMobius(): number[] {
  return [0, 0, 0, 0, 0, 0, 0, 0];
}

/**
 * The Möbius map of the rotation R_q (see the file's comment); q is normalised first.
 * @throws RangeError for the zero quaternion or a non-finite one.
 */
export function mobiusOfQuat(q: Quat, out: MutMobius = newMobius()): MutMobius {
  const u = unitByMax('mobiusOfQuat', q, 'is not a rotation', _u);
  const a0 = u[0];
  const a1 = u[1];
  const a2 = u[2];
  const a3 = u[3];
  out[0] = a0;
  out[1] = a3;
  out[2] = -a2;
  out[3] = a1;
  out[4] = a2;
  out[5] = a1;
  out[6] = a0;
  out[7] = -a3;
  return out;
}

const _u: MutQuat = [1, 0, 0, 0];
const _qr: MutQuat = [1, 0, 0, 0];
const _qt: MutQuat = [1, 0, 0, 0];

/**
 * The Möbius map of R_q seen through the projection from the pole P (`stereographicFromPole` with
 * r = `poleFrame(P)`): M^P_q = M_{r̄ q r}, since p_P(R_q x) = p(R_r̄ R_q R_r R_r̄ x). It is a Euclidean
 * rotation of P's plane exactly when P lies on the axis of q (P = ±u). No allocation.
 * @throws RangeError for a bad q or pole.
 */
export function mobiusOfQuatFromPole(q: Quat, pole: Vec3, out: MutMobius = newMobius()): MutMobius {
  const r = poleFrame(pole, _qr);
  // t = r̄ q r (r̄ = conj r for a unit r)
  mul(mul(conj(r, _qt), q, _qt), r, _qt);
  return mobiusOfQuat(_qt, out);
}

/**
 * M(z) = (az + b)/(cz + d) on the Riemann sphere ℂ ∪ {∞}: `null` stands for ∞ (as input and as
 * output: M(∞) = a/c, and M(−d/c) = ∞). No allocation.
 */
export function mobiusApply(m: Mobius, z: Complex | null, out: MutComplex = [0, 0]): MutComplex | null {
  let nr: number;
  let ni: number;
  let dr: number;
  let di: number;
  if (z === null) {
    nr = m[0];
    ni = m[1];
    dr = m[4];
    di = m[5];
  } else {
    const x = z[0];
    const y = z[1];
    nr = m[0] * x - m[1] * y + m[2];
    ni = m[0] * y + m[1] * x + m[3];
    dr = m[4] * x - m[5] * y + m[6];
    di = m[4] * y + m[5] * x + m[7];
  }
  if (dr === 0 && di === 0) return null;
  _num[0] = nr;
  _num[1] = ni;
  _den[0] = dr;
  _den[1] = di;
  return divide(_num, _den, out);
}
const _num: MutComplex = [0, 0];
const _den: MutComplex = [0, 0];

/** The composition M₁ ∘ M₂ (M₂ first): the product of their matrices [[a, b], [c, d]]. */
export function mobiusCompose(m1: Mobius, m2: Mobius, out: MutMobius = newMobius()): MutMobius {
  // Entry (r, c) of the product, at 4r + 2c: m1's row r (entries at 4r and 4r + 2) times m2's
  // column c (entries at 2c and 4 + 2c), in complex arithmetic; through a scratch, so that out may
  // alias m1 or m2.
  for (let r = 0; r < 2; r++) {
    for (let c = 0; c < 2; c++) {
      const x = 4 * r;
      const y = 2 * c;
      const pr = m1[x];
      const pi = m1[x + 1];
      const qr = m1[x + 2];
      const qi = m1[x + 3];
      const ur = m2[y];
      const ui = m2[y + 1];
      const wr = m2[y + 4];
      const wi = m2[y + 5];
      _prod[x + y] = pr * ur - pi * ui + (qr * wr - qi * wi);
      _prod[x + y + 1] = pr * ui + pi * ur + (qr * wi + qi * wr);
    }
  }
  for (let i = 0; i < 8; i++) out[i] = _prod[i];
  return out;
}
const _prod = new Float64Array(8);

/** ad − bc (1 for the map of a unit quaternion). */
export function mobiusDeterminant(m: Mobius, out: MutComplex = [0, 0]): MutComplex {
  out[0] = m[0] * m[6] - m[1] * m[7] - (m[2] * m[4] - m[3] * m[5]);
  out[1] = m[0] * m[7] + m[1] * m[6] - (m[2] * m[5] + m[3] * m[4]);
  return out;
}

function maxCoef(m: Mobius): number {
  let x = 0;
  for (let i = 0; i < 8; i++) x = Math.max(x, Math.abs(m[i]));
  return x;
}

/** Whether two maps are one map: their matrices agree up to a common sign (within eps, relative). */
export function sameMobius(m1: Mobius, m2: Mobius, eps: number = 1e-9): boolean {
  const s = Math.max(maxCoef(m1), maxCoef(m2), 1e-300);
  let plus = 0;
  let minus = 0;
  for (let i = 0; i < 8; i++) {
    plus = Math.max(plus, Math.abs(m1[i] - m2[i]));
    minus = Math.max(minus, Math.abs(m1[i] + m2[i]));
  }
  return Math.min(plus, minus) <= eps * s;
}

/** True when M is a Euclidean rotation of the plane about 0, z ↦ (a/d) z with |a/d| = 1 (b = c = 0). */
export function isEuclideanRotation(m: Mobius, eps: number = MOBIUS_EPS): boolean {
  const s = maxCoef(m);
  if (!(s > 0)) return false;
  const small = eps * s;
  if (Math.hypot(m[2], m[3]) > small || Math.hypot(m[4], m[5]) > small) return false;
  return Math.abs(Math.hypot(m[0], m[1]) - Math.hypot(m[6], m[7])) <= small;
}

/**
 * The fixed points of M, the roots of c z² + (d − a) z − b = 0, as a pair (`null` is ∞: when c = 0
 * one of them is ∞), computed without cancellation; `null` for the identity, which fixes every
 * point. For the map of a rotation about u they are p(u) and p(−u).
 */
export function mobiusFixedPoints(m: Mobius): [MutComplex | null, MutComplex | null] | null {
  const s = maxCoef(m);
  const small = MOBIUS_EPS * s;
  const cr = m[4];
  const ci = m[5];
  const cZero = Math.hypot(cr, ci) <= small;
  const er = m[0] - m[6];
  const ei = m[1] - m[7];
  const bZero = Math.hypot(m[2], m[3]) <= small;
  if (cZero && bZero && Math.hypot(er, ei) <= small) return null;
  // disc = (a − d)² + 4bc
  const bcr = m[2] * cr - m[3] * ci;
  const bci = m[2] * ci + m[3] * cr;
  const sq = cSqrt([er * er - ei * ei + 4 * bcr, 2 * er * ei + 4 * bci]);
  // Choose the sign that makes |(a − d) ± √disc| the larger.
  let fr = er + sq[0];
  let fi = ei + sq[1];
  const gr = er - sq[0];
  const gi = ei - sq[1];
  if (Math.hypot(gr, gi) > Math.hypot(fr, fi)) {
    fr = gr;
    fi = gi;
  }
  // z₁ = f/(2c) (∞ when c = 0), z₂ = −2b/f.
  const z1 = cZero ? null : cDiv([fr, fi], [2 * cr, 2 * ci]);
  const z2 = Math.hypot(fr, fi) === 0 ? z1 : cDiv([-2 * m[2], -2 * m[3]], [fr, fi]);
  return [z1, z2];
}
