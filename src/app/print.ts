/**
 * Handouts: printing a scene (Ctrl+P, or "Save as PDF") gives a clean sheet: the lab's name, the
 * scene and the step, a still of the view as it is on screen, the derivation with its live numbers,
 * and the URL that reproduces the state; no controls, no chrome (print.css hides them). The still is
 * taken when printing starts (`beforeprint`, or the print media query turning on: a PDF export
 * emulates it) and removed afterwards.
 */
import { h } from '../kit/dom';
import { t } from './i18n';
import type { Lifecycle } from './lifecycle';
import type { Store } from './store';
import { tr } from '../kit/types';

export function installPrint(root: HTMLElement, store: Store, lifecycle: Lifecycle): void {
  let sheet: HTMLElement | null = null;

  function prepare(): void {
    // beforeprint and the print media query both announce one printing: one still is enough.
    if (sheet) return;
    const { def, common } = store.state;
    const lang = common.lang;
    const step = def.steps[common.step - 1];
    const url = new URL(location.href);
    url.search = store.query(true);
    url.hash = '';
    let still: HTMLImageElement | null = null;
    try {
      const dataUrl = lifecycle.viewport?.snapshot();
      if (dataUrl) still = h('img', { class: 'print-still', src: dataUrl, alt: `${tr(def.title, lang)}` });
    } catch (err) {
      console.error(err);
    }
    sheet = h(
      'section',
      { class: 'print-sheet', 'aria-hidden': 'true' },
      h('p', { class: 'print-lab' }, t('appTitle', lang)),
      h('h1', { class: 'print-title' }, tr(def.title, lang)),
      h(
        'p',
        { class: 'print-step' },
        `${t('stepOf', lang, { n: common.step, total: def.steps.length })} · ${step ? tr(step.title, lang) : ''}`,
      ),
      still,
      h('p', { class: 'print-url' }, url.href),
    );
    root.prepend(sheet);
  }
  function finish(): void {
    sheet?.remove();
    sheet = null;
  }

  window.addEventListener('beforeprint', prepare);
  window.addEventListener('afterprint', finish);
  // A PDF export (headless Chromium, some print dialogs) switches to print media without beforeprint.
  const media = window.matchMedia('print');
  media.addEventListener('change', (e) => (e.matches ? prepare() : finish()));
}
