/**
 * The page chrome, put together from its parts: the header (header.ts), the notices, the view's frame
 * and its messages, the side panel (side-panel.ts, with the step bar of step-bar.ts), the page's modes
 * (modes.ts: stage mode, the embed tabs), the blank screen, the presenter keys, and the dialogs (their
 * own chunk, loaded on first use). It builds the DOM once and shows a state it is given; every change
 * it asks for goes to the store.
 */
import type { ThemeName } from '../render/colors';
import type { DerivationPanel } from './derivation';
import type { DialogKind, Dialogs } from './dialogs';
import { h } from '../kit/dom';
import { createHeader } from './header';
import { createTextBinder, t, type UiKey } from './i18n';
import { createEmbedTabs, createStageMode } from './modes';
import type { Notice } from './params';
import type { NoticeArea } from './notices';
import { installPresenterKeys } from './presenter';
import { SCENES } from './registry';
import { createSidePanel } from './side-panel';
import type { Change, Store, StoreState } from './store';
import { tr, type Lang } from '../kit/types';

export interface Chrome {
  /** The element the viewport's canvas goes into. */
  readonly viewEl: HTMLElement;
  /** The scene's own panel (`SceneHost.panel`). */
  readonly scenePanel: HTMLElement;
  readonly derivation: DerivationPanel;
  /** The aria-live readout (`describe`, `ctx.announce`). */
  readonly readout: HTMLElement;
  /** Shows one of the view's messages (loading, no WebGL, lost context...), or none. */
  showMessage(key: UiKey | null): void;
  addNotices(list: readonly Notice[]): void;
  /** A new scene is being shown: empty panels, scrolled to the top, its controls. */
  resetForScene(state: StoreState): void;
  /** After every settled change: controls, step bar, and the header when lang / theme / scene changed. */
  render(state: StoreState, change: Change): void;
}

export function createChrome(root: HTMLElement, store: Store, opts: { defaultTheme: ThemeName }): Chrome {
  const html = document.documentElement;
  const tx = createTextBinder();
  const lang = (): Lang => store.state.common.lang;

  /** The theme to go back to when P turns the projector theme off. */
  let themeBeforeProjector: ThemeName =
    store.state.common.theme === 'projector' ? opts.defaultTheme : store.state.common.theme;
  function setTheme(theme: ThemeName): void {
    if (theme !== 'projector') themeBeforeProjector = theme;
    store.setTheme(theme);
  }
  const dialogs = dialogOpener(root, store);
  const header = createHeader(tx, {
    lang: (l) => store.setLang(l),
    theme: setTheme,
    scene: (def) => store.setScene(def),
    dialog: dialogs,
  });

  // Notices: their own chunk, loaded the first time there is something to say.
  const noticesEl = tx(
    h('div', { class: 'notices', hidden: true, role: 'region' }),
    'noticesLabel',
    'aria-label',
  );
  let noticeArea: Promise<NoticeArea> | null = null;

  const viewEl = h('div', { class: 'view' });
  const viewMessage = h('p', { class: 'view-message', hidden: true });
  const viewHint = h('p', { class: 'view-hint' });
  const viewSection = tx(h('section', { class: 'view-wrap' }, viewEl, viewHint), 'view3d', 'aria-label');
  viewEl.append(viewMessage);

  const side = createSidePanel(tx, store);
  const left = h('div', { class: 'left' }, viewSection);
  const main = h('main', { class: 'stage' }, left, side.element);
  const blank = h(
    'div',
    { class: 'blank', hidden: true },
    tx(h('p', { class: 'visually-hidden' }), 'blankHint'),
  );
  root.replaceChildren(header.element, noticesEl, createEmbedTabs(tx), main, blank);

  const stage = createStageMode(tx, store, {
    header: header.element,
    menu: header.menu,
    tools: header.tools,
    viewSection,
    viewHint,
    side: side.element,
    derivationList: side.derivationList,
  });

  function renderHeader(state: StoreState): void {
    const { def, common } = state;
    const l = common.lang;
    html.lang = l;
    html.dataset.theme = common.theme;
    html.classList.toggle('is-embed', common.embed);
    tx.render(l);
    header.render(state);
    document.title = `${tr(def.title, l)} · ${t('appTitle', l)}`;
    side.renderTitle(state);
    if (!viewMessage.hidden && viewMessage.dataset.key)
      viewMessage.textContent = t(viewMessage.dataset.key as UiKey, l);
    viewHint.textContent = common.embed ? t('embedWheelHint', l) : t('view3dHint', l);
    void noticeArea?.then((a) => a.setLang(l));
  }
  function renderStepBar(state: StoreState): void {
    stage.setStepText(`${tr(state.def.title, state.common.lang)} · ${side.stepBar.indicator.textContent}`);
  }

  blank.addEventListener('click', () => (blank.hidden = true));
  const step = (): number => store.state.common.step;
  installPresenterKeys({
    blank,
    step: (n) => store.setStep(n),
    currentStep: step,
    stepCount: () => store.state.def.steps.length,
    projector: () => setTheme(store.state.common.theme === 'projector' ? themeBeforeProjector : 'projector'),
    help: () => dialogs('help'),
    stage: () => stage.toggle(),
    fullscreenTarget: () => left,
    scene: (i) => {
      if (i < SCENES.length) store.setScene(SCENES[i]);
    },
  });

  renderHeader(store.state);

  return {
    viewEl,
    scenePanel: side.scenePanel,
    derivation: side.derivation,
    readout: side.readout,
    showMessage(key) {
      viewMessage.hidden = key === null;
      viewMessage.dataset.key = key ?? '';
      if (key) viewMessage.textContent = t(key, lang());
    },
    addNotices(list) {
      if (list.length === 0) return;
      noticeArea ??= import('./notices').then((m) => m.createNoticeArea(noticesEl, lang()));
      void noticeArea.then((a) => {
        a.setLang(lang());
        a.add(list);
      });
    },
    resetForScene(state) {
      renderHeader(state);
      side.reset(state);
      renderStepBar(state);
    },
    render(state, change) {
      side.render(state, change.lang);
      renderStepBar(state);
      if (change.lang || change.theme || change.embed) renderHeader(state);
    },
  };
}

/**
 * Opens (or closes) one of the dialogs: keys, conventions, share. Their code and prose are a chunk of
 * their own, fetched on first use.
 */
function dialogOpener(root: HTMLElement, store: Store): (kind: DialogKind) => void {
  let dialogs: Promise<Dialogs> | null = null;
  const lang = (): Lang => store.state.common.lang;
  function shareInfo(): { url: string; iframe: string } {
    const { def } = store.state;
    const url = `${location.origin}${location.pathname}${store.query(true)}`;
    const title = `${t('appTitle', lang())}: ${tr(def.title, lang())}`.replace(
      /[&<>"]/g,
      (c) => `&#${c.charCodeAt(0)};`,
    );
    const iframe = `<iframe src="${url.replace(/&/g, '&amp;')}&amp;embed=1" title="${title}" width="800" height="520" style="border:0; max-width:100%" loading="lazy" allow="fullscreen"></iframe>`;
    return { url, iframe };
  }
  return (kind) => {
    dialogs ??= import('./dialogs').then((m) => m.createDialogs(root, lang()));
    void dialogs.then((d) => {
      d.setLang(lang());
      d.toggle(kind, kind === 'share' ? shareInfo() : undefined);
    });
  };
}
