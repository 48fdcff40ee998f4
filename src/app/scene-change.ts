/**
 * What changed between two snapshots of one scene, as a scene's `update` is told it (`SceneChange`,
 * src/kit/types.ts): the step, the parameters whose values changed (numbers, booleans and strings by
 * `===`, quaternions and vectors component by component), language, theme and reduced motion. Pure.
 */
import type { AnyParams, ParamValue, SceneChange, SceneState } from '../kit/types';

/** Two parameter values are the same value (arrays component by component). */
export function sameValue(a: ParamValue | undefined, b: ParamValue | undefined): boolean {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** The change from `prev` to `next`; with no `prev` (a view mounted again), nothing changed. */
export function sceneChange(prev: SceneState | null, next: SceneState): SceneChange<AnyParams> {
  const params = new Set<string>();
  if (prev && prev.params !== next.params) {
    for (const name of Object.keys(next.params))
      if (!sameValue(prev.params[name], next.params[name])) params.add(name);
    for (const name of Object.keys(prev.params)) if (!(name in next.params)) params.add(name);
  }
  const step = prev !== null && prev.step !== next.step;
  return {
    step,
    params,
    onlyStep: step && params.size === 0,
    lang: prev !== null && prev.lang !== next.lang,
    theme: prev !== null && prev.theme !== next.theme,
    reducedMotion: prev !== null && prev.reducedMotion !== next.reducedMotion,
  };
}
