/**
 * The `slerp` scene (lecture 2.2), its SceneModule: `model`, `derive`, `derivation` and `describe`
 * are pure (model.ts, derivation.ts, describe.ts); `mount` wires the 3D view (view.ts) and the panel
 * (panel.ts) and owns the animation time.
 *
 * - Play: t goes back and forth between 0 and 1 (one pass per PASS_SECONDS / speed seconds); the
 *   time lives here, not in the state. Each frame samples the three paths into one preallocated
 *   Sample and moves the view and the panel's markers; about every LIVE_THROTTLE_MS the frame's t
 *   goes to `ctx.live` (the derivation, the readout and `qlab:state` follow it). Pausing commits
 *   `t` and `play = 0` with ctx.setParams. With reduced motion, play jumps to t = 1.
 * - A step reached by keys or messages moves to its preset (params.ts): the discrete parameters at
 *   once, t gliding there (not under reduced motion), then committed.
 * - At steps 3 and 5 the step's chart stands in the view's second panel; at steps 2 and 4 that panel
 *   shows the projected S³.
 */
import { LIVE_THROTTLE_MS, type SceneMount } from '../../kit/types';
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
  const viewport = host.viewport;
  let snap = initial;
  const sample = createSample();
  const view = createView(viewport);
  const panel = createPanel(host.panel, ctx, { onPlay, onRewind });

  // Animation state: phase in [0, 2): t = phase on the way out, 2 − phase on the way back.
  let phase = initial.params.t;
  let tLive = initial.params.t;
  let playing = false;
  let stopLoop: (() => void) | null = null;
  // A step's glide of t towards its preset.
  let glideFrom = 0;
  let glideTo = 0;
  let glideMs = -1;
  let sinceLive = 0;
  const livePatch: { t: number } = { t: 0 };
  let lastStep = initial.step;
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

  function frame(dtMs: number): boolean {
    if (playing) {
      phase += (dtMs / 1000) * (snap.params.speed / PASS_SECONDS);
      if (phase >= 2) phase -= 2;
      tLive = phase <= 1 ? phase : 2 - phase;
    } else if (glideMs >= 0) {
      glideMs += dtMs;
      const u = Math.min(1, glideMs / GLIDE_MS);
      tLive = glideFrom + (glideTo - glideFrom) * u * u * (3 - 2 * u);
      if (u >= 1) {
        glideMs = -1;
        tLive = glideTo;
        phase = glideTo;
        apply(tLive);
        ctx.live(null);
        ctx.setParams({ t: glideTo });
        return false;
      }
    } else return false;
    apply(tLive);
    sinceLive += dtMs;
    if (sinceLive >= LIVE_THROTTLE_MS) {
      sinceLive = 0;
      livePatch.t = rounded(tLive);
      ctx.live(livePatch);
    }
    return true;
  }

  /** One frame callback for play and glide; the viewport drops it when it returns false. */
  function tick(dtMs: number): boolean {
    const go = frame(dtMs);
    if (!go) stopLoop = null;
    return go;
  }

  function runLoop(): void {
    if (!stopLoop) stopLoop = viewport.animate(tick);
  }

  function start(): void {
    if (playing) return;
    glideMs = -1;
    playing = true;
    sinceLive = LIVE_THROTTLE_MS;
    runLoop();
  }

  function stop(): void {
    if (!playing) return;
    playing = false;
    stopLoop?.();
    stopLoop = null;
    ctx.live(null);
  }

  function onPlay(): void {
    if (snap.reducedMotion && !playing) {
      // Reduced motion: no animation; "play" is a step to the end.
      tLive = 1;
      phase = 1;
      ctx.setParams({ t: 1, play: false });
      return;
    }
    if (playing) {
      stop();
      ctx.setParams({ play: false, t: rounded(tLive) });
    } else {
      start();
      ctx.setParams({ play: true });
    }
  }
  function onRewind(): void {
    tLive = 0;
    phase = 0;
    glideMs = -1;
    ctx.setParams({ t: 0 });
  }

  /** A new step (keys, messages): its preset, t gliding there. */
  function toPreset(step: number): void {
    const preset = STEPS[step - 1]?.preset;
    if (!preset) return;
    if (playing) stop();
    const { t, ...rest } = preset;
    if (t === undefined || snap.reducedMotion || Math.abs(t - tLive) < 1e-9) {
      ctx.setParams(preset);
      return;
    }
    ctx.setParams({ ...rest, t: snap.params.t });
    glideFrom = tLive;
    glideTo = t;
    glideMs = 0;
    sinceLive = LIVE_THROTTLE_MS;
    runLoop();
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

  function update(next: SlerpSnapshot): void {
    const prev = snap;
    snap = next;
    const stepChanged = next.step !== lastStep;
    lastStep = next.step;
    view.update(next);
    placeChart(next.step);
    // A new t from outside (slider, URL, message) moves the animation there; while paused the
    // state's t is the truth.
    const tChanged =
      next.params.t !== prev.params.t && Math.abs(next.params.t - tLive) > 0.5 / 10 ** T_DECIMALS;
    if ((!playing && glideMs < 0) || tChanged) {
      tLive = next.params.t;
      phase = next.params.t;
      if (tChanged) glideMs = -1;
    }
    if (next.params.play && !playing) {
      if (next.reducedMotion) {
        tLive = 1;
        phase = 1;
        ctx.setParams({ t: 1, play: false });
      } else start();
    } else if (!next.params.play && playing) {
      stop();
      const tc = rounded(tLive);
      if (tc !== next.params.t) ctx.setParams({ t: tc });
    }
    panel.update(next, playing);
    apply(tLive);
    if (stepChanged) toPreset(next.step);
  }

  update(initial);

  return {
    update,
    dispose() {
      stop();
      stopLoop?.();
      if (shownChart) panel.restore(shownChart);
      panel.dispose();
      view.dispose();
    },
  };
};
