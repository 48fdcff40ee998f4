/**
 * The `slerp` scene (lecture 2.2), its SceneModule: `model`, `derive`, `derivation` and `describe`
 * are pure (model.ts, derivation.ts, describe.ts); `mount` wires the 3D view (view.ts) and the panel
 * (panel.ts) and owns the animation time.
 *
 * - Play: a loop on the motion clock (`host.motion`): t goes back and forth between 0 and 1 (one
 *   pass per PASS_SECONDS / speed seconds). Each frame samples the three paths into one
 *   preallocated Sample and moves the view and the panel's markers; the frame's t is the motion's
 *   live value (the derivation, the readout and `qlab:state` follow it). Pausing commits `t` and
 *   `play = 0`. With reduced motion, play jumps to t = 1.
 * - A step reached by keys or messages moves to its preset (params.ts): the discrete parameters at
 *   once, t gliding there (not under reduced motion), then committed.
 * - At steps 3 and 5 the step's chart stands in the view's second panel; at steps 2 and 4 that panel
 *   shows the projected S³.
 */
import type { Motion } from '../../kit/motion';
import type { SceneChange, SceneMount } from '../../kit/types';
import { chartOf, createSample, sampleAt, type Model, type SlerpSnapshot } from './model';
import { createPanel, type FigureName } from './panel';
import { PASS_SECONDS, STEPS, type Params } from './params';
import { createView } from './view';
import './slerp.css';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** t is committed to the URL with this many decimals. */
const T_DECIMALS = 4;
/** How long a step's glide of t to its preset takes. */
const GLIDE_MS = 900;

export const mount: SceneMount<Params, Model> = (host, initial, ctx) => {
  const { viewport, motion } = host;
  let snap = initial;
  const sample = createSample();
  const view = createView(viewport);
  const panel = createPanel(host.panel, ctx, { onPlay, onRewind });

  // Play: phase in [0, 2) goes round; t = phase on the way out, 2 − phase on the way back.
  let phase = initial.params.t;
  let tLive = initial.params.t;
  let playing: Motion<Params> | null = null;
  let gliding: Motion<Params> | null = null;
  const livePatch: { t: number } = { t: 0 };
  let shownChart: FigureName | null = null;

  function apply(t: number): void {
    sampleAt(snap.model.path, t, snap.params.precision, sample);
    view.setFrame(sample);
    panel.setFrame(t, sample);
  }

  function rounded(t: number): number {
    const f = 10 ** T_DECIMALS;
    return Math.round(t * f) / f;
  }

  const live = (): Partial<Params> => {
    livePatch.t = rounded(tLive);
    return livePatch;
  };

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
      // Reduced motion: no animation; "play" is a step to the end.
      reduced() {
        tLive = 1;
        phase = 1;
        return { t: 1, play: false };
      },
    });
  }

  function onPlay(): void {
    if (playing?.running) playing.stop({ play: false, t: rounded(tLive) });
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

  /** A new step (keys, messages): its preset, t gliding there. */
  function toPreset(step: number): void {
    const preset = STEPS[step - 1]?.preset;
    if (!preset) return;
    playing?.stop();
    const { t, ...rest } = preset;
    if (t === undefined || snap.reducedMotion || Math.abs(t - tLive) < 1e-9) {
      ctx.setParams(preset);
      return;
    }
    ctx.setParams({ ...rest, t: snap.params.t });
    const from = tLive;
    gliding = motion.play({
      durationMs: GLIDE_MS,
      frame(s) {
        tLive = from + (t - from) * s;
        apply(tLive);
      },
      live,
      end() {
        tLive = t;
        phase = t;
        return { t };
      },
    });
  }

  /** The step's chart in the view's second panel (steps 3 and 5); back in the panel otherwise. */
  function placeChart(step: number): void {
    const c = chartOf(step);
    const chart = view.split.mode === 'chart' && c !== 'none' && c !== 'circle' ? c : null;
    if (chart === shownChart) return;
    if (shownChart) panel.restore(shownChart);
    if (chart) view.split.content.replaceChildren(panel.figure(chart));
    shownChart = chart;
  }

  function update(next: SlerpSnapshot, change?: SceneChange<Params>): void {
    snap = next;
    view.update(next);
    placeChart(next.step);
    // A new t from outside (slider, URL, message) moves the animation there; while still, the
    // state's t is the truth.
    const tChanged =
      change?.params.has('t') === true && Math.abs(next.params.t - tLive) > 0.5 / 10 ** T_DECIMALS;
    const moving = playing?.running === true || gliding?.running === true;
    if (!moving || tChanged) {
      tLive = next.params.t;
      phase = next.params.t;
      if (tChanged) gliding?.stop();
    }
    if (next.params.play && !playing?.running) start();
    else if (!next.params.play && playing?.running) {
      const tc = rounded(tLive);
      playing.stop(tc !== next.params.t ? { t: tc } : null);
    }
    panel.update(next, playing?.running === true);
    apply(tLive);
    if (change?.step) toPreset(next.step);
  }

  update(initial);

  return {
    update,
    dispose() {
      if (shownChart) panel.restore(shownChart);
      panel.dispose();
      view.dispose();
    },
  };
};
