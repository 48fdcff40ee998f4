/**
 * The page's modes (modes.css lays them out). Stage mode (`layout=stage`, the V key): the view on the
 * whole screen below a one-line header, the current step's key formula (the first highlighted
 * derivation line, its typeset copy) as a caption under it, the side panel as a drawer. Narrow
 * embeds: View · Derivation · Controls as tabs. `embedHeight=auto`: an embed as tall as its content.
 * The modes are page options in the store's state (`StoreState.page`), so the URL keeps them.
 */
import { h } from '../kit/dom';
import type { TextBinder } from './i18n';
import type { Store } from './store';

export interface StageMode {
  readonly on: boolean;
  toggle(): void;
  /** The step's name in the one-line header (the step bar's text with the scene's title). */
  setStepText(text: string): void;
}

export interface StageParts {
  readonly header: HTMLElement;
  readonly menu: HTMLElement;
  readonly tools: HTMLElement;
  readonly viewSection: HTMLElement;
  readonly viewHint: HTMLElement;
  readonly side: HTMLElement;
  readonly derivationList: HTMLElement;
}

export function createStageMode(tx: TextBinder, store: Store, parts: StageParts): StageMode {
  const html = document.documentElement;
  const { derivationList: list } = parts;
  const stepText = h('p', { class: 'stage-step stage-only' });
  const drawerButton = tx(
    h('button', {
      type: 'button',
      class: 'tool-button stage-only',
      'data-tool': 'drawer',
      'aria-expanded': 'false',
      'aria-controls': parts.side.id,
    }),
    'stageDerivation',
  );
  parts.header.insertBefore(stepText, parts.menu);
  parts.tools.prepend(drawerButton);
  const caption = h('div', { class: 'stage-caption stage-only', 'aria-hidden': 'true' });
  parts.viewSection.insertBefore(caption, parts.viewHint);
  const isOn = (): boolean => store.state.page.layout === 'stage';

  const updateCaption = (): void => {
    if (!isOn()) return;
    const src =
      list.querySelector('.deriv-line.is-current .katex-display') ?? list.querySelector('.katex-display');
    const copy = src?.cloneNode(true) as HTMLElement | undefined;
    copy?.querySelectorAll('.katex-mathml').forEach((m) => m.remove());
    // The caption is a copy for the eyes (aria-hidden): no keyboard stop of the original comes with it.
    copy?.removeAttribute('tabindex');
    copy?.querySelectorAll('[tabindex]').forEach((m) => m.removeAttribute('tabindex'));
    if (copy) caption.replaceChildren(copy);
    else caption.replaceChildren();
  };
  // The caption follows the derivation at once (one copy per batch of changes), also its characters:
  // an animation's live numbers are written into the typeset formulas in place (tex-live.ts), and a
  // caption a frame late would lag a whole frame behind the view.
  new MutationObserver(updateCaption).observe(list, {
    subtree: true,
    childList: true,
    characterData: true,
    attributes: true,
    attributeFilter: ['class'],
  });
  function setDrawer(open: boolean): void {
    html.classList.toggle('stage-drawer-open', open);
    drawerButton.setAttribute('aria-expanded', String(open));
  }
  function apply(on: boolean): void {
    html.classList.toggle('is-stage', on);
    if (!on) setDrawer(false);
    updateCaption();
  }
  drawerButton.addEventListener('click', () => setDrawer(!html.classList.contains('stage-drawer-open')));
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && html.classList.contains('stage-drawer-open') && !e.defaultPrevented)
      setDrawer(false);
  });
  apply(isOn());
  html.classList.toggle('embed-auto', store.state.page.embedHeight === 'auto');

  return {
    get on() {
      return isOn();
    },
    toggle() {
      store.setPage('layout', !isOn());
      apply(isOn());
    },
    setStepText(text) {
      stepText.textContent = text;
    },
  };
}

const TABS = [
  ['view', 'embedTabView'],
  ['derivation', 'embedTabDerivation'],
  ['controls', 'embedTabControls'],
] as const;

/** The tabs of a narrow embed (app.css shows one part at a time; wider pages never show the tabs). */
export function createEmbedTabs(tx: TextBinder): HTMLElement {
  const html = document.documentElement;
  const bar = tx(h('div', { class: 'embed-tabs', role: 'tablist' }), 'embedTabs', 'aria-label');
  const buttons = TABS.map(([name, key]) => {
    const b = tx(
      h('button', {
        type: 'button',
        role: 'tab',
        class: 'embed-tab',
        'data-tab': name,
        'aria-selected': 'false',
      }),
      key,
    );
    b.addEventListener('click', () => select(name));
    bar.append(b);
    return b;
  });
  function select(name: (typeof TABS)[number][0]): void {
    html.dataset.embedTab = name;
    buttons.forEach((b) => b.setAttribute('aria-selected', String(b.dataset.tab === name)));
  }
  select('view');
  return bar;
}
