/**
 * Scene `double-cover`: the module the shell loads (its own chunk). It wires the view (view.ts) and
 * the panel (panel.ts) to the state, and says what its three motions move, on the view's motion
 * clock (`host.motion`): θ from its value to 720° (the loop), the belt trick's τ from 0 to 1 (only
 * at 720°), and at 360° the attempt, which flattens the belt only by turning the body once more.
 * The clock owns the time, the live values (the derivation, the readout, `qlab:state` and this
 * panel's table follow the frame) and the commit at the end; a pause commits the frame on screen.
 */
import { fmt, fmtVec } from '../../kit/format';
import { linear } from '../../kit/ease';
import type { Motion, MotionClock } from '../../kit/motion';
import type { SceneChange, SceneContext, SceneMount } from '../../kit/types';
import { createLabelLayer } from '../../render/labels';
import type { Viewport } from '../../render/viewport';
import { antipodeAngleDeg, type DoubleCoverModel, type DoubleCoverSnapshot } from './model';
import { createPanel, type AnimationShown } from './panel';
import { STEPS, type Params } from './params';
import { ptext, type PanelKey } from './strings';
import { createView, type PointName } from './view';
import './double-cover.css';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** The loop's speed: two full turns in nine seconds. */
const LOOP_DEG_PER_MS = 720 / 9000;
/** The belt trick's duration (τ from 0 to 1). */
const UNTWIST_MS = 6000;
/** A pointer that moves less than this between down and up is a click (a pick), not an orbit. */
const CLICK_SLOP_PX = 6;

function round2(x: number): number {
  return Math.round(x * 100) / 100;
}

/** The angle a step's figure ends at (its preset), or null when the step has none. */
function presetAngle(step: number): number | null {
  return STEPS[step - 1]?.preset?.angle ?? null;
}

type AnimKind = 'loop' | 'untwist' | 'attempt';

/** Clicks on the canvas that are not orbit drags, handed to `onClick` (the function returned stops). */
function listenForClicks(
  viewport: Viewport,
  onClick: (clientX: number, clientY: number) => void,
): () => void {
  let downX = 0;
  let downY = 0;
  let downId = -1;
  const onDown = (e: PointerEvent): void => {
    downX = e.clientX;
    downY = e.clientY;
    downId = e.pointerId;
  };
  const onUp = (e: PointerEvent): void => {
    if (e.pointerId !== downId) return;
    downId = -1;
    if (Math.hypot(e.clientX - downX, e.clientY - downY) <= CLICK_SLOP_PX) onClick(e.clientX, e.clientY);
  };
  viewport.canvas.addEventListener('pointerdown', onDown);
  viewport.canvas.addEventListener('pointerup', onUp);
  return () => {
    viewport.canvas.removeEventListener('pointerdown', onDown);
    viewport.canvas.removeEventListener('pointerup', onUp);
  };
}

/** What the player needs: the clock, the shell, and where the frame goes. */
interface PlayerDeps {
  readonly motion: MotionClock<Params, DoubleCoverSnapshot>;
  readonly ctx: SceneContext<Params>;
  /** The state now (its axis, language and q). */
  snap(): DoubleCoverSnapshot;
  /** Draws the frame: θ = angleDeg about the state's axis, the belt trick at τ. */
  pose(angleDeg: number, tau: number): void;
  /** The panel's buttons follow the motion; its table follows the frame's model at each live tick. */
  showAnimation(shown: AnimationShown): void;
  showLive(m: DoubleCoverModel, angleDeg: number): void;
}

/**
 * The frame on screen (θ and the belt's τ) and the motion that moves it, on the clock: the loop,
 * the belt trick and the attempt at 360°, each at constant speed, its end committed by the clock.
 */
