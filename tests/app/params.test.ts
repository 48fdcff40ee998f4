/** URL and message parameters: parsing, validation, notices, serialisation (src/app/params.ts). */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { norm } from '../../src/math';
import {
  MAX_QUERY_CHARS,
  defaultParams,
  formatParam,
  parseQuery,
  safeName,
  serializeQuery,
  validateParam,
} from '../../src/app/params';
import { defineScene, type ParamSpec, type SceneDefinition } from '../../src/kit/types';
import { noticeText } from '../../src/app/notices';
import { DEFAULT_MAX_ABS, parseNumber } from '../../src/kit/param-kind';

const label = { en: 'x', es: 'x' };
const demo: SceneDefinition = defineScene({
  id: 'demo',
  order: 1,
  title: label,
  summary: label,
  params: {
    n: { kind: 'number', default: 1, min: -10, max: 10, step: 0.1, label },
    k: { kind: 'number', default: 2, min: 0, max: 5, step: 1, integer: true, label },
    q: { kind: 'quat', default: [1, 0, 0, 0], nonzero: true, label },
    u: { kind: 'quat', default: [1, 0, 0, 0], normalize: true, label },
    p: { kind: 'quat', default: [0, 1, 0, 0], maxAbs: 5, label },
    v: { kind: 'vec3', default: [0, 0, 1], nonzero: true, label },
    b: { kind: 'bool', default: false, label },
    e: { kind: 'enum', default: 'xyz', options: ['xyz', 'zyx'], label },
  },
  steps: [{ title: label }, { title: label }, { title: label }],
  load: async () => {
    throw new Error('not needed');
  },
});
const other: SceneDefinition = {
  ...demo,
  id: 'other',
  order: 2,
  params: { t: { kind: 'number', default: 0, min: 0, max: 1, step: 0.01, label } },
};
const scenes = [demo, other];
const env = { defaultLang: 'en' as const, defaultTheme: 'light' as const };

describe('parseNumber', () => {
  it('accepts plain decimals and exponents, refuses the rest', () => {
    expect(parseNumber('1.5')).toBe(1.5);
    expect(parseNumber('-2e-3')).toBe(-0.002);
    expect(parseNumber('.5')).toBe(0.5);
    for (const bad of [
      '',
      ' ',
      'NaN',
      'Infinity',
      '1e400',
      '0x10',
      '1,2',
      '1 2',
      '--1',
      '1e',
      'abc',
      '<b>1</b>',
    ]) {
      expect(parseNumber(bad)).toBeNull();
    }
  });
  it('round-trips every finite double through formatParam', () => {
    const spec: ParamSpec = { kind: 'number', default: 0, min: -Infinity, max: Infinity, step: 1, label };
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e12, max: 1e12 }), (x) => {
        const back = parseNumber(formatParam(spec, x));
        expect(back).not.toBeNull();
        expect(Math.abs(back! - x)).toBeLessThanOrEqual(Math.abs(x) * 1e-11 + 1e-300);
      }),
    );
  });
});

