/**
 * The scene lifecycle: loads a scene's module (its own chunk, once), builds the `Snapshot` (the
 * state with `module.model(state)`, built ONCE per state), mounts the view, updates it, renders the
 * derivation and the readout, shows an animation's live values (`ctx.live`), disposes it, and
 * mounts it again with the same camera after an off-screen embed gave its WebGL context back.
 * three.js is reached only through src/render.
 */
import { createViewport, webglAvailable, type Viewport, type ViewState } from '../render/viewport';
import type { Chrome } from './chrome';
import { katexReady } from './derivation';
import { t } from './i18n';
import type { Change, Store, StoreState } from './store';
import {
  LIVE_THROTTLE_MS,
  tr,
  type AnyParams,
  type ParamValue,
  type SceneContext,
  type SceneDefinition,
  type SceneHandle,
  type SceneModule,
  type SceneState,
  type Snapshot,
} from '../kit/types';
import { createMotionClock } from '../kit/motion';
import { sceneChange } from './scene-change';

/** The aria-live summary waits for the reader to pause. */
const ANNOUNCE_DELAY_MS = 700;

export interface LifecycleOptions {
  /** Whether the view may be mounted now (an off-screen embed waits). */
  canMount(): boolean;
  /** Whether rendering is paused now (hidden page, off-screen embed). */
  shouldPause(): boolean;
  /** An animation's live values changed (throttled): the embed side tells the host. */
  onLive(shown: Snapshot): void;
  /** Wheel zoom at mount (embeds: off until the reader clicks into the view). */
  wheelZoom(): boolean;
}

export interface Lifecycle {
  readonly viewport: Viewport | null;
  readonly module: SceneModule | null;
  /** Whether the scene's view is mounted. */
  readonly mounted: boolean;
  /** The current state with its model (cached per state). */
  snapshot(): Snapshot;
  /** What is shown now: during an animation the live frame's values (`ctx.live`), else `snapshot()`. */
  displayed(): Snapshot;
  /** `derive` of a snapshot (the current one by default); {} when none or when it throws. */
  derive(snap?: Snapshot): Record<string, unknown>;
  /** Resolves when the latest scene shown has loaded (or failed). */
  shown(): Promise<void>;
  mountView(): void;
  unmountView(): void;
  /** Store phase 1. */
  update(state: StoreState, change: Change): void;
  /** Store phase 2 (after the chrome's). */
  render(state: StoreState, change: Change): void;
}

