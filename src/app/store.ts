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
 * scene needs a guard of its own, and nothing is ever rendered from a stale state.
 */
import {
  applyRaw,
  defaultParams,
  serializeQuery,
  validateParam,
  type Common,
  type Notice,
  type ParsedQuery,
} from './params';
import { setsNoSceneParam, withStepPreset } from './presets';
import { throttle } from './protocol';
import type { Lang, ParamValue, SceneDefinition } from './types';
import type { ThemeName } from '../render/colors';

/** URL writes while dragging (browsers rate-limit history calls). */
export const URL_THROTTLE_MS = 200;
/** Queued changes that keep queueing more are cut off after this many rounds (a scene bug). */
const MAX_ROUNDS = 20;

export type Params = Readonly<Record<string, ParamValue>>;

/** The state. Replaced, never mutated: `params` and `common` keep their identity while unchanged. */
export interface StoreState {
  readonly def: SceneDefinition;
  readonly params: Params;
  readonly common: Readonly<Common>;
  /** Whether lang / theme were chosen (URL, menu, message): only then are they written to the URL. */
  readonly langGiven: boolean;
  readonly themeGiven: boolean;
}

/** What a commit changed, beyond the parameters. */
export interface Change {
  /** Another scene (load and mount it). */
  scene: boolean;
  /** A scene chosen by the reader (keys, menu): a new history entry. */
  fresh: boolean;
  lang: boolean;
  theme: boolean;
  embed: boolean;
  /** Only live changes (a slider being dragged): the URL write may wait for the throttle. */
  live: boolean;
}

export const NO_CHANGE: Change = {
  scene: false,
  fresh: false,
  lang: false,
  theme: false,
  embed: false,
  live: false,
};

function merge(a: Change, b: Change): Change {
  return {
    scene: a.scene || b.scene,
    fresh: a.fresh || b.fresh,
    lang: a.lang || b.lang,
    theme: a.theme || b.theme,
    embed: a.embed || b.embed,
    live: a.live && b.live,
  };
}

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

/** The first state, from a parsed URL: a URL that sets none of the scene's parameters gets its step's preset. */
export function initialState(scenes: readonly SceneDefinition[], parsed: ParsedQuery): StoreState {
  const def = scenes.find((s) => s.id === parsed.sceneId) ?? scenes[0];
  const common: Common = {
    sceneId: def.id,
    step: parsed.step,
    lang: parsed.lang,
    embed: parsed.embed,
    theme: parsed.theme,
  };
  const params = setsNoSceneParam(def, parsed.given)
    ? withStepPreset(def, parsed.params, parsed.step, parsed.notices)
    : parsed.params;
  return { def, params, common, langGiven: parsed.langGiven, themeGiven: parsed.themeGiven };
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
  /** Raw values by URL name (a `qlab:set-state` message, a history entry), validated as the URL is. */
  applyRaw(raw: ReadonlyMap<string, unknown>): void;
  /** Delivers the current state again (a module arrived, reduced motion changed). */
  touch(change?: Partial<Change>): void;
  /** The state's query string; `forShare`: without embed and without the projector theme. */
  query(forShare?: boolean): string;
}

type Mutation = (s: StoreState) => { next: StoreState; change: Change } | null;

export function createStore(
  scenes: readonly SceneDefinition[],
  initial: StoreState,
  sinks: StoreSinks,
): Store {
  let state = initial;
  let busy = false;
  const queue: Mutation[] = [];

  function query(forShare = false): string {
    const { def, params, common, langGiven, themeGiven } = state;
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

  const paramsChange = (live: boolean): Change => ({ ...NO_CHANGE, live });

  /** The reader chose a language or theme: it is written to the URL from now on, even if unchanged. */
  function chosen<K extends 'lang' | 'theme'>(
    key: K,
    given: 'langGiven' | 'themeGiven',
    value: Common[K],
  ): Mutation {
    return (s) => {
      if (value === s.common[key])
        return s[given] ? null : { next: { ...s, [given]: true }, change: NO_CHANGE };
      return {
        next: { ...s, [given]: true, common: { ...s.common, [key]: value } },
        change: { ...NO_CHANGE, [key]: true },
      };
    };
  }

  function validated(
    s: StoreState,
    patch: Readonly<Record<string, unknown>>,
    found: Notice[],
  ): Record<string, ParamValue> | null {
    let next: Record<string, ParamValue> | null = null;
    for (const [name, value] of Object.entries(patch)) {
      const spec = Object.prototype.hasOwnProperty.call(s.def.params, name) ? s.def.params[name] : undefined;
      if (!spec) continue;
      const r = validateParam(name, spec, value);
      if (r.notice) found.push(r.notice);
      if (r.ok) (next ??= { ...s.params })[name] = r.value;
    }
    return next;
  }

  return {
    get state() {
      return state;
    },
    get busy() {
      return busy;
    },
    setParams(patch, live = true) {
      commit((s) => {
        const found: Notice[] = [];
        const next = validated(s, patch, found);
        if (found.length) sinks.notices(found);
        return { next: next ? { ...s, params: next } : s, change: paramsChange(live) };
      });
    },
    setControl(name, value, live) {
      commit((s) => {
        const next = validated(s, { [name]: value }, []);
        return next ? { next: { ...s, params: next }, change: paramsChange(live) } : null;
      });
    },
    setStep(step) {
      commit((s) => {
        const n = Math.max(1, Math.min(s.def.steps.length, Math.round(step)));
        if (n === s.common.step || !Number.isFinite(n)) return null;
        return { next: { ...s, common: { ...s.common, step: n } }, change: NO_CHANGE };
      });
    },
    setLang: (lang) => commit(chosen('lang', 'langGiven', lang)),
    setTheme: (theme) => commit(chosen('theme', 'themeGiven', theme)),
    setScene(def) {
      commit((s) => {
        if (def.id === s.def.id) return null;
        const found: Notice[] = [];
        const params = withStepPreset(def, defaultParams(def), 1, found);
        if (found.length) sinks.notices(found);
        return {
          next: { ...s, def, params, common: { ...s.common, sceneId: def.id, step: 1 } },
          change: { ...NO_CHANGE, scene: true, fresh: true },
        };
      });
    },
    applyRaw(raw) {
      commit((s) => {
        const found: Notice[] = [];
        const out = applyRaw(
          scenes,
          { common: s.common, params: s.params as Record<string, ParamValue> },
          raw,
          found,
        );
        const sceneChanged = out.def.id !== s.def.id;
        // A new scene whose parameters the message does not set gets its step's preset.
        const params =
          sceneChanged && setsNoSceneParam(out.def, raw.keys())
            ? withStepPreset(out.def, out.params, out.common.step, found)
            : out.params;
        if (found.length) sinks.notices(found);
        const change: Change = {
          ...NO_CHANGE,
          scene: sceneChanged,
          lang: out.common.lang !== s.common.lang,
          theme: out.common.theme !== s.common.theme,
          embed: out.common.embed !== s.common.embed,
        };
        const same = (k: keyof Common): boolean => out.common[k] === s.common[k];
        const common =
          same('sceneId') && same('step') && same('lang') && same('theme') && same('embed')
            ? s.common
            : out.common;
        return {
          next: {
            def: out.def,
            params,
            common,
            langGiven: s.langGiven || (raw.has('lang') && change.lang),
            themeGiven: s.themeGiven || (raw.has('theme') && change.theme),
          },
          change,
        };
      });
    },
    touch(change = {}) {
      commit((s) => ({ next: s, change: { ...NO_CHANGE, ...change } }));
    },
    query,
  };
}
