/**
 * The `screw` scene, its SceneModule: `model`, `derive`, `derivation` and `describe` are pure
 * (model.ts, derivation.ts, describe.ts); `mount` wires the 3D view (view.ts) and the panel
 * (panel.ts) and says what moves, on the motion clock (`host.motion`):
 *
 * - Play: a loop, t back and forth between 0 and 1 (one pass per PASS_SECONDS / speed seconds). Each
 *   frame samples the three motions into one preallocated Sample and moves the view and the panel's
 *   cursor; the frame's t is the motion's live value. Pausing commits `t` and `play = 0`. Under
 *   reduced motion, play is a step to t = 1.
 * - A step reached by keys or messages moves to its preset (params.ts): `t` and `twist` glide there
 *   (the bars blended afresh each frame into preallocated buffers), then are committed.
 * - At the speed step the speed chart stands in the view's region below the bodies.
 */
import type { Motion } from '../../kit/motion';
import type { SceneChange, SceneMount } from '../../kit/types';
import type { Model, ScrewSnapshot } from './model';
import { blendAt, createBlendFrame } from './model-blend';
import { createSample, sampleAt } from './model-path';
import { createPanel, type Panel } from './panel';
import { PASS_SECONDS, STEPS, type Params } from './params';
import { createView, type View } from './view';
import './screw.css';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** t is committed to the URL with this many decimals, the twist with one. */
const T_DECIMALS = 4;
/** How long a step's glide of t and the twist to its preset takes. */
const GLIDE_MS = 900;

const rounded = (x: number, decimals: number): number => {
  const f = 10 ** decimals;
  return Math.round(x * f) / f;
};

/** The speed chart in the view's region (at the speed step), back in the panel otherwise; returns where it is. */
function placeChart(view: View, panel: Panel, inViewNow: boolean): boolean {
  const inView = view.region.shown;
  if (inView === inViewNow) return inView;
  if (inView) view.region.content.replaceChildren(panel.speedFigure);
  else panel.restoreSpeed();
  return inView;
}

export const mount: SceneMount<Params, Model> = (host, initial, ctx) => {
  const { viewport, motion } = host;
  let snap = initial;
  const sample = createSample();
  const blendFrame = createBlendFrame();
  const view = createView(viewport);
  const panel = createPanel(host.panel, { onPlay, onRewind });

  // Play: phase in [0, 2) goes round; t = phase on the way out, 2 − phase on the way back.
  let phase = initial.params.t;
  let tLive = initial.params.t;
  let twistLive = initial.params.twist;
  let playing: Motion<Params> | null = null;
  let gliding: Motion<Params> | null = null;
  const livePatch: { t: number; twist: number } = { t: 0, twist: 0 };
  let chartInView = false;

  function apply(t: number): void {
    sampleAt(snap.model.path, t, sample);
    view.setFrame(sample, t);
    panel.setFrame(t);
  }

  // The twist the bars show now (NaN: none yet).
  let blendShown = NaN;
  function applyTwist(twistDeg: number): void {
    blendAt((twistDeg * Math.PI) / 180, blendFrame);
    view.setBlend(blendFrame);
    blendShown = twistDeg;
  }

  const live = (): Partial<Params> => {
    livePatch.t = rounded(tLive, T_DECIMALS);
    livePatch.twist = rounded(twistLive, 1);
    return livePatch;
  };
  const shown = (s: ScrewSnapshot): void => panel.update(s, playing?.running === true);

  function start(): void {
    if (playing?.running) return;
    playing = motion.loop({
      frame(dtMs) {
        phase += (dtMs / 1000) * (snap.params.speed / PASS_SECONDS);
        if (phase >= 2) phase -= 2;
        tLive = phase <= 1 ? phase : 2 - phase;
        apply(tLive);
      },
      live,
      reduced() {
        tLive = 1;
        phase = 1;
        return { t: 1, play: false };
      },
    });
  }

  function onPlay(): void {
    if (playing?.running) playing.stop({ play: false, t: rounded(tLive, T_DECIMALS) });
    else {
      start();
      if (playing?.running) ctx.setParams({ play: true });
    }
  }
  function onRewind(): void {
    tLive = 0;
    phase = 0;
    gliding?.stop();
    ctx.setParams({ t: 0 });
  }

  /** A new step (keys, messages): its preset, t and the twist gliding there. */
  function toPreset(step: number): void {
    const preset = STEPS[step - 1]?.preset;
    if (!preset) return;
    playing?.stop();
    const { t, twist, ...rest } = preset;
    const toT = t ?? tLive;
    const toTwist = twist ?? twistLive;
    const still = Math.abs(toT - tLive) < 1e-9 && Math.abs(toTwist - twistLive) < 1e-9;
    if (snap.reducedMotion || still) {
      ctx.setParams(preset);
      return;
    }
    ctx.setParams({ ...rest, t: snap.params.t, twist: snap.params.twist });
    const fromT = tLive;
    const fromTwist = twistLive;
    gliding = motion.play({
      durationMs: GLIDE_MS,
      frame(s) {
        tLive = fromT + (toT - fromT) * s;
        twistLive = fromTwist + (toTwist - fromTwist) * s;
        apply(tLive);
        if (toTwist !== fromTwist) applyTwist(twistLive);
      },
      live,
      shown,
      end() {
        tLive = toT;
        phase = toT;
        twistLive = toTwist;
        return { t: toT, twist: toTwist };
      },
    });
  }

  function update(next: ScrewSnapshot, change?: SceneChange<Params>): void {
    snap = next;
    view.update(next);
    chartInView = placeChart(view, panel, chartInView);
    const moving = playing?.running === true || gliding?.running === true;
    // A new t or twist from outside (slider, URL, message) moves the animation there; while still,
    // the state's values are the truth.
    const tChanged =
      change?.params.has('t') === true && Math.abs(next.params.t - tLive) > 0.5 / 10 ** T_DECIMALS;
    const twistChanged =
      change?.params.has('twist') === true && Math.abs(next.params.twist - twistLive) > 0.05;
    if (!moving || tChanged) {
      tLive = next.params.t;
      phase = next.params.t;
    }
    if (!moving || twistChanged) twistLive = next.params.twist;
    if (twistLive === next.params.twist && blendShown !== twistLive) {
      view.setBlend(next.model.blend.frame);
      blendShown = twistLive;
    }
    if (tChanged || twistChanged) gliding?.stop();
    if (next.params.play && !playing?.running) start();
    else if (!next.params.play && playing?.running) {
      const tc = rounded(tLive, T_DECIMALS);
      playing.stop(tc !== next.params.t ? { t: tc } : null);
    }
    panel.update(next, playing?.running === true);
    apply(tLive);
    if (change?.onlyStep) toPreset(next.step);
  }

  update(initial);

  return {
    update,
    dispose() {
      panel.restoreSpeed();
      panel.dispose();
      view.dispose();
    },
  };
};
