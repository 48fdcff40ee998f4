/**
 * Controls generated from a scene's `ParamSpec`s: a slider with a number field for numbers and for
 * each component of a quaternion or vector, a checkbox for booleans, a select for enums. Each is
 * labelled (with its unit), keyboard-operable (native inputs: arrows step by `step`), and sends its
 * value to the shell, which validates it like a URL value. Labels are plain text.
 */
import { h } from '../kit/dom';
import { formatNumber, parseNumber } from './params';
import { tr, type Lang, type ParamSpec, type ParamValue, type SceneDefinition } from '../kit/types';

export interface ControlsOptions {
  /** A control changed; `live` is true while a slider is being dragged. */
  onChange(name: string, value: ParamValue, live: boolean): void;
}

export interface ControlsPanel {
  /** Writes the current values into the inputs (except the one being typed in). */
  sync(params: Readonly<Record<string, ParamValue>>): void;
  dispose(): void;
}

const COMPONENT_NAMES = {
  quat: ['a₀', 'a₁', 'a₂', 'a₃'],
  vec3: ['x', 'y', 'z'],
} as const;

let uid = 0;

/** Slider range for a quaternion/vector component: its bound when small, else ±2. */
function componentRange(spec: ParamSpec): number {
  if ((spec.kind === 'quat' || spec.kind === 'vec3') && spec.maxAbs !== undefined && spec.maxAbs <= 10) {
    return spec.maxAbs;
  }
  return 2;
}

export function createControls(
  container: HTMLElement,
  def: SceneDefinition,
  lang: Lang,
  opts: ControlsOptions,
): ControlsPanel {
  const syncers: ((params: Readonly<Record<string, ParamValue>>) => void)[] = [];
  const root = h('div', { class: 'controls-list' });
  container.appendChild(root);

  function numberPair(
    parent: HTMLElement,
    labelText: string,
    ariaLabel: string,
    min: number,
    max: number,
    step: number,
    fieldLimit: number,
    onValue: (x: number, live: boolean) => void,
  ): { set(x: number): void } {
    const id = `ctl-${++uid}`;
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

  for (const [name, spec] of Object.entries(def.params)) {
    if (spec.control === false) continue;
    const unit = spec.unit ? ` (${spec.unit})` : '';
    const label = `${tr(spec.label, lang)}${unit}`;
    const wrap = h('div', { class: `ctl ctl-${spec.kind}`, 'data-param': name });
    let helpId: string | undefined;
    if (spec.help) {
      helpId = `ctl-help-${++uid}`;
    }
    switch (spec.kind) {
      case 'number': {
        const limit = Math.max(Math.abs(spec.min), Math.abs(spec.max));
        const pair = numberPair(wrap, label, label, spec.min, spec.max, spec.step, limit, (x, live) =>
          opts.onChange(name, x, live),
        );
        syncers.push((p) => pair.set(p[name] as number));
        break;
      }
      case 'quat':
      case 'vec3': {
        const fs = h('fieldset', {}, h('legend', {}, label));
        const names = COMPONENT_NAMES[spec.kind];
        const r = componentRange(spec);
        const limit = spec.maxAbs ?? 1e6;
        let current: number[] = [...spec.default];
        const pairs = names.map((cn, c) =>
          numberPair(fs, cn, `${tr(spec.label, lang)} ${cn}`, -r, r, 0.05, limit, (x, live) => {
            const next = [...current];
            next[c] = x;
            current = next;
            opts.onChange(name, next, live);
          }),
        );
        wrap.appendChild(fs);
        syncers.push((p) => {
          current = [...(p[name] as readonly number[])];
          current.forEach((x, c) => pairs[c].set(x));
        });
        break;
      }
      case 'bool': {
        const id = `ctl-${++uid}`;
        const box = h('input', { type: 'checkbox', id });
        const lab = h('label', { for: id }, label);
        box.addEventListener('change', () => opts.onChange(name, box.checked, false));
        wrap.append(box, lab);
        syncers.push((p) => {
          box.checked = !!p[name];
        });
        break;
      }
      case 'enum': {
        const id = `ctl-${++uid}`;
        const lab = h('label', { for: id }, label);
        const sel = h('select', { id });
        for (const o of spec.options)
          sel.append(h('option', { value: o }, spec.optionLabels?.[o] ? tr(spec.optionLabels[o], lang) : o));
        sel.addEventListener('change', () => opts.onChange(name, sel.value, false));
        wrap.append(lab, sel);
        syncers.push((p) => {
          sel.value = String(p[name]);
        });
        break;
      }
    }
    if (spec.help && helpId) {
      const help = h('p', { class: 'ctl-help', id: helpId }, tr(spec.help, lang));
      wrap.appendChild(help);
      wrap.querySelectorAll('input, select').forEach((el) => {
        el.setAttribute('aria-describedby', helpId);
        (el as HTMLElement).title = help.textContent ?? '';
      });
    }
    root.appendChild(wrap);
  }

  return {
    sync(params) {
      for (const s of syncers) s(params);
    },
    dispose() {
      root.remove();
      syncers.length = 0;
    },
  };
}
