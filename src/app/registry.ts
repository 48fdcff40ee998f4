/**
 * The scene registry. Every `src/scenes/<id>/index.ts` exports its `SceneDefinition` as `default`;
 * this module finds them all at build time, so adding a scene touches no shared file. Only the small
 * definitions are in the main chunk; each scene's `load()` brings its own chunk on demand.
 */
import type { SceneDefinition } from '../kit/types';

const found = import.meta.glob<{ default: SceneDefinition }>('../scenes/*/index.ts', { eager: true });

/** Checks a definition before it is listed: a broken scene must not take the others down. */
export function isUsableDefinition(def: unknown): def is SceneDefinition {
  if (!def || typeof def !== 'object') return false;
  const d = def as Partial<SceneDefinition>;
  return (
    typeof d.id === 'string' &&
    /^[a-z][a-z0-9-]*$/.test(d.id) &&
    typeof d.order === 'number' &&
    typeof d.load === 'function' &&
    Array.isArray(d.steps) &&
    d.steps.length > 0 &&
    !!d.params &&
    typeof d.params === 'object' &&
    !!d.title
  );
}

/** Sorts definitions by `order` (then id), drops unusable ones and duplicate ids. */
export function buildRegistry(mods: Iterable<unknown>): SceneDefinition[] {
  const list: SceneDefinition[] = [];
  const seen = new Set<string>();
  for (const def of mods) {
    if (!isUsableDefinition(def) || seen.has(def.id)) continue;
    seen.add(def.id);
    list.push(def);
  }
  return list.sort((a, b) => a.order - b.order || (a.id < b.id ? -1 : 1));
}

/** Every registered scene, in the lecture's order. */
export const SCENES: readonly SceneDefinition[] = buildRegistry(Object.values(found).map((m) => m.default));

export function findScene(id: string): SceneDefinition | undefined {
  return SCENES.find((s) => s.id === id);
}
