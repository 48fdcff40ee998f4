/**
 * The `number` kind: a number in [min, max] (angles in degrees), written `1.5` in the URL; its control
 * is a slider with a number field beside it. The slider-and-field pair is also each component's control
 * of a quaternion or a vector (kind-vec3.ts).
 */
import { h } from './dom';
import {
  defineParamKind,
  formatNumber,
  notANumber,
  parseNumber,
  problem,
  type ParamBase,
  type Problem,
} from './param-kind';

/** A number in [min, max]; `step` is the slider's and the arrow keys' step. */
export interface NumberParam extends ParamBase {
  readonly kind: 'number';
  readonly default: number;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** Only whole numbers (a plane count, a step). */
  readonly integer?: boolean;
}

declare module './param-kind' {
  interface ParamKinds<_S> {
    number: { spec: NumberParam; value: number };
  }
}

/** A finite number given as a number or as the URL writes it. */
export function parseFinite(raw: unknown): number | Problem {
  if (typeof raw === 'string') return parseNumber(raw) ?? notANumber(raw);
  if (typeof raw !== 'number') return problem('whyType');
  return Number.isFinite(raw) ? raw : problem('whyNotFinite');
}

export interface NumberRow {
  /** Shows a value (the field keeps what the reader is typing). */
  set(x: number): void;
}

/**
 * A labelled slider over [min, max] with a number field beside it that takes any value up to
 * ±`fieldLimit` (the slider shows it clamped). Dragging reports live values, releasing a final one;
 * the field reports what parses, and marks the rest invalid.
 */
export function numberRow(
  parent: HTMLElement,
  opts: {
    id: string;
    label: string;
    ariaLabel: string;
    min: number;
    max: number;
    step: number;
    fieldLimit: number;
    onValue(x: number, live: boolean): void;
  },
): NumberRow {
  const { id, label: labelText, ariaLabel, min, max, step, fieldLimit, onValue } = opts;
  const label = h('label', { for: id }, labelText);
  const range = h('input', { type: 'range', id, min: String(min), max: String(max), step: String(step) });
  const field = h('input', {
    type: 'number',
    class: 'ctl-number',
    step: String(step),
    min: String(-fieldLimit),
    max: String(fieldLimit),
    'aria-label': ariaLabel,
  });
  if (ariaLabel !== labelText) range.setAttribute('aria-label', ariaLabel);
  field.inputMode = 'decimal';
  range.addEventListener('input', () => {
    const x = Number(range.value);
    field.value = formatNumber(x);
    onValue(x, true);
  });
  range.addEventListener('change', () => onValue(Number(range.value), false));
  const fromField = (live: boolean): void => {
    const x = parseNumber(field.value);
    const okNum = x !== null && Math.abs(x) <= fieldLimit;
    field.setAttribute('aria-invalid', okNum ? 'false' : 'true');
    if (okNum) onValue(x, live);
  };
  field.addEventListener('input', () => fromField(true));
  field.addEventListener('change', () => fromField(false));
  parent.appendChild(h('div', { class: 'ctl-row' }, label, range, field));
  return {
    set(x) {
      range.value = String(Math.max(min, Math.min(max, x)));
      if (document.activeElement !== field) {
        field.value = formatNumber(x);
        field.setAttribute('aria-invalid', 'false');
      }
    },
  };
}

export default defineParamKind<NumberParam, number, number>({
  kind: 'number',
  parse: parseFinite,
  validate(spec, x) {
    if (spec.integer && !Number.isInteger(x)) return problem('whyNotInteger');
    if (x < spec.min || x > spec.max) return problem('whyOutOfRange', { min: spec.min, max: spec.max });
    return { ok: true, value: x === 0 ? 0 : x };
  },
  format: (_spec, x) => formatNumber(x),
  control(spec, parent, ctx) {
    const row = numberRow(parent, {
      id: ctx.id(),
      label: ctx.label,
      ariaLabel: ctx.label,
      min: spec.min,
      max: spec.max,
      step: spec.step,
      fieldLimit: Math.max(Math.abs(spec.min), Math.abs(spec.max)),
      onValue: (x, live) => ctx.onChange(x, live),
    });
    return (x) => row.set(x);
  },
});
