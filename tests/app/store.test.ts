/**
 * The shell's store (src/app/store.ts), in Node: one mechanism for changes asked for during a
 * refresh (queued, applied right after, the render phase sees only the final state), the URL it
 * writes, and the rule for step presets (a URL or message that sets none of the scene's own
 * parameters gets its step's preset; one that sets any is shown as written; keys keep the params).
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { parseQuery, type Notice } from '../../src/app/params';
import { withStepPreset } from '../../src/app/presets';
import {
  createStore,
  initialState,
  type Change,
  type StoreState,
  type StoreSinks,
} from '../../src/app/store';
import { defineScene, type SceneDefinition } from '../../src/kit/types';

const label = { en: 'x', es: 'x' };
const demo: SceneDefinition = defineScene({
  id: 'demo',
  order: 1,
  title: label,
  summary: label,
  params: {
    t: { kind: 'number', default: 0.5, min: 0, max: 1, step: 0.01, label },
    play: { kind: 'bool', default: false, label },
    q: { kind: 'quat', default: [1, 0, 0, 0], nonzero: true, label },
  },
  steps: [
    { title: label },
    { title: label, preset: { t: 1 } },
    { title: label, preset: { t: 0, q: [0, 1, 0, 0] } },
    // A preset with a bad value: validated like any value, skipped with a notice.
    { title: label, preset: { t: 7, play: true } },
  ],
  load: async () => {
    throw new Error('not needed');
  },
});
const other: SceneDefinition = defineScene({
  id: 'other',
  order: 2,
  title: label,
  summary: label,
  params: { angle: { kind: 'number', default: 120, min: 0, max: 720, step: 1, label } },
  steps: [
    { title: label, preset: { angle: 360 } },
    { title: label, preset: { angle: 720 } },
  ],
  load: async () => {
    throw new Error('not needed');
  },
});
const scenes = [demo, other];
const env = { defaultLang: 'en' as const, defaultTheme: 'light' as const };

interface Log {
  updates: StoreState[];
  renders: { state: StoreState; change: Change }[];
  notices: Notice[];
  urls: { query: string; push: boolean }[];
}

function setup(
  search: string,
  hooks: Partial<Pick<StoreSinks, 'update' | 'render'>> = {},
): { store: ReturnType<typeof createStore>; log: Log } {
  const log: Log = { updates: [], renders: [], notices: [], urls: [] };
  const parsed = parseQuery(search, scenes, env);
  const store = createStore(scenes, initialState(scenes, parsed), {
    update(state, change) {
      log.updates.push(state);
      hooks.update?.(state, change);
    },
    render(state, change) {
      log.renders.push({ state, change });
      hooks.render?.(state, change);
    },
    notices: (list) => log.notices.push(...list),
    writeUrl: (query, push) => log.urls.push({ query, push }),
  });
  return { store, log };
}

beforeEach(() => vi.useFakeTimers());
afterEach(() => vi.useRealTimers());

describe('changes asked for during a refresh', () => {
  it('a setParams from inside update is applied after it, and render sees only the final state', () => {
    // A scene whose update commits its own parameter (slerp at the end of its path, say).
    const derivations: number[] = [];
    const made = setup('scene=demo&t=0.2', {
      update(state) {
        // Nested: the store must not deliver this change inside this call.
        if (state.params.t !== 1) {
          const before = state.params.t;
          store.setParams({ t: 1 });
          expect(store.state.params.t).toBe(before);
        }
      },
      render(state) {
        derivations.push(state.params.t as number);
      },
    });
    const store = made.store;
    store.setParams({ t: 0.3 });
    // The view saw 0.3, then the queued 1; the derivation was rendered once, from the final state.
    expect(made.log.updates.map((s) => s.params.t)).toEqual([0.3, 1]);
    expect(derivations).toEqual([1]);
    expect(store.state.params.t).toBe(1);
    expect(store.busy).toBe(false);
  });

  it('queued changes of every kind are applied in order, each seeing the state before it', () => {
    let once = true;
    const made = setup('scene=demo', {
      update() {
        if (!once) return;
        once = false;
        store.setStep(3);
        store.setParams({ t: 0.9 });
        store.setParams({ t: 0.8, play: true });
      },
    });
    const store = made.store;
    store.setLang('es');
    expect(made.log.renders).toHaveLength(1);
    const { state, change } = made.log.renders[0];
    expect(state.common).toMatchObject({ step: 3, lang: 'es' });
    expect(state.params).toMatchObject({ t: 0.8, play: true });
    expect(change.lang).toBe(true);
  });

  it('a change asked for during render gets its own update and render', () => {
    const made = setup('scene=demo', {
      render(state) {
        if (state.common.step === 1) store.setStep(2);
      },
    });
    const store = made.store;
    store.setParams({ t: 0.1 });
    expect(made.log.renders.map((r) => r.state.common.step)).toEqual([1, 2]);
    expect(made.log.updates.map((s) => s.common.step)).toEqual([1, 2]);
  });

  it('a scene that keeps asking is cut off instead of looping for ever', () => {
    const err = vi.spyOn(console, 'error').mockImplementation(() => undefined);
    let n = 0;
    const made = setup('scene=demo', {
      update() {
        store.setParams({ t: (n++ % 2) * 0.5 });
      },
    });
    const store = made.store;
    store.setParams({ t: 0.3 });
    expect(made.log.updates.length).toBeLessThanOrEqual(25);
    expect(made.log.renders).toHaveLength(1);
    expect(err).toHaveBeenCalled();
    expect(store.busy).toBe(false);
    err.mockRestore();
  });

  it('changes that change nothing deliver nothing; invalid values are said and skipped', () => {
    const { store, log } = setup('scene=demo');
    store.setStep(1);
    store.setControl('t', 5, false);
    expect(log.updates).toHaveLength(0);
    store.setParams({ t: 5, nope: 1 } as Record<string, unknown>);
    expect(log.notices.map((n) => n.key)).toEqual(['noticeBadValue']);
    expect(store.state.params.t).toBe(0.5);
  });
});

describe('the URL', () => {
  it('is written at once after a change, throttled while live, pushed for a scene chosen by the reader', () => {
    const { store, log } = setup('scene=demo');
    store.setParams({ t: 0.25 }, false);
    expect(log.urls.at(-1)).toEqual({ query: '?scene=demo&t=0.25&play=0&q=1,0,0,0&step=1', push: false });
    store.setControl('t', 0.3, true);
    store.setControl('t', 0.35, true);
    const n = log.urls.length;
    vi.advanceTimersByTime(250);
    expect(log.urls.length).toBe(n + 1);
    expect(log.urls.at(-1)!.query).toContain('t=0.35');
    store.setScene(other);
    expect(log.urls.find((u) => u.push)).toEqual({ query: '?scene=other&angle=360&step=1', push: true });
  });
  it('writes lang and theme only once they were chosen, and never embed or projector in a shared link', () => {
    const { store } = setup('scene=demo&embed=1');
    expect(store.query()).not.toContain('lang=');
    store.setTheme('projector');
    store.setLang('es');
    expect(store.query()).toContain('lang=es');
    expect(store.query()).toContain('theme=projector');
    expect(store.query()).toContain('embed=1');
    expect(store.query(true)).not.toContain('embed');
    expect(store.query(true)).not.toContain('theme');
  });
});

describe('steps are presets', () => {
  it('a URL that sets none of the scene’s parameters gets its step’s preset', () => {
    expect(setup('scene=demo&step=2').store.state.params.t).toBe(1);
    expect(setup('scene=demo&step=3').store.state.params).toMatchObject({ t: 0, q: [0, 1, 0, 0] });
    expect(setup('scene=other&step=2&lang=es&theme=dark').store.state.params.angle).toBe(720);
    // The first scene by default, its step 1's (empty) preset: the defaults.
    expect(setup('step=1').store.state.params).toEqual({ t: 0.5, play: false, q: [1, 0, 0, 0] });
  });
  it('a URL that sets any of them is shown exactly as written', () => {
    expect(setup('scene=demo&step=3&t=0.4').store.state.params).toEqual({
      t: 0.4,
      play: false,
      q: [1, 0, 0, 0],
    });
    // Even a parameter given at its default, or a bad value (replaced by the default with a notice).
    expect(setup('scene=other&step=2&angle=120').store.state.params.angle).toBe(120);
    expect(setup('scene=demo&step=2&t=abc').store.state.params.t).toBe(0.5);
  });
  it('presets are validated like any value: a bad one is skipped with a notice', () => {
    const found: Notice[] = [];
    const p = withStepPreset(demo, { t: 0.5, play: false, q: [1, 0, 0, 0] }, 4, found);
    expect(p).toEqual({ t: 0.5, play: true, q: [1, 0, 0, 0] });
    expect(found.map((n) => n.key)).toEqual(['noticeBadValue']);
    // At load, the preset's notices join the URL's.
    const parsed = parseQuery('scene=demo&step=4', scenes, env);
    expect(initialState(scenes, parsed).params).toMatchObject({ t: 0.5, play: true });
    expect(parsed.notices.map((n) => n.key)).toEqual(['noticeBadValue']);
  });
  it('a step reached by keys or messages keeps the current parameters', () => {
    const { store } = setup('scene=demo&t=0.2');
    store.setStep(2);
    expect(store.state.params.t).toBe(0.2);
    store.applyRaw(new Map([['step', 3]]));
    expect(store.state.common.step).toBe(3);
    expect(store.state.params.t).toBe(0.2);
  });
  it('a scene chosen by keys or the menu starts at step 1 with its preset', () => {
    const { store, log } = setup('scene=demo&t=0.2');
    store.setScene(other);
    expect(store.state.def.id).toBe('other');
    expect(store.state.common.step).toBe(1);
    expect(store.state.params.angle).toBe(360);
    expect(log.renders.at(-1)!.change).toMatchObject({ scene: true, fresh: true });
  });
  it('a message that switches the scene gets the step’s preset unless it sets the scene’s parameters', () => {
    const a = setup('scene=demo').store;
    a.applyRaw(
      new Map<string, unknown>([
        ['scene', 'other'],
        ['step', 2],
      ]),
    );
    expect(a.state.params.angle).toBe(720);
    const b = setup('scene=demo').store;
    b.applyRaw(
      new Map<string, unknown>([
        ['scene', 'other'],
        ['step', 2],
        ['angle', 30],
      ]),
    );
    expect(b.state.params.angle).toBe(30);
  });
});

describe('back and forward, and the page options', () => {
  it('a history entry is restored as parseQuery validated it, once: no step preset, no second pass', () => {
    const { store, log } = setup('scene=demo&t=0.2&embed=1&layout=stage');
    const parsed = parseQuery('?scene=other&step=2&lang=es', scenes, env);
    // A value no validation would give: restored as it is, so it was not validated a second time.
    store.restore({ ...parsed, params: { angle: 1234 } });
    expect(store.state.def.id).toBe('other');
    expect(store.state.params).toEqual({ angle: 1234 });
    expect(store.state.common).toMatchObject({ sceneId: 'other', step: 2, lang: 'es', embed: true });
    expect(store.state.langGiven).toBe(true);
    expect(store.state.page).toEqual({ layout: 'stage' });
    expect(log.renders.at(-1)!.change).toMatchObject({ scene: true, fresh: false, lang: true });
    // The entry's URL is not pushed again.
    expect(log.urls.some((u) => u.push)).toBe(false);
  });
  it('the notices of a history entry are said, like a URL’s', () => {
    const { store, log } = setup('scene=demo');
    store.restore(parseQuery('?scene=demo&t=9', scenes, env));
    expect(log.notices.map((n) => n.vars.name)).toEqual(['t']);
    expect(store.state.params.t).toBe(0.5);
  });
  it('page options are part of the state: the URL carries them, nothing is shown again', () => {
    const { store, log } = setup('scene=demo&layout=stage&embedHeight=auto');
    expect(store.state.page).toEqual({ layout: 'stage', embedHeight: 'auto' });
    expect(store.query()).toMatch(/layout=stage/);
    const renders = log.renders.length;
    store.setPage('layout', false);
    expect(store.state.page).toEqual({ embedHeight: 'auto' });
    expect(log.urls.at(-1)!.query).not.toMatch(/layout=/);
    expect(log.urls.at(-1)!.query).toMatch(/embedHeight=auto/);
    store.setPage('layout', true);
    expect(log.urls.at(-1)).toMatchObject({ push: false });
    expect(log.urls.at(-1)!.query).toMatch(/layout=stage/);
    expect(log.renders.length).toBe(renders);
    // A value other than the option's own is not a page option.
    expect(setup('scene=demo&layout=wide').store.state.page).toEqual({});
  });
});
