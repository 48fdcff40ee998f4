/**
 * The gimbal scene's pure parts: derive (against src/math computed here), the derivation lines and
 * the description, the parameter specs, and the rig's nesting (three.js objects, no renderer): the
 * body carried by the three rings must end up exactly where fromEuler says, in every order.
 */
import * as THREE from 'three';
import fc from 'fast-check';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import type { Lang, SceneState, Snapshot } from '../../src/kit/types';
import { parseQuery, validateParam } from '../../src/app/params';
import {
  EULER_ORDERS,
  eulerMatrix3,
  eulerRateDeterminant,
  fromEuler,
  parseEulerOrder,
  sameRotation,
  toEuler,
  type EulerOrder,
  type Quat,
} from '../../src/math';
import def from '../../src/scenes/gimbal/index';
import * as scene from '../../src/scenes/gimbal/scene';
import { derivation, derive, describe as describeState } from '../../src/scenes/gimbal/scene';
import { otherKind, type GimbalModel } from '../../src/scenes/gimbal/model';
import type { Params } from '../../src/scenes/gimbal/params';
import { createRig } from '../../src/scenes/gimbal/view-rig';
import { createAircraft, linearLuminance, setAircraftTheme } from '../../src/scenes/gimbal/view-aircraft';
import { COLORS, THEME_VIEW } from '../../src/render/colors';
import { nudgeText, plotTitle, plotVerdict, statusTexts } from '../../src/scenes/gimbal/describe';
import {
  DERIVATION,
  DESCRIBE,
  PANEL,
  PANEL_AEROSPACE_WORDS,
  PANEL_APOLLO,
  PANEL_HOW,
  PANEL_LECTURE_WORDS,
  PANEL_LIBS,
  PANEL_PLOT,
  PANEL_RINGS,
  VIEW,
  VIEW_RINGS,
} from '../../src/scenes/gimbal/strings';
import { defaultsOf, maxDiff, sceneState, snapshotOf } from './helpers';

type Snap = Snapshot<Params, GimbalModel>;
const stateOf = (params: Record<string, unknown>, extra: Partial<SceneState> = {}): Snap =>
  snapshotOf(scene, sceneState(defaultsOf(def.params), params, extra) as SceneState<Params>);

const DEG = Math.PI / 180;

const angleDeg = fc.double({ min: -180, max: 180, noNaN: true });
const orderArb = fc.constantFrom(...EULER_ORDERS);

describe('gimbal: definition and parameters', () => {
  it('is scene 3 with five steps and the four parameters', () => {
    expect(def.id).toBe('gimbal');
    expect(def.order).toBe(3);
    expect(def.steps).toHaveLength(5);
    expect(Object.keys(def.params).sort()).toEqual(['order', 'pitch', 'roll', 'yaw']);
    const order = def.params.order;
    expect(order.kind === 'enum' && order.options).toEqual(EULER_ORDERS);
    expect(order.kind === 'enum' && order.default).toBe('xyz');
    for (const k of ['yaw', 'pitch', 'roll']) {
      const p = def.params[k];
      expect(p.kind === 'number' && [p.min, p.max]).toEqual([-180, 180]);
    }
  });

  it('the shell refuses bad values from the specs (they fall back to the default with a notice)', () => {
    expect(validateParam('order', def.params.order, 'bogus').ok).toBe(false);
    expect(validateParam('pitch', def.params.pitch, 'NaN').ok).toBe(false);
    expect(validateParam('pitch', def.params.pitch, '200').ok).toBe(false);
    expect(validateParam('order', def.params.order, 'ZXZ')).toEqual({ ok: true, value: 'ZXZ' });
  });

  it('has both languages on every label and step', () => {
    for (const p of Object.values(def.params)) {
      expect(p.label.en.length).toBeGreaterThan(0);
      expect(p.label.es.length).toBeGreaterThan(0);
      if (p.kind === 'enum') for (const o of p.options) expect(p.optionLabels?.[o]?.es).toBeTruthy();
    }
    for (const s of def.steps) expect(s.title.es.length).toBeGreaterThan(0);
  });
});

