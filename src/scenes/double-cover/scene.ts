/**
 * Scene `double-cover`: the module the shell loads (its own chunk). It wires the view (view.ts) and
 * the panel (panel.ts) to the state, and runs the two animations: θ from its value to 720° (the
 * loop), and the belt trick's τ from 0 to 1 (only at 720°; at 360° the attempt, which needs the body
 * to turn once more). An animation's time stays here: each frame poses the view, about every
 * LIVE_THROTTLE_MS the frame's values go to `ctx.live` and the panel, and the end (or a pause) is
 * committed with `ctx.setParams`.
 */
import { fmt, fmtVec } from '../../kit/format';
import { LIVE_THROTTLE_MS, type SceneMount } from '../../kit/types';
import { createLabelLayer } from '../../render/labels';
import { antipodeAngleDeg, model, type DoubleCoverModel, type DoubleCoverSnapshot } from './model';
import { createDoubleCoverPanel, type AnimationShown } from './panel';
import { STEPS, type Params } from './params';
import { ptext, type PanelKey } from './strings';
import { createDoubleCoverView, type PointName } from './view';
import './double-cover.css';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** The loop's speed: two full turns in nine seconds. */
const LOOP_DEG_PER_MS = 720 / 9000;
/** The belt trick's duration. */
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

