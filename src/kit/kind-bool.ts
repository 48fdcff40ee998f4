/** The `bool` kind: written `1|0|true|false` in the URL (and `1` or `0` back); its control is a checkbox. */
import { h } from './dom';
import { defineParamKind, problem, type ParamBase } from './param-kind';

export interface BoolParam extends ParamBase {
  readonly kind: 'bool';
  readonly default: boolean;
}

declare module './param-kind' {
  interface ParamKinds<_S> {
    bool: { spec: BoolParam; value: boolean };
  }
}

export default defineParamKind<BoolParam, boolean, boolean>({
  kind: 'bool',
  parse(raw) {
    if (typeof raw === 'boolean') return raw;
    if (raw === 1 || raw === '1' || raw === 'true') return true;
    if (raw === 0 || raw === '0' || raw === 'false') return false;
    return problem('whyNotBool');
  },
  validate: (_spec, value) => ({ ok: true, value }),
  format: (_spec, value) => (value ? '1' : '0'),
  control(_spec, parent, ctx) {
    const id = ctx.id();
    const box = h('input', { type: 'checkbox', id });
    box.addEventListener('change', () => ctx.onChange(box.checked, false));
    parent.append(box, h('label', { for: id }, ctx.label));
    return (value) => {
      box.checked = !!value;
    };
  },
});
