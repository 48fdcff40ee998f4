/**
 * The registry of exercises, found by scene. Every exercises file exports `EXERCISES`, a list of
 * `defineExercise` results; this module finds the files at build time (as the shell finds the
 * scenes), so adding an exercise touches no shared file. An exercise is addressed as its id, or as
 * its scene and its 1-based place there (`scene=reflections&mode=practice&exercise=2&seed=7`).
 */
import type { AnyExercise } from './exercise';
import type { SceneId } from './types';

const found = import.meta.glob<{ EXERCISES: readonly AnyExercise[] }>('./exercises/*.ts', { eager: true });

/** The scenes in the lecture's order (the order of the Practice lists). */
export const SCENE_ORDER: readonly SceneId[] = [
  'algebra',
  'reflections',
  'gimbal',
  'double-cover',
  'slerp',
  'stereographic',
];

/**
 * The exercises in scene order, each scene's in its file's order.
 * @throws RangeError when two exercises share an id (a broken registry must not be half-used).
 */
export function buildExerciseRegistry(lists: Iterable<readonly AnyExercise[]>): AnyExercise[] {
  const all = [...lists].flat();
  const ids = new Set<string>();
  for (const ex of all) {
    if (ids.has(ex.id)) throw new RangeError(`exercise registry: the id ${ex.id} is used twice`);
    ids.add(ex.id);
  }
  return SCENE_ORDER.flatMap((scene) => all.filter((ex) => ex.scene === scene));
}

/** Every registered exercise. */
export const EXERCISES: readonly AnyExercise[] = buildExerciseRegistry(
  Object.keys(found)
    .sort()
    .map((path) => found[path].EXERCISES),
);

/** The exercises of one scene, in order. */
export function exercisesFor(scene: string): readonly AnyExercise[] {
  return EXERCISES.filter((ex) => ex.scene === scene);
}

/** The exercise with this id. */
export function findExercise(id: string): AnyExercise | undefined {
  return EXERCISES.find((ex) => ex.id === id);
}

/** The `n`th exercise (1-based) of a scene, as a URL names it. */
export function exerciseAt(scene: string, n: number): AnyExercise | undefined {
  return Number.isInteger(n) && n >= 1 ? exercisesFor(scene)[n - 1] : undefined;
}