describe('gimbal: derive', () => {
  it('quaternion and matrix3 are fromEuler and eulerMatrix3 of the angles in radians, in every order', () => {
    fc.assert(
      fc.property(angleDeg, angleDeg, angleDeg, orderArb, (a, b, c, order) => {
        const d = derive(stateOf({ yaw: a, pitch: b, roll: c, order }));
        const rad = [a * DEG, b * DEG, c * DEG] as const;
        expect(maxDiff(d.quaternion as number[], fromEuler(rad, order))).toBeLessThan(1e-15);
        expect(maxDiff(d.matrix3 as number[], eulerMatrix3(rad, order))).toBeLessThan(1e-15);
        expect(d.determinant).toBeCloseTo(eulerRateDeterminant(rad, order), 15);
        expect(d.order).toBe(order);
        // The recovered angles give the same rotation.
        const rec = d.recovered as { anglesRad: number[]; gimbalLock: boolean };
        const back = fromEuler(rec.anglesRad as unknown as readonly [number, number, number], order);
        expect(sameRotation(back, d.quaternion as unknown as Quat, 1e-7)).toBe(true);
      }),
      { numRuns: 200 },
    );
  });

  it('gimbalLock: true at pitch ±90° in xyz, false at 60°; rank and det follow; det = cos φ', () => {
    for (const pitch of [90, -90]) {
      const d = derive(stateOf({ pitch, yaw: 25, roll: -70 }));
      expect(d.gimbalLock).toBe(true);
      expect(d.rank).toBe(2);
      expect(Math.abs(d.determinant as number)).toBeLessThan(1e-15);
      expect((d.recovered as { gimbalLock: boolean }).gimbalLock).toBe(true);
    }
    const d60 = derive(stateOf({ pitch: 60 }));
    expect(d60.gimbalLock).toBe(false);
    expect(d60.rank).toBe(3);
    expect(d60.determinant).toBeCloseTo(Math.cos(60 * DEG), 15);
    // W4: yaw or roll at ±90° is not a lock.
    expect(derive(stateOf({ yaw: 90, pitch: 10, roll: -90 })).gimbalLock).toBe(false);
  });

  it('gimbalLock agrees with toEuler’s flag, and locks where the order says (proper Euler at 0 and 180°)', () => {
    fc.assert(
      fc.property(angleDeg, angleDeg, orderArb, fc.integer({ min: 0, max: 3 }), (a, c, order, which) => {
        const proper = parseEulerOrder(order).proper;
        const mids = proper ? [0, 180, -180, 37] : [90, -90, 270 - 360, 37];
        const b = mids[which];
        const d = derive(stateOf({ yaw: a, pitch: b, roll: c, order }));
        const flag = toEuler(fromEuler([a * DEG, b * DEG, c * DEG], order), order).gimbalLock;
        expect(d.gimbalLock).toBe(flag);
        expect(d.gimbalLock).toBe(b !== 37);
      }),
      { numRuns: 200 },
    );
  });

  it('the lock combination: ψ − θ at +90°, ψ + θ at −90° (W4), and derived is plain JSON', () => {
    const up = derive(stateOf({ yaw: 10, pitch: 90, roll: 50 }));
    expect(up.lockCombination).toEqual({ expression: 'ψ − θ', sign: -1, valueDeg: 40 });
    const down = derive(stateOf({ yaw: 10, pitch: -90, roll: 50 }));
    expect((down.lockCombination as { expression: string }).expression).toBe('ψ + θ');
    expect(JSON.parse(JSON.stringify(up))).toEqual(up);
    // At the lock the rates are out of reach: null, not NaN.
    expect((up.ratesPerUnitOmega as Record<string, unknown>).x).toBeNull();
  });

  it('the ghost is the same angles with the other kind of axes: the reversed product', () => {
    const d = derive(stateOf({ yaw: 30, pitch: 40, roll: 20 }));
    const ghost = d.ghost as { order: EulerOrder; quaternion: number[]; angleBetweenDeg: number };
    expect(ghost.order).toBe('XYZ');
    const rad = [30 * DEG, 40 * DEG, 20 * DEG] as const;
    // XYZ [θ, φ, ψ] = Rx(θ) Ry(φ) Rz(ψ) = extrinsic zyx [ψ, φ, θ].
    expect(
      sameRotation(ghost.quaternion as unknown as Quat, fromEuler([rad[2], rad[1], rad[0]], 'zyx')),
    ).toBe(true);
    expect(ghost.angleBetweenDeg).toBeGreaterThan(5);
    expect(otherKind('ZXZ')).toBe('zxz');
  });

  it('falls back to the defaults for values the shell refuses (the model never sees them)', () => {
    const parsed = parseQuery('scene=gimbal&order=bogus&pitch=NaN', [def], {
      defaultLang: 'en',
      defaultTheme: 'light',
    });
    const d = derive(stateOf(parsed.params));
    expect(d.order).toBe('xyz');
    expect((d.anglesDeg as number[])[1]).toBe(40);
  });
});

