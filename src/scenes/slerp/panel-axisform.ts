/**
 * The `slerp` panel's axis–angle entry for the two ends (q_s and q_f "by axis and angle"): a
 * collapsed <details> with one small form per end, axis x, y, z and an angle in degrees. Apply (the
 * button, or Enter in a field) builds the end with `fromAxisAngle` and commits it with
 * ctx.setParams; a zero axis (or a number missing or out of range) is said inline in the form
 * (role="alert"), not thrown. The fields follow the state (`toAxisAngle` of the current end) except
 * while the focus is inside that form, so an edit in progress is never overwritten. DOM only.
 */
import { h } from '../../kit/dom';
import { fmt } from '../../kit/format';
import type { Lang, SceneContext } from '../../kit/types';
import { fromAxisAngle, toAxisAngle, type AxisAngle, type Quat } from '../../math';
import type { Params } from './params';
import { PANEL } from './strings';
import { setRich } from './panel-rich';

type End = 'qs' | 'qf';

export interface AxisAngleForm {
  readonly element: HTMLDetailsElement;
  /** Shows the current ends as axis and angle (skipping a form being edited), in `lang`. */
  update(qs: Quat, qf: Quat, lang: Lang): void;
  dispose(): void;
}

/** Angle field bounds, in degrees. */
const ANGLE_MAX = 360;

/** A field's text for a number: at most 6 decimals, no trailing zeros, an ASCII minus (a number input). */
function fieldText(v: number): string {
  return fmt(v, 6, { asciiMinus: true });
}

/** The number typed in a field, or null when it is empty or not a finite number. */
function readNumber(input: HTMLInputElement): number | null {
  const s = input.value.trim();
  if (s === '') return null;
  const v = Number(s);
  return Number.isFinite(v) ? v : null;
}

interface EndForm {
  readonly end: End;
  readonly form: HTMLFormElement;
  readonly legend: HTMLLegendElement;
  readonly axisLegend: HTMLLegendElement;
  readonly axis: readonly [HTMLInputElement, HTMLInputElement, HTMLInputElement];
  readonly angle: HTMLInputElement;
  readonly angleLabel: HTMLSpanElement;
  readonly apply: HTMLButtonElement;
  readonly message: HTMLParagraphElement;
  q: Quat | null;
}

export function createAxisAngleForm(ctx: SceneContext<Params>): AxisAngleForm {
  const summary = h('summary');
  const body = h('div', { class: 'slerp-aa-body' });
  const details = h('details', { class: 'slerp-aa' }, summary, body);

  let lang: Lang = 'en';
  const cleanups: (() => void)[] = [];

  function numberInput(
    labelText: string,
    field: string,
  ): { label: HTMLLabelElement; input: HTMLInputElement; span: HTMLSpanElement } {
    const span = h('span', {}, labelText);
    const input = h('input', { type: 'number', step: 'any', 'data-field': field });
    return { label: h('label', {}, span, input), input, span };
  }

  function makeForm(end: End): EndForm {
    const legend = h('legend');
    const axisLegend = h('legend');
    const [x, y, z] = ['x', 'y', 'z'].map((n) => numberInput(n, n));
    const axisSet = h('fieldset', { class: 'slerp-aa-axis' }, axisLegend, x.label, y.label, z.label);
    const angle = numberInput('', 'angle');
    angle.input.min = String(-ANGLE_MAX);
    angle.input.max = String(ANGLE_MAX);
    const apply = h('button', { type: 'submit', class: 'slerp-aa-apply' });
    const row = h('div', { class: 'slerp-aa-row' }, angle.label, apply);
    const message = h('p', { class: 'slerp-aa-msg', role: 'alert' });
    const form = h(
      'form',
      { class: 'slerp-aa-form', 'data-end': end },
      h('fieldset', {}, legend, axisSet, row, message),
    );
    form.noValidate = true;
    body.append(form);
    const axis = [x.input, y.input, z.input] as const;
    const f: EndForm = {
      end,
      form,
      legend,
      axisLegend,
      axis,
      angle: angle.input,
      angleLabel: angle.span,
      apply,
      message,
      q: null,
    };

    const onSubmit = (e: Event): void => {
      e.preventDefault();
      const v = [readNumber(axis[0]), readNumber(axis[1]), readNumber(axis[2])];
      const deg = readNumber(f.angle);
      if (v[0] === null || v[1] === null || v[2] === null || deg === null) {
        message.textContent = PANEL.aaNotNumber[lang];
        return;
      }
      if (Math.abs(deg) > ANGLE_MAX) {
        message.textContent = PANEL.aaAngleRange[lang];
        return;
      }
      let q: Quat;
      try {
        q = fromAxisAngle([v[0], v[1], v[2]], (deg * Math.PI) / 180);
      } catch (err) {
        if (!(err instanceof RangeError)) throw err;
        message.textContent = PANEL.aaZeroAxis[lang];
        return;
      }
      message.textContent = '';
      ctx.setParams({ [end]: [q[0], q[1], q[2], q[3]] });
    };
    const onInput = (): void => {
      message.textContent = '';
    };
    // Focus leaving the form: the fields go back to showing the state.
    const onFocusOut = (e: FocusEvent): void => {
      const next = e.relatedTarget;
      if (next instanceof Node && form.contains(next)) return;
      show(f);
    };
    form.addEventListener('submit', onSubmit);
    form.addEventListener('input', onInput);
    form.addEventListener('focusout', onFocusOut);
    cleanups.push(() => {
      form.removeEventListener('submit', onSubmit);
      form.removeEventListener('input', onInput);
      form.removeEventListener('focusout', onFocusOut);
    });
    return f;
  }

  function show(f: EndForm): void {
    if (!f.q) return;
    const active = document.activeElement;
    if (active && f.form.contains(active)) return;
    let aa: AxisAngle;
    try {
      aa = toAxisAngle(f.q);
    } catch {
      return; // the shell never hands a zero or non-finite end; nothing to show if it did
    }
    for (let i = 0; i < 3; i++) f.axis[i].value = fieldText(aa.axis[i]);
    f.angle.value = fieldText((aa.angleRad * 180) / Math.PI);
  }

  function setLang(f: EndForm): void {
    setRich(f.legend, f.end === 'qs' ? PANEL.aaStart[lang] : PANEL.aaFinal[lang]);
    f.axisLegend.textContent = PANEL.aaAxis[lang];
    f.angleLabel.textContent = PANEL.aaAngle[lang];
    f.apply.textContent = PANEL.aaApply[lang];
    f.apply.setAttribute('aria-label', (f.end === 'qs' ? PANEL.aaApplyStart : PANEL.aaApplyFinal)[lang]);
  }

  const forms = [makeForm('qs'), makeForm('qf')] as const;
  let lastLang: Lang | null = null;

  return {
    element: details,
    update(qs, qf, nextLang) {
      lang = nextLang;
      if (lang !== lastLang) {
        lastLang = lang;
        setRich(summary, PANEL.aaSummary[lang]);
        for (const f of forms) setLang(f);
      }
      forms[0].q = qs;
      forms[1].q = qf;
      for (const f of forms) show(f);
    },
    dispose() {
      for (const c of cleanups) c();
      details.remove();
    },
  };
}
