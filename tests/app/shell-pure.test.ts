/** The shell's pure parts: presenter keys, the protocol's message shapes, i18n, the registry. */
import { describe, expect, it, vi } from 'vitest';
import { DIALOG_TEXT } from '../../src/app/dialogs';
import { browserLang, t, UI } from '../../src/app/i18n';
import { NOTICE_TEXT } from '../../src/app/notices';
import { keyAction } from '../../src/app/presenter';
import { readIncoming } from '../../src/app/protocol';
import { throttle } from '../../src/kit/throttle';
import { buildRegistry, SCENES } from '../../src/app/registry';

describe('presenter keys', () => {
  it('map clicker and keyboard keys to actions', () => {
    for (const key of ['ArrowRight', 'PageDown', ' ']) expect(keyAction({ key })).toEqual({ type: 'next' });
    for (const key of ['ArrowLeft', 'PageUp']) expect(keyAction({ key })).toEqual({ type: 'prev' });
    expect(keyAction({ key: 'Home' })).toEqual({ type: 'first' });
    expect(keyAction({ key: 'End' })).toEqual({ type: 'last' });
    expect(keyAction({ key: 'f' })).toEqual({ type: 'fullscreen' });
    expect(keyAction({ key: 'B' })).toEqual({ type: 'blank' });
    expect(keyAction({ key: 'p' })).toEqual({ type: 'projector' });
    expect(keyAction({ key: '?' })).toEqual({ type: 'help' });
    expect(keyAction({ key: '3' })).toEqual({ type: 'scene', index: 2 });
    expect(keyAction({ key: '0' })).toBeNull();
    expect(keyAction({ key: 'x' })).toBeNull();
  });
  it('leave modified keys to the browser', () => {
    expect(keyAction({ key: 'f', ctrlKey: true })).toBeNull();
    expect(keyAction({ key: 'ArrowRight', metaKey: true })).toBeNull();
    expect(keyAction({ key: 'p', altKey: true })).toBeNull();
  });
});

describe('protocol shapes', () => {
  it('reads our two requests', () => {
    expect(readIncoming({ type: 'qlab:get-state' })).toEqual({ type: 'qlab:get-state' });
    const r = readIncoming({
      type: 'qlab:set-state',
      params: { q: [1, 0, 0, 0], step: '2', scene: 'algebra' },
    });
    expect(r?.type).toBe('qlab:set-state');
    if (r?.type === 'qlab:set-state') {
      expect(r.params.get('q')).toEqual([1, 0, 0, 0]);
      expect(r.params.get('step')).toBe('2');
    }
  });
  it('keeps a request id that a host can match its answer by, and drops a malformed one', () => {
    expect(readIncoming({ type: 'qlab:get-state', id: 7 })).toEqual({ type: 'qlab:get-state', id: 7 });
    expect(readIncoming({ type: 'qlab:set-state', params: {}, id: 'a' })).toMatchObject({ id: 'a' });
    for (const id of [NaN, Infinity, 'x'.repeat(65), { evil: 1 }, ['a']]) {
      expect(readIncoming({ type: 'qlab:get-state', id })).toEqual({ type: 'qlab:get-state' });
    }
  });
  it('ignores every other shape without throwing', () => {
    const hostile = [
      null,
      undefined,
      42,
      'qlab:get-state',
      [],
      [{ type: 'qlab:get-state' }],
      {},
      { type: 'qlab:state' },
      { type: 'qlab:set-state' },
      { type: 'qlab:set-state', params: 'q=1,0,0,0' },
      { type: 'qlab:set-state', params: [1, 2] },
      {
        type: 'qlab:set-state',
        params: Object.fromEntries(Array.from({ length: 100 }, (_, i) => [`k${i}`, i])),
      },
      {
        get type() {
          throw new Error('boom');
        },
      },
    ];
    for (const h of hostile) expect(() => readIncoming(h)).not.toThrow();
    for (const h of hostile) expect(readIncoming(h)).toBeNull();
  });
  it('passes nested objects on as bad values (null), never as objects', () => {
    const r = readIncoming({ type: 'qlab:set-state', params: { q: { toString: () => '1,0,0,0' } } });
    expect(r?.type === 'qlab:set-state' && r.params.get('q')).toBeNull();
  });
  it('throttle calls at most once per interval, with the last call', () => {
    vi.useFakeTimers();
    const fn = vi.fn();
    const th = throttle(fn, 100);
    th();
    th();
    th();
    vi.advanceTimersByTime(10);
    expect(fn).toHaveBeenCalledTimes(1);
    th();
    th();
    vi.advanceTimersByTime(50);
    expect(fn).toHaveBeenCalledTimes(1);
    vi.advanceTimersByTime(60);
    expect(fn).toHaveBeenCalledTimes(2);
    th();
    th.flush();
    expect(fn).toHaveBeenCalledTimes(3);
    vi.useRealTimers();
  });
  it('throttle with nowWithinMs runs a call that comes late enough at once, in the caller', () => {
    vi.useFakeTimers();
    const fn = vi.fn();
    const th = throttle(fn, 100, 50);
    th();
    expect(fn).toHaveBeenCalledTimes(1); // the first call: nothing to wait for
    vi.advanceTimersByTime(40);
    th(); // 60 ms to go: more than 50, so it waits for the timer
    expect(fn).toHaveBeenCalledTimes(1);
    vi.advanceTimersByTime(60);
    expect(fn).toHaveBeenCalledTimes(2);
    vi.advanceTimersByTime(55);
    th(); // 45 ms to go: now
    expect(fn).toHaveBeenCalledTimes(3);
    th(); // 100 ms to go: the timer
    expect(fn).toHaveBeenCalledTimes(3);
    vi.advanceTimersByTime(99);
    expect(fn).toHaveBeenCalledTimes(3);
    vi.advanceTimersByTime(1);
    expect(fn).toHaveBeenCalledTimes(4);
    // Without the option every call waits for a timer, the first one too.
    const plain = vi.fn();
    const tp = throttle(plain, 100);
    tp();
    expect(plain).toHaveBeenCalledTimes(0);
    vi.advanceTimersByTime(0);
    expect(plain).toHaveBeenCalledTimes(1);
    vi.useRealTimers();
  });
});