export const mount: SceneMount<Params, DoubleCoverModel> = (host, initial, ctx) => {
  const { viewport } = host;
  let snap = initial;
  const labels = createLabelLayer(viewport);
  const view = createDoubleCoverView(viewport, labels, snap);

  // ---- Animation --------------------------------------------------------------------------
  /** What runs (loop: θ → `target`; untwist: τ → `target` at 720°; attempt: τ → 1 at 360°). */
  let anim: AnimKind | null = null;
  let target = 0;
  let stopLoop: (() => void) | null = null;
  let liveAngle = snap.model.angleDeg;
  let liveTau = snap.model.untwist;
  let sinceLiveMs = 0;
  /** The patch `ctx.live` gets, rewritten in place (the shell copies it). */
  const livePatch = { angle: 0, untwist: 0 };
  /** The panel's view of the animation, rewritten in place. */
  const shown = { kind: null as AnimKind | null, angleDeg: 0, tau: 0 };

  const t = (key: PanelKey, slots?: Readonly<Record<string, string>>): string => ptext(key, snap.lang, slots);

  function animationShown(): AnimationShown {
    shown.kind = anim;
    shown.angleDeg = liveAngle;
    shown.tau = liveTau;
    return shown;
  }

  const panel = createDoubleCoverPanel(host.panel, snap, {
    play() {
      if (anim === 'loop') {
        stopAnimation();
        commit();
        return;
      }
      startLoop(liveAngle >= 720 ? 0 : liveAngle, 720);
    },
    untwist() {
      if (anim === 'attempt') {
        // Half an attempt is not a state of the URL: back to the start of it.
        stopAnimation();
        liveTau = 0;
        pose();
        ctx.live(null);
        return;
      }
      if (anim === 'untwist') {
        stopAnimation();
        commit();
        return;
      }
      startUntwist(liveTau >= 1 ? 0 : 1);
    },
    useQ: () => usePoint('q'),
    useMinusQ: () => usePoint('-q'),
  });

  function pose(): void {
    view.setPose(liveAngle, snap.model.u, liveTau);
  }

  function stopAnimation(): void {
    stopLoop?.();
    stopLoop = null;
    anim = null;
    panel.showAnimation(animationShown());
  }

  /** Stores the frame on screen (the end of an animation, or a pause). Away from 720° τ is 0. */
  function commit(): void {
    ctx.setParams({ angle: round2(liveAngle), untwist: liveAngle === 720 ? round2(liveTau) : 0 });
  }

  /** The frame's values to the shell (derivation, readout, qlab:state) and to the panel. */
  function showLive(): void {
    livePatch.angle = round2(liveAngle);
    livePatch.untwist = liveAngle === 720 ? round2(liveTau) : 0;
    // The frame's own model (a state that is not stored), built once by the shell for the derivation
    // and the readout, is the panel's table's too: ten times a second.
    const shown = ctx.live(livePatch);
    panel.showLive(shown?.model ?? model({ ...snap, params: { ...snap.params, ...livePatch } }), liveAngle);
  }

  function frameTick(dtMs: number): boolean {
    if (!anim) return false;
    let done: boolean;
    if (anim === 'loop') {
      liveAngle = Math.min(target, liveAngle + LOOP_DEG_PER_MS * dtMs);
      done = liveAngle >= target;
    } else {
      const dir = target >= liveTau ? 1 : -1;
      liveTau = Math.min(1, Math.max(0, liveTau + (dir * dtMs) / UNTWIST_MS));
      done = dir > 0 ? liveTau >= target : liveTau <= target;
      if (done) liveTau = target;
    }
    pose();
    sinceLiveMs += dtMs;
    if (!done) {
      if (sinceLiveMs >= LIVE_THROTTLE_MS) {
        sinceLiveMs = 0;
        showLive();
      }
      return true;
    }
    const kind = anim;
    anim = null;
    stopLoop = null;
    if (kind === 'attempt') {
      finishAttempt();
    } else {
      commit();
      if (kind === 'untwist' && liveTau === 1) ctx.announce(t('saidUntwisted'));
      else if (kind === 'loop' && liveAngle === 720) ctx.announce(t('saidLoopEnd720'));
      else if (kind === 'loop' && liveAngle === 360) ctx.announce(t('saidLoopEnd360'));
    }
    panel.showAnimation(animationShown());
    return false;
  }

  function run(kind: AnimKind, to: number): void {
    anim = kind;
    target = to;
    sinceLiveMs = 0;
    panel.showAnimation(animationShown());
    stopLoop = viewport.animate(frameTick);
  }

  function startLoop(from: number, to: number): void {
    stopAnimation();
    liveAngle = from;
    liveTau = 0;
    pose();
    if (snap.reducedMotion || from >= to) {
      liveAngle = to;
      pose();
      commit();
      return;
    }
    run('loop', to);
  }

  /**
   * The end of the attempt at 360°: the belt is flat and the body back, after one more full turn
   * (about u × w). That is the state "720°, untwisted": commit it as such.
   */
  function finishAttempt(): void {
    liveAngle = 720;
    liveTau = 1;
    pose();
    commit();
    ctx.announce(t('saidAttempt'));
  }

  function startUntwist(to: number): void {
    stopAnimation();
    if (liveAngle === 360 && to === 1) {
      liveTau = 0;
      if (snap.reducedMotion) {
        finishAttempt();
        return;
      }
      ctx.announce(t('saidAttemptStart'));
      run('attempt', 1);
      return;
    }
    if (liveAngle !== 720) {
      ctx.announce(t('saidNoUntwist', { angle: fmt(liveAngle, 2), q: fmtVec(snap.model.q) }));
      return;
    }
    if (snap.reducedMotion) {
      liveTau = to;
      pose();
      commit();
      if (to === 1) ctx.announce(t('saidUntwisted'));
      return;
    }
    run('untwist', to);
  }

  function usePoint(which: PointName): void {
    stopAnimation();
    if (which === 'q') {
      ctx.announce(t('saidUseQ'));
      return;
    }
    const angle = antipodeAngleDeg(snap.model.angleDeg);
    ctx.setParams({ angle, untwist: 0 });
    ctx.announce(t('saidUseMinusQ', { angle: fmt(angle, 2) }));
  }

  // Picking a point in the view (a click that is not an orbit drag).
  let downX = 0;
  let downY = 0;
  let downId = -1;
  const onPointerDown = (e: PointerEvent): void => {
    downX = e.clientX;
    downY = e.clientY;
    downId = e.pointerId;
  };
  const onPointerUp = (e: PointerEvent): void => {
    if (e.pointerId !== downId) return;
    downId = -1;
    if (Math.hypot(e.clientX - downX, e.clientY - downY) > CLICK_SLOP_PX) return;
    const which = view.pick(e.clientX, e.clientY);
    if (which) usePoint(which);
  };
  viewport.canvas.addEventListener('pointerdown', onPointerDown);
  viewport.canvas.addEventListener('pointerup', onPointerUp);

  /** A step reached by keys or a message plays towards its figure (its preset, params.ts). */
  function stepChanged(step: number): void {
    view.frameStep(step, !snap.reducedMotion);
    const end = presetAngle(step);
    if (step === 3 && end !== null) startLoop(0, end);
    else if (step === 4 && end !== null) startLoop(liveAngle === 360 ? 360 : 0, end);
    else if (step === 5) {
      if (liveAngle !== 720) {
        liveAngle = 720;
        liveTau = 0;
        pose();
        commit();
      }
      startUntwist(1);
    }
  }

  function apply(next: DoubleCoverSnapshot, prev: DoubleCoverSnapshot | null): void {
    snap = next;
    if (prev) {
      const a = next.params;
      const b = prev.params;
      const paramsChanged =
        a.angle !== b.angle ||
        a.untwist !== b.untwist ||
        a.axis[0] !== b.axis[0] ||
        a.axis[1] !== b.axis[1] ||
        a.axis[2] !== b.axis[2];
      // Someone else moved the angle or the axis (a control, a message): theirs wins over a
      // running animation (this scene commits only once its animation has stopped).
      if (anim && paramsChanged) stopAnimation();
      // The belt trick's progress is a state only at 720°: any other angle starts the belt twisted.
      if (a.angle !== 720 && a.untwist !== 0) ctx.setParams({ untwist: 0 });
    }
    if (!anim) {
      liveAngle = next.model.angleDeg;
      liveTau = next.model.untwist;
      pose();
    }
    view.update(next);
    panel.update(next, animationShown());
    if (prev && next.step !== prev.step) stepChanged(next.step);
  }

  apply(initial, null);

  return {
    update(next) {
      apply(next, snap);
    },
    dispose() {
      stopAnimation();
      viewport.canvas.removeEventListener('pointerdown', onPointerDown);
      viewport.canvas.removeEventListener('pointerup', onPointerUp);
      view.dispose();
      labels.dispose();
      panel.dispose();
    },
  };
};
