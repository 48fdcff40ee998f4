/**
 * The embed protocol (README, "Embedding"). Host → frame: `{ type: 'qlab:get-state' }` and
 * `{ type: 'qlab:set-state', params }`, `{ type: 'qlab:get-image' }`; frame → host: `qlab:state`
 * `{ scene, params, steps, derived }`, `qlab:image` `{ dataUrl }` (a PNG of the view, for stills in
 * slides and handouts), `qlab:ready`, `qlab:resize` `{ height }`. The same messages work when a page posts to itself.
 * Anything of another shape is ignored without an error. This module reads shapes (pure) and posts
 * messages; the shell applies them.
 */
import type { ParamValue } from '../kit/types';

/**
 * A request may carry an `id` (a finite number, or a string of at most 64 characters); the
 * `qlab:state` that answers it carries the same `id`, so a host can tell its answer from a
 * change notification sent meanwhile.
 */
export type RequestId = string | number;

export type Incoming =
  | { type: 'qlab:get-state'; id?: RequestId }
  | { type: 'qlab:get-image'; id?: RequestId }
  | { type: 'qlab:set-state'; params: ReadonlyMap<string, unknown>; id?: RequestId };

export interface StateMessage {
  type: 'qlab:state';
  scene: string;
  params: Record<string, ParamValue | string>;
  /** How many presenter steps the scene has (`params.step` is 1 … steps). */
  steps: number;
  derived: Record<string, unknown>;
  /** The `id` of the request this answers; absent on change notifications. */
  id?: RequestId;
}

function readId(data: object): RequestId | undefined {
  const id = (data as { id?: unknown }).id;
  if (typeof id === 'number' && Number.isFinite(id)) return id;
  if (typeof id === 'string' && id.length <= 64) return id;
  return undefined;
}

/** No legitimate state has more parameters than this; more is a malformed message. */
const MAX_PARAMS = 64;

/** Reads a message; null when it is not one of ours (or malformed). Never throws. */
export function readIncoming(data: unknown): Incoming | null {
  try {
    if (!data || typeof data !== 'object' || Array.isArray(data)) return null;
    const type = (data as { type?: unknown }).type;
    const id = readId(data);
    if (type === 'qlab:get-state' || type === 'qlab:get-image')
      return id === undefined ? { type } : { type, id };
    if (type !== 'qlab:set-state') return null;
    const params = (data as { params?: unknown }).params;
    if (!params || typeof params !== 'object' || Array.isArray(params)) return null;
    const keys = Object.keys(params);
    if (keys.length > MAX_PARAMS) return null;
    const map = new Map<string, unknown>();
    for (const k of keys) {
      const v = (params as Record<string, unknown>)[k];
      // Only plain values travel: strings, numbers, booleans, arrays of numbers or strings.
      if (typeof v === 'string' || typeof v === 'number' || typeof v === 'boolean') map.set(k, v);
      else if (
        Array.isArray(v) &&
        v.length <= 16 &&
        v.every((x) => typeof x === 'number' || typeof x === 'string')
      )
        map.set(k, [...v]);
      else map.set(k, null); // reported as a bad value by the validator
    }
    return id === undefined ? { type, params: map } : { type, params: map, id };
  } catch {
    return null;
  }
}

/** Posts a message; one that cannot be cloned (a scene bug) goes as its JSON copy. */
export function post(target: MessageEventSource | Window | null, msg: unknown, origin: string): void {
  if (!target) return;
  try {
    (target as Window).postMessage(msg, origin);
  } catch {
    try {
      (target as Window).postMessage(JSON.parse(JSON.stringify(msg)), origin);
    } catch {
      /* the host went away */
    }
  }
}
