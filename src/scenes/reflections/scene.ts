/**
 * Scene `reflections`, the loaded chunk: `mount` wires the view, the panel, plane dragging and the
 * motion; `model`, `derive`, `derivation` and `describe` are the pure parts the shell calls. State
 * flows one way: the shell's validated params -> `model` (once per state) -> view, panel,
 * derivation. A drag or the panel changes the planes through `ctx.setParams` only.
 *
 * - Play: the composite's motion on the motion clock (`host.motion`), t from 0 to 1 at constant
 *   speed, its t the motion's live value; the end commits t = 1. Repeat: a loop back and forth until
 *   stopped, which commits the t reached. Under reduced motion, play is a jump to t = 1.
 * - A step reached by keys or messages moves to its preset's planes (params.ts); once the shell
 *   hands them back through `update` the figure is framed and the motion plays. A decomposition from
 *   the panel does the same with its four planes.
 */
import type { Motion, MotionClock } from '../../kit/motion';
import { linear } from '../../kit/ease';
import type { SceneChange, SceneMount, Snapshot } from '../../kit/types';
import { h } from '../../kit/dom';
import { compose, decomposeMotion, type Model } from './model';
import { describeModel, detailOf, kindOf, notesOf } from './describe';
import { createPanel } from './panel';
import { PLANE_PARAM_NAMES, STEPS, type Params } from './params';
import { createView } from './view';
import { createPlaneDrag, dragParams } from './view-drag';
import './reflections.css';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** How long the motion plays, in milliseconds (four planes get a little longer). */
const PLAY_MS = 2600;
const PLAY_MS_SCREW = 3400;
/** The step whose derivation is the proof of Theorem 2.1 (its panel links to the statement). */
const PROOF_STEP = 6;

/** Whether the parameters already hold every value of `patch` (then setting it changes nothing). */
function holds(params: Params, patch: Partial<Params>): boolean {
  return (Object.keys(patch) as (keyof Params)[]).every((k) => {
    const a = params[k];
    const b = patch[k];
    if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
    return a === b;
  });
}

const round3 = (t: number): number => Math.round(t * 1000) / 1000;

/** What the player needs of the scene. */
interface PlayerHooks {
  /** The model drawn now (its screw is the motion played). */
  shown(): Model;
  /** Draws the moving body at time t. */
  setTime(t: number): void;
  /** The playing state changed (the panel's buttons follow). */
  changed(): void;
}

/**
 * The composite's motion on the motion clock: once from t = 0 to 1 at constant speed (the end
 * committed), or back and forth until stopped (`stop(true)` commits the t reached). `t` is the
 * time shown while it plays, the motion's live value.
 */
function createPlayer(motion: MotionClock<Params, Snapshot<Params, Model>>, hooks: PlayerHooks) {
  let playing: Motion<Params> | null = null;
  let repeating = false;
  let tNow = 0;
  const livePatch = { t: 0 };
  const live = (): Partial<Params> => {
    livePatch.t = round3(tNow);
    return livePatch;
  };
  const durationMs = (): number => (hooks.shown().count === 4 ? PLAY_MS_SCREW : PLAY_MS);

  /** The end of the motion (also what reduced motion jumps to): t = 1, committed. */
  function ended(): Partial<Params> {
    repeating = false;
    tNow = 1;
    hooks.setTime(1);
    playing = null;
    hooks.changed();
    return { t: 1 };
  }

  function playOnce(): Motion<Params> {
    return motion.play({
      durationMs: durationMs(),
      ease: linear,
      frame(s) {
        tNow = s;
        hooks.setTime(s);
      },
      live,
      end: ended,
    });
  }

  function playRepeat(): Motion<Params> {
    let direction = 1;
    return motion.loop({
      frame(dtMs) {
        tNow += (direction * dtMs) / durationMs();
        if (tNow >= 1) {
          tNow = 1;
          direction = -1;
        } else if (tNow <= 0) {
          tNow = 0;
          direction = 1;
        }
        hooks.setTime(tNow);
      },
      live,
      // Reduced motion: no loop; the motion's end instead.
      reduced: ended,
    });
  }

  return {
    get playing(): boolean {
      return playing?.running === true;
    },
    get repeating(): boolean {
      return repeating;
    },
    get t(): number {
      return tNow;
    },
    set t(t: number) {
      tNow = t;
    },
    /** Plays the motion from t = 0 (stopping the one playing). */
    play(repeat: boolean): void {
      repeating = repeat;
      tNow = 0;
      hooks.setTime(0);
      playing = repeat ? playRepeat() : playOnce();
      hooks.changed();
    },
    /** Stops the motion; with `commit`, the time reached becomes the state's `t`. */
    stop(commit: boolean): void {
      const running = playing;
      playing = null;
      repeating = false;
      if (running?.running) running.stop(commit ? { t: round3(tNow) } : null);
      hooks.changed();
    },
  };
}

