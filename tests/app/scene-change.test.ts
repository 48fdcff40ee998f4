/** What a scene's update is told changed: by value, the step alone, a view mounted again. */
import { describe, expect, it } from 'vitest';
import { sameValue, sceneChange } from '../../src/app/scene-change';
import type { SceneState } from '../../src/kit/types';

const base: SceneState = {
  params: { q: [1, 0, 0, 0], t: 0.5, play: false, order: 'zyx' },
  step: 1,
  lang: 'en',
  theme: 'light',
  reducedMotion: false,
  embed: false,
};

describe('sceneChange', () => {
  it('compares quaternions and vectors by value, not by identity', () => {
    const next = { ...base, params: { ...base.params, q: [1, 0, 0, 0] } };
    const c = sceneChange(base, next);
    expect(c.params.size).toBe(0);
    expect(c.step).toBe(false);
    expect(c.onlyStep).toBe(false);
  });

  it('names each parameter whose value changed', () => {
    const next = { ...base, params: { ...base.params, q: [0, 1, 0, 0], t: 0.75 } };
    expect([...sceneChange(base, next).params].sort()).toEqual(['q', 't']);
  });

  it('a step reached with the parameters untouched is onlyStep; with a parameter too it is not', () => {
    expect(sceneChange(base, { ...base, step: 2 })).toMatchObject({ step: true, onlyStep: true });
    const both = sceneChange(base, { ...base, step: 2, params: { ...base.params, t: 1 } });
    expect(both).toMatchObject({ step: true, onlyStep: false });
  });

  it('language, theme and reduced motion', () => {
    const c = sceneChange(base, { ...base, lang: 'es', theme: 'projector', reducedMotion: true });
    expect(c).toMatchObject({ lang: true, theme: true, reducedMotion: true, step: false, onlyStep: false });
  });

  it('with no previous snapshot (a view mounted again) nothing changed', () => {
    const c = sceneChange(null, { ...base, step: 3 });
    expect(c).toMatchObject({ step: false, onlyStep: false, lang: false, theme: false });
    expect(c.params.size).toBe(0);
  });
});

describe('sameValue', () => {
  it('numbers, strings, booleans by ===; arrays component by component', () => {
    expect(sameValue(1, 1)).toBe(true);
    expect(sameValue(1, 2)).toBe(false);
    expect(sameValue('a', 'a')).toBe(true);
    expect(sameValue([1, 2, 3], [1, 2, 3])).toBe(true);
    expect(sameValue([1, 2, 3], [1, 2])).toBe(false);
    expect(sameValue([1, 2, 3], [1, 2, 4])).toBe(false);
    expect(sameValue(0, [0])).toBe(false);
  });
});
