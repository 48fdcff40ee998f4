/**
 * The motion clock: the one way a scene moves anything in time. A scene says WHAT moves (a frame at
 * progress s, the values to show while it moves, what to commit at the end); the clock owns HOW time
 * passes: the frame loop (the viewport's `animate`), the ease, the live tick (the shell's one
 * throttle: the derivation, the readout and the host see the frame's values about every
 * LIVE_THROTTLE_MS), reduced motion (no motion: the end at once) and the commit at the end (once,
 * with `setParams`). The shell makes one clock per mounted view (`host.motion`) and stops it when the
 * view goes, so a scene need not stop it in `dispose`.
 *
 * One motion runs at a time: `play` or `loop` stops the one running (without committing it).
 * Nothing is allocated per frame: the clock's frame callback is made once, and `live()` may return
 * the same object each time (the shell copies it at its tick).
 */
import type { Ease } from './ease';
import { smoothstep } from './ease';

/** What a motion shows while it runs (both optional). */
interface LiveSpec<V, S> {
  /**
   * The frame's values, by parameter name, shown in the derivation, the readout and `qlab:state`
   * (never stored, never in the URL). Asked for every frame; the same object may be returned each
   * time, rewritten in place.
   */
  live?(): Partial<V>;
  /** The snapshot the shell built from `live()` at its tick (a scene's panel can follow it). */
  shown?(snapshot: S): void;
}

/** A motion of a set duration: a glide to a step's figure, a turn, a sweep. */
export interface MotionSpec<V, S> extends LiveSpec<V, S> {
  /** How long it runs, in ms (a value ≤ 0 jumps to the end). */
  readonly durationMs: number;
  /** Raw progress → drawn progress; default `smoothstep`. */
  readonly ease?: Ease;
  /** Draws the frame at progress s ∈ [0, 1] (eased); the last call has s = 1 exactly. */
  frame(s: number): void;
  /**
   * Under reduced motion nothing is drawn between the start and the end; a motion whose end depends
   * on the path (a small rotation followed by continuous Euler angles) asks for this many frames to
   * be computed, undrawn, on the way (default 1: the end alone).
   */
  readonly reducedSubsteps?: number;
  /** What to commit at the end, once (`setParams`); nothing: the stored state is shown again. */
  end?(): Partial<V> | null | void;
}

/** A motion that runs until stopped (a loop played back and forth). */
export interface LoopSpec<V, S> extends LiveSpec<V, S> {
  /** Advances the motion by `dtMs` and draws the frame. */
  frame(dtMs: number): void;
  /** Under reduced motion the loop does not run: what to commit instead (say, the end of a pass). */
  reduced?(): Partial<V> | null | void;
}

export interface Motion<V> {
  /** Whether it is still running (false once it ended, was stopped, or was replaced). */
  readonly running: boolean;
  /** Stops it where it is; commits `commit` when given (else the stored state is shown again). */
  stop(commit?: Partial<V> | null): void;
}

export interface MotionClock<V, S> {
  /** Starts a motion of a set duration (stopping the one running). Under reduced motion: its end at once. */
  play(spec: MotionSpec<V, S>): Motion<V>;
  /** Starts a loop (stopping the one running). Under reduced motion it does not run (`spec.reduced`). */
  loop(spec: LoopSpec<V, S>): Motion<V>;
  /** Whether a motion is running. */
  readonly running: boolean;
  /** Stops the running motion, if any (see `Motion.stop`). */
  stop(commit?: Partial<V> | null): void;
}

/** What the shell gives the clock. */
export interface MotionSink<V, S> {
  /** The viewport's frame loop: `cb` every frame until it returns false; the function returned stops it. */
  animate(cb: (dtMs: number) => boolean): () => void;
  /** `prefers-reduced-motion: reduce` now. */
  reducedMotion(): boolean;
  /**
   * The shell's live tick: the frame's values (null: back to the stored state). Returns the snapshot
   * shown when this call was a tick (the shell's throttle), null otherwise.
   */
  live(patch: Partial<V> | null): S | null;
  /** Commits parameters (`ctx.setParams`); the live values give way to the stored state. */
  commit(patch: Partial<V>): void;
}

