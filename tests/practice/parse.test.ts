/**
 * Typed answers as people write them: every accepted form of every kind reads to the right value;
 * garbage gives a clear message in the reader's language and never throws; the preview TeX is
 * built from the parsed numbers alone, so no user text ever reaches TeX.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MAX_INPUT, readLinear, readNumber, readTuple } from '../../src/practice/expr';
import { answerKind, KIND_NAMES } from '../../src/practice/kinds';
import type { AnswerSpec, Lang } from '../../src/practice/types';

const H = Math.SQRT1_2;
const R3 = Math.sqrt(3) / 2;
const close = (a: readonly number[], b: readonly number[]): void => {
  expect(a.length).toBe(b.length);
  a.forEach((x, i) => expect(x).toBeCloseTo(b[i], 12));
};
function value<T>(kind: AnswerSpec, text: string, lang: Lang = 'en'): T {
  const r = answerKind(kind.kind).parse(text, lang, kind as never);
  if (!r.ok) throw new Error(`"${text}" did not parse: ${r.message}`);
  return r.value as T;
}
function message(kind: AnswerSpec, text: string, lang: Lang = 'en'): string {
  const r = answerKind(kind.kind).parse(text, lang, kind as never);
  expect(r.ok, `"${text}" should not parse`).toBe(false);
  return r.ok ? '' : r.message;
}

const Q: AnswerSpec = { kind: 'quaternion' };
const V: AnswerSpec = { kind: 'vector' };
const DEG: AnswerSpec = { kind: 'angle', unit: 'deg' };
const RAD: AnswerSpec = { kind: 'angle', unit: 'rad' };

describe('the quaternion answer', () => {
  it.each([
    ['0.5,1,0,0', [0.5, 1, 0, 0]],
    ['(0.5, 1, 0, 0)', [0.5, 1, 0, 0]],
    ['[0.5 1 0 0]', [0.5, 1, 0, 0]],
    ['[1 -1 0 0]', [1, -1, 0, 0]],
    ['(0.5, (1, 0, 0))', [0.5, 1, 0, 0]],
    ['0.5 + i - 2k', [0.5, 1, 0, -2]],
    ['-j', [0, 0, -1, 0]],
    ['−j', [0, 0, -1, 0]],
    ['1/2 + (√3/2)k', [0.5, 0, 0, R3]],
    ['1/2 + sqrt(3)/2 k', [0.5, 0, 0, R3]],
    ['0.5+0.5i+0.5j+0.5k', [0.5, 0.5, 0.5, 0.5]],
    ['√2/2 − √2/2 i', [H, -H, 0, 0]],
    ['(√2/2)(1 + k)', [H, 0, 0, H]],
    ['2k·3', [0, 0, 0, 6]],
    ['−1', [-1, 0, 0, 0]],
    ['i/2', [0, 0.5, 0, 0]],
    ['⟨1, 0, 0, 0⟩', [1, 0, 0, 0]],
    ['1; 2; 3; 4', [1, 2, 3, 4]],
  ])('reads %s', (text, want) => close(value(Q, text), want));

  it.each([
    ['', 'Type an answer first.'],
    ['1,2,3', 'I read 3 numbers; this answer has 4.'],
    [
      '0,5,1,0,0',
      'I read 5 numbers; this answer has 4. For decimals use a point (0.5): the comma separates the components.',
    ],
    ['ij', 'A product of two units (at character 1) is not read: write the result, e.g. k for ij.'],
    ['i*j', 'A product of two units (at character 2) is not read: write the result, e.g. k for ij.'],
    ['1/i', 'Dividing by i, j or k (at character 2) is not read: multiply by the inverse instead.'],
    ['1 + (2', 'The bracket opened at character 5 is never closed.'],
    ['1 +', 'The answer stops too early: something is missing at the end.'],
    ['1/0', 'A division by zero at character 2.'],
    ['√(-2)', 'The square root at character 1 is of a negative number.'],
    ['1.2.3', '“1.2.3” (at character 1) is not a number.'],
    ['x + 2', 'I cannot read “x” at character 1.'],
    ['1 ☃ 2', 'I cannot read “☃” at character 3.'],
    ['1 2', 'I cannot read “2” at character 3.'],
  ])('refuses %j with a clear message', (text, msg) => expect(message(Q, text)).toBe(msg));

  it('says it in Spanish too', () => {
    expect(message(Q, '1,2,3', 'es')).toBe('Leo 3 números; esta respuesta tiene 4.');
    expect(message({ kind: 'quaternion', match: 'rotation' }, '0', 'es')).toMatch(/cero/);
  });

  it('refuses over-long and over-nested input', () => {
    expect(message(Q, '1+'.repeat(MAX_INPUT))).toMatch(/too long/);
    expect(message(Q, `1 + ${'('.repeat(20)}1${')'.repeat(20)}`)).toMatch(/nested/);
    expect(message(Q, '√'.repeat(20) + '2')).toMatch(/nested/);
  });
});

describe('the vector answer', () => {
  it.each([
    ['1,0,0', [1, 0, 0]],
    ['(1, 0, 0)', [1, 0, 0]],
    ['[1 0 -1]', [1, 0, -1]],
    ['i - k', [1, 0, -1]],
    ['√2/2 (i + j)', [H, H, 0]],
    ['(−1/3, −5/3, −1/3)', [-1 / 3, -5 / 3, -1 / 3]],
  ])('reads %s', (text, want) => close(value(V, text), want));
  it('refuses a real part and the wrong count', () => {
    expect(message(V, '1 + i')).toMatch(/no real part/);
    expect(message(V, '1, 2, 3, 4')).toBe('I read 4 numbers; this answer has 3.');
  });
});

describe('the angle answer', () => {
  const d90 = Math.PI / 2;
  it.each([
    [DEG, '90', d90],
    [DEG, '90°', d90],
    [DEG, '90º', d90],
    [DEG, '90 deg', d90],
    [DEG, '90 grados', d90],
    [DEG, 'pi/2 rad', d90],
    [DEG, 'π/2', d90],
    [DEG, '1.5708 rad', 1.5708],
    [RAD, '1.5708', 1.5708],
    [RAD, 'π/2', d90],
    [RAD, '90°', d90],
    [RAD, '90 deg', d90],
    [RAD, '2π/3 rad', (2 * Math.PI) / 3],
    [RAD, '−π', -Math.PI],
  ] as const)('%j reads %s', (spec, text, want) => expect(value<number>(spec, text)).toBeCloseTo(want, 12));
  it('refuses a unit it does not know', () => {
    expect(message(DEG, '90 gradians')).toBe('“gradians” is not an angle unit: write °, deg or rad.');
    expect(message(DEG, '90 rad rad')).toMatch(/cannot read/);
  });
  it('is equal modulo 360° only where the spec says so', () => {
    const k = answerKind('angle');
    expect(k.equal(d90 + 2 * Math.PI, d90, { kind: 'angle', unit: 'deg', modulo: true })).toBe(true);
    expect(k.equal(d90 + 2 * Math.PI, d90, DEG as never)).toBe(false);
    expect(k.equal(d90 + 0.004, d90, DEG as never)).toBe(true);
    expect(k.equal(d90 + 0.02, d90, DEG as never)).toBe(false);
  });
});

describe('numbers, complex numbers, choices, scene states', () => {
  it('reads numbers and complex numbers', () => {
    expect(value<number>({ kind: 'number' }, '-√2/2')).toBeCloseTo(-H, 12);
    expect(value<number>({ kind: 'number' }, '2π/3')).toBeCloseTo((2 * Math.PI) / 3, 12);
    close(value({ kind: 'complex' }, '1/2 + (√3/2)i'), [0.5, R3]);
    close(value({ kind: 'complex' }, '-i'), [0, -1]);
    expect(message({ kind: 'number' }, 'k')).toMatch(/no place/);
    expect(message({ kind: 'complex' }, '1 + j')).toMatch(/no place/);
  });
  it('reads a choice by letter, number, id or label in either language', () => {
    const spec: AnswerSpec = {
      kind: 'choice',
      options: [
        { id: 'yes', label: { en: 'Yes', es: 'Sí' } },
        { id: 'no', label: { en: 'No', es: 'No' } },
      ],
    };
    for (const t of ['yes', 'a', 'A)', '1', 'Yes', 'si', ' SÍ ']) expect(value(spec, t)).toBe('yes');
    for (const t of ['no', 'b', '2.']) expect(value(spec, t)).toBe('no');
    expect(message(spec, 'maybe')).toBe('Choose one of the options (its letter, its number or its name).');
  });
  it('points a scene state answer at the handles', () => {
    const spec: AnswerSpec = { kind: 'scene-state', params: ['a'], note: { en: '{tol}', es: '{tol}' } };
    expect(message(spec, 'a=1', 'es')).toBe(
      'Esta respuesta es la figura: mueva los controles de la escena y compruebe.',
    );
  });
});

describe('garbage', () => {
  const SPECS: AnswerSpec[] = [
    Q,
    { kind: 'quaternion', match: 'scaled' },
    V,
    DEG,
    RAD,
    { kind: 'number' },
    { kind: 'complex' },
    { kind: 'choice', options: [{ id: 'a', label: { en: 'A', es: 'A' } }] },
  ];
  const ALPHABET = '0123456789.,;+-−*/()[]{}⟨⟩√πpisqrtijk °ºdegrad\\$&#^_%~<>"\'`é☃';
  const text = fc.oneof(
    fc.string({ maxLength: 40 }),
    fc.array(fc.constantFrom(...ALPHABET), { maxLength: 40 }).map((a) => a.join('')),
  );

  it('never throws: a value or a non-empty message, in both languages', () => {
    fc.assert(
      fc.property(text, fc.constantFrom(...SPECS), fc.constantFrom<Lang>('en', 'es'), (t, spec, lang) => {
        const r = answerKind(spec.kind).parse(t, lang, spec as never);
        if (!r.ok) expect(r.message.length).toBeGreaterThan(5);
        else expect(JSON.stringify(r.value)).not.toMatch(/null/);
      }),
      { numRuns: 3000 },
    );
  });

  it('the preview TeX comes from numbers only (no character of the input reaches TeX)', () => {
    const marker = fc.constantFrom('\\href{x}', '$', '\\evil', '<b>', '{}', '#');
    fc.assert(
      fc.property(text, marker, text, fc.constantFrom(...SPECS), (a, m, b, spec) => {
        const kind = answerKind(spec.kind);
        const r = kind.parse(`${a}${m}${b}`, 'en', spec as never);
        if (!r.ok) return;
        const tex = kind.tex(r.value as never, spec as never, 'en');
        expect(tex).toBe(kind.tex(JSON.parse(JSON.stringify(r.value)), spec as never, 'en'));
        expect(tex).not.toMatch(/href|evil|\$|<|#/);
      }),
      { numRuns: 2000 },
    );
  });

  it('every kind is registered', () => {
    expect([...KIND_NAMES].sort()).toEqual(
      ['angle', 'choice', 'complex', 'number', 'quaternion', 'scene-state', 'vector'].sort(),
    );
  });

  it('the low-level readers agree', () => {
    expect(readNumber('3/4')).toEqual({ ok: true, value: 0.75 });
    expect(readLinear('2i', [1])).toEqual({ ok: true, value: [0, 2, 0, 0] });
    expect(readLinear('2j', [1])).toMatchObject({ ok: false, error: { code: 'unit-not-allowed', at: 2 } });
    expect(readTuple('1 2 3', 3, [])).toEqual({ ok: true, value: { list: [1, 2, 3] } });
  });
});