describe('gimbal: derivation and description', () => {
  it('gives TeX without holes, notes in both languages, the W4 and W6 errata, and highlights the step', () => {
    for (const step of [1, 2, 3, 4, 5])
      for (const lang of ['en', 'es'] as const) {
        const lines = derivation(stateOf({ pitch: step === 4 ? 90 : 40 }, { step, lang }));
        expect(lines.length).toBeGreaterThanOrEqual(6);
        for (const l of lines) {
          expect(l.tex).not.toMatch(/undefined|NaN|null/);
          if (l.note) expect(l.note.es.length).toBeGreaterThan(0);
        }
        expect(lines.some((l) => l.highlight)).toBe(true);
        const errata = lines.filter((l) => l.erratum).map((l) => l.erratum!.en);
        expect(errata.some((e) => /any of the angles/.test(e))).toBe(true);
        expect(errata.some((e) => /yaw/.test(e) && /roll/.test(e))).toBe(true);
      }
    const locked = derivation(stateOf({ yaw: 10, pitch: 90, roll: 50 }));
    expect(locked.some((l) => l.tex.includes('\\psi - \\theta'))).toBe(true);
  });

  it('describes the state in words, and says the lock', () => {
    expect(describeState(stateOf({}))).toMatch(/Order xyz .*θ = 30° about x.*Three degrees of freedom/);
    expect(describeState(stateOf({ pitch: 90 }))).toMatch(/Gimbal lock.*ψ − θ/);
    expect(describeState(stateOf({ pitch: 90 }, { lang: 'es' }))).toMatch(/Bloqueo del cardán/);
  });
});

