/**
 * Reading the parameters a scene hands over for a `scene-state` answer: a checker never trusts
 * their shape (a number where a vector was expected reads as null, and the answer is simply wrong).
 */
import type { Vec3 } from '../math/types';
import type { SceneParams } from './types';

/** A finite number, or null. */
export function paramNumber(params: SceneParams, key: string): number | null {
  const v = params[key];
  return typeof v === 'number' && Number.isFinite(v) ? v : null;
}

/** A vector of three finite numbers, not all zero, or null. */
export function paramVec3(params: SceneParams, key: string): Vec3 | null {
  const v = params[key];
  if (!Array.isArray(v) || v.length !== 3 || !v.every((x) => typeof x === 'number' && Number.isFinite(x)))
    return null;
  return v[0] === 0 && v[1] === 0 && v[2] === 0 ? null : [v[0], v[1], v[2]];
}

/** A string, or null. */
export function paramString(params: SceneParams, key: string): string | null {
  const v = params[key];
  return typeof v === 'string' ? v : null;
}
