/**
 * The reflections scene's pure parts: composing the state's planes, the motion it plays as, the
 * step presets, `derived`, the decomposition of a rigid motion into four planes, and the derivation's
 * lines (both languages, the errata, no broken TeX). Expected values come from src/math, computed
 * here, or from the lecture's geometry worked out by hand.
 */
import fc from 'fast-check';
import katex from 'katex';
import { describe as group, expect, it } from 'vitest';
import {
  classifyIsometry,
  composeReflections,
  mul,
  reflectionMatrix,
  screwMatrix,
  screwOf,
  type Plane,
  type Quat,
} from '../../src/math';
import type { ParamValue, SceneState, Snapshot } from '../../src/kit/types';
import { validateParam } from '../../src/app/params';
import {
  allPlanes,
  compose,
  decomposeMotion,
  derive as deriveSnap,
  deriveFrom,
  model,
  motionMatrix,
  padToFour,
  VIEW_RADIUS,
  type Model,
} from '../../src/scenes/reflections/model';
import { derivation as derivationSnap, derivationOf } from '../../src/scenes/reflections/derivation';
import { PARAMS, PLANE_PARAM_NAMES, STEPS, type Params } from '../../src/scenes/reflections/params';
import { describe as describeSnap, notesOf } from '../../src/scenes/reflections/describe';
import {
  DERIVATION,
  DESCRIBE,
  DESCRIBE_TYPES,
  PANEL,
  PANEL_ERRORS,
  THEOREM_STATEMENT_STEP,
  VIEW,
} from '../../src/scenes/reflections/strings';
import { STATEMENT_HREF } from '../../src/scenes/reflections/panel';
import { defaultsOf, sceneState, maxDiff } from './helpers';

const DEFAULT_PARAMS = defaultsOf(PARAMS) as unknown as Params;
type Snap = Snapshot<Params, Model>;
/** Loose parameters (as the old untyped tests wrote them) over the defaults, typed for the model. */
const P = (params: Record<string, unknown> = {}): Params => ({ ...DEFAULT_PARAMS, ...params }) as Params;
const state = (params: Record<string, unknown> = {}, extra: Partial<SceneState> = {}): Snap => {
  const s = sceneState(DEFAULT_PARAMS, params, extra) as unknown as SceneState<Params>;
  return { ...s, model: model(s) };
};
const derive = (s: Snap): Record<string, unknown> => deriveSnap(s);
const derivation = (s: Snap) => derivationSnap(s);
const describe = (s: Snap): string => describeSnap(s);
const presetOf = (i: number): Record<string, ParamValue> => STEPS[i].preset as Record<string, ParamValue>;

const unitish = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1);
const offset = fc.double({ min: -5, max: 5, noNaN: true });

/** A number as the page writes it in prose (0.25, −1.5, 2.5·10⁻⁴) back to a number. */
function readNumber(text: string): number {
  const [m, e] = text.replace('−', '-').split('·10');
  const sup = '⁰¹²³⁴⁵⁶⁷⁸⁹';
  const exp = e === undefined ? 0 : Number([...e].map((ch) => (ch === '⁻' ? '-' : sup.indexOf(ch))).join(''));
  return Number(m) * 10 ** exp;
}
const planesArb = fc.array(fc.tuple(unitish, offset), { minLength: 4, maxLength: 4 });

function paramsOf(planes: [number[], number][], count: number): Record<string, ParamValue> {
  const p: Record<string, ParamValue> = { count };
  planes.forEach(([n, d], i) => {
    p[`n${i + 1}`] = n;
    p[`d${i + 1}`] = d;
  });
  return p;
}

