/** The motion clock: progress and ease, the end committed once, the live tick, reduced motion, loops. */
import { describe, expect, it } from 'vitest';
import { linear, smoothstep } from '../../src/kit/ease';
import { createMotionClock, type MotionSink } from '../../src/kit/motion';

type P = { t: number };

/** A sink whose frames are stepped by hand; it records what reached the shell. */
function fakeSink(opts: { reduced?: boolean; tickEvery?: number } = {}) {
  let cb: ((dt: number) => boolean) | null = null;
  const commits: Partial<P>[] = [];
  const lives: (Partial<P> | null)[] = [];
  let calls = 0;
  const sink: MotionSink<P, string> = {
    animate(f) {
      cb = f;
      return () => {
        if (cb === f) cb = null;
      };
    },
    reducedMotion: () => opts.reduced ?? false,
    live(patch) {
      lives.push(patch ? { ...patch } : null);
      if (patch === null) return null;
      calls++;
      return calls % (opts.tickEvery ?? 1) === 0 ? `snap t=${patch.t}` : null;
    },
    commit: (patch) => commits.push(patch),
  };
  const step = (dt: number): boolean => {
    const f = cb;
    if (!f) return false;
    const go = f(dt);
    if (!go && cb === f) cb = null;
    return go;
  };
  return {
    sink,
    commits,
    lives,
    step,
    get looping() {
      return cb !== null;
    },
  };
}

describe('eases', () => {
  it('start at 0, end at 1, clamp outside, smoothstep at rest at both ends', () => {
    for (const e of [smoothstep, linear]) {
      expect(e(0)).toBe(0);
      expect(e(1)).toBe(1);
      expect(e(-2)).toBe(0);
      expect(e(3)).toBe(1);
    }
    expect(smoothstep(0.5)).toBe(0.5);
    expect(smoothstep(0.01)).toBeLessThan(0.01 * 0.1);
    expect(1 - smoothstep(0.99)).toBeLessThan(0.01 * 0.1);
    expect(linear(0.3)).toBe(0.3);
  });
});

