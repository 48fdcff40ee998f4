import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { mul, nlerp, normalize, slerp, toEuler, fromEuler, angleBetween, type Quat } from '../../src/math';
import type { ParamValue, SceneState } from '../../src/kit/types';
import { validateParam } from '../../src/app/params';
import slerpScene from '../../src/scenes/slerp/index';
import { PARAMS, type Params } from '../../src/scenes/slerp/params';
import { unitQuat as unitQuatArb } from '../arbitraries';
import * as scene from '../../src/scenes/slerp/scene';
import { derive, derivation, describe as describeScene } from '../../src/scenes/slerp/scene';
import { sciText } from '../../src/scenes/slerp/derivation';
import { createSample, pathModel, sampleAt, SAMPLES, type SlerpSnapshot } from '../../src/scenes/slerp/model';
import { sceneState, defaultsOf, snapshotOf } from './helpers';
import { PANEL, richParts, VIEW } from '../../src/scenes/slerp/strings';

/** The snapshot the shell would hand the scene: the state over the defaults, with its model. */
const state = (params: Record<string, ParamValue> = {}, extra: Partial<SceneState> = {}): SlerpSnapshot =>
  snapshotOf(scene, sceneState(defaultsOf(PARAMS), params, extra) as SceneState<Params>);
const SLERP_PARAMS = PARAMS;

// Each new pair of ends runs the 100,000-frame precision experiment once (its model): allow time.
vi.setConfig({ testTimeout: 120_000 });

/** Every number anywhere in x is finite (no NaN, no ±Infinity). */
function finiteDeep(x: unknown, path = '$'): string[] {
  if (typeof x === 'number') return Number.isFinite(x) ? [] : [path];
  if (Array.isArray(x)) return x.flatMap((v, i) => finiteDeep(v, `${path}[${i}]`));
  if (x && typeof x === 'object') return Object.entries(x).flatMap(([k, v]) => finiteDeep(v, `${path}.${k}`));
  return [];
}

const unitQuat = unitQuatArb.map((q) => [...q] as number[]);

const neg = (q: readonly number[]): number[] => q.map((x) => -x);

describe('slerp scene: definition', () => {
  it('is scene 5 with five steps, and its parameters have the documented kinds and defaults', () => {
    expect(slerpScene.id).toBe('slerp');
    expect(slerpScene.order).toBe(5);
    expect(slerpScene.steps).toHaveLength(5);
    const p = slerpScene.params;
    expect(Object.keys(p).sort()).toEqual(
      ['compare', 'play', 'precision', 'qf', 'qs', 'shortest', 'speed', 't'].sort(),
    );
    expect(p.qs).toMatchObject({ kind: 'quat', nonzero: true, normalize: true });
    expect(p.qf).toMatchObject({ kind: 'quat', nonzero: true, normalize: true });
    expect(p.t).toMatchObject({ kind: 'number', min: 0, max: 1 });
    expect(p.speed).toMatchObject({ kind: 'number', min: 0.1, max: 4 });
    expect(p.shortest).toMatchObject({ kind: 'bool', default: true });
    expect(p.precision).toMatchObject({ kind: 'enum', options: ['64', '32'], default: '64' });
    for (const q of [p.qs.default, p.qf.default] as unknown as number[][])
      expect(Math.hypot(...q)).toBeCloseTo(1, 15);
    for (const s of slerpScene.steps) expect(s.title.en.length * s.title.es.length).toBeGreaterThan(0);
  });
});