function createPlayer(deps: PlayerDeps) {
  const { motion, ctx } = deps;
  let angle = deps.snap().model.angleDeg;
  let tau = deps.snap().model.untwist;
  /** The motion running (its kind, for the panel's buttons), or none. */
  let kind: AnimKind | null = null;
  let running: Motion<Params> | null = null;
  /** The frame's values, rewritten in place (the clock's `live`; the shell copies them). */
  const livePatch = { angle: 0, untwist: 0 };
  const t = (key: PanelKey, slots?: Readonly<Record<string, string>>): string =>
    ptext(key, deps.snap().lang, slots);

  /** The panel's view of the motion (asked when a motion starts or stops, never per frame). */
  function animationShown(): AnimationShown {
    return { kind: running?.running ? kind : null, angleDeg: angle, tau };
  }

  /** The frame on screen as parameters (the clock's `live`): away from 720° the belt's τ is 0. */
  function live(): { angle: number; untwist: number } {
    livePatch.angle = round2(angle);
    livePatch.untwist = angle === 720 ? round2(tau) : 0;
    return livePatch;
  }

  /** Stops the running motion; `commit` stores the frame on screen (a pause). */
  function stop(commit: boolean): void {
    const m = running;
    running = null;
    if (m?.running) m.stop(commit ? { ...live() } : null);
    kind = null;
    deps.showAnimation(animationShown());
  }

  /** Starts a motion of `k` over `durationMs` at constant speed; `end` gives what to commit. */
  function play(
    k: AnimKind,
    durationMs: number,
    frame: (s: number) => void,
    end: () => Partial<Params>,
  ): void {
    stop(false);
    kind = k;
    const m = motion.play({
      durationMs,
      ease: linear,
      frame(s) {
        frame(s);
        deps.pose(angle, tau);
      },
      live,
      shown: (snapshot) => deps.showLive(snapshot.model, angle),
      // Asked once the motion is over (under reduced motion: within this call).
      end() {
        running = null;
        kind = null;
        const patch = end();
        deps.showAnimation(animationShown());
        return patch;
      },
    });
    running = m.running ? m : null;
    deps.showAnimation(animationShown());
  }

  function loop(from: number, to: number): void {
    angle = from;
    tau = 0;
    deps.pose(angle, tau);
    play(
      'loop',
      Math.max(0, to - from) / LOOP_DEG_PER_MS,
      (s) => {
        angle = s >= 1 ? to : from + (to - from) * s;
      },
      () => {
        if (angle === 720) ctx.announce(t('saidLoopEnd720'));
        else if (angle === 360) ctx.announce(t('saidLoopEnd360'));
        return { angle: round2(angle), untwist: 0 };
      },
    );
  }

  /** The attempt at 360°: it ends at "720°, untwisted", the body turned once more (about u × w). */
  function attempt(): void {
    tau = 0;
    ctx.announce(t('saidAttemptStart'));
    play(
      'attempt',
      UNTWIST_MS,
      (s) => {
        tau = s;
      },
      () => {
        angle = 720;
        tau = 1;
        deps.pose(angle, tau);
        ctx.announce(t('saidAttempt'));
        return { angle: 720, untwist: 1 };
      },
    );
  }

  /** The belt trick towards τ = `to` (only at 720°; at 360° the attempt). */
  function untwist(to: number): void {
    if (angle === 360 && to === 1) return attempt();
    if (angle !== 720) {
      stop(false);
      ctx.announce(t('saidNoUntwist', { angle: fmt(angle, 2), q: fmtVec(deps.snap().model.q) }));
      return;
    }
    const from = tau;
    play(
      'untwist',
      Math.abs(to - from) * UNTWIST_MS,
      (s) => {
        tau = s >= 1 ? to : from + (to - from) * s;
      },
      () => {
        if (to === 1) ctx.announce(t('saidUntwisted'));
        return { angle: 720, untwist: round2(tau) };
      },
    );
  }

  return {
    get angle() {
      return angle;
    },
    get tau() {
      return tau;
    },
    /** The kind of the motion running, or null. */
    get kind(): AnimKind | null {
      return running?.running ? kind : null;
    },
    animationShown,
    /** Shows (θ, τ) without a motion (a state, or a step's start); stops nothing. */
    set(angleDeg: number, t: number): void {
      angle = angleDeg;
      tau = t;
      deps.pose(angle, tau);
    },
    stop,
    loop,
    untwist,
  };
}

export const mount: SceneMount<Params, DoubleCoverModel> = (host, initial, ctx) => {
  const { viewport } = host;
  let snap = initial;
  const labels = createLabelLayer(viewport);
  const view = createView(viewport, labels, snap);
  const player = createPlayer({
    motion: host.motion,
    ctx,
    snap: () => snap,
    pose: (angleDeg, tau) => view.setPose(angleDeg, snap.model.u, tau),
    showAnimation: (shown) => panel.showAnimation(shown),
    showLive: (m, angleDeg) => panel.showLive(m, angleDeg),
  });

  const panel = createPanel(host.panel, snap, {
    play() {
      if (player.kind === 'loop') player.stop(true);
      else player.loop(player.angle >= 720 ? 0 : player.angle, 720);
    },
    untwist() {
      if (player.kind === 'attempt') {
        // Half an attempt is not a state of the URL: back to the start of it.
        player.stop(false);
        player.set(player.angle, 0);
      } else if (player.kind === 'untwist') player.stop(true);
      else player.untwist(player.tau >= 1 ? 0 : 1);
    },
    useQ: () => usePoint('q'),
    useMinusQ: () => usePoint('-q'),
  });

  function usePoint(which: PointName): void {
    player.stop(false);
    if (which === 'q') {
      ctx.announce(ptext('saidUseQ', snap.lang));
      return;
    }
    const angle = antipodeAngleDeg(snap.model.angleDeg);
    ctx.setParams({ angle, untwist: 0 });
    ctx.announce(ptext('saidUseMinusQ', snap.lang, { angle: fmt(angle, 2) }));
  }

  const stopClicks = listenForClicks(viewport, (x, y) => {
    const which = view.pick(x, y);
    if (which) usePoint(which);
  });

  /** A step reached by keys or a message plays towards its figure (its preset, params.ts). */
  function stepChanged(step: number): void {
    view.frameStep(step, !snap.reducedMotion);
    const end = presetAngle(step);
    if (step === 3 && end !== null) player.loop(0, end);
    else if (step === 4 && end !== null) player.loop(player.angle === 360 ? 360 : 0, end);
    else if (step === 5) {
      // The belt trick needs 720° (the same rotation as 0°): the body is set there and the belt
      // untwists; the trick's end commits both.
      if (player.angle !== 720) player.set(720, 0);
      player.untwist(1);
    }
  }

  function update(next: DoubleCoverSnapshot, change?: SceneChange<Params>): void {
    snap = next;
    if (change) {
      // Someone else moved the angle or the axis (a control, a message): theirs wins over a
      // running motion (the clock commits only once its motion has ended).
      if (player.kind && change.params.size > 0) player.stop(false);
      // The belt trick's progress is a state only at 720°: any other angle starts the belt twisted.
      if (next.params.angle !== 720 && next.params.untwist !== 0) ctx.setParams({ untwist: 0 });
    }
    if (!player.kind) player.set(next.model.angleDeg, next.model.untwist);
    view.update(next);
    panel.update(next, player.animationShown());
    if (change?.step) stepChanged(next.step);
  }

  update(initial);

  return {
    update,
    dispose() {
      player.stop(false);
      stopClicks();
      view.dispose();
      labels.dispose();
      panel.dispose();
    },
  };
};
