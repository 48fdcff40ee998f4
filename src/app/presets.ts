/**
 * Steps are presets: each step may declare the parameters its figure needs (`StepSpec.preset`, the
 * figure as it looks at the end of the step's animation). The rule, one for every scene: a URL (or a
 * message that switches the scene) that sets none of the scene's own parameters gets its step's
 * preset; one that sets any of them is shown exactly as written; a step reached by keys or messages
 * keeps the current parameters (the scene animates towards the preset and commits it); a scene chosen
 * by keys or the menu starts at step 1 with that step's preset. Preset values are validated like any
 * other value (params.ts, `applyValues`). Pure.
 */
import { applyValues, type Notice } from './params';
import type { AnyParams, SceneDefinition } from '../kit/types';

/** The step's preset over `params`, each value validated like any other (a bad one is skipped, with a notice). */
export function withStepPreset(
  def: SceneDefinition,
  params: AnyParams,
  step: number,
  notices: Notice[],
): AnyParams {
  const preset = def.steps[step - 1]?.preset;
  if (!preset) return params;
  const values = Object.entries(preset).filter(([, v]) => v !== undefined);
  return applyValues(def, params, values, notices) ?? { ...params };
}

/** True when `names` includes none of the scene's own parameters (the step's preset then applies). */
export function setsNoSceneParam(def: SceneDefinition, names: Iterable<string>): boolean {
  for (const n of names) if (Object.prototype.hasOwnProperty.call(def.params, n)) return false;
  return true;
}
