/**
 * Controls generated from a scene's `ParamSpec`s: each spec's kind (src/kit/kind-*.ts) builds its own
 * control (a slider with a number field for a number and for each component of a quaternion or a
 * vector, a checkbox, a select…). Each is labelled (with its unit), keyboard-operable (native inputs:
 * arrows step by `step`), and sends its value to the shell, which validates it like a URL value.
 * Labels are plain text.
 */
import { h } from '../kit/dom';
import { kindOf } from '../kit/param-kinds';
import { tr, type AnyParams, type Lang, type ParamValue, type SceneDefinition } from '../kit/types';

export interface ControlsOptions {
  /** A control changed; `live` is true while a slider is being dragged. */
  onChange(name: string, value: ParamValue, live: boolean): void;
}

export interface ControlsPanel {
  /** Writes the current values into the inputs (except the one being typed in). */
  sync(params: AnyParams): void;
  dispose(): void;
}

export function createControls(
  container: HTMLElement,
  def: SceneDefinition,
  lang: Lang,
  opts: ControlsOptions,
): ControlsPanel {
  const syncers: ((params: AnyParams) => void)[] = [];
  const root = h('div', { class: 'controls-list' });
  container.appendChild(root);
  let uid = 0;
  const id = (): string => `ctl-${++uid}`;

  for (const [name, spec] of Object.entries(def.params)) {
    if (spec.control === false) continue;
    const label = `${tr(spec.label, lang)}${spec.unit ? ` (${spec.unit})` : ''}`;
    const wrap = h('div', { class: `ctl ctl-${spec.kind}`, 'data-param': name });
    const helpId = spec.help ? `ctl-help-${++uid}` : '';
    const show = kindOf(spec).control?.(spec, wrap, {
      label,
      name: tr(spec.label, lang),
      lang,
      id,
      onChange: (value, live) => opts.onChange(name, value, live),
    });
    if (show) syncers.push((p) => show(p[name]));
    if (spec.help) {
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