export const mount: SceneMount<Params, Model> = (host, initial, ctx) => {
  const { viewport, motion } = host;
  let snap = initial;
  const view = createView(viewport, snap.theme);
  /** What is drawn: the state's model, or during a drag the model of the dragged planes. */
  let shown: Model = snap.model;

  const player = createPlayer(motion, {
    shown: () => shown,
    setTime: (t) => {
      view.setTime(t);
      viewport.requestRender();
    },
    changed: () => syncPanel(),
  });
  player.t = snap.params.t;

  const panel = createPanel(host.panel, snap.lang, {
    play: () => play(false),
    toggleRepeat: () => {
      if (player.repeating) stopMotion(true);
      else play(true);
      syncPanel();
    },
    decompose: (axis, point, angleDeg, slide) => {
      const r = decomposeMotion(axis, point, angleDeg, slide);
      if (!r.ok) return r.error;
      stopMotion(false);
      setPlanesThenPlay(r.params);
      return null;
    },
  });

  const drags = createPlaneDrag(viewport, view, {
    model: () => snap.model,
    layout: () => shown.layout,
    begin: () => stopMotion(false),
    moved: redraw,
    commit: (patch) => ctx.setParams(patch),
  });

  function redraw(): void {
    // During a drag the planes on screen are not the state's yet: their model is built here, from
    // the dragged planes, once per pointer move (the shell's model is of the committed state).
    const drag = drags.current();
    shown = drag ? compose(dragParams(snap.params, drag), drag.layout) : snap.model;
    view.setModel(shown, snap.lang);
    view.setTime(player.playing ? player.t : snap.params.t);
    syncPanel();
    viewport.requestRender();
  }

  // Notes about the axis, over the view itself: it is ill-conditioned, or too far away to draw.
  const viewNote = h('p', { class: 'refl-view-note' });
  viewNote.hidden = true;
  viewport.host.appendChild(viewNote);

  function syncPanel(): void {
    const lang = snap.lang;
    const notes = notesOf(shown, lang);
    panel.setReadout(kindOf(shown, lang), detailOf(shown, lang), notes);
    const axisNotes = notes.slice(shown.determinant === -1 ? 1 : 0);
    viewNote.hidden = axisNotes.length === 0;
    const text = axisNotes.join(' ');
    if (viewNote.textContent !== text) viewNote.textContent = text;
    panel.setMotion(canPlay(), player.playing, player.repeating);
    panel.setProofLink(snap.step === PROOF_STEP);
    viewport.canvas.setAttribute('aria-label', describeModel(shown, lang));
  }

  const canPlay = (): boolean => shown.screw !== null && shown.info.type !== 'identity';

  function play(repeat: boolean): void {
    if (canPlay()) player.play(repeat);
  }
  function stopMotion(commit: boolean): void {
    player.stop(commit);
  }

  // Planes set by the scene itself (a step's preset, a decomposition) play their motion once the
  // shell hands them back through `update`.
  let playWhenPlanesArrive = false;
  function setPlanesThenPlay(patch: Partial<Params>): void {
    if (holds(snap.params, patch)) {
      view.frame(snap.model, !snap.reducedMotion);
      play(false);
      return;
    }
    playWhenPlanesArrive = true;
    ctx.setParams(patch);
  }

  redraw();
  view.frame(snap.model, false);

  function update(next: typeof snap, change: SceneChange<Params>): void {
    snap = next;
    if (change.theme) view.setTheme(next.theme);
    if (change.lang) panel.setLang(next.lang);
    const planesChanged = PLANE_PARAM_NAMES.some((k) => change.params.has(k));
    // New planes, or a time set from outside: the motion in progress no longer applies.
    if (player.playing && !drags.current() && (planesChanged || change.params.has('t'))) stopMotion(false);
    if (!player.playing) player.t = next.params.t;
    redraw();
    const glide = !next.reducedMotion;
    // A step change that comes alone moves to the step's planes: the shell queues this change
    // and hands it back through `update`, where the figure is framed and the motion plays.
    const preset = STEPS[next.step - 1]?.preset;
    if (change.step && !planesChanged && preset) setPlanesThenPlay(preset);
    else if (change.step) view.frame(next.model, glide);
    else if (planesChanged && playWhenPlanesArrive) {
      playWhenPlanesArrive = false;
      view.frame(next.model, glide);
      play(false);
    }
  }

  return {
    update,
    dispose() {
      stopMotion(false);
      drags.release();
      viewNote.remove();
      panel.dispose();
      view.dispose();
    },
  };
};
