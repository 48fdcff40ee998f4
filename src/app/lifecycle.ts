/**
 * The scene lifecycle: loads a scene's module (its own chunk, once), mounts its view (view-mount.ts),
 * updates it with each state's `Snapshot` (snapshots.ts: the state with `module.model(state)`, built
 * ONCE per state), renders the derivation and the readout, shows an animation's live values
 * (live.ts), disposes it, and mounts it again with the same camera after an off-screen embed gave its
 * WebGL context back. three.js is reached only through src/render.
 */
import { webglAvailable, type Viewport } from '../render/viewport';
import type { Chrome } from './chrome';
import { katexReady } from './derivation';
import { t } from './i18n';
import { createLiveValues } from './live';
import { createSnapshots } from './snapshots';
import type { Change, Store, StoreState } from './store';
import { tr, type SceneContext, type SceneDefinition, type SceneModule, type Snapshot } from '../kit/types';
import { createViewMount } from './view-mount';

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
  let mountToken = 0;
  let showing: Promise<void> = Promise.resolve();

  const snapshots = createSnapshots(
    store,
    chrome,
    () => module,
    () => reducedMotion.matches,
  );
  const live = createLiveValues(store, snapshots, { loaded: () => module !== null, onLive: opts.onLive });
  const ctx: SceneContext = {
    setParams: (patch) => store.setParams(patch, true),
    setStep: (step) => store.setStep(step),
    announce(message) {
      chrome.readout.textContent = message;
    },
  };
  const view = createViewMount({
    store,
    chrome,
    live,
    ctx,
    snapshot: () => snapshots.current(),
    reducedMotion: () => reducedMotion.matches,
    shouldPause: opts.shouldPause,
    wheelZoom: opts.wheelZoom,
    canvasLabel,
  });

  /** The aria-live summary waits for the reader to pause. */
  let announceTimer: ReturnType<typeof setTimeout> | null = null;
  function announceSoon(): void {
    if (announceTimer !== null) clearTimeout(announceTimer);
    announceTimer = setTimeout(() => {
      announceTimer = null;
      snapshots.describe(snapshots.current());
    }, ANNOUNCE_DELAY_MS);
  }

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
  function markReady(token: number): void {
    if (token !== mountToken) return;
    const id = store.state.def.id;
    if (html.dataset.qlabReady === id) return;
    html.dataset.qlabReady = id;
    performance.mark(`qlab-ready:${id}`);
    chrome.derivation.warmUp();
  }

  function mountView(): void {
    if (!module || view.mounted || !hasWebgl || !opts.canMount()) return;
    const token = mountToken;
    view.mount(module, () => {
      if (token === mountToken) void katexReady.then(() => markReady(token));
    });
  }

  async function showScene(next: SceneDefinition): Promise<void> {
    const token = ++mountToken;
    delete html.dataset.qlabReady;
    view.unmount();
    view.forgetView();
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
    if (!hasWebgl) void katexReady.then(() => markReady(token));
  }

  reducedMotion.addEventListener('change', () => store.touch());
  if (!hasWebgl) chrome.showMessage('noWebgl');

  return {
    get viewport() {
      return view.viewport;
    },
    get module() {
      return module;
    },
    get mounted() {
      return view.mounted;
    },
    snapshot: () => snapshots.current(),
    displayed: () => live.shown ?? snapshots.current(),
    derive: (snap = snapshots.current()) => snapshots.derive(snap),
    shown: () => showing,
    mountView,
    unmountView: () => view.unmount(),
    update(state, change) {
      live.drop();
      if (change.scene) {
        showing = showScene(state.def);
        return;
      }
      if (change.theme) view.viewport?.setTheme(state.common.theme);
      if (change.lang) view.viewport?.canvas.setAttribute('aria-label', canvasLabel());
      try {
        view.deliver(snapshots.current());
      } catch (err) {
        console.error(err);
      }
    },
    render() {
      if (!module) return;
      snapshots.renderDerivation(snapshots.current());
      announceSoon();
    },
  };
}