group('compose', () => {
  it('composes the acting planes x·n = d with src/math, plane 1 first, made unit as (n/|n|, d/|n|)', () => {
    fc.assert(
      fc.property(planesArb, fc.integer({ min: 1, max: 4 }), (planes, count) => {
        const params = paramsOf(planes, count);
        const c = compose(P(params));
        const expected = composeReflections(
          planes.slice(0, count).map(([n, d]) => ({ normal: [n[0], n[1], n[2]], offset: d }) as Plane),
        );
        // Rounding only: the scene makes the planes unit, and src/math does it again.
        expect(maxDiff(c.matrix, expected)).toBeLessThan(1e-12);
        expect(c.determinant).toBe(count % 2 === 0 ? 1 : -1);
        expect(c.info.type).toBe(classifyIsometry(expected).type);
        for (const p of c.planes) expect(Math.hypot(...p.normal)).toBeCloseTo(1, 12);
      }),
      { numRuns: 200 },
    );
  });

  it('defaults are the lecture’s S_i: the reflection in the yz-plane', () => {
    const c = compose(P());
    expect(c.count).toBe(1);
    expect(c.info.type).toBe('reflection');
    expect(c.determinant).toBe(-1);
    expect(c.screw).toBeNull();
    expect(maxDiff(c.matrix, reflectionMatrix({ normal: [1, 0, 0], offset: 0 }))).toBe(0);
  });

  it('two intersecting planes: rotation by 2φ about n1×n2, quaternion −n2n1 = (n1·n2, n1×n2)', () => {
    const c = compose(P({ count: 2, n2: [0.6, 0.64, 0.48], d2: 0 }));
    expect(c.pair).toBe('intersecting');
    expect(c.phiRad).toBeCloseTo(Math.acos(0.6), 14);
    expect(c.info.type).toBe('rotation');
    expect(c.info.angleRad).toBeCloseTo(2 * Math.acos(0.6), 12);
    expect(maxDiff(c.pairAxis!, [0, -0.6, 0.8])).toBeLessThan(1e-14);
    const n2n1 = mul([0, 0.6, 0.64, 0.48], [0, 1, 0, 0]);
    expect(maxDiff(c.n2n1!, n2n1)).toBe(0);
    // −n2n1 = (n1·n2, n1×n2) = (0.6, (0, −0.48, 0.64)): the polar form with θ = 2φ.
    expect(maxDiff(c.n2n1!, [-0.6, 0, 0.48, -0.64])).toBeLessThan(1e-15);
    expect(maxDiff(c.quaternion!, [0.6, 0, -0.48, 0.64])).toBeLessThan(1e-12);
  });

  it('parallel planes translate by 2(d2 − d1)n, also when n2 = −n1; coincident planes give the identity', () => {
    // 2x = 0.5 is the plane x = 0.25.
    const par = compose(P({ count: 2, n1: [2, 0, 0], d1: 0.5, n2: [1, 0, 0], d2: 1 }));
    expect(par.pair).toBe('parallel');
    expect(par.planes[0].offset).toBe(0.25);
    expect(maxDiff(par.info.translation!, [1.5, 0, 0])).toBeLessThan(1e-14);
    const anti = compose(P({ count: 2, n1: [0, 1, 0], d1: 0.5, n2: [0, -1, 0], d2: 0.5 }));
    expect(anti.pair).toBe('parallel');
    // Plane 2 is y = −0.5: from y = 0.5 towards it, twice the distance 1.
    expect(maxDiff(anti.info.translation!, [0, -2, 0])).toBeLessThan(1e-14);
    const same = compose(P({ count: 2, n1: [0, 0, 1], d1: 1, n2: [0, 0, -3], d2: -3 }));
    expect(same.pair).toBe('coincident');
    expect(same.info.type).toBe('identity');
    expect(same.phiRad).toBeNull();
  });

  it('nearly parallel planes: a far, ill-conditioned axis, while the matrix stays near the translation', () => {
    const delta = 1e-5;
    const c = compose({
      ...DEFAULT_PARAMS,
      count: 2,
      n1: [1, 0, 0],
      d1: 0,
      n2: [Math.cos(delta), Math.sin(delta), 0],
      d2: 1,
    });
    expect(c.info.type).toBe('rotation');
    expect(c.illConditioned).toBe(true);
    expect(c.axisDistance!).toBeGreaterThan(1e4);
    expect(c.axisDistance!).toBeGreaterThan(VIEW_RADIUS);
    expect(c.phiRad!).toBeCloseTo(delta, 18);
    const translation = composeReflections([
      { normal: [1, 0, 0], offset: 0 },
      { normal: [1, 0, 0], offset: 1 },
    ]);
    expect(maxDiff(c.matrix, translation)).toBeLessThan(1e-4);
    const d = deriveFrom(c);
    expect(d.illConditioned).toBe(true);
    expect(d.axisInView).toBe(false);
  });

  it('a zero normal never reaches the model: the shell refuses it, and the default plane stands', () => {
    // Validation is the shell's, once (src/app/params.ts); the model trusts the typed params.
    expect(validateParam('n2', PARAMS.n2, [0, 0, 0]).ok).toBe(false);
    expect(validateParam('n3', PARAMS.n3, 'x').ok).toBe(false);
    expect(maxDiff(allPlanes(DEFAULT_PARAMS)[1].normal, DEFAULT_PARAMS.n2)).toBeLessThan(1e-15);
    expect(allPlanes(DEFAULT_PARAMS)[2].normal).toEqual([0, 0, 1]);
    expect(allPlanes(DEFAULT_PARAMS)).toHaveLength(4);
  });
});

