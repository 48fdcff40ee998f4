/**
 * The algebra scene's pure parts: `derive` agrees with src/math, every step's derivation typesets in
 * KaTeX (throwOnError: true, trust: false) for random states, and the lecture's claims hold on the
 * numbers the panel shows.
 */
import fc from 'fast-check';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import {
  conj,
  leftMatrix,
  mul,
  norm,
  normSq,
  rightMatrix,
  rotationMatrix4,
  scale,
  vec3Cross,
  vec3Dot,
} from '../../src/math';
import type { SceneState } from '../../src/kit/types';
import { maxDiff, snapshotOf } from './helpers';
import { D_SYMBOLIC, evalMatrix, L_SYMBOLIC, R_SYMBOLIC } from '../../src/scenes/algebra/derivation-symbolic';
import type { AlgebraSnapshot } from '../../src/scenes/algebra/model';
import type { Params } from '../../src/scenes/algebra/params';
import algebra from '../../src/scenes/algebra/index';
import * as scene from '../../src/scenes/algebra/scene';

const comp = fc.double({ min: -5, max: 5, noNaN: true });
const quat = fc.tuple(comp, comp, comp, comp);
const nonzero = quat.filter((q) => Math.max(...q.map(Math.abs)) > 1e-3);
const unit = fc.constantFrom('1', 'i', 'j', 'k');

function state(
  p: number[],
  q: number[],
  step: number,
  lang: 'en' | 'es' = 'en',
  u1 = 'i',
  u2 = 'j',
): AlgebraSnapshot {
  const st: SceneState<Params> = {
    params: { p, q, u1, u2 } as unknown as Params,
    step,
    lang,
    theme: 'light',
    reducedMotion: true,
    embed: false,
  };
  return snapshotOf(scene, st);
}

describe('algebra scene', () => {
  it('derive reports the products, norms and matrices src/math computes', () => {
    fc.assert(
      fc.property(quat, nonzero, (p, q) => {
        const d = scene.derive(state(p, q, 1)) as Record<string, unknown>;
        expect(d.pq).toEqual(mul(p, q));
        expect(d.qp).toEqual(mul(q, p));
        expect(d.Lq).toEqual(leftMatrix(q));
        expect(d.Dq).toEqual(rightMatrix(q));
        expect(d.Rq).toEqual(rotationMatrix4(q));
        const norms = d.norms as { p: number; q: number; pq: number };
        expect(norms.pq).toBeCloseTo(norms.p * norms.q, 9);
        const uq = d.quaternion as number[];
        expect(norm(uq as [number, number, number, number])).toBeCloseTo(1, 12);
      }),
      { numRuns: 200 },
    );
  });
  it('every step typesets without a KaTeX error, in both languages, for random states', () => {
    fc.assert(
      fc.property(
        quat,
        nonzero,
        fc.integer({ min: 1, max: algebra.steps.length }),
        fc.constantFrom('en', 'es'),
        unit,
        unit,
        (p, q, step, lang, u1, u2) => {
          const lines = scene.derivation(state(p, q, step, lang as 'en' | 'es', u1, u2));
          expect(lines.length).toBeGreaterThan(0);
          expect(lines.some((l) => l.highlight)).toBe(true);
          for (const l of lines) {
            expect(() =>
              katex.renderToString(l.tex, { throwOnError: true, trust: false, strict: 'ignore' }),
            ).not.toThrow();
            if (l.title) expect(l.title[lang as 'en' | 'es'].length).toBeGreaterThan(0);
          }
        },
      ),
      { numRuns: 150 },
    );
  }, 60_000);
  it('the unit table follows Hamilton’s rule (7)', () => {
    const expected: Record<string, string> = {
      ii: '−1',
      jj: '−1',
      kk: '−1',
      ij: 'k',
      jk: 'i',
      ki: 'j',
      ji: '−k',
      kj: '−i',
      ik: '−j',
      '1i': 'i',
      i1: 'i',
      '11': '1',
    };
    for (const [pair, product] of Object.entries(expected)) {
      const d = scene.derive(state([1, 0, 0, 0], [1, 0, 0, 0], 7, 'en', pair[0], pair[1])) as {
        unitProduct: { product: string };
      };
      expect(d.unitProduct.product, pair).toBe(product);
    }
  });
  it('q q̄ = |q|² and conj(pq) = q̄ p̄ on the panel’s numbers', () => {
    fc.assert(
      fc.property(quat, nonzero, (p, q) => {
        const d = scene.derive(state(p, q, 5)) as { qConjugate: number[]; norms: { q: number } };
        const qq = mul(q, d.qConjugate as unknown as [number, number, number, number]);
        expect(qq[0]).toBeCloseTo(d.norms.q ** 2, 9);
        const lhs = conj(mul(p, q));
        const rhs = mul(conj(q), conj(p));
        for (let c = 0; c < 4; c++) expect(lhs[c]).toBeCloseTo(rhs[c], 9);
      }),
    );
  });
  it('describe says the state in both languages', () => {
    const en = scene.describe(state([0.5, 1, 0, 0], [1, 0, 1, 1], 3, 'en'));
    const es = scene.describe(state([0.5, 1, 0, 0], [1, 0, 1, 1], 3, 'es'));
    expect(en).toContain('turns by 109.5°');
    expect(es).toContain('gira 109.5°');
  });
});

