/**
 * The app shell: the page around the scenes. It reads the URL into a validated state, mounts the
 * scene through its lifecycle (`mount(host, state, ctx) -> { update, dispose }`), renders the
 * derivation panel and the generated controls, keeps the URL current (`history.replaceState`),
 * answers the embed protocol, and handles presenter keys, themes, languages, embedding and a lost
 * WebGL context. Data flows one way: URL / controls / messages -> `validate` -> state -> scene view
 * and derivation. Every string reaches the page through `textContent`.
 */
import { applyColorVariables, type ThemeName } from '../render/colors';
import { createViewport, webglAvailable, type Viewport } from '../render/viewport';
import { createControls, type ControlsPanel } from './controls';
import { createDerivationPanel, katexReady } from './derivation';
import type { DialogKind, Dialogs, ShareInfo } from './dialogs';
import { h } from './dom';
import { browserLang, t, type UiKey } from './i18n';
import type { NoticeArea } from './notices';
import {
  applyRaw,
  LANGS,
  paramsForMessage,
  parseQuery,
  serializeQuery,
  THEMES,
  validateParam,
  type Common,
  type Notice,
} from './params';
import { isEditingTarget, keyAction } from './presenter';
import { readIncoming, throttle, type StateMessage } from './protocol';
import { SCENES } from './registry';
import {
  tr,
  type Lang,
  type ParamValue,
  type SceneContext,
  type SceneDefinition,
  type SceneHandle,
  type SceneModule,
  type SceneState,
  type Snapshot,
  LIVE_THROTTLE_MS,
} from './types';

/** How long an embed may stay off-screen before it gives its WebGL context back. */
const RELEASE_AFTER_MS = 1500;
/** URL writes while dragging (browsers rate-limit history calls). */
const URL_THROTTLE_MS = 200;
/** `qlab:state` notifications to the host while something changes. */
const STATE_THROTTLE_MS = 150;
/** The aria-live summary waits for the user to pause. */
const ANNOUNCE_DELAY_MS = 700;

/** What the browser tests read (`window.__qlab`). */
interface QlabDebug {
  readonly frames: number;
  readonly scene: string;
  /** Whether the wheel zooms the view now (embeds: only after a click into the view). */
  readonly wheelZoom: boolean;
  /** Whether the scene's view is mounted (an off-screen embed gives its WebGL context back). */
  readonly mounted: boolean;
}

declare global {
  interface Window {
    __qlab?: QlabDebug;
  }
}

