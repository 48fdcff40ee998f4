import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import katex from 'katex';
import type { SceneState } from '../../src/kit/types';
import { fromAxisAngle, rotationMatrix3, sameRotation, stereographic, vec3Normalize } from '../../src/math';
import definition from '../../src/scenes/double-cover/index';
import { antipodeAngleDeg, type DoubleCoverSnapshot } from '../../src/scenes/double-cover/model';
import type { Params } from '../../src/scenes/double-cover/params';
import * as scene from '../../src/scenes/double-cover/scene';
import { DESCRIBE, PANEL, VIEW } from '../../src/scenes/double-cover/strings';
import { sceneState, snapshotOf, maxDiff } from './helpers';

const { model } = scene;

/** A state over the scene's defaults, as the shell would validate it. */
const state = (params: Record<string, unknown>, extra: Partial<SceneState> = {}): SceneState<Params> =>
  sceneState({ axis: [0, 0, 1], angle: 120, untwist: 0 }, params, extra) as SceneState<Params>;

/** The snapshot the shell hands the scene: the state with its model. */
const snap = (params: Record<string, unknown>, extra: Partial<SceneState> = {}): DoubleCoverSnapshot =>
  snapshotOf(scene, state(params, extra));
const derive = (s: DoubleCoverSnapshot) => scene.derive(s);
const derivation = (s: DoubleCoverSnapshot) => scene.derivation(s);
const describeScene = (s: DoubleCoverSnapshot) => scene.describe(s);