/** Complex numbers as [re, im] (ℂ = span{1, i} inside ℍ). */
type C = readonly [number, number];
const cmul = (a: C, b: C): C => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
const cadd = (a: C, b: C): C => [a[0] + b[0], a[1] + b[1]];
const cbar = (a: C): C => [a[0], -a[1]];
const cneg = (a: C): C => [-a[0], -a[1]];
/** q = z + w j with z = a0 + a1 i, w = a2 + a3 i. */
const zw = (q: readonly number[]): [C, C] => [
  [q[0], q[1]],
  [q[2], q[3]],
];

describe('algebra scene: what the lecture prints and the page shows', () => {
  it('the symbolic matrices (8)–(10) in a0…a3 are the lecture’s: evaluated, they are L_q, D_q and R_q', () => {
    fc.assert(
      fc.property(nonzero, (q) => {
        expect(maxDiff(evalMatrix(L_SYMBOLIC, q), leftMatrix(q))).toBeLessThan(1e-12);
        expect(maxDiff(evalMatrix(D_SYMBOLIC, q), rightMatrix(q))).toBeLessThan(1e-12);
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        expect(maxDiff(evalMatrix(R_SYMBOLIC, q, n2), rotationMatrix4(q))).toBeLessThan(1e-9);
      }),
    );
  });
  it('the symbolic matrices stand beside the live ones at the steps of (8)–(10), typeset as printed', () => {
    const s8 = scene.derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 8)).map((l) => l.tex);
    expect(s8[0]).toContain('L_q &= \\begin{pmatrix}a_0 & -a_1 & -a_2 & -a_3 \\\\ a_1 & a_0 & -a_3 & a_2');
    expect(s8[1]).toContain('D_q &= \\begin{pmatrix}a_0 & -a_1 & -a_2 & -a_3 \\\\ a_1 & a_0 & a_3 & -a_2');
    // Beside each: the live matrix (q = (1, (0, 1, 1)): the first row of L_q is 1, 0, −1, −1).
    expect(s8[0]).toContain('\\begin{pmatrix}1 & 0 & -1 & -1');
    // The block Â is set a size smaller with its columns a little closer (kerns between the entries).
    const s9 = scene
      .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 9))
      .map((l) => l.tex.replace(/\\mkern-?\d+mu /g, ''));
    expect(s9[0]).toContain('\\frac{1}{|q|^2}');
    expect(s9[0]).toContain('a_0^2 +a_1^2 -a_2^2 -a_3^2 & 2a_1a_2 -2a_0a_3 & 2a_1a_3 +2a_0a_2');
    expect(s9[0]).toContain('2a_1a_3 -2a_0a_2 & 2a_0a_1 +2a_2a_3 & a_0^2 -a_1^2 -a_2^2 +a_3^2');
  });
  it('ℍ as ℂ²: (z1 + w1 j)(z2 + w2 j) = (z1 z2 − w1 w̄2) + (z1 w2 + w1 z̄2) j is the Hamilton product', () => {
    fc.assert(
      fc.property(quat, quat, (p, q) => {
        const [z1, w1] = zw(p);
        const [z2, w2] = zw(q);
        const Z = cadd(cmul(z1, z2), cneg(cmul(w1, cbar(w2))));
        const W = cadd(cmul(z1, w2), cmul(w1, cbar(z2)));
        expect(maxDiff([Z[0], Z[1], W[0], W[1]], mul(p, q))).toBeLessThan(1e-9);
      }),
    );
  });
  it('the matrix [[z, w], [−w̄, z̄]] turns the product into the matrix product, det = |q|² (the group, SU(2))', () => {
    const M = (q: readonly number[]): C[] => {
      const [z, w] = zw(q);
      return [z, w, cneg(cbar(w)), cbar(z)];
    };
    const mm = (a: C[], b: C[]): C[] => [
      cadd(cmul(a[0], b[0]), cmul(a[1], b[2])),
      cadd(cmul(a[0], b[1]), cmul(a[1], b[3])),
      cadd(cmul(a[2], b[0]), cmul(a[3], b[2])),
      cadd(cmul(a[2], b[1]), cmul(a[3], b[3])),
    ];
    fc.assert(
      fc.property(quat, quat, (p, q) => {
        expect(maxDiff(mm(M(p), M(q)).flat(), M(mul(p, q)).flat())).toBeLessThan(1e-9);
        const m = M(q);
        const det = cadd(cmul(m[0], m[3]), cneg(cmul(m[1], m[2])));
        expect(det[0]).toBeCloseTo(norm(q) ** 2, 9);
        expect(det[1]).toBeCloseTo(0, 9);
      }),
    );
  });
  it('the page shows p + q, 2p and p, q, pq as pairs of complex numbers with the model’s numbers', () => {
    const snap = state([0.5, 1, 0, 0], [1, 0, 1, 1], 2);
    expect(snap.model.sum).toEqual([1.5, 1, 1, 1]);
    expect(snap.model.twoP).toEqual([1, 2, 0, 0]);
    const tex = scene.derivation(snap).map((l) => l.tex);
    expect(tex[0]).toContain('\\left(1.5,\\,(1,\\,1,\\,1)\\right)');
    // pq = (0.5, (1, −0.5, 1.5)) = (0.5 + 1 i) + (−0.5 + 1.5 i) j.
    expect(tex[2]).toMatch(/pq &= \(0\.5 \+ 1\\,.*\) \+ \(-0\.5 \+ 1\.5\\,/);
  });
  it('one naming throughout: p = (p0, x), q = (q0, y); q̄ = (q0, −y), q² = (q0² − |y|², 2 q0 y)', () => {
    for (let step = 1; step <= algebra.steps.length; step++)
      for (const lang of ['en', 'es'] as const) {
        const lines = scene.derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], step, lang));
        for (const l of lines) {
          // The lecture's (a0, x)(b0, y) is gone, and a0 never names p's or q's scalar part with x or y.
          expect(l.tex).not.toMatch(/b_0/);
          expect(l.tex).not.toMatch(/\(a_0,\s*\\textcolor\{[^}]*\}\{\\mathbf\{[xy]\}\}/);
          expect(l.tex).not.toMatch(/2a_0\s*\\textcolor/);
        }
      }
    const s1 = scene
      .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 1))
      .map((l) => l.tex)
      .join(' ');
    expect(s1).toMatch(/pq &= \(p_0, .*\)\\,\(q_0, .*\) \\\\ &= \\bigl\(p_0 q_0 - /);
    const s3 = scene
      .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 3))
      .map((l) => l.tex)
      .join(' ');
    expect(s3).toMatch(/\\bar q = \(q_0, -\\textcolor\{[^}]*\}\{\\mathbf\{y\}\}\)/);
    const s6 = scene
      .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 6))
      .map((l) => l.tex)
      .join(' ');
    expect(s6).toMatch(/q\^2 = \(q_0\^2 - \|\\textcolor\{[^}]*\}\{\\mathbf\{y\}\}\|\^2,\\ 2q_0/);
  });
  it('the corrected sentences, in both languages', () => {
    const notes = (step: number, lang: 'en' | 'es'): string =>
      scene
        .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], step, lang))
        .map((l) => `${l.title?.[lang]} ${l.note?.[lang] ?? ''} ${l.erratum?.[lang] ?? ''}`)
        .join(' ');
    expect(notes(1, 'en')).toContain(
      'the view draws i, j, k as the axes; 1, the scalar direction, is not drawn',
    );
    expect(notes(1, 'es')).toContain(
      'la vista dibuja i, j, k como ejes; 1, la dirección escalar, no se dibuja',
    );
    expect(notes(8, 'en')).toContain(
      'differ only in the off-diagonal entries of their lower-right 3×3 blocks',
    );
    expect(notes(8, 'es')).toContain(
      'solo en las entradas fuera de la diagonal de su bloque 3×3 inferior derecho',
    );
    expect(notes(5, 'es')).toContain('Un inverso bilateral');
    expect(notes(5, 'es')).not.toContain('por ambos lados');
    expect(notes(9, 'en')).toContain('Same shape, different objects');
    expect(notes(9, 'es')).toContain('La misma forma, objetos distintos');
    for (let step = 1; step <= algebra.steps.length; step++) {
      expect(notes(step, 'es')).not.toMatch(/rotación|\btú\b/i);
      const tex = scene
        .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], step, 'es'))
        .map((l) => l.tex)
        .join(' ');
      expect(tex).not.toContain('\\text{pure}');
      expect(tex).not.toMatch(/\\sin\b/);
    }
    const es6 = scene.derivation(state([0, 1, 0, 0], [0, 0.5, 1, 1], 6, 'es'))[0].tex;
    expect(es6).toContain('\\ \\text{puro}');
    expect(scene.derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 3, 'es'))[1].tex).toContain(
      '\\operatorname{sen}',
    );
  });
  it('every step has a preset, and the pure step’s makes p and q pure', () => {
    for (const s of algebra.steps) expect(s.preset).toBeDefined();
    const pure = algebra.steps[5].preset as { p: number[]; q: number[] };
    expect(pure.p[0]).toBe(0);
    expect(pure.q[0]).toBe(0);
  });
});