describe('gimbal: the rig nests the rings as the product M = R_outer R_middle R_inner', () => {
  it('carries the body to fromEuler’s orientation, in every order', () => {
    const rigs = new Map<string, ReturnType<typeof createRig>>();
    const q = new THREE.Quaternion();
    fc.assert(
      fc.property(angleDeg, angleDeg, angleDeg, orderArb, (a, b, c, order) => {
        let rig = rigs.get(order);
        if (!rig) {
          rig = createRig(parseEulerOrder(order));
          rigs.set(order, rig);
        }
        const rad = [a * DEG, b * DEG, c * DEG] as const;
        rig.setAngles(rad);
        rig.root.updateMatrixWorld(true);
        rig.body.getWorldQuaternion(q);
        const expected = fromEuler(rad, order);
        expect(sameRotation([q.w, q.x, q.y, q.z], expected, 1e-6)).toBe(true);
      }),
      { numRuns: 200 },
    );
    for (const rig of rigs.values()) rig.dispose();
  });

  it('at the lock the outer and middle rings are coplanar and the inner axis lies on the outer one', () => {
    const rig = createRig(parseEulerOrder('xyz'));
    rig.setAngles([0.4, Math.PI / 2, -0.3]);
    rig.root.updateMatrixWorld(true);
    const innerAxis = new THREE.Vector3(1, 0, 0).applyQuaternion(
      rig.middle.object.getWorldQuaternion(new THREE.Quaternion()),
    );
    const outerAxis = new THREE.Vector3(0, 0, 1);
    expect(Math.abs(innerAxis.dot(outerAxis))).toBeCloseTo(1, 12);
    // Ring normals: outer ⊥ (z × y ∝ x) turned by ψ; middle (y × x ∝ z) turned by the outer and middle rings.
    const outerN = new THREE.Vector3(1, 0, 0).applyQuaternion(
      rig.outer.object.getWorldQuaternion(new THREE.Quaternion()),
    );
    const middleN = new THREE.Vector3(0, 0, 1).applyQuaternion(
      rig.middle.object.getWorldQuaternion(new THREE.Quaternion()),
    );
    expect(Math.abs(outerN.dot(middleN))).toBeCloseTo(1, 12);
    rig.dispose();
  });
});

// ---------------------------------------------------------------------------------------------
// What a student reads, every step, both languages (panel readouts included).

const LANGS = ['en', 'es'] as const;
const stepState = (step: number, lang: Lang, order: EulerOrder = 'xyz'): Snap =>
  stateOf({ ...def.steps[step - 1].preset, order }, { step, lang });

/** Every sentence the panel shows for a state (readouts, plot, notes), besides the derivation. */
function panelTexts(snap: Snap): string[] {
  const m = snap.model;
  const lang = snap.lang;
  const st = statusTexts(m, lang);
  const texts = [st.big, st.dof, st.middle, st.lost, nudgeText(m, null, lang)];
  texts.push(
    nudgeText(m, { axis: 0, deltaDeg: 10, jumpsDeg: [40, 2, -38], dq: 0.0872, maxSpeedRatio: 9 }, lang),
  );
  for (const axis of [0, 1, 2] as const) texts.push(plotVerdict(m, axis, lang), plotTitle(m, axis, lang));
  // Every template too, its slots blanked (the filled ones are above).
  const records = [PANEL, PANEL_PLOT, VIEW, DERIVATION, DESCRIBE];
  for (const r of records) for (const t of Object.values(r)) texts.push(t[lang].replace(/\{\w+\}/g, '…'));
  for (const t of [...PANEL_LIBS, ...PANEL_HOW, ...PANEL_APOLLO, ...PANEL_RINGS, ...VIEW_RINGS])
    texts.push(t[lang]);
  return texts.filter((t) => t.length > 0);
}

const CODE = [
  /\bsrc\//,
  /\b(?!three\.js)[\w-]+\.(?:ts|js|md|css)\b/,
  /\bnotes?\.md\b/,
  /\b[a-z]+[A-Z][A-Za-z0-9]*\b/, // camelCase identifiers (toEuler, eulerRatesFor, setFromRotationMatrix)
  /\b[A-Za-z_]\w*\(\)/,
  /\bas_euler\b/,
];