describe('validateParam', () => {
  it('numbers: bounds and integers', () => {
    expect(validateParam('n', demo.params.n, '2.5')).toMatchObject({ ok: true, value: 2.5 });
    expect(validateParam('n', demo.params.n, 2.5)).toMatchObject({ ok: true, value: 2.5 });
    expect(validateParam('n', demo.params.n, '11').ok).toBe(false);
    expect(validateParam('n', demo.params.n, Number.NaN).ok).toBe(false);
    expect(validateParam('n', demo.params.n, Infinity).ok).toBe(false);
    expect(validateParam('k', demo.params.k, '2.5').ok).toBe(false);
    expect(validateParam('k', demo.params.k, '3')).toMatchObject({ ok: true, value: 3 });
  });
  it('quaternions: four numbers, the zero one refused where nonzero, normalised where asked', () => {
    expect(validateParam('q', demo.params.q, '0,1,0,0')).toMatchObject({ ok: true, value: [0, 1, 0, 0] });
    expect(validateParam('q', demo.params.q, [0, 1, 0, 0])).toMatchObject({ ok: true, value: [0, 1, 0, 0] });
    expect(validateParam('q', demo.params.q, '0,0,0,0').ok).toBe(false);
    expect(validateParam('q', demo.params.q, '1e-300,0,0,0').ok).toBe(false);
    expect(validateParam('q', demo.params.q, '1,2,3').ok).toBe(false);
    expect(validateParam('q', demo.params.q, '1,2,3,4,5').ok).toBe(false);
    expect(validateParam('q', demo.params.q, '1,2,NaN,4').ok).toBe(false);
    expect(validateParam('q', demo.params.q, '1,2,1e400,4').ok).toBe(false);
    expect(validateParam('q', demo.params.q, [1, 2, Infinity, 4]).ok).toBe(false);
    const r = validateParam('u', demo.params.u, '0,3,0,4');
    expect(r.ok).toBe(true);
    const v = (r.ok ? r.value : []) as number[];
    [0, 0.6, 0, 0.8].forEach((x, i) => expect(v[i]).toBeCloseTo(x, 15));
  });
  it('normalises tiny and huge quaternions without underflow or overflow', () => {
    for (const s of [1e-200, 1e-20, 1, 1e5]) {
      const r = validateParam('u', demo.params.u, [s, 2 * s, 3 * s, 4 * s]);
      expect(r.ok).toBe(true);
      if (r.ok) expect(norm(r.value as [number, number, number, number])).toBeCloseTo(1, 14);
    }
  });
  it('clamps components beyond maxAbs and says so', () => {
    const r = validateParam('p', demo.params.p, '9,0,-7,1');
    expect(r).toMatchObject({ ok: true, value: [5, 0, -5, 1] });
    expect(r.notice?.key).toBe('noticeClamped');
    const big = validateParam('q', demo.params.q, `${DEFAULT_MAX_ABS * 10},0,0,0`);
    expect(big).toMatchObject({ ok: true, value: [DEFAULT_MAX_ABS, 0, 0, 0] });
  });
  it('vectors, booleans, enums', () => {
    expect(validateParam('v', demo.params.v, '0,0,0').ok).toBe(false);
    expect(validateParam('v', demo.params.v, '1,0,0')).toMatchObject({ ok: true, value: [1, 0, 0] });
    expect(validateParam('b', demo.params.b, '1')).toMatchObject({ ok: true, value: true });
    expect(validateParam('b', demo.params.b, false)).toMatchObject({ ok: true, value: false });
    expect(validateParam('b', demo.params.b, 'yes').ok).toBe(false);
    expect(validateParam('e', demo.params.e, 'zyx')).toMatchObject({ ok: true, value: 'zyx' });
    expect(validateParam('e', demo.params.e, 'ZYX').ok).toBe(false);
    expect(validateParam('e', demo.params.e, 'constructor').ok).toBe(false);
  });
  it('refuses wrong types and very long strings', () => {
    expect(validateParam('n', demo.params.n, { valueOf: () => 1 }).ok).toBe(false);
    expect(validateParam('q', demo.params.q, null).ok).toBe(false);
    expect(validateParam('n', demo.params.n, '1'.repeat(500)).ok).toBe(false);
  });
});