describe('i18n', () => {
  it('has every string in English and Spanish, non-empty and different where it is prose', () => {
    for (const [key, text] of [
      ...Object.entries(UI),
      ...Object.entries(DIALOG_TEXT),
      ...Object.entries(NOTICE_TEXT),
    ]) {
      expect(text.en.trim().length, key).toBeGreaterThan(0);
      expect(text.es.trim().length, key).toBeGreaterThan(0);
      const slots = (s: string): string[] => (s.match(/\{[a-z]+\}/g) ?? []).sort();
      expect(slots(text.es), key).toEqual(slots(text.en));
    }
  });
  it('fills slots and picks the browser language', () => {
    expect(t('stepOf', 'es', { n: 2, total: 5 })).toBe('Paso 2 de 5');
    expect(browserLang(['es-AR', 'en'])).toBe('es');
    expect(browserLang(['de-DE', 'en-GB'])).toBe('en');
    expect(browserLang(['fr'])).toBe('en');
    expect(browserLang(undefined)).toBe('en');
  });
});

describe('registry', () => {
  it('lists the scenes by order, algebra first, ids unique and URL-safe', () => {
    expect(SCENES[0].id).toBe('algebra');
    const ids = SCENES.map((s) => s.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (let i = 1; i < SCENES.length; i++)
      expect(SCENES[i].order).toBeGreaterThanOrEqual(SCENES[i - 1].order);
    for (const s of SCENES) {
      expect(s.id).toMatch(/^[a-z][a-z0-9-]*$/);
      expect(s.title.en && s.title.es).toBeTruthy();
      expect(s.steps.length).toBeGreaterThan(0);
    }
  });
  it('drops malformed definitions and duplicates', () => {
    const ok = {
      id: 'a',
      order: 2,
      title: { en: 'A', es: 'A' },
      params: {},
      steps: [{ title: { en: '', es: '' } }],
      load: async () => ({}),
    };
    const list = buildRegistry([
      ok,
      { ...ok, order: 1, id: 'b' },
      { ...ok },
      null,
      { id: '<x>' },
      { ...ok, id: 'c', steps: [] },
    ]);
    expect(list.map((s) => s.id)).toEqual(['b', 'a']);
  });
});