const axisArb = fc
  .tuple(
    fc.double({ min: -5, max: 5, noNaN: true }),
    fc.double({ min: -5, max: 5, noNaN: true }),
    fc.double({ min: -5, max: 5, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-2);

describe('double-cover definition', () => {
  it('is scene 4 with an axis, an angle in [0, 720] and six steps', () => {
    expect(definition.id).toBe('double-cover');
    expect(definition.order).toBe(4);
    const angle = definition.params.angle;
    expect(angle.kind === 'number' && angle.min === 0 && angle.max === 720).toBe(true);
    const axis = definition.params.axis;
    expect(axis.kind === 'vec3' && axis.nonzero).toBe(true);
    expect(definition.steps.length).toBe(6);
  });
});

describe('double-cover derive', () => {
  it('matches src/math for random axes and angles', () => {
    fc.assert(
      fc.property(axisArb, fc.double({ min: 0, max: 720, noNaN: true }), (axis, angle) => {
        const d = derive(snap({ axis, angle })) as Record<string, number[] | null>;
        const q = fromAxisAngle(axis, (angle * Math.PI) / 180);
        expect(maxDiff(d.quaternion!, q)).toBeLessThan(1e-12);
        expect(
          maxDiff(
            d.antipode!,
            q.map((x) => -x),
          ),
        ).toBeLessThan(1e-12);
        expect(maxDiff(d.axis!, vec3Normalize(axis))).toBeLessThan(1e-12);
        expect(maxDiff(d.rotationMatrix!, rotationMatrix3(q))).toBeLessThan(1e-12);
        expect(maxDiff(d.rotationMatrixAntipode!, d.rotationMatrix!)).toBeLessThan(1e-14);
        expect(sameRotation(d.quaternion as never, d.antipode as never)).toBe(true);
        const p = stereographic(q);
        const pm = stereographic(q.map((x) => -x) as never);
        // Away from whole turns, null in derived exactly where src/math has no finite point (at
        // whole turns fromAxisAngle's 1e-16 noise keeps the pole finite: tested exactly below).
        if (Math.abs(angle - 360 * Math.round(angle / 360)) > 1e-6) {
          expect(d.projected === null).toBe(!(p && p.every(Number.isFinite)));
          expect(d.projectedAntipode === null).toBe(!(pm && pm.every(Number.isFinite)));
        }
        if (p && p.every(Number.isFinite) && d.projected) {
          // fromAxisAngle's sin(π − ε) carries a relative error ~1e-16/ε, and |p| ~ 1/ε near −1:
          // the oracle itself is only good to ~1e-16·|p|² there (the sharp test is further down).
          const scale = Math.max(1, Math.hypot(...p));
          expect(maxDiff(d.projected, p) / scale).toBeLessThan(1e-12 * scale);
        }
        if (pm && pm.every(Number.isFinite) && d.projectedAntipode) {
          const scale = Math.max(1, Math.hypot(...pm));
          expect(maxDiff(d.projectedAntipode, pm) / scale).toBeLessThan(1e-12 * scale);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('puts p(q) and p(−q) on one line through 1, on opposite sides, |p(q)|·|p(−q)| = 1', () => {
    fc.assert(
      fc.property(axisArb, fc.double({ min: 0.01, max: 719.99, noNaN: true }), (axis, angle) => {
        fc.pre(Math.abs(angle - 360) > 0.01);
        const d = derive(snap({ axis, angle })) as Record<string, number[] | number>;
        const p = d.projected as number[];
        const pm = d.projectedAntipode as number[];
        const np = Math.hypot(...p);
        const nm = Math.hypot(...pm);
        expect(Math.abs((d.normProduct as number) - 1)).toBeLessThan(1e-9);
        expect(Math.abs(np * nm - 1)).toBeLessThan(1e-9);
        // Opposite sides: p(−q) = −p(q)/|p(q)|².
        const cos = (p[0] * pm[0] + p[1] * pm[1] + p[2] * pm[2]) / (np * nm);
        expect(cos).toBeCloseTo(-1, 9);
      }),
    );
  });

  it('is exact at 0°, 180°, 360°, 540° and 720°', () => {
    const axis = [1, -2, 2];
    const u = [1 / 3, -2 / 3, 2 / 3];
    const at = (angle: number) => derive(snap({ axis, angle })) as Record<string, unknown>;
    expect(at(0).quaternion).toEqual([1, 0, 0, 0]);
    expect(at(0).projected).toEqual([0, 0, 0]);
    expect(at(0).projectedAntipode).toBeNull();
    expect(at(0).atInfinity).toBe('-q');
    expect(at(720).quaternion).toEqual([1, 0, 0, 0]);
    expect(at(720).projectedAntipode).toBeNull();
    expect(at(360).quaternion).toEqual([-1, 0, 0, 0]);
    expect(at(360).antipode).toEqual([1, 0, 0, 0]);
    expect(at(360).projected).toBeNull();
    expect(at(360).projectedAntipode).toEqual([0, 0, 0]);
    expect(at(360).atInfinity).toBe('q');
    expect(at(360).normProduct).toBeNull();
    const q180 = at(180).quaternion as number[];
    expect(q180[0]).toBe(0);
    expect(maxDiff(q180.slice(1), u)).toBeLessThan(1e-15);
    // 180°: q is pure, so p(q) = x and p(−q) = −x, both on the unit sphere.
    expect(maxDiff(at(180).projected as number[], u)).toBeLessThan(1e-15);
    expect(
      maxDiff(
        at(180).projectedAntipode as number[],
        u.map((x) => -x),
      ),
    ).toBeLessThan(1e-15);
    expect((at(540).quaternion as number[])[0]).toBe(0);
  });

  it('stays accurate near −1 (the accurate form of docs/lecture-notes.md §4.10)', () => {
    // p(q) = tan(θ/4) u = cot((360° − θ)/4) u: 360 − θ is exact for these θ, so the oracle is sharp.
    for (const angle of [359.9999, 359.999999, 360 - 1e-9, 360 + 1e-7, 359.5]) {
      const d = derive(snap({ axis: [0, 0, 1], angle })) as Record<string, number[]>;
      const deltaRad = (((360 - angle) / 4) * Math.PI) / 180;
      const expected = 1 / Math.tan(deltaRad);
      expect(Math.abs(d.projected[2] / expected - 1)).toBeLessThan(1e-9);
      expect(d.projected[0]).toBe(0);
    }
  });

  it('carries the belt state: untwist only at 720°', () => {
    expect(derive(snap({ angle: 720, untwist: 0.5 })).untwist).toBe(0.5);
    expect(derive(snap({ angle: 700, untwist: 0.5 })).untwist).toBe(0);
    expect(derive(snap({ angle: 720 })).beltUntwistable).toBe(true);
    expect(derive(snap({ angle: 360 })).beltUntwistable).toBe(false);
  });

  it('falls back to the default axis when the axis is unusable', () => {
    const m = model(state({ axis: [0, 0, 0] }));
    expect(m.axisFellBack).toBe(true);
    expect(m.u).toEqual([0, 0, 1]);
    expect(model(state({ axis: 'nonsense' })).axisFellBack).toBe(true);
    expect(model(state({ axis: [1, 0, 0] })).axisFellBack).toBe(false);
  });
});

describe('antipodeAngleDeg', () => {
  it('moves θ by 360° within [0, 720]: the other lift of the same rotation', () => {
    fc.assert(
      fc.property(axisArb, fc.double({ min: 0, max: 720, noNaN: true }), (axis, angle) => {
        const other = antipodeAngleDeg(angle);
        expect(other).toBeGreaterThanOrEqual(0);
        expect(other).toBeLessThanOrEqual(720);
        const q = derive(snap({ axis, angle })).quaternion as number[];
        const q2 = derive(snap({ axis, angle: other })).quaternion as number[];
        expect(
          maxDiff(
            q2,
            q.map((x) => -x),
          ),
        ).toBeLessThan(1e-12);
      }),
    );
  });
});

describe('double-cover derivation and description', () => {
  const cases = [0, 120, 180, 359.9999, 360, 500, 720];

  it('renders every formula with KaTeX (trust off), in both languages', () => {
    for (const angle of cases) {
      for (const lang of ['en', 'es'] as const) {
        const lines = derivation(
          snap({ axis: [1, 2, 3], angle, untwist: angle === 720 ? 0.3 : 0 }, { lang }),
        );
        expect(lines.length).toBeGreaterThanOrEqual(8);
        for (const l of lines) {
          expect(() =>
            katex.renderToString(l.tex, { throwOnError: true, trust: false, strict: 'error' }),
          ).not.toThrow();
          if (l.title) expect(l.title.en.length * l.title.es.length).toBeGreaterThan(0);
          if (l.note) expect(l.note.en.length * l.note.es.length).toBeGreaterThan(0);
          expect(l.tex).not.toMatch(/NaN/);
        }
      }
    }
  }, 30_000);

  it('highlights some line at every step, and different lines at different steps', () => {
    const marks = [1, 2, 3, 4, 5, 6].map((step) =>
      derivation(snap({}, { step }))
        .map((l) => (l.highlight ? '1' : '0'))
        .join(''),
    );
    for (const m of marks) expect(m).toContain('1');
    expect(new Set(marks).size).toBeGreaterThanOrEqual(5);
  });

  it('states the corrected Theorem 2.1 with an erratum on “clockwise”', () => {
    const lines = derivation(snap({}));
    const thm = lines.find((l) => l.title?.en.startsWith('Theorem 2.1'));
    expect(thm?.note?.en).toMatch(/counter-clockwise seen from the tip of u/);
    expect(thm?.erratum?.en).toMatch(/clockwise/);
    expect(lines.some((l) => l.tex.includes('R_{') && l.tex.includes('pmatrix'))).toBe(true);
    expect(lines.some((l) => l.tex.includes('\\mathbb{R}P^3'))).toBe(true);
  });

  it('shows infinity rather than garbage at 360°', () => {
    const tex = derivation(snap({ angle: 360 }))
      .map((l) => l.tex)
      .join(' ');
    expect(tex).toContain('\\infty');
    expect(tex).not.toMatch(/10\^\{1[5-9]\}/);
  });

  it('describes the state in words, in both languages', () => {
    expect(describeScene(snap({ angle: 360 }))).toMatch(/q = −1/);
    expect(describeScene(snap({ angle: 120 }, { lang: 'es' }))).toMatch(/Giro de 120°/);
    expect(describeScene(snap({ angle: 720, untwist: 1 }))).toMatch(/100% done/);
  });
});

/** Every string a student reads for a state: derivation titles, notes, errata, the description. */
function studentText(s: DoubleCoverSnapshot): string[] {
  const out: string[] = [scene.describe(s)];
  for (const l of scene.derivation(s)) {
    for (const t of [l.title, l.note, l.erratum]) if (t) out.push(t[s.lang]);
  }
  return out;
}

const ALL_STEPS = [1, 2, 3, 4, 5, 6];
const ANGLES = [0, 120, 360, 500, 720];
/** English words that must not stand inside \text{} in Spanish TeX. */
const ENGLISH = /\b(onto|pure|lock|tie|kept|raw|formula|and|the|of|at|not|flipped|infinity|near)\b/i;
/** File, module and function names, and citations of notes, that students have no use for. */
const IMPLEMENTATION =
  /src\/|\.ts\b|notes\.md|\bnotes? \d|toEuler|polarQuatDeg|unitAxis|beltFrame|beltCurve|stereographicParts|readModel/;
/** Remarks on how the page computes: only in the panel's collapsed "How this is computed" aside. */
const REMARK = /computed exactly|is the form used/;

describe('double-cover: what a student reads', () => {
  it('renders every step’s derivation in both languages, Spanish TeX without English words and with “sen”', () => {
    for (const step of ALL_STEPS)
      for (const angle of ANGLES)
        for (const lang of ['en', 'es'] as const) {
          const s = snap({ angle, untwist: angle === 720 ? 0.5 : 0 }, { step, lang });
          for (const l of scene.derivation(s)) {
            expect(() =>
              katex.renderToString(l.tex, { throwOnError: true, trust: false, strict: 'ignore' }),
            ).not.toThrow();
            if (lang === 'es') {
              for (const m of l.tex.matchAll(/\\text\{([^}]*)\}/g)) expect(m[1]).not.toMatch(ENGLISH);
              expect(l.tex).not.toMatch(/\\sin\b/);
            }
          }
        }
  }, 60_000);

  it('names no file, module or function and cites no notes, in any step or language', () => {
    for (const step of ALL_STEPS)
      for (const angle of ANGLES)
        for (const lang of ['en', 'es'] as const)
          for (const t of studentText(snap({ angle }, { step, lang }))) {
            expect(t).not.toMatch(IMPLEMENTATION);
            expect(t).not.toMatch(REMARK);
          }
    for (const [key, t] of Object.entries(PANEL)) {
      expect(t.en, key).not.toMatch(IMPLEMENTATION);
      expect(t.es, key).not.toMatch(IMPLEMENTATION);
    }
  });

  it('writes Spanish with giro, usted and «…»: no “…”, no tú, rotación only in the theorem’s fixed name', () => {
    const spanish = [
      ...ALL_STEPS.flatMap((step) => studentText(snap({ angle: 500 }, { step, lang: 'es' }))),
      ...Object.values(PANEL).map((t) => t.es),
      ...Object.values(DESCRIBE).map((t) => t.es),
      ...Object.values(VIEW).map((t) => t.es),
    ];
    for (const t of spanish) {
      expect(t).not.toMatch(/[“”]/);
      expect(t).not.toMatch(/\btú\b/i);
      expect(t.replace('teorema de rotación de Euler', '')).not.toMatch(/rotaci[oó]n/i);
    }
  });

  it('says p(−q) points the opposite way, “Sobreyectividad”, and the quotient map in Spanish', () => {
    const line = (lang: 'en' | 'es', title: RegExp) =>
      scene.derivation(snap({}, { lang })).find((l) => title.test(l.title?.en ?? ''))!;
    expect(line('en', /^p\(q\) and p\(−q\)/).note?.en).toMatch(/the direction opposite to x/);
    expect(line('en', /^p\(q\) and p\(−q\)/).note?.en).not.toMatch(/same direction/);
    expect(line('es', /^p\(q\) and p\(−q\)/).note?.es).toMatch(/el sentido opuesto al de x/);
    const quotient = line('es', /^SO\(3\)/);
    expect(quotient.note?.es).toMatch(/^Sobreyectividad:/);
    expect(quotient.tex).toContain('\\text{sobreyectiva}');
    expect(quotient.tex).not.toContain('onto');
    expect(line('en', /^SO\(3\)/).tex).toContain('\\text{onto}');
  });

  it('states Theorem 2.1 counter-clockwise seen from the tip of u, points to its proof, notes the print', () => {
    for (const lang of ['en', 'es'] as const) {
      const thm = scene.derivation(snap({}, { lang })).find((l) => l.title?.en.startsWith('Theorem 2.1'))!;
      expect(thm.note?.en).toMatch(/counter-clockwise seen from the tip of u/);
      expect(thm.note?.en).toMatch(/reflections scene, step 6/);
      expect(thm.note?.es).toMatch(/antihorario visto desde la punta de u/);
      expect(thm.note?.es).toMatch(/escena de reflexiones, paso 6/);
      expect(thm.erratum?.en).toMatch(/printed statement of Theorem 2\.1 says “clockwise”/);
      expect(thm.erratum?.es).toMatch(/dice «en sentido horario»/);
    }
    expect(PANEL.proofLink.en).toMatch(/reflections scene, step 6/);
  });
});

describe('double-cover steps are presets', () => {
  /** The state a URL with only `step=N` gets: the defaults with the step's preset. */
  const atStep = (step: number) => snap({ ...definition.steps[step - 1].preset }, { step });

  it('step 3 shows 360° (q = −1), step 4 720° (q = 1, twisted), step 5 720° untwisted', () => {
    const d3 = derive(atStep(3));
    expect(d3.angleDeg).toBe(360);
    expect(d3.quaternion).toEqual([-1, 0, 0, 0]);
    expect(d3.atInfinity).toBe('q');
    const d4 = derive(atStep(4));
    expect(d4.angleDeg).toBe(720);
    expect(d4.quaternion).toEqual([1, 0, 0, 0]);
    expect(d4.untwist).toBe(0);
    const d5 = derive(atStep(5));
    expect(d5.angleDeg).toBe(720);
    expect(d5.untwist).toBe(1);
    expect(d5.beltUntwistable).toBe(true);
    for (const step of [1, 2, 6]) expect(derive(atStep(step)).angleDeg).toBe(120);
  });
});

describe('double-cover: notation as typeset, not as a program writes it', () => {
  /** 9e-5, 1.1e-16, 2e+3: a number in e-notation. */
  const E_NOTATION = /\d(\.\d+)?e[-+]?\d/;
  /** a0 … a3 written without their subscripts. */
  const BARE_INDEX = /\ba[0-3]\b/;
  it('writes powers of ten and the components a₀ … a₃ as a reader does, in every step, language and table', () => {
    const texts = [
      ...ALL_STEPS.flatMap((step) =>
        ANGLES.flatMap((angle) =>
          (['en', 'es'] as const).flatMap((lang) =>
            studentText(snap({ angle: angle + 0.37 }, { step, lang })),
          ),
        ),
      ),
      ...Object.values(PANEL).flatMap((t) => [t.en, t.es]),
      ...Object.values(DESCRIBE).flatMap((t) => [t.en, t.es]),
      ...Object.values(VIEW).flatMap((t) => [t.en, t.es]),
    ];
    for (const t of texts) {
      expect(t).not.toMatch(E_NOTATION);
      expect(t).not.toMatch(BARE_INDEX);
    }
    // The two matrices of a generic angle differ by rounding: said as 1.1·10⁻¹⁶, say.
    const note = scene.derivation(snap({ angle: 37 })).find((l) => l.note?.en.includes('agree'))!.note!.en;
    expect(note).toMatch(/agree to (the last digit|\d\.\d·10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+)\./);
  });

  it('the belt paragraph writes no raw subscripts (R_q, f_τ): the formula above typesets them', () => {
    for (const lang of ['en', 'es'] as const) {
      const belt = scene
        .derivation(snap({ angle: 720 }, { step: 5, lang }))
        .find((l) => l.tex.includes('F_\\tau'))!;
      expect(belt.note![lang]).not.toMatch(/[A-Za-z]_[A-Za-zτ{]/);
      // f, the lift, is defined in the formula before f_τ(1) is used
      expect(belt.tex.indexOf('f_\\tau(s) =')).toBeGreaterThanOrEqual(0);
      expect(belt.tex.indexOf('f_\\tau(s) =')).toBeLessThan(belt.tex.indexOf('f_\\tau(1)'));
    }
  });

  it('the quotient’s erratum does not claim that Theorem 2.1 alone makes the map onto: Euler’s theorem is needed too', () => {
    for (const lang of ['en', 'es'] as const) {
      const q = scene.derivation(snap({ angle: 120 }, { step: 6, lang })).find((l) => l.highlight)!;
      expect(q.erratum![lang]).toMatch(
        lang === 'en' ? /Euler’s rotation theorem/ : /teorema de rotación de Euler/,
      );
      expect(q.erratum!.en).not.toMatch(/theorem shows that the map is onto/);
    }
  });
});
