/**
 * The page chrome: the header (title, scene menu, language and theme menus, Conventions, Share,
 * Keys), the notices, the view's frame and its messages, the side panel (scene title, step bar,
 * derivation, the scene's own panel, the generated controls, the readout), the blank screen, the
 * presenter keys, and the dialogs (their own chunk, loaded on first use). It builds the DOM once
 * and shows a state it is given; every change it asks for goes to the store.
 */
import type { ThemeName } from '../render/colors';
import { createControls, type ControlsPanel } from './controls';
import { createDerivationPanel, type DerivationPanel } from './derivation';
import type { DialogKind, Dialogs } from './dialogs';
import { h } from '../kit/dom';
import { t, type UiKey } from './i18n';
import type { NoticeArea } from './notices';
import { LANGS, setPageParam, THEMES, type Notice } from './params';
import { installPresenterKeys } from './presenter';
import { SCENES } from './registry';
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
  const i18nNodes: { el: HTMLElement; key: UiKey; attr?: string }[] = [];
  const tx = <E extends HTMLElement>(el: E, key: UiKey, attr?: string): E => {
    i18nNodes.push({ el, key, attr });
    return el;
  };
  const lang = (): Lang => store.state.common.lang;

  // ---------- Header ----------
  const menuList = h('ol', { class: 'scene-menu-list' });
  const menu = tx(h('nav', { class: 'scene-menu chrome' }, menuList), 'scenes', 'aria-label');
  const langSelect = h('select', { class: 'tool-select', 'data-tool': 'lang' });
  for (const l of LANGS)
    langSelect.append(h('option', { value: l, title: l === 'en' ? 'English' : 'Español' }, l.toUpperCase()));
  const themeSelect = h('select', { class: 'tool-select', 'data-tool': 'theme' });
  const themeKeys: Record<ThemeName, UiKey> = {
    light: 'themeLight',
    dark: 'themeDark',
    projector: 'themeProjector',
  };
  for (const th of THEMES) themeSelect.append(tx(h('option', { value: th }), themeKeys[th]));
  const convButton = tx(
    h('button', { type: 'button', class: 'tool-button', 'data-tool': 'conventions' }),
    'conventions',
  );
  const shareButton = tx(
    h('button', { type: 'button', class: 'tool-button', 'data-tool': 'share' }),
    'share',
  );
  const helpButton = h('button', { type: 'button', class: 'tool-button', 'data-tool': 'help' }, '?');
  tx(helpButton, 'help', 'aria-label');
  tx(helpButton, 'help', 'title');
  const header = h(
    'header',
    { class: 'app-header chrome' },
    h(
      'div',
      { class: 'brand' },
      tx(h('h1', { class: 'brand-title' }), 'appTitle'),
      tx(h('p', { class: 'brand-tagline' }), 'appTagline'),
    ),
    menu,
    h(
      'div',
      { class: 'tools' },
      h(
        'label',
        { class: 'tool-label' },
        tx(h('span', { class: 'visually-hidden' }), 'language'),
        langSelect,
      ),
      h('label', { class: 'tool-label' }, tx(h('span', { class: 'visually-hidden' }), 'theme'), themeSelect),
      convButton,
      shareButton,
      helpButton,
    ),
  );

  // ---------- Notices (their own chunk, loaded the first time there is something to say) ----------
  const noticesEl = h('div', { class: 'notices', hidden: true });
  tx(noticesEl, 'noticesLabel', 'aria-label');
  noticesEl.setAttribute('role', 'region');
  let noticeArea: Promise<NoticeArea> | null = null;

  // ---------- The view ----------
  const viewEl = h('div', { class: 'view' });
  const viewMessage = h('p', { class: 'view-message', hidden: true });
  const viewHint = tx(h('p', { class: 'view-hint' }), 'view3dHint');
  const viewSection = h('section', { class: 'view-wrap' }, viewEl, viewMessage, viewHint);
  tx(viewSection, 'view3d', 'aria-label');
  viewEl.append(viewMessage);

  // ---------- The side panel ----------
  const prevButton = h('button', { type: 'button', class: 'step-button', 'data-step': 'prev' }, '←');
  const nextButton = h('button', { type: 'button', class: 'step-button', 'data-step': 'next' }, '→');
  tx(prevButton, 'prevStep', 'aria-label');
  tx(nextButton, 'nextStep', 'aria-label');
  tx(prevButton, 'prevStep', 'title');
  tx(nextButton, 'nextStep', 'title');
  const stepIndicator = h('p', { class: 'step-indicator' });
  const sceneTitle = h('h2', { class: 'scene-title' });
  const stepBar = h('div', { class: 'step-bar' }, prevButton, stepIndicator, nextButton);

  const derivList = h('ol', { class: 'derivation' });
  const derivation = createDerivationPanel(derivList);
  const derivHeading = tx(h('h2', { class: 'panel-heading' }), 'derivation');
  const derivScroll = h('div', { class: 'deriv-scroll' }, derivHeading, derivList);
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
  const side = h(
    'section',
    { class: 'side' },
    h('div', { class: 'side-head' }, sceneTitle, stepBar),
    derivScroll,
    scenePanel,
    controlsSection,
    readout,
  );
  const left = h('div', { class: 'left' }, viewSection);
  const main = h('main', { class: 'stage' }, left, side);

  const blank = h('div', { class: 'blank', hidden: true });
  blank.append(tx(h('p', { class: 'visually-hidden' }), 'blankHint'));

  root.replaceChildren(header, noticesEl, main, blank);

  // ---------- Stage mode (layout=stage, V), the embed tabs, embedHeight=auto ----------
  // Stage: the view on the whole screen below a one-line header, the current step's key formula (the
  // first highlighted derivation line, its typeset copy) as a caption under it, the derivation as a
  // drawer. Narrow embeds: View · Derivation · Controls as tabs (app.css shows one at a time).
  const pageQuery = new URLSearchParams(location.search);
  const stageStep = h('p', { class: 'stage-step stage-only' });
  const drawerButton = tx(
    h('button', {
      type: 'button',
      class: 'tool-button stage-only',
      'data-tool': 'drawer',
      'aria-expanded': 'false',
      'aria-controls': 'qlab-side',
    }),
    'stageDerivation',
  );
  side.id = 'qlab-side';
  header.insertBefore(stageStep, menu);
  header.querySelector('.tools')?.prepend(drawerButton);
  const caption = h('div', { class: 'stage-caption stage-only', 'aria-hidden': 'true' });
  viewSection.insertBefore(caption, viewHint);
  let stage = false;
  const updateCaption = (): void => {
    if (!stage) return;
    const src =
      derivList.querySelector('.deriv-line.is-current .katex-display') ??
      derivList.querySelector('.katex-display');
    const copy = src?.cloneNode(true) as HTMLElement | undefined;
    copy?.querySelectorAll('.katex-mathml').forEach((m) => m.remove());
    // The caption is a copy for the eyes (aria-hidden): no keyboard stop of the original comes with it.
    copy?.removeAttribute('tabindex');
    copy?.querySelectorAll('[tabindex]').forEach((m) => m.removeAttribute('tabindex'));
    if (copy) caption.replaceChildren(copy);
    else caption.replaceChildren();
  };
  // A display formula that scrolls sideways is a keyboard stop too (arrow keys scroll it).
  let overflowQueued = false;
  // A formula's width also changes without any DOM change (fonts arriving, the projector theme's
  // larger type, the panel's width): each display and its formula are watched for their size.
  const sizes = new ResizeObserver(() => markScrollers());
  const markScrollers = (): void => {
    overflowQueued = false;
    for (const el of side.querySelectorAll<HTMLElement>('.katex-display')) {
      sizes.observe(el);
      if (el.firstElementChild) sizes.observe(el.firstElementChild);
      // Every display formula is a keyboard stop: one that scrolls needs it (arrow keys scroll it),
      // and whether it scrolls changes with fonts, theme and panel width after this runs (a closed
      // drawer, for one, has no width at all): a stop on each is the robust answer.
      if (el.tabIndex !== 0) el.tabIndex = 0;
    }
  };
  const queueScrollers = (): void => {
    if (overflowQueued) return;
    overflowQueued = true;
    requestAnimationFrame(markScrollers);
  };
  window.addEventListener('resize', queueScrollers);
  // KaTeX's fonts arriving widen the formulas without a DOM change.
  void document.fonts?.ready.then(queueScrollers);
  document.fonts?.addEventListener?.('loadingdone', queueScrollers);
  // At once after a change (a test or a tool reading the page right after it sees the stops).
  new MutationObserver(markScrollers).observe(side, { subtree: true, childList: true });
  // The caption follows the derivation at once (one copy per batch of changes), also its
  // characters: an animation's live numbers are written into the typeset formulas in place
  // (tex-live.ts), and a caption a frame late would lag a whole frame behind the view.
  new MutationObserver(updateCaption).observe(derivList, {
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
  function setStage(on: boolean): void {
    stage = on;
    html.classList.toggle('is-stage', on);
    setPageParam('layout', on ? 'stage' : null);
    if (!on) setDrawer(false);
    updateCaption();
    if (store.state) history.replaceState(null, '', `${location.pathname}${store.query()}${location.hash}`);
  }
  drawerButton.addEventListener('click', () => setDrawer(!html.classList.contains('stage-drawer-open')));
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && html.classList.contains('stage-drawer-open') && !e.defaultPrevented)
      setDrawer(false);
  });
  stage = pageQuery.get('layout') === 'stage';
  html.classList.toggle('is-stage', stage);
  setPageParam('layout', stage ? 'stage' : null);
  const embedAuto = pageQuery.get('embedHeight') === 'auto';
  html.classList.toggle('embed-auto', embedAuto);
  setPageParam('embedHeight', embedAuto ? 'auto' : null);

  const TABS = [
    ['view', 'embedTabView'],
    ['derivation', 'embedTabDerivation'],
    ['controls', 'embedTabControls'],
  ] as const;
  const tabBar = tx(h('div', { class: 'embed-tabs', role: 'tablist' }), 'embedTabs', 'aria-label');
  const tabButtons = TABS.map(([name, key]) => {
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
    b.addEventListener('click', () => setTab(name));
    tabBar.append(b);
    return b;
  });
  function setTab(name: (typeof TABS)[number][0]): void {
    html.dataset.embedTab = name;
    tabButtons.forEach((b) => b.setAttribute('aria-selected', String(b.dataset.tab === name)));
  }
  setTab('view');
  root.insertBefore(tabBar, main);

  // ---------- Dialogs (keys, conventions, share: their own chunk) ----------
  let dialogs: Promise<Dialogs> | null = null;
  function toggleDialog(kind: DialogKind): void {
    dialogs ??= import('./dialogs').then((m) => m.createDialogs(root, lang()));
    void dialogs.then((d) => {
      d.setLang(lang());
      d.toggle(kind, kind === 'share' ? shareInfo() : undefined);
    });
  }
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

  // ---------- Showing a state ----------
  let controls: ControlsPanel | null = null;
  function rebuildControls(state: StoreState): void {
    controls?.dispose();
    controls = createControls(controlsBox, state.def, state.common.lang, {
      onChange: (name, value, live) => store.setControl(name, value, live),
    });
    controlsSection.hidden = controlsBox.querySelector('.ctl') === null;
    controls.sync(state.params);
  }

  function renderHeader(state: StoreState): void {
    const { def, common } = state;
    const l = common.lang;
    html.lang = l;
    html.dataset.theme = common.theme;
    html.classList.toggle('is-embed', common.embed);
    for (const { el, key, attr } of i18nNodes) {
      const s = t(key, l);
      if (attr) el.setAttribute(attr, s);
      else if (el.textContent !== s) el.textContent = s;
    }
    langSelect.value = l;
    themeSelect.value = common.theme;
    document.title = `${tr(def.title, l)} · ${t('appTitle', l)}`;
    menuList.replaceChildren();
    SCENES.forEach((s, i) => {
      const a = h('a', { href: `?scene=${s.id}`, 'data-scene': s.id, class: 'scene-link' });
      a.append(h('span', { class: 'scene-key', 'aria-hidden': 'true' }, String(i + 1)), ` ${tr(s.title, l)}`);
      a.title = tr(s.summary, l);
      if (s.id === def.id) a.setAttribute('aria-current', 'page');
      a.addEventListener('click', (e) => {
        if (e.ctrlKey || e.metaKey || e.shiftKey || e.button !== 0) return;
        e.preventDefault();
        store.setScene(s);
      });
      menuList.append(h('li', {}, a));
    });
    sceneTitle.textContent = tr(def.title, l);
    if (!viewMessage.hidden && viewMessage.dataset.key)
      viewMessage.textContent = t(viewMessage.dataset.key as UiKey, l);
    viewHint.textContent = common.embed ? t('embedWheelHint', l) : t('view3dHint', l);
    void noticeArea?.then((a) => a.setLang(l));
  }

  function renderStepBar(state: StoreState): void {
    const { def, common } = state;
    const n = def.steps.length;
    stepIndicator.textContent = `${t('stepOf', common.lang, { n: common.step, total: n })} · ${tr(def.steps[common.step - 1].title, common.lang)}`;
    prevButton.disabled = common.step <= 1;
    nextButton.disabled = common.step >= n;
    stepBar.hidden = n <= 1;
    stageStep.textContent = `${tr(def.title, common.lang)} · ${stepIndicator.textContent}`;
  }

  // ---------- Events ----------
  /** The theme to go back to when P turns the projector theme off. */
  let themeBeforeProjector: ThemeName =
    store.state.common.theme === 'projector' ? opts.defaultTheme : store.state.common.theme;
  function setTheme(theme: ThemeName): void {
    if (theme !== 'projector') themeBeforeProjector = theme;
    store.setTheme(theme);
  }
  const step = (): number => store.state.common.step;
  langSelect.addEventListener('change', () => store.setLang(langSelect.value as Lang));
  themeSelect.addEventListener('change', () => setTheme(themeSelect.value as ThemeName));
  convButton.addEventListener('click', () => toggleDialog('conventions'));
  helpButton.addEventListener('click', () => toggleDialog('help'));
  shareButton.addEventListener('click', () => toggleDialog('share'));
  prevButton.addEventListener('click', () => store.setStep(step() - 1));
  nextButton.addEventListener('click', () => store.setStep(step() + 1));
  blank.addEventListener('click', () => (blank.hidden = true));

  installPresenterKeys({
    blank,
    step: (n) => store.setStep(n),
    currentStep: step,
    stepCount: () => store.state.def.steps.length,
    projector: () => setTheme(store.state.common.theme === 'projector' ? themeBeforeProjector : 'projector'),
    help: () => toggleDialog('help'),
    stage: () => setStage(!stage),
    fullscreenTarget: () => left,
    scene: (i) => {
      if (i < SCENES.length) store.setScene(SCENES[i]);
    },
  });

  renderHeader(store.state);

  return {
    viewEl,
    scenePanel,
    derivation,
    readout,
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
      derivation.clear();
      side.scrollTop = 0;
      derivScroll.scrollTop = 0;
      readout.textContent = '';
      renderHeader(state);
      rebuildControls(state);
      renderStepBar(state);
    },
    render(state, change) {
      if (change.lang) rebuildControls(state);
      else controls?.sync(state.params);
      renderStepBar(state);
      if (change.lang || change.theme || change.embed) renderHeader(state);
    },
  };
}