group('motion', () => {
  it('runs from the identity at t = 0 to the composite at t = 1, about a fixed screw axis', () => {
    fc.assert(
      fc.property(
        planesArb,
        fc.constantFrom(2, 4),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (planes, count, t) => {
          const c = compose(P(paramsOf(planes, count)));
          if (!c.screw) throw new Error('an even count is a motion');
          const out = new Float64Array(16);
          expect(motionMatrix(c.screw, 0, out)).toBe(out);
          expect(maxDiff(out, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])).toBeLessThan(1e-9);
          motionMatrix(c.screw, 1, out);
          expect(maxDiff(out, c.matrix)).toBeLessThan(1e-6 * Math.max(1, c.axisDistance ?? 1));
          // At time t: the screw with angle·t and slide·t (Chasles, docs/lecture-notes.md W5).
          motionMatrix(c.screw, t, out);
          const s = c.screw;
          const expected = screwMatrix({ ...s, angleRad: s.angleRad * t, slide: s.slide * t });
          expect(maxDiff(out, expected)).toBeLessThan(1e-12);
          const info = screwOf(out);
          if (s.axisDirection && t > 1e-3 && s.angleRad * t > 1e-6) {
            expect(info.angleRad).toBeCloseTo(s.angleRad * t, 6);
          }
        },
      ),
      { numRuns: 200 },
    );
  });
});

group('steps', () => {
  it('each step’s preset composes to what the step says', () => {
    const types = STEPS.map((s) => compose(P(s.preset)).info.type);
    expect(types).toEqual(['reflection', 'rotation', 'rotation', 'translation', 'screw', 'rotation']);
    const two = compose(P(STEPS[1].preset));
    expect(two.info.angleRad).toBeCloseTo(Math.PI / 3, 12); // φ = 30°, 2φ = 60°
    const three = compose(P(STEPS[2].preset));
    expect(three.info.angleRad).toBeCloseTo(Math.PI / 2, 12);
    const four = compose(P(STEPS[3].preset));
    expect(maxDiff(four.info.translation!, [1.5, 0, 0])).toBeLessThan(1e-14);
    const five = compose(P(STEPS[4].preset));
    expect(five.screw!.angleRad).toBeCloseTo(Math.PI / 2, 12);
    expect(five.screw!.slide).toBeCloseTo(1.5, 12);
    expect(maxDiff(five.screw!.axisPoint!, [0.5, -0.5, 0])).toBeLessThan(1e-12);
  });

  it('presets only set plane parameters; the defaults are step 1', () => {
    for (const s of STEPS)
      for (const k of Object.keys(s.preset ?? {})) expect(PLANE_PARAM_NAMES).toContain(k);
    for (const [k, v] of Object.entries(presetOf(0))) expect(DEFAULT_PARAMS[k as keyof Params]).toEqual(v);
  });
});

group('derived', () => {
  it('holds the classification and the composed matrix, as plain JSON', () => {
    const s = state({ ...presetOf(4) });
    const d = derive(s);
    expect(JSON.parse(JSON.stringify(d))).toEqual(d);
    const planes = allPlanes(s.params);
    const m = composeReflections(planes);
    expect(maxDiff(d.matrix as number[], m)).toBe(0);
    const info = classifyIsometry(m);
    expect(d.type).toBe(info.type);
    expect(d.angleRad).toBe(info.angleRad);
    expect(d.slide).toBe(info.slide);
    expect(d.axisPoint).toEqual(info.axisPoint);
    expect(d.axisDirection).toEqual(info.axisDirection);
    expect(d.orientation).toBe('preserving');
    expect((d.quaternion as number[])[0]).toBeGreaterThanOrEqual(0);
  });

  it('a reflection reports its plane and no quaternion', () => {
    const d = derive(state());
    expect(d.type).toBe('reflection');
    expect(d.orientation).toBe('reversing');
    expect(d.quaternion).toBeNull();
    expect(d.plane).toEqual({ normal: [1, 0, 0], offset: 0 });
  });
});

