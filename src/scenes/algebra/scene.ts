/**
 * Scene `algebra` (lecture introduction, 1.1–1.2), its own chunk: wires the model, the view, the
 * panel and the derivation, and says what moves on a step change; the motion clock (`host.motion`)
 * owns how time passes. A step reached by keys or messages is one motion: p and q glide to the
 * step's preset (linearly in ℝ⁴, eased; the frame's values are the motion's live values, the end is
 * committed), and at the rotation steps the body turns from 1 to q/|q| at a constant rate. Each
 * step is framed when it opens (a camera glide, a jump under reduced motion); the reader's orbit is
 * kept within a step.
 */
import './algebra.css';
import { linear, smoothstep } from '../../kit/ease';
import type { Motion, MotionClock } from '../../kit/motion';
import type { SceneChange, SceneMount } from '../../kit/types';
import type { MutQuat, Quat } from '../../math/types';
import { boxOfPoints } from '../../render/framing';
import type { Viewport } from '../../render/viewport';
import { fillFrame, newFrame, UNIT_QUAT, type AlgebraSnapshot, type Model, type Unit } from './model';
import { STEPS, type Params } from './params';
import { createPanel } from './panel';
import { createView, shows, stepPoints, type View } from './view';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** How long p and q take to glide to a step's preset, and the body to turn from 1 to q/|q|. */
const GLIDE_DURATION_MS = 700;
const TURN_DURATION_MS = 1200;
/** Share of the view's shorter side the step's objects fill. */
const STEP_FILL = 0.9;
/** How far the camera leans towards the tip of n at a rotation step (added to its direction). */
const TOWARDS_N = 1.4;
/** Below this largest component, q is (nearly) zero on its glide: the last frame stays on screen. */
const Q_TINY = 1e-6;

const sameQuat = (a: Quat, b: Quat): boolean =>
  a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3];
const copy = (a: ArrayLike<number>): MutQuat => [a[0], a[1], a[2], a[3]];
const zeroPair = (): [MutQuat, MutQuat] => [
  [0, 0, 0, 0],
  [0, 0, 0, 0],
];

/**
 * A step's motion on the clock: p and q from `from` to `to` over GLIDE_DURATION_MS (smoothstep)
 * and, at a rotation step, the body's turn from 1 to q/|q| over TURN_DURATION_MS (constant rate),
 * both from the motion's start; the end commits the pair. Under reduced motion the clock draws the
 * end at once. Nothing is allocated per frame.
 */
function createStepMotion(motion: MotionClock<Params, AlgebraSnapshot>, view: View) {
  const from = zeroPair();
  const to = zeroPair();
  const at = zeroPair();
  const frame = newFrame();
  let glides = false;
  let turns = false;
  /** The share of the turn done when the motion started (a turn resumed after a glide gave way). */
  let turnFrom = 0;
  let turnAt = 1;
  let running: Motion<Params> | null = null;
  // The live values: written in place each frame; copied into fresh arrays once the shell has shown
  // them (it keeps that snapshot), so nothing it holds changes under it.
  const livePatch: { p: MutQuat; q: MutQuat } = { p: [0, 0, 0, 0], q: [0, 0, 0, 0] };

  function glideFrame(elapsedMs: number): void {
    const s = smoothstep(elapsedMs / GLIDE_DURATION_MS);
    for (let k = 0; k < 2; k++)
      for (let c = 0; c < 4; c++) at[k][c] = from[k][c] + (to[k][c] - from[k][c]) * s;
    // q passes near 0 only if it glides through it: keep the last frame there.
    const q = at[1];
    if (Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3])) <= Q_TINY) return;
    fillFrame(at[0], at[1], frame);
    for (let c = 0; c < 4; c++) {
      livePatch.p[c] = at[0][c];
      livePatch.q[c] = at[1][c];
    }
    view.showFrame(frame, false);
  }

  function play(): void {
    const durationMs = turns ? (1 - turnFrom) * TURN_DURATION_MS : GLIDE_DURATION_MS;
    if (turns) view.setTurn(turnFrom);
    for (let c = 0; c < 4; c++) {
      livePatch.p[c] = from[0][c];
      livePatch.q[c] = from[1][c];
    }
    running = motion.play({
      durationMs,
      ease: linear,
      frame(u) {
        const elapsedMs = u * durationMs;
        if (turns) {
          turnAt = turnFrom + elapsedMs / TURN_DURATION_MS;
          view.setTurn(u >= 1 ? 1 : turnAt);
        }
        if (glides) glideFrame(u >= 1 ? GLIDE_DURATION_MS : elapsedMs);
      },
      live: glides ? () => livePatch : undefined,
      shown() {
        view.showFrame(frame, true);
        livePatch.p = copy(livePatch.p);
        livePatch.q = copy(livePatch.q);
      },
      end() {
        turnAt = 1;
        return glides ? { p: copy(to[0]), q: copy(to[1]) } : null;
      },
    });
  }

  return {
    /** Starts the step's motion from the stored pair `now` to `target` (a turn when `turn`). */
    start(now: readonly [Quat, Quat], target: readonly [Quat, Quat], turn: boolean): void {
      glides = !sameQuat(now[0], target[0]) || !sameQuat(now[1], target[1]);
      turns = turn;
      turnFrom = 0;
      turnAt = turns ? 0 : 1;
      for (let k = 0; k < 2; k++)
        for (let c = 0; c < 4; c++) {
          from[k][c] = now[k][c];
          to[k][c] = target[k][c];
        }
      if (glides || turns) play();
      else {
        motion.stop();
        view.setTurn(1);
      }
    },
    /** A pair set from elsewhere (a control, a message) wins over a glide; a turn goes on. */
    yieldGlide(): void {
      if (!running?.running || !glides) return;
      running.stop();
      glides = false;
      if (!turns || turnAt >= 1) return;
      turnFrom = turnAt;
      play();
    },
  };
}