const vec = fc.tuple(comp, comp, comp);
const lambda = fc.double({ min: -50, max: 50, noNaN: true }).filter((l) => Math.abs(l) > 1e-2);
const texts = (step: number, lang: 'en' | 'es'): string =>
  scene
    .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], step, lang))
    .map((l) => `${l.title?.[lang]} ${l.note?.[lang] ?? ''} ${l.erratum?.[lang] ?? ''}`)
    .join(' ');

describe('algebra scene: the arguments and remarks the page adds to the lecture', () => {
  it('|pq|² = pq·conj(pq) = p q q̄ p̄ = p |q|² p̄ = |p|²|q|², each link on src/math', () => {
    fc.assert(
      fc.property(quat, quat, (p, q) => {
        const pq = mul(p, q);
        const links = [
          mul(pq, conj(pq)),
          mul(mul(p, mul(q, conj(q))), conj(p)),
          mul(scale(p, normSq(q)), conj(p)),
          [normSq(p) * normSq(q), 0, 0, 0],
        ];
        const tol = 1e-9 * (1 + normSq(p) * normSq(q));
        for (const l of links) expect(maxDiff(l, [normSq(pq), 0, 0, 0])).toBeLessThan(tol);
        // The middle link: q q̄ is real, so it moves past p̄.
        expect(maxDiff(mul(q, conj(q)), [normSq(q), 0, 0, 0])).toBeLessThan(1e-9 * (1 + normSq(q)));
      }),
    );
  });
  it('the multiplicative norm is argued by that chain, not by taking norms of (1), in both languages', () => {
    const line = scene.derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 5)).find((l) => l.highlight)!;
    expect(line.tex).toContain(
      '|pq|^2 = pq\\,\\overline{pq} = p\\,q\\,\\bar q\\,\\bar p = p\\,|q|^2\\,\\bar p',
    );
    expect(line.note!.en).toMatch(
      /the conjugate of a product is the product of the conjugates in the other order/,
    );
    expect(line.note!.es).toMatch(
      /el conjugado de un producto es el producto de los conjugados en el otro orden/,
    );
    for (const lang of ['en', 'es'] as const)
      expect(line.note![lang]).not.toMatch(/Taking norms|Tomando normas/);
  });
  it('(6) in mechanics: (0, r)(0, F) has the vector part r × F, the moment; (0, F)(0, d) the scalar part −F·d, minus the work', () => {
    fc.assert(
      fc.property(vec, vec, (a, b) => {
        const prod = mul([0, ...a], [0, ...b]);
        expect(maxDiff(prod, [-vec3Dot(a, b), ...vec3Cross(a, b)])).toBeLessThan(1e-9);
      }),
    );
    const line = scene
      .derivation(state([0, 1, 0, 0], [0, 0.5, 1, 1], 6))
      .find((l) => l.title?.en.startsWith('The lecture’s remark on (6)'))!;
    expect(line.tex).toContain('\\mathbf{M} = \\mathbf{r}\\times\\mathbf{F}');
    expect(line.tex).toContain('W = \\mathbf{F}\\cdot\\mathbf{d}');
    expect(line.note!.en).toContain('“the energy and the moment in mechanics”');
    expect(line.note!.es).toContain('«la energía y el momento en mecánica»');
  });
  it('(b): R_λq = R_q for real λ ≠ 0, R_q = I only for real q, so R_p = R_q only for p ∥ q (ℝP³ goes one-to-one into SO(3))', () => {
    fc.assert(
      fc.property(nonzero, lambda, (q, l) => {
        expect(maxDiff(rotationMatrix4(scale(q, l)), rotationMatrix4(q))).toBeLessThan(1e-9);
      }),
    );
    const identity = rotationMatrix4([1, 0, 0, 0]);
    fc.assert(
      fc.property(nonzero, (q) => {
        const real = Math.hypot(q[1], q[2], q[3]) <= 1e-12 * norm(q);
        if (real) expect(maxDiff(rotationMatrix4(q), identity)).toBeLessThan(1e-12);
        else if (Math.hypot(q[1], q[2], q[3]) > 1e-3 * norm(q))
          expect(maxDiff(rotationMatrix4(q), identity)).toBeGreaterThan(1e-7);
      }),
    );
    fc.assert(
      fc.property(nonzero, nonzero, (p, q) => {
        const cos = Math.abs(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3]) / (norm(p) * norm(q));
        fc.pre(cos < 0.999);
        expect(maxDiff(rotationMatrix4(p), rotationMatrix4(q))).toBeGreaterThan(1e-6);
      }),
    );
    for (const [lang, question, space] of [
      [
        'en',
        '“Have you seen this kind of quotient in general topology or linear geometry?”',
        'the real projective space of dimension 3, ℝP³',
      ],
      [
        'es',
        '«¿Han visto este tipo de cociente en topología general o en geometría lineal?»',
        'el espacio proyectivo real de dimensión 3, ℝP³',
      ],
    ] as const) {
      expect(texts(9, lang)).toContain(question);
      expect(texts(9, lang)).toContain(space);
    }
    const tex = scene
      .derivation(state([0.5, 1, 0, 0], [1, 0, 1, 1], 9))
      .map((l) => l.tex)
      .join(' ');
    expect(tex).toContain('R_{\\lambda q} = R_q');
    expect(tex).toContain('(\\mathbb{H}\\setminus\\{0\\})/\\mathbb{R}^* = \\mathbb{R}P^3');
  });
  it('no raw subscript, no e-notation, no a0 in what a student reads of the scene, in both languages', () => {
    for (const lang of ['en', 'es'] as const) {
      const all = [algebra.title[lang], algebra.summary[lang], ...algebra.steps.map((s) => s.title[lang])];
      for (let step = 1; step <= algebra.steps.length; step++) {
        all.push(texts(step, lang), scene.describe(state([0.5, 1, 0, 0], [1, 0, 1, 1], step, lang)));
      }
      for (const t of all) {
        expect(t).not.toMatch(/[A-Za-zα-ω]_[A-Za-z0-9{]/);
        expect(t).not.toMatch(/\d(?:\.\d+)?e[-+−]?\d/i);
        expect(t).not.toMatch(/\b[a-z]\d\b/);
      }
    }
  });
});