export function startShell(root: HTMLElement): void {
  const html = document.documentElement;
  if (SCENES.length === 0) {
    root.textContent = 'No scene is registered.';
    return;
  }
  const reducedMotionQuery = window.matchMedia('(prefers-reduced-motion: reduce)');
  const darkQuery = window.matchMedia('(prefers-color-scheme: dark)');
  const env = {
    defaultLang: browserLang(navigator.languages?.length ? navigator.languages : [navigator.language]),
    defaultTheme: (darkQuery.matches ? 'dark' : 'light') as ThemeName,
  };
  const parsed = parseQuery(location.search, SCENES, env);
  const embedded = window.parent !== window;
  const hasWebgl = webglAvailable();

  // The state: one source of truth.
  let def: SceneDefinition = SCENES.find((s) => s.id === parsed.sceneId) ?? SCENES[0];
  let params: Record<string, ParamValue> = parsed.params;
  let common: Common = {
    sceneId: parsed.sceneId,
    step: parsed.step,
    lang: parsed.lang,
    embed: parsed.embed,
    theme: parsed.theme,
  };
  let langGiven = parsed.langGiven;
  let themeGiven = parsed.themeGiven;
  /** The theme to go back to when P turns the projector theme off. */
  let themeBeforeProjector: ThemeName = common.theme === 'projector' ? env.defaultTheme : common.theme;

  let module: SceneModule | null = null;
  let handle: SceneHandle | null = null;
  let viewport: Viewport | null = null;
  let controls: ControlsPanel | null = null;
  let mountToken = 0;
  let onScreen = true;
  let releaseTimer: ReturnType<typeof setTimeout> | null = null;
  let savedCamera: { position: number[]; target: number[] } | null = null;
  let ready = false;
  const moduleCache = new Map<string, Promise<SceneModule>>();

  // ---------- The page ----------
  applyColorVariables(html);
  const i18nNodes: { el: HTMLElement; key: UiKey; attr?: string }[] = [];
  const tx = <E extends HTMLElement>(el: E, key: UiKey, attr?: string): E => {
    i18nNodes.push({ el, key, attr });
    return el;
  };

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

  const noticesEl = h('div', { class: 'notices', hidden: true });
  tx(noticesEl, 'noticesLabel', 'aria-label');
  noticesEl.setAttribute('role', 'region');
  // The notice area is its own chunk, loaded the first time there is something to say.
  let noticeArea: Promise<NoticeArea> | null = null;
  const notices = {
    add(list: readonly Notice[]): void {
      if (list.length === 0) return;
      noticeArea ??= import('./notices').then((m) => m.createNoticeArea(noticesEl, common.lang));
      void noticeArea.then((a) => {
        a.setLang(common.lang);
        a.add(list);
      });
    },
    setLang(lang: Lang): void {
      void noticeArea?.then((a) => a.setLang(lang));
    },
  };

  const viewEl = h('div', { class: 'view' });
  const viewMessage = h('p', { class: 'view-message', hidden: true });
  const viewHint = tx(h('p', { class: 'view-hint' }), 'view3dHint');
  const viewSection = h('section', { class: 'view-wrap' }, viewEl, viewMessage, viewHint);
  tx(viewSection, 'view3d', 'aria-label');
  viewEl.append(viewMessage);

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
  const blankHint = tx(h('p', { class: 'visually-hidden' }), 'blankHint');
  blank.append(blankHint);

  root.replaceChildren(header, noticesEl, main, blank);

  // The dialogs (keys, conventions, share) are their own chunk, loaded on first use.
  let dialogs: Promise<Dialogs> | null = null;
  function toggleDialog(kind: DialogKind, share?: ShareInfo): void {
    dialogs ??= import('./dialogs').then((m) => m.createDialogs(root, common.lang));
    void dialogs.then((d) => {
      d.setLang(common.lang);
      d.toggle(kind, share);
    });
  }

  // ---------- State ----------
  /** The state with the scene's model, built once per state (params and common are replaced, never mutated). */
  let cached: {
    params: unknown;
    common: Common;
    reduced: boolean;
    mod: SceneModule | null;
    snap: Snapshot;
  } | null = null;
  function sceneState(): Snapshot {
    const reduced = reducedMotionQuery.matches;
    if (
      cached &&
      cached.params === params &&
      cached.common === common &&
      cached.reduced === reduced &&
      cached.mod === module
    )
      return cached.snap;
    const state: SceneState = {
      params,
      step: common.step,
      lang: common.lang,
      theme: common.theme,
      reducedMotion: reduced,
      embed: common.embed,
    };
    let model: unknown = undefined;
    if (module?.model) {
      try {
        model = module.model(state);
      } catch (err) {
        console.error(err);
      }
    }
    const snap: Snapshot = { ...state, model };
    cached = { params, common, reduced, mod: module, snap };
    return snap;
  }

  function currentQuery(forShare = false): string {
    return serializeQuery(
      def,
      params,
      { ...common, embed: forShare ? false : common.embed },
      {
        includeLang: forShare || langGiven,
        includeTheme: themeGiven && !(forShare && common.theme === 'projector'),
      },
    );
  }

  const writeUrl = throttle(() => {
    const url = `${location.pathname}${currentQuery()}${location.hash}`;
    if (url !== `${location.pathname}${location.search}${location.hash}`) history.replaceState(null, '', url);
  }, URL_THROTTLE_MS);

  function stateMessage(): StateMessage {
    const derived = module ? safeDerive(module) : {};
    return {
      type: 'qlab:state',
      scene: def.id,
      params: { ...paramsForMessage(params), step: common.step, lang: common.lang, theme: common.theme },
      derived,
    };
  }

  function safeDerive(m: SceneModule, snap: Snapshot = sceneState()): Record<string, unknown> {
    try {
      return m.derive(snap);
    } catch (err) {
      console.error(err);
      return {};
    }
  }

  function post(target: MessageEventSource | Window | null, msg: unknown, origin: string): void {
    if (!target) return;
    try {
      (target as Window).postMessage(msg, origin);
    } catch {
      // A value that cannot be cloned (a scene bug): send its JSON copy instead.
      try {
        (target as Window).postMessage(JSON.parse(JSON.stringify(msg)), origin);
      } catch {
        /* the host went away */
      }
    }
  }

  /** The last state told to the host: a change notification is sent only when something changed. */
  let lastNotified = '';
  const notifyHost = throttle(() => {
    if (!embedded || !ready) return;
    const key = `${def.id}${currentQuery()}`;
    if (key === lastNotified) return;
    lastNotified = key;
    post(window.parent, stateMessage(), '*');
  }, STATE_THROTTLE_MS);

  let announceTimer: ReturnType<typeof setTimeout> | null = null;
  function announceSoon(): void {
    if (announceTimer !== null) clearTimeout(announceTimer);
    announceTimer = setTimeout(() => {
      announceTimer = null;
      if (!module) return;
      try {
        readout.textContent = module.describe(sceneState());
      } catch (err) {
        console.error(err);
      }
    }, ANNOUNCE_DELAY_MS);
  }

  /** After any change of params / step / lang / theme: update everything that shows the state. */
  function refresh(opts: { live?: boolean; chrome?: boolean } = {}): void {
    liveParams = null;
    const s = sceneState();
    if (handle) {
      try {
        handle.update(s);
      } catch (err) {
        console.error(err);
      }
    }
    if (module) {
      try {
        derivation.render(module.derivation(s), common.lang);
      } catch (err) {
        console.error(err);
      }
    }
    controls?.sync(params);
    renderStepBar();
    if (opts.chrome) renderChrome();
    if (opts.live) writeUrl();
    else {
      writeUrl();
      writeUrl.flush();
    }
    notifyHost();
    announceSoon();
  }

  function setScene(next: SceneDefinition): void {
    if (next.id === def.id) return;
    void showScene(next, { fresh: true });
  }

  function setStep(step: number): void {
    const n = Math.max(1, Math.min(def.steps.length, Math.round(step)));
    if (n === common.step) return;
    common = { ...common, step: n };
    refresh();
  }

  function setLang(lang: Lang): void {
    langGiven = true;
    if (lang === common.lang) return;
    common = { ...common, lang };
    rebuildControls();
    refresh({ chrome: true });
  }

  function setTheme(theme: ThemeName): void {
    themeGiven = true;
    if (theme === common.theme) return;
    if (theme !== 'projector') themeBeforeProjector = theme;
    common = { ...common, theme };
    viewport?.setTheme(theme);
    refresh({ chrome: true });
  }

  /** Applies validated raw values (URL names) from a message or popstate. */
  async function applyExternal(raw: ReadonlyMap<string, unknown>): Promise<void> {
    const found: Notice[] = [];
    const out = applyRaw(SCENES, { common, params }, raw, found);
    notices.add(found);
    if (raw.has('lang') && out.common.lang !== common.lang) langGiven = true;
    if (raw.has('theme') && out.common.theme !== common.theme) themeGiven = true;
    const sceneChanged = out.def.id !== def.id;
    const langChanged = out.common.lang !== common.lang;
    const themeChanged = out.common.theme !== common.theme;
    const embedChanged = out.common.embed !== common.embed;
    params = out.params;
    common = out.common;
    if (sceneChanged) {
      await showScene(out.def, { fresh: false });
      return;
    }
    if (themeChanged) viewport?.setTheme(common.theme);
    if (embedChanged) applyEmbed();
    if (langChanged) rebuildControls();
    refresh({ chrome: langChanged || themeChanged });
  }

  /** Values of the frame on screen while a scene animates (`ctx.live`); never stored or written to the URL. */
  let liveParams: Record<string, ParamValue> | null = null;
  const renderLive = throttle(() => {
    if (!module) return;
    const base = sceneState();
    const shown: Snapshot = liveParams
      ? { ...base, params: liveParams, model: module.model?.({ ...base, params: liveParams }) }
      : base;
    try {
      derivation.render(module.derivation(shown), common.lang);
    } catch (err) {
      console.error(err);
    }
    if (embedded && ready)
      post(
        window.parent,
        {
          ...stateMessage(),
          params: {
            ...paramsForMessage(shown.params),
            step: common.step,
            lang: common.lang,
            theme: common.theme,
          },
          derived: safeDerive(module, shown),
        },
        '*',
      );
  }, LIVE_THROTTLE_MS);

  const ctx: SceneContext = {
    setParams(patch) {
      const found: Notice[] = [];
      const next = { ...params };
      for (const [name, value] of Object.entries(patch)) {
        const spec = Object.prototype.hasOwnProperty.call(def.params, name) ? def.params[name] : undefined;
        if (!spec) continue;
        const r = validateParam(name, spec, value);
        if (r.notice) found.push(r.notice);
        if (r.ok) next[name] = r.value;
      }
      notices.add(found);
      params = next;
      refresh({ live: true });
    },
    live(patch) {
      liveParams = patch ? ({ ...params, ...patch } as Record<string, ParamValue>) : null;
      renderLive();
    },
    setStep,
    announce(message) {
      readout.textContent = message;
    },
  };

  // ---------- Mounting ----------
  function loadModule(d: SceneDefinition): Promise<SceneModule> {
    let p = moduleCache.get(d.id);
    if (!p) {
      p = d.load();
      moduleCache.set(d.id, p);
      p.catch(() => moduleCache.delete(d.id));
    }
    return p;
  }

  function showMessage(key: UiKey | null): void {
    viewMessage.hidden = key === null;
    viewMessage.dataset.key = key ?? '';
    if (key) viewMessage.textContent = t(key, common.lang);
  }

  function mountView(): void {
    if (!module || handle || !hasWebgl) return;
    if (common.embed && !onScreen) return;
    const token = mountToken;
    try {
      viewport = createViewport(viewEl, { theme: common.theme, wheelZoom: !common.embed });
      viewport.canvas.setAttribute(
        'aria-label',
        `${t('view3d', common.lang)}: ${tr(def.title, common.lang)}`,
      );
      const canvas = viewport.canvas;
      canvas.addEventListener('webglcontextlost', () => {
        if (viewport?.canvas === canvas) showMessage('contextLost');
      });
      canvas.addEventListener('webglcontextrestored', () => {
        if (viewport?.canvas !== canvas) return;
        showMessage(null);
        handle?.update(sceneState());
        viewport?.requestRender();
      });
      if (savedCamera) {
        viewport.camera.position.fromArray(savedCamera.position);
        viewport.controls.target.fromArray(savedCamera.target);
        viewport.controls.update();
      }
      handle = module.mount({ viewport, panel: scenePanel }, sceneState(), ctx);
      viewport.setPaused(shouldPause());
      viewport.requestRender();
    } catch (err) {
      console.error(err);
      showMessage('loadFailed');
      return;
    }
    const vp = viewport;
    const waitFirstFrame = (): void => {
      if (token !== mountToken || viewport !== vp) return;
      if (vp.frameCount > 0) {
        void katexReady.then(() => {
          if (token === mountToken) markReady();
        });
        return;
      }
      requestAnimationFrame(waitFirstFrame);
    };
    waitFirstFrame();
  }

  /** The scene is mounted, its first frame drawn and its formulas typeset (the tests wait for this). */
  function markReady(): void {
    if (html.dataset.qlabReady === def.id) return;
    html.dataset.qlabReady = def.id;
    performance.mark(`qlab-ready:${def.id}`);
  }

  function unmountView(): void {
    if (viewport) {
      savedCamera = {
        position: viewport.camera.position.toArray(),
        target: viewport.controls.target.toArray(),
      };
    }
    try {
      handle?.dispose();
    } catch (err) {
      console.error(err);
    }
    handle = null;
    // Forget the viewport before disposing it: its forced context loss is not a lost context.
    const vp = viewport;
    viewport = null;
    vp?.dispose();
    scenePanel.replaceChildren();
  }

  function rebuildControls(): void {
    controls?.dispose();
    controls = createControls(controlsBox, def, common.lang, {
      onChange(name, value, live) {
        const spec = def.params[name];
        const r = validateParam(name, spec, value);
        if (!r.ok) return;
        params = { ...params, [name]: r.value };
        refresh({ live });
      },
    });
    controlsSection.hidden = controlsBox.querySelector('.ctl') === null;
    controls.sync(params);
  }

  async function showScene(next: SceneDefinition, opts: { fresh: boolean }): Promise<void> {
    const token = ++mountToken;
    delete html.dataset.qlabReady;
    unmountView();
    savedCamera = null;
    derivation.clear();
    if (opts.fresh) {
      params = applyRaw(SCENES, { common, params }, new Map([['scene', next.id]]), []).params;
      common = { ...common, sceneId: next.id, step: 1 };
    }
    def = next;
    common = { ...common, sceneId: next.id };
    side.scrollTop = 0;
    derivScroll.scrollTop = 0;
    module = null;
    readout.textContent = '';
    renderChrome();
    rebuildControls();
    renderStepBar();
    showMessage(hasWebgl ? 'loading' : 'noWebgl');
    let m: SceneModule;
    try {
      m = await loadModule(next);
    } catch (err) {
      if (token !== mountToken) return;
      console.error(err);
      showMessage('loadFailed');
      return;
    }
    if (token !== mountToken) return;
    module = m;
    showMessage(hasWebgl ? null : 'noWebgl');
    refresh();
    mountView();
    if (!hasWebgl) void katexReady.then(() => token === mountToken && markReady());
    if (opts.fresh) history.pushState(null, '', `${location.pathname}${currentQuery()}`);
  }

  // ---------- Chrome ----------
  function renderChrome(): void {
    const lang = common.lang;
    html.lang = lang;
    html.dataset.theme = common.theme;
    html.classList.toggle('is-embed', common.embed);
    for (const { el, key, attr } of i18nNodes) {
      const s = t(key, lang);
      if (attr) el.setAttribute(attr, s);
      else if (el.textContent !== s) el.textContent = s;
    }
    langSelect.value = lang;
    themeSelect.value = common.theme;
    document.title = `${tr(def.title, lang)} · ${t('appTitle', lang)}`;
    menuList.replaceChildren();
    SCENES.forEach((s, i) => {
      const a = h('a', { href: `?scene=${s.id}`, 'data-scene': s.id, class: 'scene-link' });
      a.append(
        h('span', { class: 'scene-key', 'aria-hidden': 'true' }, String(i + 1)),
        ` ${tr(s.title, lang)}`,
      );
      a.title = tr(s.summary, lang);
      if (s.id === def.id) a.setAttribute('aria-current', 'page');
      a.addEventListener('click', (e) => {
        if (e.ctrlKey || e.metaKey || e.shiftKey || e.button !== 0) return;
        e.preventDefault();
        setScene(s);
      });
      menuList.append(h('li', {}, a));
    });
    sceneTitle.textContent = tr(def.title, lang);
    if (!viewMessage.hidden && viewMessage.dataset.key)
      viewMessage.textContent = t(viewMessage.dataset.key as UiKey, lang);
    viewHint.textContent = common.embed ? t('embedWheelHint', lang) : t('view3dHint', lang);
    notices.setLang(lang);
    if (viewport) viewport.canvas.setAttribute('aria-label', `${t('view3d', lang)}: ${tr(def.title, lang)}`);
  }

  function renderStepBar(): void {
    const n = def.steps.length;
    const lang = common.lang;
    stepIndicator.textContent = `${t('stepOf', lang, { n: common.step, total: n })} · ${tr(def.steps[common.step - 1].title, lang)}`;
    prevButton.disabled = common.step <= 1;
    nextButton.disabled = common.step >= n;
    stepBar.hidden = n <= 1;
  }

  // ---------- Embedding, visibility ----------
  function applyEmbed(): void {
    html.classList.toggle('is-embed', common.embed);
    viewport?.setWheelZoom(!common.embed);
  }

  /**
   * Paused while the page is hidden; an embed also pauses off-screen (and soon gives its context
   * back). A full page keeps drawing a view scrolled out of sight, so that a scene switched to while
   * the view is scrolled away still draws its first frame.
   */
  function shouldPause(): boolean {
    return document.hidden || (common.embed && !onScreen);
  }

  function updatePaused(): void {
    viewport?.setPaused(shouldPause());
    if (!common.embed) return;
    if (!onScreen || document.hidden) {
      if (releaseTimer === null && handle) {
        releaseTimer = setTimeout(() => {
          releaseTimer = null;
          if (!onScreen || document.hidden) unmountView();
        }, RELEASE_AFTER_MS);
      }
    } else {
      if (releaseTimer !== null) clearTimeout(releaseTimer);
      releaseTimer = null;
      if (!handle) mountView();
    }
  }

  const io = new IntersectionObserver((entries) => {
    const last = entries[entries.length - 1];
    onScreen = last.isIntersecting;
    updatePaused();
  });
  io.observe(viewEl);
  document.addEventListener('visibilitychange', updatePaused);

  // The wheel zooms an embed only after a click into the view, until the pointer leaves it.
  viewEl.addEventListener('pointerdown', () => {
    if (common.embed) viewport?.setWheelZoom(true);
  });
  viewEl.addEventListener('pointerleave', () => {
    if (common.embed) viewport?.setWheelZoom(false);
  });

  let lastHeight = -1;
  const postResize = (): void => {
    if (!embedded) return;
    const height = Math.ceil(document.documentElement.scrollHeight);
    if (height === lastHeight) return;
    lastHeight = height;
    post(window.parent, { type: 'qlab:resize', height }, '*');
  };
  new ResizeObserver(postResize).observe(document.body);

  // ---------- Events ----------
  langSelect.addEventListener('change', () => setLang(langSelect.value as Lang));
  themeSelect.addEventListener('change', () => setTheme(themeSelect.value as ThemeName));
  convButton.addEventListener('click', () => toggleDialog('conventions'));
  helpButton.addEventListener('click', () => toggleDialog('help'));
  shareButton.addEventListener('click', () => {
    const url = `${location.origin}${location.pathname}${currentQuery(true)}`;
    const title = `${t('appTitle', common.lang)}: ${tr(def.title, common.lang)}`.replace(
      /[&<>"]/g,
      (c) => `&#${c.charCodeAt(0)};`,
    );
    const iframe = `<iframe src="${url.replace(/&/g, '&amp;')}&amp;embed=1" title="${title}" width="800" height="520" style="border:0; max-width:100%" loading="lazy" allow="fullscreen"></iframe>`;
    toggleDialog('share', { url, iframe });
  });
  prevButton.addEventListener('click', () => setStep(common.step - 1));
  nextButton.addEventListener('click', () => setStep(common.step + 1));
  blank.addEventListener('click', () => (blank.hidden = true));

  reducedMotionQuery.addEventListener('change', () => refresh());

  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented) return;
    if (!blank.hidden && (e.key === 'b' || e.key === 'B' || e.key === '.' || e.key === 'Escape')) {
      blank.hidden = true;
      e.preventDefault();
      return;
    }
    if (isEditingTarget(e.target, e.key)) return;
    const action = keyAction(e);
    if (!action) return;
    e.preventDefault();
    switch (action.type) {
      case 'next':
        setStep(common.step + 1);
        break;
      case 'prev':
        setStep(common.step - 1);
        break;
      case 'first':
        setStep(1);
        break;
      case 'last':
        setStep(def.steps.length);
        break;
      case 'fullscreen':
        if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
        else void document.documentElement.requestFullscreen?.().catch(() => undefined);
        break;
      case 'blank':
        blank.hidden = !blank.hidden;
        break;
      case 'projector':
        setTheme(common.theme === 'projector' ? themeBeforeProjector : 'projector');
        break;
      case 'help':
        toggleDialog('help');
        break;
      case 'scene':
        if (action.index < SCENES.length) setScene(SCENES[action.index]);
        break;
    }
  });

  window.addEventListener('popstate', () => {
    const p = parseQuery(location.search, SCENES, { defaultLang: common.lang, defaultTheme: common.theme });
    const raw = new Map<string, unknown>([
      ['scene', p.sceneId],
      ['step', p.step],
      ['lang', p.lang],
      ['theme', p.theme],
      ...Object.entries(p.params),
    ]);
    void applyExternal(raw);
  });

  let queue: Promise<void> = Promise.resolve();
  window.addEventListener('message', (e: MessageEvent) => {
    // Our own outgoing messages (a page posting to itself) and foreign shapes are ignored.
    const msg = readIncoming(e.data);
    if (!msg) return;
    const source = e.source ?? (e.origin === location.origin ? window : null);
    const origin = e.origin && e.origin !== 'null' ? e.origin : '*';
    queue = queue
      .then(async () => {
        await readyPromise;
        if (msg.type === 'qlab:set-state') await applyExternal(msg.params);
        const reply = stateMessage();
        if (msg.id !== undefined) reply.id = msg.id;
        post(source, reply, origin);
        // The host has just been told this state: no second, throttled notification of it.
        if (embedded && source === window.parent) lastNotified = `${def.id}${currentQuery()}`;
      })
      .catch((err) => console.error(err));
  });

  // ---------- Start ----------
  Object.defineProperty(window, '__qlab', {
    configurable: true,
    value: {
      get frames() {
        return viewport?.frameCount ?? 0;
      },
      get scene() {
        return def.id;
      },
      get wheelZoom() {
        return viewport?.controls.enableZoom ?? false;
      },
      get mounted() {
        return handle !== null;
      },
    } satisfies QlabDebug,
  });

  applyEmbed();
  renderChrome();
  if (!hasWebgl) showMessage('noWebgl');
  notices.add(parsed.notices);
  const readyPromise = showScene(def, { fresh: false }).then(() => {
    ready = true;
    history.replaceState(null, '', `${location.pathname}${currentQuery()}${location.hash}`);
    const readyMsg = { type: 'qlab:ready', scene: def.id };
    if (embedded) post(window.parent, readyMsg, '*');
    post(window, readyMsg, location.origin);
    lastNotified = `${def.id}${currentQuery()}`;
    postResize();
  });
}
