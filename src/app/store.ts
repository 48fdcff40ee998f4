/**
 * The shell's store: the one source of truth for what the page shows (the scene, its validated
 * parameters, the step, language, theme, embed flag), the URL kept in step with it, and the single
 * rule for changes that arrive while the page is being refreshed. Pure: no DOM, no three.js; the
 * history is an injected sink, so the unit tests run it in Node.
 *
 * Every change goes through `commit`: the new state is set, then the shell is told in two phases,
 * `update` (the scene's view) and `render` (derivation, controls, URL, host). A change asked for
 * during either phase (a scene's `update` calling `ctx.setParams`, say) is QUEUED and applied right
 * after the phase, and `update` runs again with it; `render` runs once, with the final state. So no
 * scene needs a guard of its own, and nothing is ever rendered from a stale state. The state and the
 * pure steps that make the next one (validation included) are in store-state.ts.
 */
import { serializeQuery, type Notice, type PageOptions, type ParsedQuery } from './params';
import { throttle } from '../kit/throttle';
import {
  chosen,
  merge,
  NO_CHANGE,
  restore,
  setControl,
  setParams,
  setRaw,
  setScene,
  setStep,
  type Change,
  type Mutation,
  type StoreState,
  withPage,
} from './store-state';
import type { Lang, ParamValue, SceneDefinition } from '../kit/types';
import type { ThemeName } from '../render/colors';

export { initialState, NO_CHANGE, type Change, type StoreState } from './store-state';

/** URL writes while dragging (browsers rate-limit history calls). */
export const URL_THROTTLE_MS = 200;
/** Queued changes that keep queueing more are cut off after this many rounds (a scene bug). */
const MAX_ROUNDS = 20;

export interface StoreSinks {
  /** Phase 1: the scene's view follows the state (may ask for more changes: they are queued). */
  update(state: StoreState, change: Change): void;
  /** Phase 2, once per settled state: everything else that shows it. */
  render(state: StoreState, change: Change): void;
  /** Inputs that were ignored or corrected, to show as notices. */
  notices(list: readonly Notice[]): void;
  /** Writes the URL's query (`history.replaceState`, or `pushState` for a new entry). */
  writeUrl(query: string, push: boolean): void;
}

export interface Store {
  readonly state: StoreState;
  /** True while a commit is being delivered (changes asked for now are queued). */
  readonly busy: boolean;
  /** A scene's own change (`ctx.setParams`): validated, unknown names skipped, bad values said. */
  setParams(patch: Readonly<Record<string, unknown>>, live?: boolean): void;
  /** A control's value: applied only when valid (the control shows the reader's input as typed). */
  setControl(name: string, value: ParamValue, live: boolean): void;
  setStep(step: number): void;
  setLang(lang: Lang): void;
  setTheme(theme: ThemeName): void;
  /** The reader picks another scene (keys, menu): its defaults, step 1 and step 1's preset. */
  setScene(def: SceneDefinition): void;
  /** Raw values by URL name (a `qlab:set-state` message), validated as the URL is. */
  applyRaw(raw: ReadonlyMap<string, unknown>): void;
  /** A history entry's state (back / forward), as `parseQuery` validated it. */
  restore(parsed: ParsedQuery): void;
  /** Sets or clears a page option (`layout=stage`): the URL follows; nothing is shown again. */
  setPage(name: keyof PageOptions, on: boolean): void;
  /** Delivers the current state again (a module arrived, reduced motion changed). */
  touch(change?: Partial<Change>): void;
  /** The state's query string; `forShare`: without embed and without the projector theme. */
  query(forShare?: boolean): string;
}

export function createStore(
  scenes: readonly SceneDefinition[],
  initial: StoreState,
  sinks: StoreSinks,
): Store {
  let state = initial;
  let busy = false;
  const queue: Mutation[] = [];

  function query(forShare = false): string {
    const { def, params, common, langGiven, themeGiven, page } = state;
    return serializeQuery(
      def,
      params,
      { ...common, embed: forShare ? false : common.embed },
      {
        includeLang: forShare || langGiven,
        includeTheme: themeGiven && !(forShare && common.theme === 'projector'),
        page,
      },
    );
  }

  const writeThrottled = throttle(() => sinks.writeUrl(query(), false), URL_THROTTLE_MS);

  /** Applies every queued change to the state; their merged change, or null when none changed it. */
  function drain(): Change | null {
    let change: Change | null = null;
    while (queue.length > 0) {
      const r = queue.shift()!(state);
      if (!r) continue;
      state = r.next;
      change = change ? merge(change, r.change) : r.change;
    }
    return change;
  }

  function commit(mutate: Mutation): void {
    if (busy) {
      queue.push(mutate);
      return;
    }
    const first = mutate(state);
    if (!first) return;
    busy = true;
    let live = first.change.live;
    try {
      state = first.next;
      let change = first.change;
      let all = first.change;
      for (let round = 1; ; round++) {
        sinks.update(state, change);
        const more = drain();
        if (more && round < MAX_ROUNDS) {
          // The view must see the queued changes before anything is rendered.
          change = more;
          all = merge(all, more);
          live &&= more.live;
          continue;
        }
        if (more) {
          console.error('store: changes kept asking for more changes; the last ones were dropped');
          queue.length = 0;
          all = merge(all, more);
        }
        if (all.fresh) sinks.writeUrl(query(), true);
        sinks.render(state, all);
        const after = drain();
        if (!after || round >= MAX_ROUNDS) break;
        change = after;
        all = after;
        live &&= after.live;
      }
    } finally {
      busy = false;
      queue.length = 0;
    }
    writeThrottled();
    if (!live) writeThrottled.flush();
  }

  const notify = (list: readonly Notice[]): void => sinks.notices(list);

  return {
    get state() {
      return state;
    },
    get busy() {
      return busy;
    },
    setParams: (patch, live = true) => commit(setParams(patch, live, notify)),
    setControl: (name, value, live) => commit(setControl(name, value, live)),
    setStep: (step) => commit(setStep(step)),
    setLang: (lang) => commit(chosen('lang', 'langGiven', lang)),
    setTheme: (theme) => commit(chosen('theme', 'themeGiven', theme)),
    setScene: (def) => commit(setScene(def, notify)),
    applyRaw: (raw) => commit(setRaw(scenes, raw, notify)),
    restore: (parsed) => commit(restore(scenes, parsed, notify)),
    setPage(name, on) {
      state = withPage(state, name, on);
      if (!busy) sinks.writeUrl(query(), false);
    },
    touch(change = {}) {
      commit((s) => ({ next: s, change: { ...NO_CHANGE, ...change } }));
    },
    query,
  };
}
