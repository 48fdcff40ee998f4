/** Shared helpers of the scenes' unit tests. */
import type { ParamSpec, ParamValue, SceneState, Snapshot } from '../../src/kit/types';

export { maxDiff } from '../math/helpers';

/** The defaults of a scene's ParamSpecs, as the shell fills them in. */
export function defaultsOf(specs: Readonly<Record<string, ParamSpec>>): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [k, spec] of Object.entries(specs)) out[k] = spec.default as ParamValue;
  return out;
}

/**
 * A state as the shell hands it to a scene: `params` over `defaults`, step 1, English, the light
 * theme, motion allowed, not embedded; `extra` overrides any of these.
 */
export function sceneState(
  defaults: Readonly<Record<string, unknown>>,
  params: Readonly<Record<string, unknown>> = {},
  extra: Partial<SceneState> = {},
): SceneState {
  return {
    params: { ...defaults, ...params } as SceneState['params'],
    step: 1,
    lang: 'en',
    theme: 'light',
    reducedMotion: false,
    embed: false,
    ...extra,
  };
}

/** The snapshot the shell would pass: the state with the scene module's model built from it. */
export function snapshotOf<V, M>(mod: object, state: SceneState<V>): Snapshot<V, M> {
  const m = mod as { model?(state: SceneState<V>): M };
  return { ...state, model: (m.model ? m.model(state) : undefined) as M };
}
