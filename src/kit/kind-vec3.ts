/**
 * The `vec3` kind: a vector written `x,y,z` (an axis, a normal, a point); its control is a slider and
 * a number field for each component. What a vector's components go through (parsed, clamped to
 * `maxAbs`, refused when zero and `nonzero`) is shared with the quaternion (kind-quat.ts) and the
 * list of vectors (kind-vec3list.ts), and so is the control.
 */
import { h } from './dom';
import { numberRow } from './kind-number';
import {
  DEFAULT_MAX_ABS,
  defineParamKind,
  formatNumber,
  maxAbsOf,
  notANumber,
  parseNumber,
  problem,
  ZERO_NORM,
  type Checked,
  type ControlContext,
  type ParamBase,
  type Problem,
} from './param-kind';

/** A vector, written `x,y,z`. `nonzero`: the zero vector is refused (an axis, a normal). */
export interface Vec3Param extends ParamBase {
  readonly kind: 'vec3';
  readonly default: readonly [number, number, number];
  readonly nonzero?: boolean;
  /** Each component is clamped to this magnitude (default 1e6). */
  readonly maxAbs?: number;
}

declare module './param-kind' {
  interface ParamKinds<_S> {
    vec3: { spec: Vec3Param; value: readonly [number, number, number] };
  }
}

/**
 * `n` numbers, written `a,b,c` or sent as an array of numbers or number strings. The first part that
 * is not a finite number says why.
 */
export function parseComponents(raw: unknown, n: number): number[] | Problem {
  let parts: unknown[];
  if (typeof raw === 'string') parts = raw.split(',');
  else if (Array.isArray(raw)) parts = raw;
  else return problem('whyType');
  if (parts.length !== n) return problem('whyCount', { n });
  const out: number[] = [];
  for (const p of parts) {
    if (typeof p === 'number') {
      if (Number.isNaN(p)) return problem('whyNotNumber');
      if (!Number.isFinite(p)) return problem('whyNotFinite');
      out.push(p);
    } else if (typeof p === 'string') {
      const x = parseNumber(p);
      if (x === null) return notANumber(p);
      out.push(x);
    } else return problem('whyType');
  }
  return out;
}

/**
 * Components against their bound: −0 becomes 0, a component past `maxAbs` is clamped (and says so),
 * and with `nonzero` a vector whose largest component is below ZERO_NORM is refused (a scale-free
 * test: no underflow in a sum of squares).
 */
export function checkComponents(
  v: readonly number[],
  spec: { readonly maxAbs?: number; readonly nonzero?: boolean },
): Checked<number[]> {
  const limit = spec.maxAbs ?? DEFAULT_MAX_ABS;
  let out = v.map((x) => (x === 0 ? 0 : x));
  let clamped: number | undefined;
  if (maxAbsOf(out) > limit) {
    out = out.map((x) => Math.max(-limit, Math.min(limit, x)));
    clamped = limit;
  }
  if (spec.nonzero && maxAbsOf(out) < ZERO_NORM) return problem('whyZero');
  return clamped === undefined ? { ok: true, value: out } : { ok: true, value: out, clamped };
}

/** Slider range for a component: its bound when small, else ±2 (the field takes any value in bounds). */
function componentRange(maxAbs: number | undefined): number {
  return maxAbs !== undefined && maxAbs <= 10 ? maxAbs : 2;
}

/** The components' names in the controls. */
export const COMPONENT_NAMES = { quat: ['a₀', 'a₁', 'a₂', 'a₃'], vec3: ['x', 'y', 'z'] } as const;

/** A fieldset with a slider and a field per component; returns how to show a value in it. */
export function componentsControl<V extends readonly number[]>(
  parent: HTMLElement,
  names: readonly string[],
  spec: { readonly default: V; readonly maxAbs?: number },
  ctx: ControlContext<V>,
): (value: V) => void {
  const fs = h('fieldset', {}, h('legend', {}, ctx.label));
  const r = componentRange(spec.maxAbs);
  let current: number[] = [...spec.default];
  const rows = names.map((cn, c) =>
    numberRow(fs, {
      id: ctx.id(),
      label: cn,
      ariaLabel: `${ctx.name} ${cn}`,
      min: -r,
      max: r,
      step: 0.05,
      fieldLimit: spec.maxAbs ?? DEFAULT_MAX_ABS,
      onValue(x, live) {
        const next = [...current];
        next[c] = x;
        current = next;
        ctx.onChange(next as unknown as V, live);
      },
    }),
  );
  parent.appendChild(fs);
  return (value) => {
    current = [...value];
    current.forEach((x, c) => rows[c].set(x));
  };
}

/** Components as the URL writes them: `a,b,c`. */
export const formatComponents = (v: readonly number[]): string => v.map(formatNumber).join(',');

export default defineParamKind<Vec3Param, readonly [number, number, number], number[]>({
  kind: 'vec3',
  parse: (raw) => parseComponents(raw, 3),
  validate: (spec, v) => checkComponents(v, spec) as Checked<readonly [number, number, number]>,
  format: (_spec, v) => formatComponents(v),
  control: (spec, parent, ctx) => componentsControl(parent, COMPONENT_NAMES.vec3, spec, ctx),
});