describe('gimbal: what a student reads', () => {
  it('every step’s derivation typesets in KaTeX in both languages and several orders; Spanish TeX has no English word and writes sen', () => {
    for (const order of ['xyz', 'ZXZ', 'yzx'] as const)
      for (let step = 1; step <= 5; step++)
        for (const lang of LANGS) {
          const lines = derivation(stepState(step, lang, order));
          for (const l of lines) {
            expect(() =>
              katex.renderToString(l.tex, { throwOnError: true, trust: false, strict: 'ignore' }),
            ).not.toThrow();
            if (lang === 'es') {
              for (const g of l.tex.match(/\\text\{[^}]*\}/g) ?? [])
                expect(g, `step ${step}`).not.toMatch(/\b(lock|the|of|and|axis|lost|angle)\b/i);
              expect(l.tex).not.toMatch(/\\sin\b/);
            }
          }
          // The recovered angles at the lock say so in the reader's language.
          if (step === 4 && order === 'xyz')
            expect(
              lines.some((l) => l.tex.includes(lang === 'es' ? '\\text{(bloqueo)}' : '\\text{(lock)}')),
            ).toBe(true);
        }
  }, 60_000);

  it('no file, module or function name in the derivation, the description and the panel, in both languages', () => {
    const failures: string[] = [];
    for (let step = 1; step <= 5; step++)
      for (const lang of LANGS) {
        const snap = stepState(step, lang);
        const prose = [describeState(snap), ...panelTexts(snap)];
        for (const l of derivation(snap))
          for (const t of [l.title, l.note, l.erratum]) if (t) prose.push(t[lang]);
        for (const s of prose) for (const re of CODE) if (re.test(s)) failures.push(`${re.source}: ${s}`);
        for (const s of prose)
          if (/\{[a-z][A-Za-z]*\}/.test(s) && !Object.values(PANEL).some((t) => t[lang] === s))
            failures.push(`unfilled slot: ${s}`);
      }
    expect([...new Set(failures)]).toEqual([]);
  });

  it('Spanish: giro, usted, sen, «…»; English: “…”', () => {
    for (let step = 1; step <= 5; step++) {
      const es = [...panelTexts(stepState(step, 'es')), describeState(stepState(step, 'es'))];
      for (const s of es) {
        expect(s).not.toMatch(/rotaci[oó]n/i);
        expect(s).not.toMatch(/\bsin\s*[(φθψα]/);
        expect(s).not.toMatch(/[“”]/);
        expect(s).not.toMatch(/\b(tú|puedes|mira|prueba|haz)\b/i);
      }
      for (const s of panelTexts(stepState(step, 'en'))) expect(s).not.toMatch(/[«»]/);
    }
    for (const p of Object.values(def.params)) {
      expect(p.label.es).not.toMatch(/rotaci[oó]n|[“”]/);
      if (p.help) expect(p.help.es).not.toMatch(/rotaci[oó]n|[“”]/);
    }
  });

  it('xyz is this lab’s convention, not the lecture’s', () => {
    const order = def.params.order;
    if (order.kind !== 'enum') throw new Error('order is an enum');
    const all = [
      order.help!.en,
      order.help!.es,
      ...Object.values(order.optionLabels!).flatMap((t) => [t.en, t.es]),
    ];
    for (const s of all)
      expect(s).not.toMatch(/xyz is the lecture’s|, the lecture’s\)|, la del texto\)|es la M = .* del texto/);
    expect(order.optionLabels!.xyz.en).toContain('this lab’s');
    expect(order.help!.en).toMatch(/leaves the order open.*this lab’s convention/);
    expect(order.help!.es).toMatch(/deja el orden abierto.*este laboratorio/);
    const libs = PANEL_LIBS.map((t) => t.en).join(' ');
    expect(libs).toContain('its ZYX is this lab’s xyz');
    expect(libs).not.toMatch(/lecture’s Rz/);
  });

  it('q moves by an arc of δ/2 on S³; 2 sin(δ/4) is the chord in ℝ⁴', () => {
    const m = stepState(5, 'en').model;
    const done = nudgeText(
      m,
      { axis: 0, deltaDeg: 10, jumpsDeg: [0, 0, 0], dq: 2 * Math.sin((10 * DEG) / 4), maxSpeedRatio: 1 },
      'en',
    );
    expect(done).toContain('|Δq| = 0.0872 in ℝ⁴ (the chord, 2 sin(δ/4)); along S³ its arc is δ/2 = 5°');
    const es = nudgeText(
      m,
      { axis: 0, deltaDeg: 10, jumpsDeg: [0, 0, 0], dq: 0.0872, maxSpeedRatio: 1 },
      'es',
    );
    expect(es).toContain('(la cuerda, 2 sen(δ/4)); sobre S³ su arco es δ/2 = 5°');
    const never = derivation(stepState(5, 'en')).find((l) => l.title?.en === DERIVATION.neverTitle.en)!;
    expect(never.note!.en).toContain('along S³ by an arc of δ/2 (the straight chord in ℝ⁴ is 2 sin(δ/4))');
    expect(never.note!.en).not.toMatch(/moves q by 2 sin/);
  });
});