group('decomposeMotion', () => {
  it('rebuilds any rigid motion from four planes', () => {
    fc.assert(
      fc.property(
        unitish,
        fc.tuple(
          fc.double({ min: -1.7, max: 1.7, noNaN: true }),
          fc.double({ min: -1.7, max: 1.7, noNaN: true }),
          fc.double({ min: -1.7, max: 1.7, noNaN: true }),
        ),
        fc.double({ min: -360, max: 360, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        (u, p, angleDeg, h) => {
          const r = decomposeMotion([u[0], u[1], u[2]], [p[0], p[1], p[2]], angleDeg, h);
          if (!r.ok) throw new Error(r.error.en);
          expect(r.params.count).toBe(4);
          const m = screwMatrix({
            angleRad: (angleDeg * Math.PI) / 180,
            axisDirection: [u[0], u[1], u[2]],
            axisPoint: [p[0], p[1], p[2]],
            slide: h,
          });
          // Exact planes compose back; the rounded params (6 digits) come within 1e-5.
          expect(maxDiff(composeReflections(r.planes), m)).toBeLessThan(1e-9);
          expect(maxDiff(compose(P(r.params)).matrix, m)).toBeLessThan(1e-4);
          for (let i = 1; i <= 4; i++)
            expect(Math.abs((r.params as Record<string, number>)[`d${i}`])).toBeLessThanOrEqual(5);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('refuses a zero axis, non-numbers and out-of-range points, with a message in both languages', () => {
    for (const r of [
      decomposeMotion([0, 0, 0], [0, 0, 0], 90, 1),
      decomposeMotion([0, 0, 1], [0, 0, Number.NaN], 90, 1),
      decomposeMotion([0, 0, 1], [4, 0, 0], 90, 1),
      decomposeMotion([0, 0, 1], [0, 0, 0], 90, 9),
    ]) {
      expect(r.ok).toBe(false);
      if (!r.ok) {
        expect(r.error.en.length).toBeGreaterThan(5);
        expect(r.error.es.length).toBeGreaterThan(5);
      }
    }
  });

  it('pads with a coincident pair: the identity needs no plane but the scene shows four', () => {
    const r = decomposeMotion([1, 0, 0], [0, 0, 0], 0, 0);
    expect(r.ok && compose(P(r.params)).info.type).toBe('identity');
    expect(padToFour([])).toHaveLength(4);
  });
});

group('derivation and describe', () => {
  const cases: [string, Record<string, ParamValue>, number][] = [
    ['one plane', {}, 1],
    ['one plane off the origin', { d1: 1.5 }, 1],
    ['rotation', presetOf(1), 2],
    ['translation', presetOf(3), 4],
    ['coincident', { count: 2, n2: [-1, 0, 0], d2: 0 }, 3],
    ['screw', presetOf(4), 5],
    ['proof', presetOf(5), 6],
    ['proof without a rotation', presetOf(3), 6],
    ['three planes', { count: 3 }, 1],
    ['nearly parallel', { count: 2, n2: [1, 1e-6, 0], d2: 1 }, 3],
  ];
  for (const [name, params, step] of cases) {
    it(`${name}: lines in both languages, TeX with numbers only`, () => {
      for (const lang of ['en', 'es'] as const) {
        const lines = derivation(state(params, { step, lang }));
        expect(lines.length).toBeGreaterThan(1);
        for (const l of lines) {
          expect(l.tex).not.toMatch(/NaN|undefined|Infinity|null/);
          for (const t of [l.title, l.note, l.erratum]) {
            if (t) {
              expect(t.en.length).toBeGreaterThan(0);
              expect(t.es.length).toBeGreaterThan(0);
            }
          }
        }
        const text = describe(state(params, { step, lang }));
        expect(text).not.toMatch(/NaN|undefined/);
      }
    });
  }

  it('says what the print has: the missing minus sign, −q̄ in the proof, Chasles’ general screw', () => {
    const errata = (params: Record<string, ParamValue>, step: number): string =>
      derivation(state(params, { step }))
        .map((l) => l.erratum?.en ?? '')
        .join(' ');
    expect(errata({}, 1)).toMatch(/minus sign/);
    expect(errata(presetOf(5), 6)).toMatch(/−q̄, not −q/);
    expect(errata(presetOf(4), 5)).toMatch(/R\(x − p\) \+ p \+ hu/);
  });

  it('the proof’s numbers: n2n1 = −q with q = (cos θ/2, sin θ/2 u) for the step-6 planes', () => {
    const c = compose(P(STEPS[5].preset));
    const lines = derivationOf(c, 6);
    const proofLines = lines.filter((l) => l.highlight);
    expect(proofLines.length).toBe(4);
    const q: Quat = [0.6, 0, -0.48, 0.64]; // (cos θ/2, sin θ/2 u), u = (0, −0.6, 0.8)
    const n2n1 = c.n2n1!;
    expect(maxDiff(n2n1, [-q[0], -q[1], -q[2], -q[3]])).toBeLessThan(1e-15);
    expect(proofLines[1].tex).toContain('-0.6');
  });

  it('a tiny φ shows in radians, not as 0°', () => {
    const lines = derivation(state({ count: 2, n2: [1, 1e-6, 0], d2: 1 }, { step: 3 }));
    const tex = lines.map((l) => l.tex).join(' ');
    expect(tex).toContain('\\varphi = \\angle');
    expect(tex).toMatch(/1\.00 \\times 10\^\{-6\}/);
  });

  it('describe names the type and its parameters', () => {
    expect(describe(state(presetOf(2)))).toMatch(/2 planes compose to a rotation\. 90\.0° about/);
    expect(describe(state({}, { lang: 'es' }))).toMatch(/Un plano da una reflexión/);
  });
});

group('what a student reads', () => {
  const LANGS = ['en', 'es'] as const;
  const katexOk = (tex: string): void => {
    expect(() =>
      katex.renderToString(tex, { throwOnError: true, trust: false, strict: 'ignore' }),
    ).not.toThrow();
  };
  /** Every state a step shows by its preset, plus the harder cases (φ > 90°, nearly parallel). */
  const cases: [string, Record<string, unknown>, number][] = [
    ...STEPS.map((s, i): [string, Record<string, unknown>, number] => [
      `step ${i + 1}`,
      { ...s.preset },
      i + 1,
    ]),
    ['φ = 120°', { count: 2, n2: [-0.5, Math.sqrt(3) / 2, 0], d2: 0 }, 2],
    ['nearly parallel', { count: 2, n2: [1, 1e-6, 0], d2: 1 }, 3],
    ['three planes', { count: 3 }, 1],
    ['proof without a rotation', presetOf(3), 6],
  ];
  const studentText = (snap: Snap): string[] => {
    const out: string[] = [];
    for (const l of derivation(snap)) {
      for (const t of [l.title, l.note, l.erratum]) if (t) out.push(t[snap.lang]);
    }
    out.push(describe(snap));
    return out;
  };
  const panelText = (lang: 'en' | 'es'): string[] =>
    [DERIVATION, DESCRIBE, DESCRIBE_TYPES, PANEL, PANEL_ERRORS, VIEW].flatMap((table) =>
      Object.values(table).map((t) => t[lang]),
    );

  for (const [name, params, step] of cases) {
    it(`${name}: every formula renders, in both languages`, () => {
      for (const lang of LANGS) for (const l of derivation(state(params, { step, lang }))) katexOk(l.tex);
    });
  }

  it('Spanish mode: no English inside \\text{}, sen for the sine, «…» quotes, giro for rotation', () => {
    for (const [, params, step] of cases) {
      const snap = state(params, { step, lang: 'es' });
      for (const l of derivation(snap)) {
        for (const m of l.tex.matchAll(/\\text\{([^}]*)\}/g)) expect(m[1].trim()).toMatch(/^(rad)?$/);
        expect(l.tex).not.toMatch(/\\sin\b/);
      }
      for (const t of [...studentText(snap), ...panelText('es')]) {
        expect(t).not.toMatch(/[“”]/);
        expect(t).not.toMatch(/\bsin ?[θφ(]/);
        expect(t).not.toMatch(/rotaci[óo]n/i);
      }
    }
    for (const t of panelText('en')) expect(t).not.toMatch(/[«»]/);
  });

  it('no file, module or function name reaches a student, and no raw TeX in prose', () => {
    const banned =
      /src\/|\.ts\b|notes?\b|notas\b|reflectionsOf|screwMatrix|screwOf|composeReflections|classifyIsometry|reflectPure|toEuler|_\{/;
    for (const [, params, step] of cases)
      for (const lang of LANGS)
        for (const t of studentText(state(params, { step, lang }))) expect(t).not.toMatch(banned);
    for (const lang of LANGS) for (const t of panelText(lang)) expect(t).not.toMatch(banned);
  });

  it('no programmer notation: numbers as 1.2·10⁻⁴, subscripts as typeset, 4×4, in prose and in the TeX’s words', () => {
    const programmer = [/\d(?:\.\d+)?e[+-]?\d/i, /\b[A-Za-z]_[A-Za-z0-9({]/, /\ba[0-3]\b/, /\b\d+x\d+\b/];
    const far = { count: 2, n2: [1, 1e-8, 0], d2: 4 };
    const failures: string[] = [];
    for (const [, params, step] of [...cases, ['axis far away', far, 3] as const])
      for (const lang of LANGS) {
        const snap = state(params, { step, lang });
        const texts = [...studentText(snap), ...notesOf(snap.model, lang), ...panelText(lang)];
        for (const l of derivation(snap)) texts.push(...(l.tex.match(/\\text\{[^}]*\}/g) ?? []));
        for (const t of texts)
          for (const re of programmer) if (re.test(t)) failures.push(`${re.source}: ${t}`);
      }
    expect([...new Set(failures)]).toEqual([]);
    // A far axis reads as a power of ten, in the readout too.
    expect(notesOf(state(far).model, 'en').join(' ')).toMatch(/\d·10[⁰¹²³⁴⁵⁶⁷⁸⁹]+/);
  });

  it('the lecture’s last remark, where the 4×4 matrices are: affine space as the affine part of ℝP³', () => {
    for (const [params, step] of [
      [{}, 1],
      [presetOf(1), 2],
      [presetOf(4), 5],
      [{ count: 3 }, 1],
    ] as const)
      for (const lang of LANGS) {
        const lines = derivation(state(params, { step, lang }));
        const at = lines.findIndex((l) => l.title === DERIVATION.projTitle);
        expect(at).toBeGreaterThan(0);
        // Right after a 4×4 matrix: the reflection's, or the composite's.
        expect([DERIVATION.matrixTitle, DERIVATION.compositeTitle]).toContain(lines[at - 1].title);
        expect(lines[at].tex).toContain('\\mathbb{RP}^3');
        katexOk(lines[at].tex);
      }
    expect(DERIVATION.projNote.en).toMatch(/affine part of the real projective 3-space ℝP³/);
    expect(DERIVATION.projNote.en).toMatch(/a point x is \(1, x\), the homogeneous coordinate first/);
    expect(DERIVATION.projNote.es).toMatch(/parte afín del espacio proyectivo real ℝP³/);
    expect(DERIVATION.projNote.es).toMatch(/un punto x es \(1, x\), con la coordenada homogénea primero/);
  });

  it('W3: counter-clockwise seen from the tip of u looking back at the origin, and what the print says', () => {
    const lines = derivation(state(presetOf(5), { step: 6 }));
    const en = lines.map((l) => `${l.note?.en ?? ''} ${l.erratum?.en ?? ''}`).join(' ');
    expect(en).toMatch(/counter-clockwise as seen from the tip of u looking back at the origin/);
    expect(en).toMatch(/clockwise only to a viewer looking along \+u/);
    expect(en).toMatch(/as printed says “clockwise”/);
    const es = derivation(state(presetOf(5), { step: 6, lang: 'es' }))
      .map((l) => `${l.note?.es ?? ''} ${l.erratum?.es ?? ''}`)
      .join(' ');
    expect(es).toMatch(/antihorario visto desde la punta de u mirando hacia el origen/);
    expect(es).toMatch(/solo parece horario a quien mira a lo largo de \+u/);
    expect(es).toMatch(/impreso dice «en sentido horario»/);
  });

  it('conditioning: the axis turns by up to 2ε/θ = ε/φ and moves by up to |p|·2ε/θ, with numbers', () => {
    const snap = state({ count: 2, n2: [1, 1e-6, 0], d2: 1 }, { step: 3 });
    const c = snap.model;
    const cond = derivation(snap).find((l) => l.title === DERIVATION.condTitle)!;
    expect(cond.note!.en).toMatch(
      /turns the axis by up to about ε\/φ = 2ε\/θ and moves it by up to about \|p\|·ε\/φ/,
    );
    expect(cond.note!.en).toMatch(/a relative shift of 2ε\/θ, here 0\.1 for ε = 10⁻⁷/);
    expect(cond.note!.es).toMatch(/desplazamiento relativo de 2ε\/θ/);
    expect(cond.tex).toContain('\\tfrac{2\\varepsilon}{\\theta} = \\tfrac{\\varepsilon}{\\varphi} = ');
    expect(cond.tex).toContain(`|\\mathbf p|\\,\\tfrac{2\\varepsilon}{\\theta} = `);
    // |p| 2ε/θ for ε = 1e-7: the axis point's distance times the relative shift.
    expect((c.axisDistance! * 2e-7) / c.info.angleRad!).toBeGreaterThan(1e-2);
    const notes = notesOf(c, 'en').join(' ');
    expect(notes).toMatch(
      /turns the axis by up to about 2ε\/θ and moves it by up to about \|p\|·2ε\/θ \(\|p\| = 1·10⁶\), a relative shift of 2ε\/θ/,
    );
    expect(notes).not.toMatch(/e\+|e-\d/);
  });

  it('conditioning, measured: an error ε = 10⁻⁷ in a normal turns the axis by the 2ε/θ the page states', () => {
    // Two nearly parallel planes meeting at φ, and four planes whose screw angle θ is small; each
    // normal is moved by ε in every direction, the axis recomputed, and its largest turn measured.
    const eps = 1e-7;
    const turnOf = (a: readonly number[], b: readonly number[]): number =>
      Math.acos(Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2])));
    const rot = (t: number): number[] => [Math.cos(t), Math.sin(t), 0];
    fc.assert(
      fc.property(
        fc.double({ min: -5, max: -3.4, noNaN: true }),
        fc.boolean(),
        fc.double({ min: 0.2, max: 1.2, noNaN: true }),
        (logAngle, four, spin) => {
          const small = 10 ** logAngle;
          const params = four
            ? {
                count: 4,
                n1: [1, 0, 0],
                d1: 0,
                n2: rot(spin),
                d2: 0,
                n3: rot(spin - small),
                d3: Math.cos(spin - small),
                n4: [1, 0, 0],
                d4: 1,
              }
            : { count: 2, n1: [1, 0, 0], d1: 0, n2: rot(small), d2: 1 };
          const snap = state(params, { step: 3 });
          const c = snap.model;
          expect(c.illConditioned).toBe(true);
          const theta = c.info.angleRad!;
          let worst = 0;
          for (let i = 1; i <= c.count; i++)
            for (const dir of [
              [1, 0, 0],
              [0, 1, 0],
              [0, 0, 1],
            ]) {
              const n = c.planes[i - 1].normal;
              const moved = compose(P({ ...params, [`n${i}`]: n.map((x, k) => x + eps * dir[k]) }));
              worst = Math.max(worst, turnOf(c.info.axisDirection!, moved.info.axisDirection!));
            }
          // The page's number is what was measured, within 3 %.
          const line = derivation(snap).find((l) => l.title === DERIVATION.condTitle)!;
          const stated = readNumber(line.note!.en.match(/here (\S+) for ε/)![1]);
          expect(Math.abs(worst / ((2 * eps) / theta) - 1)).toBeLessThan(0.03);
          expect(Math.abs(stated / worst - 1)).toBeLessThan(0.03);
          if (!four) expect(Math.abs(worst / (eps / c.phiRad!) - 1)).toBeLessThan(0.03);
        },
      ),
      { numRuns: 40 },
    );
  });

  it('the note on an axis off the origin names the plane that misses it, and the axis does miss it', () => {
    const meets = fc.tuple(unitish, unitish).filter(([a, b]) => {
      const la = Math.hypot(...a);
      const lb = Math.hypot(...b);
      const cx = a[1] * b[2] - a[2] * b[1];
      const cy = a[2] * b[0] - a[0] * b[2];
      const cz = a[0] * b[1] - a[1] * b[0];
      return Math.hypot(cx, cy, cz) / (la * lb) > 0.05;
    });
    const maybeZero = fc.oneof(
      fc.constant(0),
      offset.filter((d) => Math.abs(d) > 1e-3),
    );
    fc.assert(
      fc.property(meets, maybeZero, maybeZero, ([n1, n2], d1, d2) => {
        for (const lang of ['en', 'es'] as const) {
          const snap = state({ count: 2, n1, d1, n2, d2 }, { step: 2, lang });
          const c = snap.model;
          expect(c.pair).toBe('intersecting');
          const line = derivation(snap).find((l) => l.title === DERIVATION.linearTitle);
          if (d1 === 0 && d2 === 0) {
            expect(line).toBeUndefined();
            expect(c.axisDistance!).toBeLessThan(1e-9);
            continue;
          }
          const want =
            d1 !== 0 && d2 !== 0
              ? DERIVATION.linearNoteBoth
              : d1 !== 0
                ? DERIVATION.linearNote1
                : DERIVATION.linearNote2;
          expect(line!.note).toBe(want);
          // What it claims: the axis misses the origin, by at least the named plane's distance from it.
          const named = Math.max(
            d1 !== 0 ? Math.abs(c.planes[0].offset) : 0,
            d2 !== 0 ? Math.abs(c.planes[1].offset) : 0,
          );
          expect(c.axisDistance!).toBeGreaterThanOrEqual(named * (1 - 1e-9));
          expect(c.axisDistance!).toBeGreaterThan(0);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('φ > 90°: the text says the view plays 360° − 2φ about −u, the angle the readout gives', () => {
    const snap = state({ count: 2, n2: [-0.5, Math.sqrt(3) / 2, 0], d2: 0 }, { step: 2 });
    expect(snap.model.phiRad!).toBeCloseTo((2 * Math.PI) / 3, 12);
    const line = derivation(snap).find((l) => l.title === DERIVATION.intersectTitle)!;
    expect(line.note!.en).toMatch(
      /2φ = 240° is more than a half-turn: the same rotation is 360° − 2φ = 120° about −u/,
    );
    expect(line.note!.en).toMatch(/The view plays that shorter turn/);
    expect(line.note!.es).toMatch(/360° − 2φ = 120° alrededor de −u/);
    expect(describe(snap)).toMatch(/^2 planes compose to a rotation\. 120\.0° about/);
    expect(snap.model.screw!.angleRad).toBeCloseTo((2 * Math.PI) / 3, 9);
  });

  it('Theorem 2.1: the proof names its statement and links to the double-cover step that shows it', () => {
    for (const lang of LANGS) {
      const lines = derivation(state(presetOf(5), { step: 6, lang }));
      const st = lines.find((l) => l.title === DERIVATION.statementTitle)!;
      expect(st.note![lang]).toContain(String(THEOREM_STATEMENT_STEP));
      katexOk(st.tex);
    }
    expect(STATEMENT_HREF).toBe(`?scene=double-cover&step=${THEOREM_STATEMENT_STEP}`);
  });

  it('2.1 d) and e) are derived: the 4x4 from S(x), det −1 from the eigenvalues, n x n in two lines', () => {
    const tex = derivation(state({}, { step: 1 }))
      .map((l) => l.tex)
      .join(' ');
    expect(tex).toMatch(
      /\\begin\{pmatrix\}1\\\\ S\(\\mathbf x\)\\end\{pmatrix\} = \\begin\{pmatrix\}1 & 0\\\\ 2d/,
    );
    expect(tex).toContain('\\det\\hat A = (-1)\\cdot 1\\cdot 1 = -1');
    expect(tex).toContain('n\\,x = (-\\mathbf n\\cdot\\mathbf x,\\ \\mathbf n\\times\\mathbf x)');
    expect(tex).toContain('\\mathbf x - 2(\\mathbf x\\cdot\\mathbf n)\\,\\mathbf n');
  });
});

group('the model while the motion plays', () => {
  it('is built once for the planes: a frame of the motion (another t) reuses it, another plane does not', () => {
    const base = sceneState(DEFAULT_PARAMS, { count: 2 }) as unknown as SceneState<Params>;
    const a = model(base);
    const frame = { ...base, params: { ...base.params, t: 0.37 } };
    expect(model(frame)).toBe(a);
    const moved = { ...base, params: { ...base.params, count: 3 } as Params };
    const b = model(moved);
    expect(b).not.toBe(a);
    expect(b.count).toBe(3);
    // What it would have built afresh.
    expect(deriveFrom(model(frame))).toEqual(deriveFrom(compose(frame.params)));
  });
});
