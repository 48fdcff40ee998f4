/**
 * The registry of parameter kinds (src/kit/param-kinds.ts): every kind file is found, each kind writes
 * a value to the URL in a form its own parse and validate read back, a problem names a reason the
 * notices can say in both languages, and a spec of no defined kind is refused with a RangeError.
 */
import { describe, expect, it } from 'vitest';
import { NOTICE_TEXT } from '../../src/app/notices';
import { isProblem, type ParamSpec, type Why } from '../../src/kit/param-kind';
import { kindNames, kindOf } from '../../src/kit/param-kinds';

const label = { en: 'x', es: 'x' };
const SPECS: ParamSpec[] = [
  { kind: 'number', default: 1.5, min: -2, max: 2, step: 0.1, label },
  { kind: 'quat', default: [0.5, 0.5, -0.5, 0.5], label },
  { kind: 'vec3', default: [0, 1, -2.25], label },
  { kind: 'bool', default: true, label },
  { kind: 'enum', default: 'zyx', options: ['xyz', 'zyx'], label },
  { kind: 'vec3list', default: [1, 0, 0, 0, 0.5, 0], maxCount: 4, label },
];

describe('parameter kinds', () => {
  it('every kind file is registered', () => {
    expect(kindNames()).toEqual(['bool', 'enum', 'number', 'quat', 'vec3', 'vec3list']);
    expect(new Set(SPECS.map((s) => s.kind))).toEqual(new Set(kindNames()));
  });
  for (const spec of SPECS) {
    it(`${spec.kind}: its URL form reads back to the same value`, () => {
      const kind = kindOf(spec);
      const text = kind.format(spec, spec.default);
      expect(typeof text).toBe('string');
      const parsed = kind.parse(text);
      expect(isProblem(parsed)).toBe(false);
      const r = kind.validate(spec, parsed);
      expect(r).toEqual({ ok: true, value: spec.default });
    });
  }
  it('a refused value names a reason the notices say in both languages', () => {
    const whys: Why[] = [
      'whyTooLong',
      'whyNotNumber',
      'whyNotFinite',
      'whyNotInteger',
      'whyOutOfRange',
      'whyCount',
      'whyType',
      'whyZero',
      'whyNotBool',
      'whyNotOption',
    ];
    for (const why of whys) {
      expect(NOTICE_TEXT[why].en.length, why).toBeGreaterThan(0);
      expect(NOTICE_TEXT[why].es.length, why).toBeGreaterThan(0);
    }
    const seen = new Set<string>();
    const bad: [ParamSpec, unknown][] = [
      [SPECS[0], 'x'],
      [SPECS[0], '1e999'],
      [SPECS[0], 9],
      [SPECS[1], '1,2,3'],
      [SPECS[3], 'yes'],
      [SPECS[4], 'abc'],
      [SPECS[5], { a: 1 }],
    ];
    for (const [spec, raw] of bad) {
      const kind = kindOf(spec);
      const p = kind.parse(raw);
      const r = isProblem(p) ? p : kind.validate(spec, p);
      expect(r.ok, `${spec.kind} ${String(raw)}`).toBe(false);
      if (!r.ok) seen.add(r.why);
    }
    expect([...seen].sort()).toEqual(
      [
        'whyCount',
        'whyNotBool',
        'whyNotFinite',
        'whyNotNumber',
        'whyNotOption',
        'whyOutOfRange',
        'whyType',
      ].sort(),
    );
  });
  it('a spec of no defined kind is refused, saying which kind', () => {
    expect(() => kindOf({ kind: 'pose', label } as unknown as ParamSpec)).toThrow(RangeError);
    expect(() => kindOf({ kind: 'pose', label } as unknown as ParamSpec)).toThrow(/pose/);
  });
});
