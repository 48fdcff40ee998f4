/**
 * The `quat` kind: a quaternion written `a0,a1,a2,a3` (scalar first, as the lecture writes
 * q = (a0, x)); its control is a slider and a number field for each component. `normalize` makes it
 * a unit quaternion (a rotation) on the way in.
 */
import { normalize } from '../math/quat';
import {
  checkComponents,
  COMPONENT_NAMES,
  componentsControl,
  formatComponents,
  parseComponents,
} from './kind-vec3';
import { defineParamKind, maxAbsOf, problem, type Checked, type ParamBase } from './param-kind';

type Quat = readonly [number, number, number, number];

/** A quaternion, written `a0,a1,a2,a3` (scalar first). `nonzero`: the zero quaternion is refused. */
export interface QuatParam extends ParamBase {
  readonly kind: 'quat';
  readonly default: Quat;
  readonly nonzero?: boolean;
  /** Each component is clamped to this magnitude (default 1e6). */
  readonly maxAbs?: number;
  /** Normalise after parsing (a unit quaternion is needed). */
  readonly normalize?: boolean;
}

declare module './param-kind' {
  interface ParamKinds<_S> {
    quat: { spec: QuatParam; value: Quat };
  }
}

export default defineParamKind<QuatParam, Quat, number[]>({
  kind: 'quat',
  parse: (raw) => parseComponents(raw, 4),
  validate(spec, parsed): Checked<Quat> {
    const r = checkComponents(parsed, spec);
    if (!r.ok || !spec.normalize) return r as Checked<Quat>;
    const big = maxAbsOf(r.value);
    if (big === 0) return problem('whyZero');
    // Divide by the largest component first so that tiny and huge inputs normalise exactly.
    const s = r.value.map((x) => x / big) as [number, number, number, number];
    const value = [...normalize(s)] as unknown as Quat;
    return r.clamped === undefined ? { ok: true, value } : { ok: true, value, clamped: r.clamped };
  },
  format: (_spec, q) => formatComponents(q),
  control: (spec, parent, ctx) => componentsControl(parent, COMPONENT_NAMES.quat, spec, ctx),
});