describe('slerp scene: derive', () => {
  it('derived.quaternion is src/math slerp, for random ends, both arcs, and any t', () => {
    fc.assert(
      fc.property(
        unitQuat,
        unitQuat,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (qs, qf, t, shortest) => {
          const d = derive(state({ qs, qf, t, shortest }));
          const expected = slerp(qs as unknown as Quat, qf as unknown as Quat, t, { shortestArc: shortest });
          const q = d.quaternion as number[];
          for (let i = 0; i < 4; i++) expect(q[i]).toBeCloseTo(expected[i], 14);
          expect(d.norm as number).toBeCloseTo(1, 12);
          expect(finiteDeep(d)).toEqual([]);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('θ, the short-arc flip, the speeds and the totals', () => {
    const qs = [0.8, 0.6, 0, 0];
    const qf = [-0.5, 0.5, 0.5, 0.5];
    const dot = qs.reduce((s, x, i) => s + x * qf[i], 0);
    const d = derive(state({ qs, qf, t: 0.3 }));
    expect(d.dot).toBeCloseTo(dot, 15);
    expect(d.flipped).toBe(true);
    expect(d.theta).toBeCloseTo(Math.acos(-dot), 12);
    expect(d.qfEnd).toEqual(neg(qf));
    expect(d.minusQf).toEqual(neg(qf));
    const speeds = d.speeds as { slerp: number; nlerp: number; euler: number };
    expect(speeds.slerp).toBeCloseTo(2 * (d.theta as number), 12);
    const totals = d.totals as { slerp: number; nlerp: number; euler: number };
    expect(totals.slerp).toBeCloseTo(angleBetween(qs as unknown as Quat, qf as unknown as Quat), 9);
    expect(totals.nlerp).toBeCloseTo(totals.slerp, 6);
    expect(totals.euler).toBeGreaterThan(totals.slerp);
    // NLERP and Euler quaternions are src/math's.
    const n = nlerp(qs as unknown as Quat, qf as unknown as Quat, 0.3);
    (d.nlerpQuaternion as number[]).forEach((x, i) => expect(x).toBeCloseTo(n[i], 14));
    const es = toEuler(qs as unknown as Quat).angles;
    const ef = toEuler(qf as unknown as Quat).angles;
    const e = fromEuler([0, 1, 2].map((i) => es[i] + 0.3 * (ef[i] - es[i])) as [number, number, number]);
    expect(angleBetween(d.eulerQuaternion as unknown as Quat, e)).toBeLessThan(1e-12);
    // The long way: shortest off, q_s·q_f < 0: the body turns by more than 180°.
    const long = derive(state({ qs, qf, t: 0.3, shortest: false }));
    expect(long.flipped).toBe(false);
    expect(long.longWay).toBe(true);
    expect(long.turnAngle as number).toBeGreaterThan(Math.PI);
    expect(d.longWay).toBe(false);
  });

  it('the SLERP speed is flat within 1e-9 across t; the NLERP one is not', () => {
    const qs = [0.8, 0.6, 0, 0];
    const qf = [-0.5, 0.5, 0.5, 0.5];
    const sl: number[] = [];
    const nl: number[] = [];
    for (const t of [0, 0.13, 0.5, 0.71, 1]) {
      const sp = derive(state({ qs, qf, t })).speeds as { slerp: number; nlerp: number };
      sl.push(sp.slerp);
      nl.push(sp.nlerp);
    }
    expect(Math.max(...sl) - Math.min(...sl)).toBeLessThan(1e-9);
    expect(Math.max(...nl) - Math.min(...nl)).toBeGreaterThan(0.1);
  });

  it('degenerate ends give no NaN anywhere: q_f = ±q_s, θ → 0, q_s·q_f = 0, nearly antipodal', () => {
    const qs = [...normalize([0.5, 0.1, -0.7, 0.2])];
    const perp = [...mul(qs as unknown as Quat, [0, 1, 0, 0])];
    const near = [...normalize([qs[0] + 1e-9, qs[1] - 1e-9, qs[2], qs[3]])];
    const nearAnti = [...normalize([-qs[0] + 1e-9, -qs[1], -qs[2], -qs[3] + 1e-9])];
    const cases: [number[], boolean][] = [
      [qs, true],
      [qs, false],
      [neg(qs), true],
      [neg(qs), false],
      [perp, true],
      [near, true],
      [nearAnti, true],
      [nearAnti, false],
    ];
    for (const [qf, shortest] of cases) {
      for (const t of [0, 0.5, 0.999, 1]) {
        for (const precision of ['64', '32']) {
          const s = state({ qs, qf, t, shortest, precision });
          const d = derive(s);
          expect(finiteDeep(d), `derive ${qf} ${shortest} ${t}`).toEqual([]);
          const q = slerp(qs as unknown as Quat, qf as unknown as Quat, t, { shortestArc: shortest });
          (d.quaternion as number[]).forEach((x, i) => expect(x).toBeCloseTo(q[i], 12));
          for (const step of [1, 2, 3, 4, 5]) {
            const lines = derivation({ ...s, step });
            expect(lines.length).toBeGreaterThan(0);
            for (const l of lines) {
              expect(l.tex).not.toMatch(/NaN|Infinity|undefined|infty/);
              for (const tx of [l.note, l.erratum, l.title])
                if (tx) expect(`${tx.en}${tx.es}`).not.toMatch(/NaN|undefined/);
            }
          }
          expect(describeScene(s)).not.toMatch(/NaN|undefined/);
        }
      }
    }
    // The tie is not flipped; q_f = −q_s with the short arc is the constant q_s.
    expect(derive(state({ qs, qf: perp })).flipped).toBe(false);
    const anti = derive(state({ qs, qf: neg(qs), t: 0.5 }));
    (anti.quaternion as number[]).forEach((x, i) => expect(x).toBeCloseTo(qs[i], 15));
    expect((anti.speeds as { slerp: number }).slerp).toBe(0);
    const antiLong = derive(state({ qs, qf: neg(qs), t: 0.5, shortest: false }));
    expect(antiLong.regime).toBe('antipodal');
    expect((antiLong.speeds as { slerp: number }).slerp).toBeCloseTo(2 * Math.PI, 12);
  });

  it('precision: the body is float32 SLERP when asked; the errors match notes 4.4 in kind', () => {
    const d = derive(state({ precision: '32', t: 0.37 }));
    const body = d.bodyQuaternion as number[];
    expect(body.every((x) => Math.fround(x) === x)).toBe(true);
    expect(angleBetween(body as unknown as Quat, d.quaternion as unknown as Quat)).toBeLessThan(2e-6);
    const p = d.precision as {
      direct32Max: number;
      accumulated32: number;
      accumulated64: number;
      frames: number;
    };
    expect(p.frames).toBe(100_000);
    expect(p.direct32Max).toBeLessThan(1e-6);
    expect(p.accumulated32).toBeGreaterThan(10 * p.direct32Max);
    expect(p.accumulated64).toBeLessThan(1e-9);
    const d64 = derive(state({ precision: '64', t: 0.37 }));
    expect(d64.bodyQuaternion).toEqual(d64.quaternion);
  });
});

describe('slerp scene: derivation and describe', () => {
  it('highlights the lines of the current step, has both languages, and states the corrections', () => {
    for (let step = 1; step <= 5; step++) {
      const lines = derivation(state({}, { step }));
      expect(lines.some((l) => l.highlight)).toBe(true);
      for (const l of lines) {
        if (l.note) expect(l.note.en.length && l.note.es.length).toBeTruthy();
        if (l.title) expect(l.title.es).not.toBe('');
      }
    }
    const lines = derivation(state());
    const all = lines.map((l) => `${l.note?.en ?? ''} ${l.erratum?.en ?? ''}`).join(' ');
    expect(all).toMatch(/dot product of ℝ⁴/);
    expect(all).toMatch(/half the rotation angle/);
    expect(all).toMatch(/fastest way/);
    expect(all).toMatch(/long way/);
    expect(lines.filter((l) => l.erratum).length).toBeGreaterThanOrEqual(2);
    // Live numbers: the current α, μ and q_t appear in the TeX.
    const d = derive(state());
    const tex = lines.map((l) => l.tex).join(' ');
    expect(tex).toContain((d.alpha as number).toFixed(4).replace(/0+$/, ''));
    expect(tex).toContain('\\frac{\\sin((1-t)\\theta)}{\\sin\\theta}');
  });

  it('describes the state in the chosen language', () => {
    expect(describeScene(state())).toMatch(/^SLERP at t = 0\.40/);
    expect(describeScene(state({}, { lang: 'es' }))).toMatch(/^SLERP en t = 0\.40/);
    expect(describeScene(state({ shortest: false }))).toMatch(/more than 180°/);
  });
});

describe('slerp scene: inputs and frame sampling', () => {
  it('malformed parameters never reach the model: the shell refuses them (the scene gets the defaults)', () => {
    // Validation happens once, in the shell (src/app/params.ts); the model reads typed values.
    const bad: [keyof typeof PARAMS, unknown][] = [
      ['qs', [0, 0, 0, 0]],
      ['qf', 'x'],
      ['t', NaN],
      ['speed', 99],
      ['compare', 'bogus'],
      ['precision', 16],
      ['shortest', 'no'],
    ];
    for (const [name, raw] of bad) {
      const r = validateParam(name, PARAMS[name], raw);
      expect(r.ok, name).toBe(false);
      expect(r.notice, name).toBeDefined();
    }
    const d = defaultsOf(PARAMS);
    expect(d.qs).toEqual(SLERP_PARAMS.qs.default);
    expect(d.qf).toEqual(SLERP_PARAMS.qf.default);
    expect(d.t).toBe(0.4);
    expect(d.compare).toBe('all');
    expect(d.precision).toBe('64');
    expect(d.shortest).toBe(true);
  });

  it('sampleAt writes the same buffers every call and matches slerp / nlerp', () => {
    const inp = state().params;
    const m = pathModel(inp.qs, inp.qf, inp.shortest);
    const s = createSample();
    const refs = [s.slerp, s.body, s.nlerp, s.euler];
    for (const t of [0, 0.25, 0.5, 1]) {
      expect(sampleAt(m, t, '64', s)).toBe(s);
      expect([s.slerp, s.body, s.nlerp, s.euler]).toEqual(refs);
      const q = slerp(inp.qs, inp.qf, t);
      s.slerp.forEach((x, i) => expect(x).toBeCloseTo(q[i], 15));
    }
    expect(m.speedSamples.slerp).toHaveLength(SAMPLES);
    expect(pathModel(inp.qs, inp.qf, inp.shortest)).toBe(m); // memoised
    expect(state().model.path).toBe(m);
  });
});

describe('slerp scene: what a student reads', () => {
  const cases: Record<string, ParamValue>[] = [
    {},
    { shortest: false },
    { qf: [0, 1, 0, 0], qs: [1, 0, 0, 0] }, // the tie q_s·q_f = 0
    { qf: [0.6, 0.8, 0, 0], qs: [0.6, 0.8, 0, 0] }, // equal ends
    { qs: [1, 0, 0, 0], qf: [-1, 0, 0, 0], shortest: false }, // antipodal, the long way
    { precision: '32' },
    { qs: [1, 0, 0, 0], qf: [0.6, 0.8, 0, 0] }, // q_s·q_f > 0: kept
  ];
  const all = (lang: 'en' | 'es'): { tex: string[]; text: string[] } => {
    const tex: string[] = [];
    const text: string[] = [slerpScene.title[lang], slerpScene.summary[lang]];
    for (const s of slerpScene.steps) text.push(s.title[lang]);
    for (const spec of Object.values(PARAMS)) {
      text.push(spec.label[lang]);
      if ('help' in spec && spec.help) text.push(spec.help[lang]);
    }
    for (const params of cases)
      for (let step = 1; step <= 5; step++) {
        const snap = state(params, { step, lang });
        for (const l of derivation(snap)) {
          tex.push(l.tex);
          for (const t of [l.title, l.note, l.erratum]) if (t) text.push(t[lang]);
        }
        text.push(describeScene(snap));
      }
    return { tex, text };
  };

  it('every line of every step typesets in KaTeX, in both languages', async () => {
    const katex = (await import('katex')).default;
    for (const lang of ['en', 'es'] as const)
      for (const tex of all(lang).tex)
        expect(
          () => katex.renderToString(tex, { throwOnError: true, trust: false, strict: 'ignore' }),
          tex,
        ).not.toThrow();
  });

  it('Spanish: no English inside \\text{}, sen for the sine, usted, «»', () => {
    const english = /\b(the|tie|not|flipped|kept|raw|formula|direct|from|printed)\b/i;
    const { tex, text } = all('es');
    for (const t of tex) {
      for (const m of t.matchAll(/\\text\{([^}]*)\}/g)) expect(m[1], t).not.toMatch(english);
      expect(t, t).not.toMatch(/\\sin\b/);
    }
    for (const t of text) {
      expect(t).not.toMatch(/[“”]/);
      expect(t).not.toMatch(/\bsin\b/);
      expect(t).not.toMatch(/\b(escribe|da un valor|mira|pulsa)\b/i);
      expect(t).not.toMatch(/rotación/);
    }
    for (const t of [...Object.values(PANEL), ...Object.values(VIEW)].flatMap((v) =>
      Array.isArray(v) ? v : 'es' in v ? [v] : Object.values(v),
    ))
      expect((t as { es: string }).es).not.toMatch(/[“”]|\b(escribe|da un valor)\b/i);
  });

  it('no file, module or function name, no raw TeX in plain text, in both languages', () => {
    for (const lang of ['en', 'es'] as const)
      for (const t of all(lang).text) {
        expect(t).not.toMatch(
          /notes?\b|notas?\s+\d|src\/|\.ts\b|toEuler|slerpF32|fromAxisAngle|Math\.|atan2/i,
        );
        expect(t, t).not.toMatch(/[a-z]_[a-z{]/i); // q_s, q_f: no underscores
        expect(t).not.toMatch(/\\[a-z]+/); // no TeX commands
      }
  });

  it('the corrected sentences: NLERP, antipodal halves of length π, at most π/2, one θ per note', () => {
    expect(slerpScene.steps[2].title.en).toMatch(/NLERP/);
    for (const lang of ['en', 'es'] as const) {
      expect(`${slerpScene.summary[lang]} ${slerpScene.steps[2].title[lang]}`).not.toMatch(/(?<!N)LERP/);
    }
    const anti = derivation(state({ qs: [1, 0, 0, 0], qf: [-1, 0, 0, 0], shortest: false }, { step: 2 }));
    const note = anti.find((l) => l.title?.en.startsWith('Antipodal'))!.note!;
    expect(note.en).toMatch(/each of its two halves between them has length π/);
    expect(note.en).not.toMatch(/has length π:/);
    expect(note.en).toMatch(/This lab takes/);
    expect(note.es).toMatch(/mide π/);
    const short = derivation(state({}, { step: 4 })).find((l) => l.title?.en.startsWith('The short arc'))!;
    expect(short.note!.en).toMatch(/at most π\/2/);
    expect(short.note!.en).not.toMatch(/shorter than π\/2/);
    expect(short.note!.es).toMatch(/a lo sumo π\/2/);
    const speed = derivation(state({}, { step: 3 })).find((l) => l.title?.en.startsWith('Angular speed'))!;
    expect(`${speed.note!.en}${speed.tex}`).not.toMatch(/R[xyz]\(θ\)|\\theta\)/);
    const how = PANEL.how.map((t) => t.en).join(' ');
    expect(how).toMatch(/accurate/);
    expect(how).not.toMatch(/\bexact\b/);
    // The tie and the kept end, in Spanish, in Spanish words.
    const tie = derivation(state({ qs: [1, 0, 0, 0], qf: [0, 1, 0, 0] }, { step: 4, lang: 'es' }));
    expect(tie.map((l) => l.tex).join(' ')).toContain('\\text{empate: no se cambia}');
    const kept = derivation(state({ qs: [1, 0, 0, 0], qf: [0.6, 0.8, 0, 0] }, { step: 4, lang: 'es' }));
    expect(kept.map((l) => l.tex).join(' ')).toContain('\\text{se conserva}');
    const raw = derivation(state({ shortest: false }, { step: 4, lang: 'es' }));
    expect(raw.map((l) => l.tex).join(' ')).toContain('\\text{la fórmula tal cual: }');
  });

  it('no programmer notation in plain text or the panel: 3.1·10⁻⁷, not 3.1e-7; a₀, not a0', () => {
    const panel = [...Object.values(PANEL), ...Object.values(VIEW)].flatMap((v) =>
      Array.isArray(v) ? v : 'es' in v ? [v] : Object.values(v),
    ) as { en: string; es: string }[];
    for (const lang of ['en', 'es'] as const)
      for (const t of [...all(lang).text, ...panel.map((p) => p[lang])]) {
        expect(t, t).not.toMatch(/\d(?:\.\d+)?e[-+−]?\d/i);
        expect(t, t).not.toMatch(/\b[a-z]\d\b/);
      }
    expect(sciText(3.04e-7)).toBe('3.0·10⁻⁷');
    expect(sciText(-1.1e-16)).toBe('−1.1·10⁻¹⁶');
    expect(sciText(2.5e12)).toBe('2.5·10¹²');
    expect(sciText(0)).toBe('0');
    const norm = derivation(state({}, { step: 2 })).find((l) => l.title?.en.startsWith('The path stays'))!;
    expect(norm.note!.en).toMatch(/Its norm minus 1 is (0|−?\d\.\d·10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+) in float64/);
  });

  it('the lecture’s basketball remark, at the first step, in both languages', () => {
    const ends = derivation(state({}, { step: 1 }))[0];
    expect(ends.highlight).toBe(true);
    expect(ends.note!.en).toContain('the most probable trajectory of a basketball throw');
    expect(ends.note!.en).toContain('a parabola, is a path of positions, which SLERP does not give');
    expect(ends.note!.es).toContain('la trayectoria más probable de un lanzamiento a canasta');
    expect(ends.note!.es).toContain('una parábola, es un camino de posiciones, que SLERP no da');
  });

  it('the weights’ Taylor series s(1 + (1 − s²)θ²/6) is sin(sθ)/sin θ to order θ⁴ (the near-equal note)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-4, max: 1e-2, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (th, s) => {
          const series = s * (1 + ((1 - s * s) * th * th) / 6);
          expect(Math.abs(series - Math.sin(s * th) / Math.sin(th))).toBeLessThan(th ** 4);
        },
      ),
    );
  });

  it('|q_t|² = α cos(tθ) + μ cos((1 − t)θ) = (sin((1 − t)θ) cos(tθ) + cos((1 − t)θ) sin(tθ))/sin θ = 1', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-3, max: Math.PI - 1e-3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (th, t) => {
          const a = Math.sin((1 - t) * th) / Math.sin(th);
          const m = Math.sin(t * th) / Math.sin(th);
          const middle =
            (Math.sin((1 - t) * th) * Math.cos(t * th) + Math.cos((1 - t) * th) * Math.sin(t * th)) /
            Math.sin(th);
          expect(a * Math.cos(t * th) + m * Math.cos((1 - t) * th)).toBeCloseTo(middle, 9);
          expect(middle).toBeCloseTo(1, 9);
        },
      ),
    );
  });

  it('where |q_s·q_f| < 0.7 (sin θ > 0.7) slerp is the lecture’s formula as printed', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, fc.double({ min: 0, max: 1, noNaN: true }), (qs, qf, t) => {
        const c = qs[0] * qf[0] + qs[1] * qf[1] + qs[2] * qf[2] + qs[3] * qf[3];
        fc.pre(Math.abs(c) < 0.7);
        const th = Math.acos(c);
        const a = Math.sin((1 - t) * th) / Math.sin(th);
        const m = Math.sin(t * th) / Math.sin(th);
        const f = c < 0 ? -1 : 1;
        // The short arc: the printed formula with the end flipped when the dot product is negative.
        const thf = Math.acos(f * c);
        const af = Math.sin((1 - t) * thf) / Math.sin(thf);
        const mf = Math.sin(t * thf) / Math.sin(thf);
        const got = slerp(qs, qf, t, { shortestArc: false });
        for (let i = 0; i < 4; i++) expect(got[i]).toBeCloseTo(a * qs[i] + m * qf[i], 12);
        const short = slerp(qs, qf, t);
        for (let i = 0; i < 4; i++) expect(short[i]).toBeCloseTo(af * qs[i] + mf * f * qf[i], 12);
      }),
    );
  });

  it('panel strings with subscripts are written with real subscripts (richParts)', () => {
    expect(richParts('Set q_s / q_f by axis')).toEqual([
      'Set q',
      { sub: 's' },
      ' / q',
      { sub: 'f' },
      ' by axis',
    ]);
    expect(richParts('−q_f')).toEqual(['−q', { sub: 'f' }]);
    expect(richParts('no subscripts')).toEqual(['no subscripts']);
  });
});

describe('slerp scene: steps are presets', () => {
  it('every step declares its preset; derived says what the step shows', () => {
    for (const [i, s] of slerpScene.steps.entries()) {
      expect(s.preset, `step ${i + 1}`).toBeDefined();
      const d = derive(state(s.preset as Record<string, ParamValue>, { step: i + 1 }));
      expect(d.s3Panel).toBe(i + 1 === 2 || i + 1 === 4);
      expect(d.chart).toBe(['none', 'circle', 'speed', 'circle', 'precision'][i]);
    }
    expect((slerpScene.steps[2].preset as { compare: string }).compare).toBe('all');
    expect((slerpScene.steps[4].preset as { precision: string }).precision).toBe('32');
    // Step 3 is not step 1's figure.
    expect(slerpScene.steps[0].preset).not.toEqual(slerpScene.steps[2].preset);
  });
});
