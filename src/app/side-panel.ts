/**
 * The side panel: the scene's title and the step bar (sticky at the top while the panel scrolls), the
 * derivation, the scene's own panel (`SceneHost.panel`), the generated controls and the aria-live
 * readout. Every display formula in it is a keyboard stop, so that one wider than the panel can be
 * scrolled with the arrow keys.
 */
import { h } from '../kit/dom';
import { tr } from '../kit/types';
import { createControls, type ControlsPanel } from './controls';
import { createDerivationPanel, type DerivationPanel } from './derivation';
import type { TextBinder } from './i18n';
import { createStepBar, type StepBar } from './step-bar';
import type { Store, StoreState } from './store';

export interface SidePanel {
  readonly element: HTMLElement;
  readonly derivation: DerivationPanel;
  /** The derivation's list (stage mode copies its key formula). */
  readonly derivationList: HTMLOListElement;
  readonly scenePanel: HTMLElement;
  readonly readout: HTMLElement;
  readonly stepBar: StepBar;
  /** A new scene: empty, scrolled to the top, its title and controls. */
  reset(state: StoreState): void;
  /** After every settled change: the controls (built again for a new language) and the step bar. */
  render(state: StoreState, langChanged: boolean): void;
  /** The scene's title in the state's language. */
  renderTitle(state: StoreState): void;
}

export function createSidePanel(tx: TextBinder, store: Store): SidePanel {
  const stepBar = createStepBar(tx, (d) => store.setStep(store.state.common.step + d));
  const sceneTitle = h('h2', { class: 'scene-title' });
  const list = h('ol', { class: 'derivation' });
  const derivation = createDerivationPanel(list);
  const derivScroll = h(
    'div',
    { class: 'deriv-scroll' },
    tx(h('h2', { class: 'panel-heading' }), 'derivation'),
    list,
  );
  const scenePanel = h('div', { class: 'scene-panel' });
  const controlsBox = h('div', { class: 'controls' });
  const controlsSection = h(
    'section',
    { class: 'controls-wrap' },
    tx(h('h2', { class: 'panel-heading' }), 'controls'),
    controlsBox,
  );
  const readout = tx(
    h('p', { class: 'readout', 'aria-live': 'polite', role: 'status' }),
    'readout',
    'aria-label',
  );
  const element = h(
    'section',
    { class: 'side', id: 'qlab-side' },
    h('div', { class: 'side-head' }, sceneTitle, stepBar.element),
    derivScroll,
    scenePanel,
    controlsSection,
    readout,
  );
  keyboardStops(element);

  let controls: ControlsPanel | null = null;
  function rebuildControls(state: StoreState): void {
    controls?.dispose();
    controls = createControls(controlsBox, state.def, state.common.lang, {
      onChange: (name, value, live) => store.setControl(name, value, live),
    });
    controlsSection.hidden = controlsBox.querySelector('.ctl') === null;
    controls.sync(state.params);
  }
  const renderTitle = (state: StoreState): void => {
    sceneTitle.textContent = tr(state.def.title, state.common.lang);
  };

  return {
    element,
    derivation,
    derivationList: list,
    scenePanel,
    readout,
    stepBar,
    reset(state) {
      derivation.clear();
      element.scrollTop = 0;
      derivScroll.scrollTop = 0;
      readout.textContent = '';
      renderTitle(state);
      rebuildControls(state);
      stepBar.render(state);
    },
    render(state, langChanged) {
      if (langChanged) rebuildControls(state);
      else controls?.sync(state.params);
      stepBar.render(state);
    },
    renderTitle,
  };
}

/**
 * Makes every display formula in `side` a keyboard stop (arrow keys scroll one that is wider than the
 * panel). Whether one scrolls changes with fonts, theme and panel width after this runs (a closed
 * drawer has no width at all): a stop on each is the robust answer. Done at once after a change (a
 * test or a tool reading the page right after it sees the stops) and again when sizes change.
 */
function keyboardStops(side: HTMLElement): void {
  let queued = false;
  // A formula's width also changes without any DOM change (fonts arriving, the projector theme's
  // larger type, the panel's width): each display and its formula are watched for their size.
  const sizes = new ResizeObserver(() => mark());
  const mark = (): void => {
    queued = false;
    for (const el of side.querySelectorAll<HTMLElement>('.katex-display')) {
      sizes.observe(el);
      if (el.firstElementChild) sizes.observe(el.firstElementChild);
      if (el.tabIndex !== 0) el.tabIndex = 0;
    }
  };
  const queue = (): void => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(mark);
  };
  window.addEventListener('resize', queue);
  // KaTeX's fonts arriving widen the formulas without a DOM change.
  void document.fonts?.ready.then(queue);
  document.fonts?.addEventListener?.('loadingdone', queue);
  new MutationObserver(mark).observe(side, { subtree: true, childList: true });
}