/**
 * Frames what the step is about, for the pair p, q it ends with (`f`, a scratch frame). At a
 * rotation step the camera turns towards the tip of n, where the turn is seen counter-clockwise and
 * the arc θ face on.
 */
function frameStep(
  viewport: Viewport,
  f: ReturnType<typeof newFrame>,
  snap: AlgebraSnapshot,
  p: Quat,
  q: Quat,
  u1: Unit,
  u2: Unit,
  animate: boolean,
): void {
  const step = snap.step;
  fillFrame(p, q, f);
  const pts = stepPoints(step, f, [UNIT_QUAT[u1], UNIT_QUAT[u2], snap.model.unitProduct]);
  let direction: [number, number, number] | undefined;
  if (shows(step).rotation) {
    const { position, target: look } = viewport.getView();
    const d = [position[0] - look[0], position[1] - look[1], position[2] - look[2]];
    const len = Math.hypot(d[0], d[1], d[2]) || 1;
    const n = f.turn.axis;
    direction = [d[0] / len + TOWARDS_N * n[0], d[1] / len + TOWARDS_N * n[1], d[2] / len + TOWARDS_N * n[2]];
  }
  viewport.frameBox(boxOfPoints(pts), { fill: STEP_FILL, animate, direction });
}

export const mount: SceneMount<Params, Model> = (host, snap, ctx) => {
  const { viewport } = host;
  const view = createView(viewport, snap);
  const panel = createPanel(host.panel, snap, { onPick: (u1, u2) => ctx.setParams({ u1, u2 }) });
  const stepMotion = createStepMotion(host.motion, view);
  const target = newFrame();

  /**
   * A new step: p and q glide to its preset unless the change `written` set them too (a message
   * that sets the step and the parameters together is shown as written); the units of the table
   * are set at once; the body turns at a rotation step; the camera frames the step's end.
   */
  function toStep(next: AlgebraSnapshot, written: boolean): void {
    const preset = STEPS[next.step - 1]?.preset ?? {};
    const { params } = next;
    const p = written ? params.p : (preset.p ?? params.p);
    const q = written ? params.q : (preset.q ?? params.q);
    const u1 = preset.u1 ?? params.u1;
    const u2 = preset.u2 ?? params.u2;
    const units = preset.u1 !== undefined || preset.u2 !== undefined;
    if (!written && units && (u1 !== params.u1 || u2 !== params.u2)) ctx.setParams({ u1, u2 });
    stepMotion.start([params.p, params.q], [p, q], shows(next.step).rotation);
    frameStep(viewport, target, next, p, q, u1, u2, !next.reducedMotion);
  }

  function update(next: AlgebraSnapshot, change: SceneChange<Params>): void {
    if ((change.params.has('p') || change.params.has('q')) && !change.step) stepMotion.yieldGlide();
    view.update(next);
    panel.update(next);
    if (change.step) toStep(next, !change.onlyStep);
  }

  const { p, q, u1, u2 } = snap.params;
  frameStep(viewport, target, snap, p, q, u1, u2, false);
  if (shows(snap.step).rotation) stepMotion.start([p, q], [p, q], true);

  return {
    update,
    dispose() {
      view.dispose();
      panel.dispose();
    },
  };
};
