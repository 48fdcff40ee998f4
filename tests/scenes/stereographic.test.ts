/** The stereographic scene: definition, model and derived values, derivation and strings in both languages. */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { validateParam } from '../../src/app/params';
import type { Lang, ParamValue, SceneState } from '../../src/kit/types';
import {
  hopf,
  inverseStereographic,
  inverseStereographicS2,
  mobiusApply,
  rotate,
  stereographicS2,
  type Vec3,
} from '../../src/math';
import def from '../../src/scenes/stereographic/index';
import { circlePlane, type StereoSnapshot } from '../../src/scenes/stereographic/model';
import { PARAMS, STEPS, type Params } from '../../src/scenes/stereographic/params';
import * as scene from '../../src/scenes/stereographic/scene';
import { placeFor } from '../../src/scenes/stereographic/model';
import { DESCRIBE, PANEL, VIEW } from '../../src/scenes/stereographic/strings';
import { defaultsOf, sceneState, snapshotOf } from './helpers';

const snap = (params: Record<string, ParamValue> = {}, extra: Partial<SceneState> = {}): StereoSnapshot =>
  snapshotOf(scene, sceneState(defaultsOf(PARAMS), params, extra) as SceneState<Params>);

/** The state a URL with only `step=N` gives: the step's preset over the defaults. */
const stepSnap = (step: number, lang: Lang = 'en'): StereoSnapshot =>
  snap({ ...(STEPS[step - 1].preset as Record<string, ParamValue>) }, { step, lang });

type C = [number, number] | null;
const mob = (d: Record<string, unknown>) => {
  const m = d.mobius as Record<string, [number, number]>;
  return [...m.a, ...m.b, ...m.c, ...m.d];
};

describe('stereographic scene: definition', () => {
  it('is scene 6 with five steps, each with a preset; the parameters validate', () => {
    expect(def.id).toBe('stereographic');
    expect(def.order).toBe(6);
    expect(def.steps).toHaveLength(5);
    for (const s of STEPS) expect(s.preset && Object.keys(s.preset).length).toBeGreaterThan(0);
    for (const [name, spec] of Object.entries(PARAMS))
      expect(validateParam(name, spec, spec.default).ok).toBe(true);
    for (const s of STEPS)
      for (const [name, v] of Object.entries(s.preset ?? {}))
        expect(validateParam(name, PARAMS[name as keyof typeof PARAMS], v).ok, name).toBe(true);
  });
});