export function createLifecycle(store: Store, chrome: Chrome, opts: LifecycleOptions): Lifecycle {
  const html = document.documentElement;
  const hasWebgl = webglAvailable();
  const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)');
  const moduleCache = new Map<string, Promise<SceneModule>>();
  let module: SceneModule | null = null;
  let handle: SceneHandle | null = null;
  let motion: ReturnType<typeof createMotionClock<AnyParams, Snapshot>> | null = null;
  /** The snapshot the handle was given last (what `SceneChange` is measured from). */
  let delivered: Snapshot | null = null;
  /** Gives the mounted scene a snapshot, with what changed since the one it had. */
  function deliver(next: Snapshot): void {
    if (!handle) return;
    const change = sceneChange(delivered, next);
    delivered = next;
    handle.update(next, change);
  }
  let viewport: Viewport | null = null;
  let mountToken = 0;
  let savedView: ViewState | null = null;
  let showing: Promise<void> = Promise.resolve();

  // ---------- The snapshot: the model built once per state ----------
  let cached: {
    params: unknown;
    common: unknown;
    reduced: boolean;
    mod: SceneModule | null;
    snap: Snapshot;
  } | null = null;
  function stateOf(params: Readonly<Record<string, ParamValue>>): SceneState {
    const { common } = store.state;
    return {
      params,
      step: common.step,
      lang: common.lang,
      theme: common.theme,
      reducedMotion: reducedMotion.matches,
      embed: common.embed,
    };
  }
  function withModel(state: SceneState): Snapshot {
    let model: unknown = undefined;
    try {
      model = module?.model(state);
    } catch (err) {
      console.error(err);
    }
    return { ...state, model };
  }
  function snapshot(): Snapshot {
    const { params, common } = store.state;
    const reduced = reducedMotion.matches;
    const c = cached;
    if (c && c.params === params && c.common === common && c.reduced === reduced && c.mod === module)
      return c.snap;
    const snap = withModel(stateOf(params));
    cached = { params, common, reduced, mod: module, snap };
    return snap;
  }
  function derive(snap: Snapshot = snapshot()): Record<string, unknown> {
    if (!module) return {};
    try {
      return module.derive(snap);
    } catch (err) {
      console.error(err);
      return {};
    }
  }

  // ---------- Derivation, readout, live values ----------
  function renderDerivation(snap: Snapshot, live = false): void {
    if (!module) return;
    try {
      chrome.derivation.render(module.derivation(snap), snap.lang, live);
    } catch (err) {
      console.error(err);
    }
  }
  function describe(snap: Snapshot): void {
    if (!module) return;
    try {
      const text = module.describe(snap);
      if (chrome.readout.textContent !== text) chrome.readout.textContent = text;
    } catch (err) {
      console.error(err);
    }
  }
  let announceTimer: ReturnType<typeof setTimeout> | null = null;
  function announceSoon(): void {
    if (announceTimer !== null) clearTimeout(announceTimer);
    announceTimer = setTimeout(() => {
      announceTimer = null;
      describe(snapshot());
    }, ANNOUNCE_DELAY_MS);
  }

  /** Values of the frame on screen while a scene animates (`ctx.live`); never stored or written to the URL. */
  let liveParams: Record<string, ParamValue> | null = null;
  /**
   * What the derivation, readout and `qlab:state` show now: the live frame's values, else the state.
   * Built at the live tick (the scene's panel gets the same snapshot).
   */
  let liveSnap: Snapshot | null = null;
  /** When the last live tick was (performance.now()). */
  let lastLiveMs = -Infinity;
  function showLive(): void {
    if (!module) return;
    const shown = liveSnap ?? snapshot();
    renderDerivation(shown, liveSnap !== null);
    describe(shown);
    opts.onLive(shown);
  }
  /**
   * The live tick, the one throttle of an animation's values: the motion clock calls this every frame;
   * at most every LIVE_THROTTLE_MS (measured on the frames, so a tick lands in the frame that made it,
   * with the scene's own panel and labels: one layout and paint) the frame's snapshot is built once
   * and shown. `null` (the motion ended or stopped) goes back to the stored state at once.
   */
  function live(patch: Readonly<Record<string, ParamValue>> | null): Snapshot | null {
    if (patch === null) {
      if (liveSnap === null && liveParams === null) return null;
      liveParams = null;
      liveSnap = null;
      lastLiveMs = -Infinity;
      showLive();
      return null;
    }
    const now = performance.now();
    if (now - lastLiveMs < LIVE_THROTTLE_MS) return null;
    lastLiveMs = now;
    liveParams = { ...store.state.params, ...patch };
    liveSnap = module ? withModel(stateOf(liveParams)) : null;
    showLive();
    return liveSnap;
  }

  const ctx: SceneContext = {
    setParams: (patch) => store.setParams(patch, true),
    live,
    setStep: (step) => store.setStep(step),
    announce(message) {
      chrome.readout.textContent = message;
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

  function canvasLabel(): string {
    const { def, common } = store.state;
    return `${t('view3d', common.lang)}: ${tr(def.title, common.lang)}`;
  }

  /** The scene is mounted, its first frame drawn and its formulas typeset (the tests wait for this). */
  function markReady(): void {
    const id = store.state.def.id;
    if (html.dataset.qlabReady === id) return;
    html.dataset.qlabReady = id;
    performance.mark(`qlab-ready:${id}`);
  }

  function mountView(): void {
    if (!module || handle || !hasWebgl || !opts.canMount()) return;
    const token = mountToken;
    const m = module;
    try {
      const vp = createViewport(chrome.viewEl, {
        theme: store.state.common.theme,
        wheelZoom: opts.wheelZoom(),
      });
      viewport = vp;
      vp.canvas.setAttribute('aria-label', canvasLabel());
      vp.canvas.addEventListener('webglcontextlost', () => {
        if (viewport === vp) chrome.showMessage('contextLost');
      });
      vp.canvas.addEventListener('webglcontextrestored', () => {
        if (viewport !== vp) return;
        chrome.showMessage(null);
        deliver(snapshot());
        vp.requestRender();
      });
      if (savedView) vp.setView(savedView);
      motion = createMotionClock<AnyParams, Snapshot>({
        animate: (cb) => vp.animate(cb),
        reducedMotion: () => reducedMotion.matches,
        live,
        commit(patch) {
          store.setParams(patch, true);
          // A commit that changed nothing (the motion ended where the state is) delivers no update:
          // the live values give way here.
          if (liveSnap !== null) live(null);
        },
      });
      const first = snapshot();
      delivered = first;
      handle = m.mount({ viewport: vp, panel: chrome.scenePanel, motion }, first, ctx);
      vp.setPaused(opts.shouldPause());
      vp.requestRender();
    } catch (err) {
      console.error(err);
      chrome.showMessage('loadFailed');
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

  function unmountView(): void {
    if (viewport) savedView = viewport.getView();
    motion?.dispose();
    motion = null;
    delivered = null;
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
    chrome.scenePanel.replaceChildren();
  }

  async function showScene(next: SceneDefinition): Promise<void> {
    const token = ++mountToken;
    delete html.dataset.qlabReady;
    unmountView();
    savedView = null;
    module = null;
    chrome.resetForScene(store.state);
    chrome.showMessage(hasWebgl ? 'loading' : 'noWebgl');
    let m: SceneModule;
    try {
      m = await loadModule(next);
    } catch (err) {
      if (token !== mountToken) return;
      console.error(err);
      chrome.showMessage('loadFailed');
      return;
    }
    if (token !== mountToken) return;
    module = m;
    chrome.showMessage(hasWebgl ? null : 'noWebgl');
    store.touch();
    mountView();
    if (!hasWebgl) void katexReady.then(() => token === mountToken && markReady());
  }

  reducedMotion.addEventListener('change', () => store.touch());
  if (!hasWebgl) chrome.showMessage('noWebgl');

  return {
    get viewport() {
      return viewport;
    },
    get module() {
      return module;
    },
    get mounted() {
      return handle !== null;
    },
    snapshot,
    displayed: () => liveSnap ?? snapshot(),
    derive,
    shown: () => showing,
    mountView,
    unmountView,
    update(state, change) {
      liveParams = null;
      liveSnap = null;
      lastLiveMs = -Infinity;
      if (change.scene) {
        showing = showScene(state.def);
        return;
      }
      if (change.theme) viewport?.setTheme(state.common.theme);
      if (change.lang) viewport?.canvas.setAttribute('aria-label', canvasLabel());
      if (!handle) return;
      try {
        deliver(snapshot());
      } catch (err) {
        console.error(err);
      }
    },
    render() {
      if (!module) return;
      renderDerivation(snapshot());
      announceSoon();
    },
  };
}