describe('createMotionClock: a motion of a set duration', () => {
  it('draws eased progress each frame, ends at s = 1 exactly and commits the end once', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    const seen: number[] = [];
    let ends = 0;
    const m = clock.play({
      durationMs: 100,
      frame: (s) => seen.push(s),
      live: () => ({ t: seen[seen.length - 1] }),
      end: () => {
        ends++;
        return { t: 1 };
      },
    });
    expect(m.running).toBe(true);
    expect(clock.running).toBe(true);
    f.step(25);
    f.step(25);
    expect(seen).toEqual([smoothstep(0.25), smoothstep(0.5)]);
    f.step(25);
    expect(f.step(40)).toBe(false);
    expect(seen[seen.length - 1]).toBe(1);
    expect(ends).toBe(1);
    expect(f.commits).toEqual([{ t: 1 }]);
    expect(m.running).toBe(false);
    expect(clock.running).toBe(false);
    expect(f.looping).toBe(false);
  });

  it('uses the ease it is given', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    const seen: number[] = [];
    clock.play({ durationMs: 100, ease: linear, frame: (s) => seen.push(s) });
    f.step(30);
    expect(seen).toEqual([0.3]);
  });

  it('passes the shell the frame values every frame, and the tick snapshot to `shown`', () => {
    const f = fakeSink({ tickEvery: 2 });
    const clock = createMotionClock(f.sink);
    const shown: string[] = [];
    const patch = { t: 0 };
    clock.play({
      durationMs: 100,
      ease: linear,
      frame: (s) => (patch.t = s),
      live: () => patch,
      shown: (snap) => shown.push(snap),
    });
    for (let k = 0; k < 4; k++) f.step(10);
    expect(f.lives.length).toBe(4);
    expect(shown).toEqual(['snap t=0.2', 'snap t=0.4']);
  });

  it('a motion with no commit gives the stored state back to the shell (live null) at its end', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    clock.play({ durationMs: 20, frame: () => {}, live: () => ({ t: 0.5 }) });
    f.step(10);
    f.step(10);
    expect(f.lives[f.lives.length - 1]).toBeNull();
    expect(f.commits).toEqual([]);
  });

  it('stop() commits what it is given, or goes back to the stored state; a stopped motion never ends', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    let ends = 0;
    const m = clock.play({
      durationMs: 100,
      frame: () => {},
      live: () => ({ t: 0.1 }),
      end: () => (ends++, { t: 1 }),
    });
    f.step(10);
    m.stop({ t: 0.25 });
    expect(f.commits).toEqual([{ t: 0.25 }]);
    expect(f.looping).toBe(false);
    f.step(200);
    expect(ends).toBe(0);
    const m2 = clock.play({ durationMs: 100, frame: () => {}, live: () => ({ t: 0.1 }) });
    f.step(10);
    m2.stop();
    expect(f.lives[f.lives.length - 1]).toBeNull();
    expect(f.commits.length).toBe(1);
  });

  it('a second play replaces the first without committing it, on the same frame loop', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    const a: number[] = [];
    const b: number[] = [];
    const first = clock.play({
      durationMs: 100,
      ease: linear,
      frame: (s) => a.push(s),
      end: () => ({ t: 9 }),
    });
    f.step(50);
    clock.play({ durationMs: 100, ease: linear, frame: (s) => b.push(s), end: () => ({ t: 2 }) });
    expect(first.running).toBe(false);
    f.step(50);
    f.step(50);
    expect(a).toEqual([0.5]);
    expect(b).toEqual([0.5, 1]);
    expect(f.commits).toEqual([{ t: 2 }]);
  });

  it('a motion started from an end commit keeps running (the frame loop is not dropped)', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    const second: number[] = [];
    clock.play({
      durationMs: 10,
      frame: () => {},
      end: () => {
        clock.play({ durationMs: 100, ease: linear, frame: (s) => second.push(s) });
      },
    });
    expect(f.step(10)).toBe(true);
    f.step(50);
    expect(second).toEqual([0.5]);
  });

  it('under reduced motion: no frame loop, the end drawn and committed at once; substeps computed on the way', () => {
    const f = fakeSink({ reduced: true });
    const clock = createMotionClock(f.sink);
    const seen: number[] = [];
    const m = clock.play({
      durationMs: 1000,
      frame: (s) => seen.push(s),
      end: () => ({ t: 1 }),
      reducedSubsteps: 4,
    });
    expect(m.running).toBe(false);
    expect(f.looping).toBe(false);
    expect(seen).toEqual([smoothstep(0.25), smoothstep(0.5), smoothstep(0.75), 1]);
    expect(f.commits).toEqual([{ t: 1 }]);
  });

  it('dispose stops the motion without committing', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    clock.play({ durationMs: 100, frame: () => {}, end: () => ({ t: 1 }) });
    f.step(10);
    clock.dispose();
    expect(f.looping).toBe(false);
    expect(f.commits).toEqual([]);
    expect(clock.running).toBe(false);
  });
});

describe('createMotionClock: loops', () => {
  it('advance by dt until stopped; stop commits', () => {
    const f = fakeSink();
    const clock = createMotionClock(f.sink);
    let total = 0;
    const m = clock.loop({ frame: (dt) => (total += dt), live: () => ({ t: total }) });
    for (let k = 0; k < 5; k++) expect(f.step(16)).toBe(true);
    expect(total).toBe(80);
    m.stop({ t: 0.5 });
    expect(f.commits).toEqual([{ t: 0.5 }]);
    expect(f.step(16)).toBe(false);
  });

  it('under reduced motion a loop does not run and commits what `reduced` gives', () => {
    const f = fakeSink({ reduced: true });
    const clock = createMotionClock(f.sink);
    const m = clock.loop({ frame: () => {}, reduced: () => ({ t: 1 }) });
    expect(m.running).toBe(false);
    expect(f.looping).toBe(false);
    expect(f.commits).toEqual([{ t: 1 }]);
  });
});