describe('stereographic scene: derived values', () => {
  it('mobius: ad − bc = 1 and M(p(x)) = p(R_q x) for points of S²', () => {
    for (const step of [3, 4]) {
      const s = stepSnap(step);
      const d = scene.derive(s);
      const m = mob(d);
      const det = [
        m[0] * m[6] - m[1] * m[7] - (m[2] * m[4] - m[3] * m[5]),
        m[0] * m[7] + m[1] * m[6] - (m[2] * m[5] + m[3] * m[4]),
      ];
      expect(det[0]).toBeCloseTo(1, 12);
      expect(det[1]).toBeCloseTo(0, 12);
      const q = d.quaternion as [number, number, number, number];
      for (const x of [
        [0.6, 0, -0.8],
        [0, 1, 0],
        [-0.48, 0.6, 0.64],
      ] as Vec3[]) {
        const w = mobiusApply(m, stereographicS2(x));
        const want = stereographicS2(rotate(q, x));
        if (w === null || want === null) expect(w === null || Math.hypot(...w) > 1e8).toBe(true);
        else
          expect(Math.hypot(w[0] - want[0], w[1] - want[1]) / Math.max(1, Math.hypot(...want))).toBeLessThan(
            1e-12,
          );
      }
    }
  });

  it('fixedPoints are fixed, and are p(u), p(−u); euclidean only for the polar axis', () => {
    const d = scene.derive(stepSnap(3));
    const fp = d.fixedPoints as C[];
    expect(fp).toHaveLength(2);
    for (const z of fp) {
      const w = mobiusApply(mob(d), z);
      expect(Math.hypot(w![0] - z![0], w![1] - z![1])).toBeLessThan(1e-12);
    }
    expect(d.euclidean).toBe(false);
    const polar = scene.derive(snap({ q: [Math.SQRT1_2, 0, 0, Math.SQRT1_2] }, { step: 3 }));
    expect(polar.euclidean).toBe(true);
    expect((polar.fixedPoints as C[]).some((z) => z === null)).toBe(true);
    const id = scene.derive(snap({ q: [1, 0, 0, 0] }, { step: 3 }));
    expect(id.identity).toBe(true);
    expect(id.fixedPoints).toEqual([]);
  });

  it('step 4: the one projection’s map fixes c and −1/c̄ and moves ∞; the sphere over c turns the plane about c', () => {
    const d = scene.derive(stepSnap(4));
    expect(d.euclidean).toBe(false);
    const c = d.centre as [number, number];
    expect(c[0]).toBeCloseTo(0.5, 12);
    expect(c[1]).toBeCloseTo(0, 12);
    const anti = d.antiCentre as [number, number];
    expect(anti[0]).toBeCloseTo(-2, 12);
    for (const z of [c, anti]) {
      const w = mobiusApply(mob(d), z)!;
      expect(Math.hypot(w[0] - z[0], w[1] - z[1])).toBeLessThan(1e-12);
    }
    expect(d.infinityImage).not.toBeNull();
    // The sphere over c: ζ ↦ c + e^{iα}(ζ − c), α the turn of M_q at c (−60° for this q)
    expect(d.centreTurnDeg as number).toBeCloseTo(-60, 9);
    const m = d.centreMobius as Record<string, [number, number]>;
    const rot = [...m.a, ...m.b, ...m.c, ...m.d];
    const w = mobiusApply(rot, [1.5, 0])!;
    expect(w[0]).toBeCloseTo(1, 12);
    expect(w[1]).toBeCloseTo(-Math.sqrt(3) / 2, 12);
    // The polar axis: c = 0 and the map a rotation about 0
    const polar = scene.derive(snap({ q: [Math.SQRT1_2, 0, 0, Math.SQRT1_2] }, { step: 4 }));
    expect(polar.euclidean).toBe(true);
    expect(Math.hypot(...(polar.centre as [number, number]))).toBe(0);
    expect(polar.antiCentre).toBeNull();
    expect(polar.infinityImage).toBeNull();
  });

  it('fibres: each point of a projected fibre, lifted back to S³, maps to its base point under h', () => {
    const d = scene.derive(stepSnap(5));
    const base = d.base as Vec3[];
    const fibres = d.fibres as {
      kind: string;
      centre?: Vec3;
      normal?: Vec3;
      radius?: number;
      point?: Vec3;
      direction?: Vec3;
    }[];
    expect(fibres).toHaveLength(base.length);
    fibres.forEach((f, i) => {
      const pts: Vec3[] = [];
      if (f.kind === 'circle') {
        const n = f.normal!;
        const a: Vec3 = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
        const e1 = [n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]];
        const l = Math.hypot(...e1);
        const u = e1.map((x) => x / l);
        const v = [n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]];
        for (let k = 0; k < 6; k++) {
          const t = k + 0.3;
          pts.push(
            [0, 1, 2].map(
              (j) => f.centre![j] + f.radius! * (Math.cos(t) * u[j] + Math.sin(t) * v[j]),
            ) as unknown as Vec3,
          );
        }
      } else
        for (const s of [-2, 0.5, 3])
          pts.push([0, 1, 2].map((j) => f.point![j] + s * f.direction![j]) as unknown as Vec3);
      for (const p of pts) {
        const h = hopf(inverseStereographic(p));
        for (let j = 0; j < 3; j++) expect(h[j]).toBeCloseTo(base[i][j], 9);
      }
    });
    // the fibre over i is a line (it passes through −1)
    const line = scene.derive(snap({ base: [1, 0, 0] }, { step: 5 }));
    expect((line.fibres as { kind: string }[])[0].kind).toBe('line');
  });

  it('step 1 and 2: the image on the line; the circle’s image is a circle, or a line through N', () => {
    const d1 = scene.derive(stepSnap(1));
    expect((d1.s1 as { image: number }).image).toBeCloseTo(0.5 / (1 - Math.sin(Math.PI / 3)), 12);
    expect((scene.derive(snap({ angle: 90 })).s1 as { image: number | null }).image).toBeNull();
    const d2 = scene.derive(stepSnap(2));
    const img = (d2.circle as { image: { kind: string; radius: number } }).image;
    expect(img.kind).toBe('circle');
    expect(img.radius).toBeCloseTo(Math.sqrt(3), 12);
    const north = scene.derive(snap({ circle: 'north', place: 10 }, { step: 2 }));
    expect((north.circle as { image: { kind: string } }).image.kind).toBe('line');
  });

  it('placeFor is the inverse of circlePlane: the circle of the returned place passes through the point', () => {
    for (const kind of ['latitude', 'great', 'north'] as const)
      for (const t of [-50, -10, 20, 60]) {
        const c = circlePlane(kind, t);
        // a point of that circle: on the meridian y = 0 side, or any point of it
        const r = Math.sqrt(1 - c.offset ** 2);
        const n = c.normal;
        // centre d·n plus r (cos s e₁ + sin s e₂), e₁ = (n₃, 0, −n₁) and e₂ = j both ⊥ n
        const cs = Math.cos(0.7);
        const sn = Math.sin(0.7);
        const x: Vec3 = [c.offset * n[0] + r * cs * n[2], r * sn, c.offset * n[2] - r * cs * n[0]];
        expect(placeFor(kind, x)).toBeCloseTo(t, 0);
      }
    expect(inverseStereographicS2(null)).toEqual([0, 0, 1]);
  });
});

