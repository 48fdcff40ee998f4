/**
 * The step bar at the top of the side panel: ← the step's number and title →. The buttons move the
 * presenter step; the bar hides for a scene of one step.
 */
import { h } from '../kit/dom';
import { tr } from '../kit/types';
import { t, type TextBinder } from './i18n';
import type { StoreState } from './store';

export interface StepBar {
  readonly element: HTMLElement;
  /** "Step n of N · title", for stage mode's one-line header too. */
  readonly indicator: HTMLElement;
  render(state: StoreState): void;
}

export function createStepBar(tx: TextBinder, go: (delta: -1 | 1) => void): StepBar {
  const prev = h('button', { type: 'button', class: 'step-button', 'data-step': 'prev' }, '←');
  const next = h('button', { type: 'button', class: 'step-button', 'data-step': 'next' }, '→');
  for (const [b, key] of [
    [prev, 'prevStep'],
    [next, 'nextStep'],
  ] as const) {
    tx(b, key, 'aria-label');
    tx(b, key, 'title');
  }
  const indicator = h('p', { class: 'step-indicator' });
  const element = h('div', { class: 'step-bar' }, prev, indicator, next);
  prev.addEventListener('click', () => go(-1));
  next.addEventListener('click', () => go(1));
  return {
    element,
    indicator,
    render({ def, common }) {
      const n = def.steps.length;
      indicator.textContent = `${t('stepOf', common.lang, { n: common.step, total: n })} · ${tr(def.steps[common.step - 1].title, common.lang)}`;
      prev.disabled = common.step <= 1;
      next.disabled = common.step >= n;
      element.hidden = n <= 1;
    },
  };
}
