/**
 * The scene's `Snapshot`s: the store's state as the scene sees it (`SceneState`) with
 * `module.model(state)`, built ONCE per state (cached by the state's identity, the module and reduced
 * motion), and the scene's pure functions run on them with their errors caught: `derive`, and the
 * derivation and readout shown in the side panel. A scene bug is logged, never thrown at the shell.
 */
import type { AnyParams, SceneModule, SceneState, Snapshot } from '../kit/types';
import type { Chrome } from './chrome';
import type { Store } from './store';

export interface Snapshots {
  /** The current state with its model (cached per state). */
  current(): Snapshot;
  /** The current state with other parameters (an animation's frame), with its model; not cached. */
  withParams(params: AnyParams): Snapshot;
  /** `derive` of a snapshot; {} when no module is loaded or when it throws. */
  derive(snap: Snapshot): Record<string, unknown>;
  /** The derivation panel shows a snapshot (`live`: an animation's frame). */
  renderDerivation(snap: Snapshot, live?: boolean): void;
  /** The readout says a snapshot (`describe`), written only when it changes. */
  describe(snap: Snapshot): void;
}

export function createSnapshots(
  store: Store,
  chrome: Chrome,
  module: () => SceneModule | null,
  reducedMotion: () => boolean,
): Snapshots {
  let cached: {
    params: unknown;
    common: unknown;
    reduced: boolean;
    mod: SceneModule | null;
    snap: Snapshot;
  } | null = null;

  function stateOf(params: AnyParams): SceneState {
    const { common } = store.state;
    return {
      params,
      step: common.step,
      lang: common.lang,
      theme: common.theme,
      reducedMotion: reducedMotion(),
      embed: common.embed,
    };
  }
  function withModel(state: SceneState): Snapshot {
    let model: unknown = undefined;
    try {
      model = module()?.model(state);
    } catch (err) {
      console.error(err);
    }
    return { ...state, model };
  }
  /** Runs one of the module's functions; a throw is logged and gives `fallback`. */
  function run<T>(fn: (m: SceneModule) => T, fallback: T): T {
    const m = module();
    if (!m) return fallback;
    try {
      return fn(m);
    } catch (err) {
      console.error(err);
      return fallback;
    }
  }

  return {
    current() {
      const { params, common } = store.state;
      const reduced = reducedMotion();
      const mod = module();
      const c = cached;
      if (c && c.params === params && c.common === common && c.reduced === reduced && c.mod === mod)
        return c.snap;
      const snap = withModel(stateOf(params));
      cached = { params, common, reduced, mod, snap };
      return snap;
    },
    withParams: (params) => withModel(stateOf(params)),
    derive: (snap) => run((m) => m.derive(snap), {}),
    renderDerivation(snap, live = false) {
      run((m) => chrome.derivation.render(m.derivation(snap), snap.lang, live), undefined);
    },
    describe(snap) {
      const text = run((m) => m.describe(snap), null);
      if (text !== null && chrome.readout.textContent !== text) chrome.readout.textContent = text;
    },
  };
}
