/**
 * The live tick: an animation's values on screen. The motion clock (src/kit/motion.ts) reports each
 * frame's parameters; at most every LIVE_THROTTLE_MS (measured on the frames, so that a tick lands in
 * the frame that made it, with the scene's own panel and labels: one layout and paint) the frame's
 * snapshot is built once and shown in the derivation, the readout and to the host. The values are
 * never stored or written to the URL; `null` (the motion ended or stopped) goes back to the stored
 * state at once.
 */
import { LIVE_THROTTLE_MS, type AnyParams, type Snapshot } from '../kit/types';
import type { Snapshots } from './snapshots';
import type { Store } from './store';

export interface LiveValues {
  /** A frame's parameters (only those that move), or null at the end: what `ctx.live` does. */
  tick(patch: Partial<AnyParams> | null): Snapshot | null;
  /** What is shown now: the live frame's snapshot, or null when nothing animates. */
  readonly shown: Snapshot | null;
  /** The stored state changed: the live values are dropped (without showing anything). */
  drop(): void;
}

export function createLiveValues(
  store: Store,
  snapshots: Snapshots,
  opts: { loaded(): boolean; onLive(shown: Snapshot): void },
): LiveValues {
  /** The frame's snapshot (the scene's panel gets the same one). */
  let liveSnap: Snapshot | null = null;
  let active = false;
  /** When the last live tick was (performance.now()). */
  let lastLiveMs = -Infinity;

  function show(): void {
    if (!opts.loaded()) return;
    const shown = liveSnap ?? snapshots.current();
    snapshots.renderDerivation(shown, liveSnap !== null);
    snapshots.describe(shown);
    opts.onLive(shown);
  }

  return {
    tick(patch) {
      if (patch === null) {
        if (!active) return null;
        active = false;
        liveSnap = null;
        lastLiveMs = -Infinity;
        show();
        return null;
      }
      const now = performance.now();
      if (now - lastLiveMs < LIVE_THROTTLE_MS) return null;
      lastLiveMs = now;
      active = true;
      liveSnap = opts.loaded()
        ? snapshots.withParams({ ...store.state.params, ...patch } as AnyParams)
        : null;
      show();
      return liveSnap;
    },
    get shown() {
      return liveSnap;
    },
    drop() {
      active = false;
      liveSnap = null;
      lastLiveMs = -Infinity;
    },
  };
}