describe('parseQuery', () => {
  it('gives the defaults for an empty query', () => {
    const r = parseQuery('', scenes, env);
    expect(r).toMatchObject({
      sceneId: 'demo',
      step: 1,
      lang: 'en',
      theme: 'light',
      embed: false,
      notices: [],
    });
    expect(r.params).toEqual(defaultParams(demo));
  });
  it('reads every common parameter', () => {
    const r = parseQuery('?scene=other&t=0.25&step=3&lang=es&theme=projector&embed=1', scenes, env);
    expect(r).toMatchObject({
      sceneId: 'other',
      step: 3,
      lang: 'es',
      theme: 'projector',
      embed: true,
      langGiven: true,
      themeGiven: true,
    });
    expect(r.params).toEqual({ t: 0.25 });
    expect(r.notices).toEqual([]);
  });
  it('replaces each bad value by its default and names it in a notice', () => {
    const cases: [string, string][] = [
      ['scene=nope', 'noticeUnknownScene'],
      ['scene=demo&q=0,0,0,0', 'noticeBadValue'],
      ['scene=demo&n=abc', 'noticeBadValue'],
      ['scene=demo&step=0', 'noticeBadValue'],
      ['scene=demo&step=4', 'noticeBadValue'],
      ['scene=demo&step=1.5', 'noticeBadValue'],
      ['scene=demo&step=-1', 'noticeBadValue'],
      ['lang=fr', 'noticeBadValue'],
      ['theme=neon', 'noticeBadValue'],
      ['embed=maybe', 'noticeBadValue'],
      ['zzz=1', 'noticeUnknownParam'],
      ['n=1&n=2', 'noticeRepeated'],
      [`n=${'9'.repeat(MAX_QUERY_CHARS)}`, 'noticeTooLong'],
    ];
    for (const [q, key] of cases) {
      const r = parseQuery(q, scenes, env);
      expect(
        r.notices.map((n) => n.key),
        q,
      ).toContain(key);
      expect(r.sceneId).toBe('demo');
      expect(r.step).toBeGreaterThanOrEqual(1);
      for (const [name, v] of Object.entries(r.params)) expect(v, `${q}: ${name}`).toBeDefined();
    }
    expect(parseQuery('n=1&n=2', scenes, env).params.n).toBe(1);
  });
  it('never throws on arbitrary strings, and always returns a complete valid state', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 300 }), (s) => {
        const r = parseQuery(s, scenes, env);
        const def = scenes.find((d) => d.id === r.sceneId)!;
        expect(def).toBeDefined();
        expect(Object.keys(r.params).sort()).toEqual(Object.keys(def.params).sort());
        expect(r.step >= 1 && r.step <= def.steps.length).toBe(true);
        for (const n of r.notices) expect(typeof noticeText(n, 'es')).toBe('string');
      }),
    );
  });
  it('serialises a state to a query that parses back to the same state', () => {
    const r = parseQuery(
      'scene=demo&n=-3.25&k=4&q=0,1,-2,3&u=0,0.6,0,0.8&p=1,2,3,4&v=0,1,0&b=1&e=zyx&step=2&lang=es',
      scenes,
      env,
    );
    expect(r.notices).toEqual([]);
    const q = serializeQuery(demo, r.params, r, { includeLang: true, includeTheme: false });
    const back = parseQuery(q, scenes, env);
    expect(back.params).toEqual(r.params);
    expect(back.step).toBe(2);
    expect(back.lang).toBe('es');
    expect(q).toContain('q=0,1,-2,3');
  });
});

describe('notices', () => {
  it('say the parameter name, shortened and without control characters, in both languages', () => {
    const long = `a${'b'.repeat(100)}\u0000\n`;
    const r = parseQuery(`${encodeURIComponent(long)}=1`, scenes, env);
    const en = noticeText(r.notices[0], 'en');
    const es = noticeText(r.notices[0], 'es');
    expect(en).toContain('Unknown parameter');
    expect(es).toContain('desconocido');
    expect(en.length).toBeLessThan(120);
    // eslint-disable-next-line no-control-regex
    expect(safeName(long)).not.toMatch(/[\u0000-\u001f]/);
  });
  it('fill the reason of a bad value', () => {
    const r = parseQuery('n=99', scenes, env);
    expect(noticeText(r.notices[0], 'en')).toBe(
      'The value of “n” was ignored (outside -10 … 10); the default is used.',
    );
    expect(noticeText(r.notices[0], 'es')).toContain('fuera de -10 … 10');
  });
});