/** The handle of a motion that ended as it started (reduced motion, no duration). */
const NO_MOTION: Motion<never> = { running: false, stop() {} };

/** The clock of one mounted view. `dispose` stops the motion running without committing it. */
export function createMotionClock<V, S>(sink: MotionSink<V, S>): MotionClock<V, S> & { dispose(): void } {
  // The motion running: its spec and elapsed time; `current` is its handle.
  let spec: MotionSpec<V, S> | null = null;
  let loopSpec: LoopSpec<V, S> | null = null;
  let elapsedMs = 0;
  let showsLive = false;
  let current: { running: boolean; stop(commit?: Partial<V> | null): void } | null = null;
  // Whether the frame callback is in the viewport's loop, and whether it is running now (a motion
  // that ends inside a frame leaves by returning false; one started from an end's commit stays).
  let registered = false;
  let inFrame = false;
  let unregister: () => void = () => {};

  function showLive(s: LiveSpec<V, S>): void {
    if (!s.live) return;
    showsLive = true;
    const shown = sink.live(s.live());
    if (shown !== null) s.shown?.(shown);
  }

  /** Forgets the running motion: no frames, no handle (nothing committed). */
  function clear(): void {
    spec = null;
    loopSpec = null;
    if (current) current.running = false;
    current = null;
    if (registered && !inFrame) {
      unregister();
      registered = false;
    }
  }

  /**
   * Ends the running motion, then commits what `end` gives (asked after the motion is over, so an
   * `end` may start the next motion), or shows the stored state again.
   */
  function settle(end?: (() => Partial<V> | null | void) | Partial<V> | null): void {
    clear();
    const patch = typeof end === 'function' ? end() : end;
    const live = showsLive;
    showsLive = false;
    if (patch && Object.keys(patch).length > 0) sink.commit(patch);
    else if (live) sink.live(null);
  }

  // One frame callback for every motion, made once.
  const onFrame = (dtMs: number): boolean => {
    inFrame = true;
    try {
      if (spec) {
        const s = spec;
        elapsedMs += dtMs;
        const u = s.durationMs > 0 ? Math.min(1, elapsedMs / s.durationMs) : 1;
        s.frame(u >= 1 ? 1 : (s.ease ?? smoothstep)(u));
        if (u >= 1) settle(() => s.end?.());
        else showLive(s);
      } else if (loopSpec) {
        const s = loopSpec;
        s.frame(dtMs);
        if (loopSpec === s) showLive(s);
      }
    } finally {
      inFrame = false;
    }
    const going = spec !== null || loopSpec !== null;
    if (!going) registered = false;
    return going;
  };

  function start(): Motion<V> {
    elapsedMs = 0;
    const m = {
      running: true,
      stop(commit?: Partial<V> | null) {
        if (current === m) settle(commit);
      },
    };
    current = m;
    if (!registered) {
      unregister = sink.animate(onFrame);
      registered = true;
    }
    return m;
  }

  const clock = {
    play(s: MotionSpec<V, S>): Motion<V> {
      clear();
      const reduced = sink.reducedMotion();
      if (reduced || s.durationMs <= 0) {
        const n = reduced ? Math.max(1, Math.floor(s.reducedSubsteps ?? 1)) : 1;
        const ease = s.ease ?? smoothstep;
        for (let k = 1; k <= n; k++) s.frame(k === n ? 1 : ease(k / n));
        settle(() => s.end?.());
        return NO_MOTION;
      }
      spec = s;
      return start();
    },
    loop(s: LoopSpec<V, S>): Motion<V> {
      clear();
      if (sink.reducedMotion()) {
        settle(() => s.reduced?.());
        return NO_MOTION;
      }
      loopSpec = s;
      return start();
    },
    get running() {
      return current !== null;
    },
    stop(commit?: Partial<V> | null) {
      if (current) settle(commit);
    },
    dispose() {
      clear();
      showsLive = false;
    },
  };

  return clock;
}
