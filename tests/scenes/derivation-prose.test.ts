/**
 * The double-cover and stereographic derivations take their prose from their catalogues' DERIV
 * tables (strings.json): each line's title, note and erratum is its table entry (the double-cover
 * quotient's, with its set braces, excepted), with every `{slot}` filled, in both languages.
 */
import { describe, expect, it } from 'vitest';
import type { DerivationLine, Lang, SceneState, Text } from '../../src/kit/types';
import * as dc from '../../src/scenes/double-cover/scene';
import { PARAMS as DC_PARAMS } from '../../src/scenes/double-cover/params';
import { DERIVATION as DC_DERIV } from '../../src/scenes/double-cover/strings';
import * as st from '../../src/scenes/stereographic/scene';
import { PARAMS as ST_PARAMS } from '../../src/scenes/stereographic/params';
import { DERIVATION as ST_DERIV } from '../../src/scenes/stereographic/strings';
import { defaultsOf, sceneState, snapshotOf } from './helpers';

const LANGS: readonly Lang[] = ['en', 'es'];

function linesOf(
  mod: object,
  params: object,
  defaults: object,
  extra: Partial<SceneState> = {},
): DerivationLine[] {
  const s = sceneState(defaults as Record<string, unknown>, params as Record<string, unknown>, extra);
  return (mod as { derivation(x: unknown): DerivationLine[] }).derivation(snapshotOf(mod, s));
}

const texts = (l: DerivationLine): Text[] =>
  [l.title, l.note, l.erratum].filter((t): t is Text => t !== undefined);

/** The table's key of a line's title (the entry itself, not a copy), or undefined. */
function titleKey(table: Readonly<Record<string, Text>>, l: DerivationLine): string | undefined {
  const k = Object.keys(table).find((key) => table[key] === l.title);
  return k?.endsWith('Title') ? k.slice(0, -'Title'.length) : undefined;
}

describe('derivation prose from the catalogue', () => {
  it('stereographic: every title, note and erratum is its DERIV entry', () => {
    for (const step of [1, 2, 3, 4, 5]) {
      const lines = linesOf(st, {}, defaultsOf(ST_PARAMS), { step });
      expect(lines.length).toBeGreaterThan(8);
      const table: Readonly<Record<string, Text>> = ST_DERIV;
      for (const l of lines) {
        const key = titleKey(table, l);
        expect(key, l.title?.en).toBeDefined();
        if (key === 'onePole') expect([ST_DERIV.onePoleNote, ST_DERIV.onePolarNote]).toContain(l.note);
        else expect(l.note).toBe(table[`${key}Note`]);
        expect(l.erratum).toBe(table[`${key}Erratum`]);
      }
    }
  });

  it('stereographic: the one projection’s line says whether its map is a rotation of the plane (polar axis) or not', () => {
    const onePole = (q: readonly number[]) =>
      linesOf(st, { q }, defaultsOf(ST_PARAMS), { step: 4 }).find((x) => x.title === ST_DERIV.onePoleTitle)!
        .note;
    expect(onePole([Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBe(ST_DERIV.onePolarNote);
    expect(onePole(ST_PARAMS.q.default)).toBe(ST_DERIV.onePoleNote);
  });

  it('double-cover: the titles are the DERIV entries (the quotient’s stays inline) and no {slot} is left', () => {
    for (const angle of [0, 100, 360, 720]) {
      const lines = linesOf(dc, { angle }, defaultsOf(DC_PARAMS));
      expect(lines.filter((l) => titleKey(DC_DERIV, l) === undefined).map((l) => l.title?.en)).toEqual([
        'SO(3) ≅ S³/{±1} ≅ ℝP³',
      ]);
      for (const l of lines)
        for (const t of texts(l))
          for (const lang of LANGS) expect(t[lang], `${l.title?.en} ${lang}`).not.toMatch(/\{\w+\}/);
    }
  });

  it('double-cover: the belt note ends with what can be done at this angle, in each language', () => {
    const belt = (angle: number, lang: Lang) =>
      linesOf(dc, { angle }, defaultsOf(DC_PARAMS), { lang }).find((l) => l.title === DC_DERIV.beltTitle)!
        .note!;
    expect(belt(0, 'en').en.endsWith('which is the 720° loop again. Now θ = 0: nothing to undo.')).toBe(true);
    expect(belt(0, 'es').es.endsWith('el lazo de 720°. Ahora θ = 0: no hay nada que deshacer.')).toBe(true);
    expect(belt(720, 'en').en.endsWith('Now θ = 720°: the belt can be untwisted.')).toBe(true);
    expect(belt(720, 'es').es.endsWith('Ahora θ = 720°: el cinturón se puede destorcer.')).toBe(true);
    expect(
      belt(100, 'en').en.endsWith('Now θ = 100°: this twist cannot be undone with the body held still.'),
    ).toBe(true);
    expect(
      belt(100, 'es').es.endsWith('Ahora θ = 100°: esta torsión no se puede deshacer con el cuerpo quieto.'),
    ).toBe(true);
  });

  it('double-cover: the sameMatrix note says how far the two matrices agree, in each language', () => {
    for (const angle of [0, 37, 100, 250, 360, 555, 720]) {
      const [l] = linesOf(dc, { angle }, defaultsOf(DC_PARAMS)).filter(
        (x) => x.title === DC_DERIV.sameMatrixTitle,
      );
      const { en, es } = l.note!;
      // A difference is written as a reader writes it (1.1·10⁻¹⁶), never as 1.1e-16.
      expect(en).toMatch(
        /agree to (the last digit|\d\.\d·10⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)\. Both points drive the same body\.$/,
      );
      expect(es).toMatch(
        /coinciden hasta (la última cifra|\d\.\d·10⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)\. Los dos puntos mueven el mismo cuerpo\.$/,
      );
      expect(en.includes('the last digit')).toBe(es.includes('la última cifra'));
    }
  });
});
