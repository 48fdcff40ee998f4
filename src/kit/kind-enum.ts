/**
 * The `enum` kind: one of a fixed list of strings (an Euler order, a precision, a comparison set),
 * written by its option's name; its control is a select. Its value's type is the union of its options.
 */
import { h } from './dom';
import { defineParamKind, problem, type ParamBase } from './param-kind';
import { tr, type Text } from './lang';

export interface EnumParam extends ParamBase {
  readonly kind: 'enum';
  readonly default: string;
  readonly options: readonly string[];
  /** Labels for the options, by option. */
  readonly optionLabels?: Readonly<Record<string, Text>>;
}

declare module './param-kind' {
  interface ParamKinds<_S> {
    enum: {
      spec: EnumParam;
      value: _S extends { readonly options: readonly (infer O extends string)[] } ? O : string;
    };
  }
}

export default defineParamKind<EnumParam, string, unknown>({
  kind: 'enum',
  parse: (raw) => raw,
  validate(spec, raw) {
    if (typeof raw === 'string' && spec.options.includes(raw)) return { ok: true, value: raw };
    return problem('whyNotOption', { options: spec.options.join(', ') });
  },
  format: (_spec, value) => String(value),
  control(spec, parent, ctx) {
    const id = ctx.id();
    const sel = h('select', { id });
    for (const o of spec.options)
      sel.append(h('option', { value: o }, spec.optionLabels?.[o] ? tr(spec.optionLabels[o], ctx.lang) : o));
    sel.addEventListener('change', () => ctx.onChange(sel.value, false));
    parent.append(h('label', { for: id }, ctx.label), sel);
    return (value) => {
      sel.value = String(value);
    };
  },
});