describe('stereographic scene: text in both languages', () => {
  const render = (tex: string) =>
    katex.renderToString(tex, { throwOnError: true, trust: false, strict: 'ignore' });
  const ENGLISH = /\\text\{[^}]*\b(the|and|of|rotation|line|centre|radius|along|through|fixes|not|point)\b/i;

  for (const lang of ['en', 'es'] as const)
    for (let step = 1; step <= 5; step++)
      it(`${lang}, step ${step}: every derivation line typesets, the step's lines are highlighted, the description reads`, () => {
        const s = stepSnap(step, lang);
        const lines = scene.derivation(s);
        expect(lines.some((l) => l.highlight)).toBe(true);
        for (const l of lines) {
          expect(() => render(l.tex)).not.toThrow();
          if (lang === 'es') {
            expect(l.tex).not.toMatch(ENGLISH);
            expect(l.tex).not.toMatch(/\\sin/);
          }
          for (const t of [l.title, l.note, l.erratum]) if (t) expect(t[lang].length).toBeGreaterThan(0);
        }
        const said = scene.describe(s);
        expect(said).toMatch(new RegExp(lang === 'en' ? `^Step ${step}` : `^Paso ${step}`));
        expect(said).not.toMatch(/NaN|undefined|\{/);
      });

  it('Spanish: usted, giro, «…», no file names anywhere', () => {
    const all = [PANEL, DESCRIBE, VIEW].flatMap((rec) => Object.values(rec).map((t) => t.es));
    const lines = [1, 2, 3, 4, 5].flatMap((s) => scene.derivation(stepSnap(s, 'es')));
    const prose = [
      ...all,
      ...lines.flatMap((l) => [l.title?.es, l.note?.es, l.erratum?.es]).filter(Boolean),
    ] as string[];
    for (const p of prose) {
      expect(p).not.toMatch(/rotación|\btú\b|\bpulsa\b|“|”/i);
      expect(p).not.toMatch(/src\/|\.ts\b|notes\.md/);
    }
    expect(PANEL.claim.es).toMatch(/^«.*»$/);
    expect(PANEL.claim.en).toMatch(/^“.*”$/);
  });

  it('the erratum on “with any centre” is said politely, beside the reading that holds', () => {
    const l = scene.derivation(stepSnap(4)).find((x) => x.erratum)!;
    expect(l.highlight).toBe(true);
    expect(l.erratum!.en).toMatch(/with any centre/);
    expect(l.erratum!.en).toMatch(/names no pole/);
    expect(l.erratum!.en).toMatch(/sphere placed over it/);
    expect(l.erratum!.es).toMatch(/no nombra ningún polo/);
    expect(l.erratum!.es).toMatch(/esfera colocada sobre él/);
    // Nothing says the pole on the axis gives another centre, nor calls the lecture's pole N.
    const all = [1, 2, 3, 4, 5].flatMap((st) =>
      scene.derivation(stepSnap(st)).flatMap((x) => [x.title?.en, x.note?.en, x.erratum?.en]),
    );
    const text = [
      ...all,
      ...Object.values(PANEL).map((t) => t.en),
      ...Object.values(VIEW).map((t) => t.en),
    ].join(' ');
    expect(text).not.toMatch(
      /pole (must )?move[sd]? onto the (rotation’s )?axis|pole follows the axis|As printed|print’s single projection/,
    );
  });
});

describe('stereographic: the picture step 3 moves', () => {
  it('is the grid (7 lines each way) and the three strokes of the F, sampled end to end', async () => {
    const { samplePicture, PICTURE_MAX_SAMPLES } =
      await import('../../src/scenes/stereographic/model-picture');
    const pieces = samplePicture();
    expect(pieces).toHaveLength(17);
    expect(pieces.filter((p) => p.accent)).toHaveLength(3);
    for (const p of pieces) {
      expect(p.zeta).toHaveLength(2 * p.count);
      expect(p.count).toBeLessThanOrEqual(PICTURE_MAX_SAMPLES);
    }
    // The F's stem runs from (−1, −2) to (−1, −0.5): in front of the spheres, away from ζ = 0.
    const stem = pieces.find((p) => p.accent)!;
    expect([stem.zeta[0], stem.zeta[1]]).toEqual([-1, -2]);
    expect([stem.zeta[2 * stem.count - 2], stem.zeta[2 * stem.count - 1]]).toEqual([-1, -0.5]);
  });
});

describe('stereographic: notation as typeset, and one meaning per letter', () => {
  it('writes no e-notation and no bare a0 … a3 in any step, language or table', () => {
    const texts = [1, 2, 3, 4, 5].flatMap((step) =>
      (['en', 'es'] as const).flatMap((lang) => {
        const s = stepSnap(step, lang);
        return [
          scene.describe(s),
          ...scene
            .derivation(s)
            .flatMap((l) => [l.title, l.note, l.erratum].filter(Boolean).map((t) => t![lang])),
        ];
      }),
    );
    texts.push(...[PANEL, DESCRIBE, VIEW].flatMap((rec) => Object.values(rec).flatMap((t) => [t.en, t.es])));
    for (const t of texts) {
      expect(t).not.toMatch(/\d(\.\d+)?e[-+]?\d/);
      expect(t).not.toMatch(/\ba[0-3]\b/);
    }
  });

  it('the Möbius map is written in z and w (q’s complex parts) of ζ (the plane’s variable): no a, b, c, d coefficients', () => {
    for (const step of [1, 2, 3, 4, 5]) {
      const lines = scene.derivation(stepSnap(step));
      const tex = lines.map((l) => l.tex).join(' ');
      // c is the centre alone, d the circle's offset alone
      expect(tex).not.toMatch(/c\\zeta|\{c\s*\\zeta|ad - bc|d = \\bar a|c = -\\bar b/);
      // the plane's variable is ζ everywhere, z only q's complex part
      expect(tex).not.toMatch(/\\operatorname\{Re\} z|p\^\{-1\}\(z\)|z = p\(x\)/);
    }
  });
});
