/**
 * The algebra scene's pure parts: `derive` agrees with src/math, every step's derivation typesets in
 * KaTeX (throwOnError: true, trust: false) for random states, and the lecture's claims hold on the
 * numbers the panel shows.
 */
import fc from 'fast-check';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { conj, leftMatrix, mul, norm, rightMatrix, rotationMatrix4 } from '../../src/math';
import type { SceneState } from '../../src/app/types';
import { snapshotOf } from './helpers';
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
