/** The `vec3list` parameter kind (a list of vectors, `x,y,z;x,y,z;…`): validation, parsing, serialisation. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatParam, parseQuery, serializeQuery, validateParam } from '../../src/app/params';
import { MAX_LIST_CHARS } from '../../src/kit/kind-vec3list';
import { defineScene, type ParamSpec, type SceneDefinition } from '../../src/kit/types';

const label = { en: 'b', es: 'b' };
const unitList: ParamSpec = { kind: 'vec3list', default: [0, 0, 1], maxCount: 4, normalize: true, label };
const plainList: ParamSpec = { kind: 'vec3list', default: [], maxCount: 2, maxAbs: 10, label };
const demo: SceneDefinition = defineScene({
  id: 'demo',
  order: 1,
  title: label,
  summary: label,
  params: { base: unitList },
  steps: [{ title: label }],
  load: () => Promise.reject(new Error('not loaded in unit tests')),
});
const env = { defaultLang: 'en', defaultTheme: 'light' } as const;

describe('vec3list parameters', () => {
  it('parses x,y,z;x,y,z into a flat list, normalising each vector with `normalize`', () => {
    const r = validateParam('base', unitList, '0,0,2;3,4,0');
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.value).toEqual([0, 0, 1, 0.6, 0.8, 0]);
    const plain = validateParam('b', plainList, '1,2,3');
    expect(plain.ok && plain.value).toEqual([1, 2, 3]);
  });

  it('an empty value is the empty list; messages may send a flat array or triples', () => {
    expect(validateParam('base', unitList, '')).toEqual({ ok: true, value: [] });
    expect(validateParam('base', unitList, [0, 3, 0, 1, 0, 0])).toEqual({
      ok: true,
      value: [0, 1, 0, 1, 0, 0],
    });
    expect(validateParam('base', unitList, [[0, 0, -5]])).toEqual({ ok: true, value: [0, 0, -1] });
  });

  it('refuses too many vectors, a zero vector (normalize), a wrong count, NaN, Infinity and other types', () => {
    const refused = ['1,0,0;0,1,0;0,0,1;1,1,1;1,0,1', '0,0,0', '1,0', '1,0,0;', 'a,b,c', '1e400,0,0'];
    for (const raw of refused) {
      const r = validateParam('base', unitList, raw);
      expect(r.ok, raw).toBe(false);
      expect(r.notice?.vars.name).toBe('base');
    }
    expect(validateParam('base', unitList, 5).ok).toBe(false);
    expect(validateParam('base', unitList, [1, 2]).ok).toBe(false);
    expect(validateParam('base', unitList, 'x'.repeat(MAX_LIST_CHARS + 1)).ok).toBe(false);
  });

  it('clamps components beyond maxAbs with a notice', () => {
    const r = validateParam('b', plainList, '20,0,0');
    expect(r.ok && r.value).toEqual([10, 0, 0]);
    expect(r.notice?.key).toBe('noticeClamped');
  });

  it('serialises with ; between vectors and parses back (the URL round trip, 16 vectors fit)', () => {
    expect(formatParam(unitList, [0, 0, 1, 0.6, 0.8, 0])).toBe('0,0,1;0.6,0.8,0');
    expect(formatParam(unitList, [])).toBe('');
    const list16: ParamSpec = { ...unitList, maxCount: 16 } as ParamSpec;
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.double({ min: -1, max: 1, noNaN: true }),
            fc.double({ min: -1, max: 1, noNaN: true }),
            fc.double({ min: 0.1, max: 1, noNaN: true }),
          ),
          { minLength: 0, maxLength: 16 },
        ),
        (vs) => {
          const first = validateParam('base', list16, vs.map((v) => v.join(',')).join(';'));
          expect(first.ok).toBe(true);
          if (!first.ok) return;
          const text = formatParam(list16, first.value);
          expect(text.length).toBeLessThanOrEqual(MAX_LIST_CHARS);
          const again = validateParam('base', list16, text);
          expect(again.ok).toBe(true);
          if (!again.ok) return;
          const a = first.value as number[];
          const b = again.value as number[];
          expect(b.length).toBe(a.length);
          for (let i = 0; i < a.length; i++) expect(b[i]).toBeCloseTo(a[i], 10);
        },
      ),
    );
  });

  it('goes through the query string: default, parsed, refused with a notice, serialised', () => {
    expect(parseQuery('?scene=demo', [demo], env).params.base).toEqual([0, 0, 1]);
    expect(parseQuery('?scene=demo&base=1,0,0;0,-2,0', [demo], env).params.base).toEqual([1, 0, 0, 0, -1, 0]);
    const bad = parseQuery('?scene=demo&base=0,0,0', [demo], env);
    expect(bad.params.base).toEqual([0, 0, 1]);
    expect(bad.notices.length).toBe(1);
    const q = parseQuery('?scene=demo&base=1,0,0;0,1,0', [demo], env);
    expect(serializeQuery(demo, q.params, q, { includeLang: false, includeTheme: false })).toBe(
      '?scene=demo&base=1,0,0;0,1,0&step=1',
    );
  });
});
