/**
 * The `vec3list` kind: at most `maxCount` vectors, written `x,y,z;x,y,z;…` (an empty value is the
 * empty list), sent by a message as an array of triples or a flat array, held flat as
 * [x₀, y₀, z₀, x₁, …]. Each vector is checked like a `vec3`; `normalize` makes each unit (a zero one
 * is refused). No generated control: the scene that has one draws its own.
 */
import { checkComponents, formatComponents, parseComponents } from './kind-vec3';
import {
  defineParamKind,
  MAX_VALUE_CHARS,
  maxAbsOf,
  problem,
  type Checked,
  type ParamBase,
} from './param-kind';

/** A list value (up to 16 vectors at full precision) may be this long. */
export const MAX_LIST_CHARS = 1200;

export interface Vec3ListParam extends ParamBase {
  readonly kind: 'vec3list';
  readonly default: readonly number[];
  readonly maxCount: number;
  readonly normalize?: boolean;
  /** Each component is clamped to this magnitude (default 1e6). */
  readonly maxAbs?: number;
}

declare module './param-kind' {
  interface ParamKinds<_S> {
    vec3list: { spec: Vec3ListParam; value: readonly number[] };
  }
}

export default defineParamKind<Vec3ListParam, readonly number[], unknown[]>({
  kind: 'vec3list',
  maxChars: MAX_LIST_CHARS,
  parse(raw) {
    if (typeof raw === 'string') return raw.trim() === '' ? [] : raw.split(';');
    if (!Array.isArray(raw)) return problem('whyType');
    if (raw.every((x) => Array.isArray(x))) return raw;
    if (raw.length % 3 !== 0) return problem('whyType');
    const items: unknown[] = [];
    for (let i = 0; i < raw.length; i += 3) items.push(raw.slice(i, i + 3));
    return items;
  },
  // Item by item, in order: the first vector that is refused says why.
  validate(spec, items): Checked<readonly number[]> {
    if (items.length > spec.maxCount) return problem('whyOutOfRange', { min: 0, max: spec.maxCount });
    const out: number[] = [];
    let clamped: number | undefined;
    for (const item of items) {
      if (typeof item === 'string' && item.length > MAX_VALUE_CHARS) return problem('whyTooLong');
      const parsed = parseComponents(item, 3);
      if (!Array.isArray(parsed)) return parsed;
      const r = checkComponents(parsed, { maxAbs: spec.maxAbs, nonzero: spec.normalize });
      if (!r.ok) return r;
      if (r.clamped !== undefined) clamped = r.clamped;
      const v = r.value;
      if (spec.normalize) {
        const big = maxAbsOf(v);
        const s = v.map((x) => x / big);
        const l = Math.hypot(s[0], s[1], s[2]);
        out.push(s[0] / l, s[1] / l, s[2] / l);
      } else out.push(v[0], v[1], v[2]);
    }
    return clamped === undefined ? { ok: true, value: out } : { ok: true, value: out, clamped };
  },
  format(_spec, v) {
    const parts: string[] = [];
    for (let i = 0; i + 2 < v.length; i += 3) parts.push(formatComponents([v[i], v[i + 1], v[i + 2]]));
    return parts.join(';');
  },
});
