/**
 * The store's state and the pure steps that make the next one (src/app/store.ts delivers them): each
 * `Mutation` maps a state to the next state and what changed, or to null when nothing changes.
 * Inputs are validated here, as the URL is (params.ts); the notices they raise go to `notify`.
 */
import {
  PAGE_PARAMS,
  applyRaw,
  applyValues,
  defaultParams,
  type Common,
  type Notice,
  type PageOptions,
  type ParsedQuery,
} from './params';
import { setsNoSceneParam, withStepPreset } from './presets';
import type { AnyParams, SceneDefinition } from '../kit/types';

/** The state. Replaced, never mutated: `params` and `common` keep their identity while unchanged. */
export interface StoreState {
  readonly def: SceneDefinition;
  readonly params: AnyParams;
  readonly common: Readonly<Common>;
  /** Whether lang / theme were chosen (URL, menu, message): only then are they written to the URL. */
  readonly langGiven: boolean;
  readonly themeGiven: boolean;
  /** How the page is laid out (`layout=stage`…): kept in the URL, no part of what the scene shows. */
  readonly page: PageOptions;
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

/** Two changes delivered as one. */
export function merge(a: Change, b: Change): Change {
  return {
    scene: a.scene || b.scene,
    fresh: a.fresh || b.fresh,
    lang: a.lang || b.lang,
    theme: a.theme || b.theme,
    embed: a.embed || b.embed,
    live: a.live && b.live,
  };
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
  return {
    def,
    params,
    common,
    langGiven: parsed.langGiven,
    themeGiven: parsed.themeGiven,
    page: parsed.page,
  };
}

/** The next state and what changed, or null when nothing changes. */
export type Mutation = (s: StoreState) => { next: StoreState; change: Change } | null;

/** Where the notices of ignored or corrected inputs go. */
export type Notify = (list: readonly Notice[]) => void;

const paramsChange = (live: boolean): Change => ({ ...NO_CHANGE, live });

/** A scene's own change (`ctx.setParams`): validated, unknown names skipped, bad values said. */
export function setParams(patch: Readonly<Record<string, unknown>>, live: boolean, notify: Notify): Mutation {
  return (s) => {
    const found: Notice[] = [];
    const next = applyValues(s.def, s.params, Object.entries(patch), found);
    if (found.length) notify(found);
    return { next: next ? { ...s, params: next } : s, change: paramsChange(live) };
  };
}

/** A control's value: applied only when valid (the control shows the reader's input as typed). */
export function setControl(name: string, value: unknown, live: boolean): Mutation {
  return (s) => {
    const next = applyValues(s.def, s.params, [[name, value]], []);
    return next ? { next: { ...s, params: next }, change: paramsChange(live) } : null;
  };
}

/** The step, rounded and clamped to the scene's steps. */
export function setStep(step: number): Mutation {
  return (s) => {
    const n = Math.max(1, Math.min(s.def.steps.length, Math.round(step)));
    if (n === s.common.step || !Number.isFinite(n)) return null;
    return { next: { ...s, common: { ...s.common, step: n } }, change: NO_CHANGE };
  };
}

/** The reader chose a language or theme: it is written to the URL from now on, even if unchanged. */
export function chosen<K extends 'lang' | 'theme'>(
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

/** The reader picks another scene (keys, menu): its defaults, step 1 and step 1's preset. */
export function setScene(def: SceneDefinition, notify: Notify): Mutation {
  return (s) => {
    if (def.id === s.def.id) return null;
    const found: Notice[] = [];
    const params = withStepPreset(def, defaultParams(def), 1, found);
    if (found.length) notify(found);
    return {
      next: { ...s, def, params, common: { ...s.common, sceneId: def.id, step: 1 } },
      change: { ...NO_CHANGE, scene: true, fresh: true },
    };
  };
}

/** Raw values by URL name (a `qlab:set-state` message, a history entry), validated as the URL is. */
export function setRaw(
  scenes: readonly SceneDefinition[],
  raw: ReadonlyMap<string, unknown>,
  notify: Notify,
): Mutation {
  return (s) => {
    const found: Notice[] = [];
    const out = applyRaw(scenes, { common: s.common, params: s.params }, raw, found);
    const sceneChanged = out.def.id !== s.def.id;
    // A new scene whose parameters the message does not set gets its step's preset.
    const params =
      sceneChanged && setsNoSceneParam(out.def, raw.keys())
        ? withStepPreset(out.def, out.params, out.common.step, found)
        : out.params;
    if (found.length) notify(found);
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
        page: s.page,
      },
      change,
    };
  };
}

/**
 * A history entry (back / forward): the state its URL says, validated once by `parseQuery` (scene,
 * parameters with their defaults, step, language, theme; no step preset, and the embed flag and the
 * page options stay as they are). Its notices are said like a URL's.
 */
export function restore(scenes: readonly SceneDefinition[], parsed: ParsedQuery, notify: Notify): Mutation {
  return (s) => {
    if (parsed.notices.length) notify(parsed.notices);
    const def = scenes.find((d) => d.id === parsed.sceneId) ?? s.def;
    const { step, lang, theme } = parsed;
    const c = s.common;
    const same = def.id === c.sceneId && step === c.step && lang === c.lang && theme === c.theme;
    const change: Change = {
      ...NO_CHANGE,
      scene: def.id !== s.def.id,
      lang: lang !== c.lang,
      theme: theme !== c.theme,
    };
    return {
      next: {
        def,
        params: parsed.params,
        common: same ? c : { ...c, sceneId: def.id, step, lang, theme },
        langGiven: s.langGiven || change.lang,
        themeGiven: s.themeGiven || change.theme,
        page: s.page,
      },
      change,
    };
  };
}

/** The page options with one set to its value (`on`) or cleared. Nothing the scene shows changes. */
export function withPage(s: StoreState, name: keyof PageOptions, on: boolean): StoreState {
  const page: Record<string, string> = { ...s.page };
  if (on) page[name] = PAGE_PARAMS[name];
  else delete page[name];
  return { ...s, page: page as PageOptions };
}