/** Programmer notation a student should not read: 9e-5, a0, R_q written raw, 4x4. */
const PROGRAMMER = [/\d(?:\.\d+)?e[+-]?\d/i, /\b[A-Za-z]_[A-Za-z0-9({]/, /\ba[0-3]\b/, /\b\d+x\d+\b/];

describe('gimbal: the third reading', () => {
  it('no programmer notation in what a student reads (prose, panel, plot and the words inside the TeX)', () => {
    const failures: string[] = [];
    for (const order of ['xyz', 'ZXZ'] as const)
      for (let step = 1; step <= 5; step++)
        for (const lang of LANGS) {
          const snap = stepState(step, lang, order);
          const prose = [describeState(snap), ...panelTexts(snap)];
          for (const l of derivation(snap)) {
            for (const t of [l.title, l.note, l.erratum]) if (t) prose.push(t[lang]);
            for (const g of l.tex.match(/\\text\{[^}]*\}/g) ?? []) prose.push(g);
          }
          for (const t of prose)
            for (const re of PROGRAMMER) if (re.test(t)) failures.push(`${re.source}: ${t}`);
        }
    // The twin's bars are named a₀ … a₃ as typeset (the label layer writes a_0 with a real subscript).
    expect([...new Set(failures)]).toEqual([]);
  });

  it('the lock is a drop of rank at one middle angle: no “2 degrees of freedom”, no angles that jump', () => {
    for (const lang of LANGS) {
      const m = stepState(4, lang).model;
      const st = statusTexts(m, lang);
      const all = [
        st.big,
        st.dof,
        ...panelTexts(stepState(4, lang)),
        ...derivation(stepState(5, lang)).map((l) => l.note?.[lang] ?? ''),
      ].join(' ');
      expect(all).not.toMatch(/2 degrees of freedom|2 grados de libertad/);
      expect(all).not.toMatch(/\bjump|\bsaltar/);
    }
    const en = statusTexts(stepState(4, 'en').model, 'en');
    expect(en.big).toBe('GIMBAL LOCK: one direction of turning is lost here');
    expect(en.dof).toMatch(
      /rank J = 2, det J = 0 at this middle angle only.*every orientation stays reachable/,
    );
    expect(statusTexts(stepState(4, 'es').model, 'es').big).toBe(
      'BLOQUEO DEL CARDÁN: aquí se pierde una dirección de giro',
    );
    // What this lab stores at the lock: the new angles are primed, θ′ = 0, ψ′ = ψ ∓ θ.
    for (const lang of LANGS) expect(PANEL_LIBS[1][lang]).toContain('θ′ = 0, ψ′ = ψ ∓ θ');
    // And it is so: at φ = 90° the angles recovered from q are (0, 90°, ψ − θ).
    const m = stepState(4, 'en').model;
    const [yaw, , roll] = m.anglesDeg;
    expect(m.recovered.angles[0]).toBe(0);
    expect(m.recovered.angles[2] / DEG).toBeCloseTo(roll - yaw, 9);
  });

  it('the table names each axis’s rotation: the lecture’s words quoted, the aerospace ones by the aircraft’s axes', () => {
    // The aircraft's nose is its point farthest along +x and its fin its highest along +z (both in
    // the accent colour): so for it the turn about x is the roll, about y (the wings) the pitch and
    // about z the yaw, the aerospace names, in Spanish alabeo, cabeceo, guiñada.
    const plane = createAircraft();
    plane.updateMatrixWorld(true);
    const extreme = (axis: 0 | 1 | 2): string => {
      let best = -Infinity;
      let color = '';
      plane.traverse((o) => {
        const mesh = o as THREE.Mesh;
        if (!mesh.isMesh) return;
        const pos = mesh.geometry.getAttribute('position');
        for (let k = 0; k < pos.count; k++) {
          const v = axis === 0 ? pos.getX(k) : axis === 1 ? pos.getY(k) : pos.getZ(k);
          if (v > best) {
            best = v;
            color = (mesh.material as THREE.MeshStandardMaterial).color.getHexString();
          }
        }
      });
      return color;
    };
    const accent = new THREE.Color(COLORS.bodyAccent).getHexString();
    expect(extreme(0)).toBe(accent);
    expect(extreme(2)).toBe(accent);
    expect(PANEL_AEROSPACE_WORDS.map((t) => t.en)).toEqual(['roll', 'pitch', 'yaw']);
    expect(PANEL_AEROSPACE_WORDS.map((t) => t.es)).toEqual(['alabeo', 'cabeceo', 'guiñada']);
    expect(PANEL_LECTURE_WORDS.map((t) => t.es)).toEqual(['«yaw»', '«pitch»', '«roll»']);
    // Spanish prose quotes the lecture's English words and agrees in number.
    const es = [
      ...panelTexts(stepState(1, 'es')),
      ...derivation(stepState(1, 'es')).flatMap((l) => [
        l.note?.es ?? '',
        l.erratum?.es ?? '',
        l.title?.es ?? '',
      ]),
    ];
    for (const t of es) {
      expect(t).not.toMatch(/(?<!«)\b(yaw|pitch|roll)\b(?!»)/);
      expect(t).not.toMatch(/extrínseco\b|intrínseco\b/);
      expect(t).not.toMatch(/velocidad angular/);
    }
    expect(PANEL_PLOT.yLabel).toEqual({ en: 'rates of θ, φ, ψ', es: 'derivadas de θ, φ, ψ' });
  });
});

describe('gimbal: the aircraft on the projector', () => {
  it('gives off enough light of its own that every pixel of it stands 3:1 against the black view', () => {
    // The renderer adds a material's own light to what the scene's lights give (no tone mapping),
    // and a translucent body is blended over the black: so a pixel's luminance is at least
    // opacity × the emitted luminance, and (L + 0.05) / 0.05 is its contrast with the background.
    const bg = THEME_VIEW.projector.background;
    expect(bg).toBe('#000000');
    const bodies = [
      createAircraft({ length: 1.7 }),
      createAircraft({ length: 1.7, opacity: 0.5, color: COLORS.euler, accent: COLORS.euler }),
    ];
    for (const body of bodies) {
      setAircraftTheme(body, 'projector');
      let glowing = 0;
      body.traverse((o) => {
        const m = (o as THREE.Mesh).material as THREE.MeshStandardMaterial | undefined;
        if (!m) return;
        glowing++;
        const lum = linearLuminance(m.emissive) * m.emissiveIntensity * m.opacity;
        expect((lum + 0.05) / 0.05).toBeGreaterThanOrEqual(3);
        // Of its own colour: the emitted light is the material's shade, not white.
        expect(m.emissive.getHex()).not.toBe(0xffffff);
      });
      expect(glowing).toBe(3);
      // In the other themes it gives off nothing: those views are unchanged.
      for (const theme of ['light', 'dark'] as const) {
        setAircraftTheme(body, theme);
        body.traverse((o) => {
          const m = (o as THREE.Mesh).material as THREE.MeshStandardMaterial | undefined;
          if (m) expect(m.emissiveIntensity).toBe(0);
        });
      }
    }
  });
});

describe('gimbal: at the lock only the lost axis is lost', () => {
  it('at step 4 (the lock) a rotation about the outer axis z needs ψ̇ = 1, θ̇ = φ̇ = 0; about the lost axis it is out of reach', () => {
    const snap = stepState(4, 'en');
    const d = derive(snap);
    expect(d.gimbalLock).toBe(true);
    const rates = d.ratesPerUnitOmega as Record<'x' | 'y' | 'z', number[] | null>;
    expect(rates.z!.map(Math.abs)).toEqual([0, 0, 1]);
    // ψ = 20°: ℓ = e_z × R_z(20°) e_y = (−cos 20°, −sin 20°, 0); x and y both have a part along it.
    expect(maxDiff(d.lostAxis as number[], [-Math.cos(20 * DEG), -Math.sin(20 * DEG), 0])).toBeLessThan(
      1e-15,
    );
    expect(rates.x).toBeNull();
    const parts = d.rateParts as Record<'x' | 'y' | 'z', { reachable: boolean; rates: (number | null)[] }>;
    expect(parts.z.reachable).toBe(true);
    expect(parts.x.reachable).toBe(false);
    // Only the outer and inner rates are out of reach; the middle one stays finite (φ̇ = e_x·R_z(ψ)e_y).
    expect(parts.x.rates[0]).toBeNull();
    expect(parts.x.rates[2]).toBeNull();
    expect(parts.x.rates[1]).toBeCloseTo(-Math.sin(20 * DEG), 15);
    expect(JSON.parse(JSON.stringify(d))).toEqual(d);
  });

  it('the panel and the plot say which rates stay finite and which axis is lost, in words', () => {
    const m = stepState(4, 'en').model;
    const st = statusTexts(m, 'en');
    expect(st.lost).toContain('Lost axis ℓ = (−0.94, −0.34, 0): perpendicular to the outer axis z');
    expect(st.lost).toContain('Still possible: about z, ψ alone');
    expect(plotVerdict(m, 2, 'en')).toContain(
      'About z, the outer axis: θ̇ = 0, φ̇ = 0, ψ̇ = 1 at every middle angle, the lock included',
    );
    expect(plotVerdict(m, 0, 'en')).toContain(
      'φ̇ = −0.34 at every middle angle, the lock included; ψ̇ and θ̇ grow like 1/|det J|',
    );
    expect(plotTitle(m, 0, 'en')).toContain('φ̇ = −0.34; ψ̇ and θ̇ out of reach (lost axis)');
    expect(plotTitle(m, 2, 'en')).toContain('θ̇ = 0, φ̇ = 0, ψ̇ = 1');
    const es = statusTexts(m, 'es');
    expect(es.lost).toContain('Eje perdido ℓ = (−0.94, −0.34, 0)');
    const all = [...panelTexts(stepState(4, 'en')), ...panelTexts(stepState(3, 'en'))].join('\n');
    expect(all).not.toMatch(/impossible: the axis is lost|grow without bound|must make large jumps/);
    const lockLine = derivation(stepState(4, 'en')).find((l) => l.title?.en === DERIVATION.lockTitle.en)!;
    expect(lockLine.tex).toContain('\\ell =');
    expect(lockLine.note!.en).toContain('The axis lost is ℓ, perpendicular to the outer axis z');
    expect(describeState(stepState(4, 'en'))).toContain('The lost axis is ℓ = (−0.94, −0.34, 0)');
  });

  it('the steps are presets: step 3 approaches the lock, steps 4 and 5 are at it', () => {
    expect(derive(stepState(1, 'en')).gimbalLock).toBe(false);
    const s3 = derive(stepState(3, 'en'));
    expect(s3.nearLock).toBe(true);
    expect(s3.gimbalLock).toBe(false);
    expect(derive(stepState(4, 'en')).gimbalLock).toBe(true);
    expect(derive(stepState(5, 'en')).gimbalLock).toBe(true);
  });
});
