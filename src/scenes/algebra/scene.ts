/**
 * Scene `algebra` (lecture introduction, 1.1–1.2), its own chunk: wires the model, the view, the
 * panel and the derivation, and owns animation time. Two animations: on a step change p and q glide
 * to the step's preset (the frame's values go to `ctx.live`, the end is committed with `setParams`),
 * and at the rotation steps the body turns from 1 to q/|q|. Each step is framed when it opens (a
 * glide, a jump under reduced motion); the reader's orbit is kept within a step.
 */
import './algebra.css';
import { LIVE_THROTTLE_MS, type SceneMount } from '../../kit/types';
import type { MutQuat, Quat } from '../../math/types';
import { boxOfPoints } from '../../render/framing';
import { fillFrame, newFrame, UNIT_QUAT, type AlgebraSnapshot, type Model, type Unit } from './model';
import { STEPS, type Params } from './params';
import { createPanel } from './panel';
import { createView, shows, stepPoints } from './view';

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

const copy4 = (a: ArrayLike<number>): Quat => [a[0], a[1], a[2], a[3]];
const sameQuat = (a: Quat, b: Quat): boolean =>
  a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3];

function sameParams(a: Params, b: Params): boolean {
  return sameQuat(a.p, b.p) && sameQuat(a.q, b.q) && a.u1 === b.u1 && a.u2 === b.u2;
}

export const mount: SceneMount<Params, Model> = (host, snap, ctx) => {
  const viewport = host.viewport;
  let current = snap;
  const view = createView(viewport, snap);
  const panel = createPanel(host.panel, snap, (u1, u2) => ctx.setParams({ u1, u2 }));

  // The glide: p and q from where they are to the step's preset, linearly in ℝ⁴.
  const frame = newFrame();
  const target = newFrame();
  const from: [MutQuat, MutQuat] = [
    [0, 0, 0, 0],
    [0, 0, 0, 0],
  ];
  const to: [MutQuat, MutQuat] = [
    [0, 0, 0, 0],
    [0, 0, 0, 0],
  ];
  const at: [MutQuat, MutQuat] = [
    [0, 0, 0, 0],
    [0, 0, 0, 0],
  ];
  let glideMs = 0;
  let sinceLiveMs = 0;
  let stopGlide: (() => void) | null = null;
  let stopTurn: (() => void) | null = null;

  function endGlide(): void {
    stopGlide?.();
    stopGlide = null;
  }

  function glideFrame(dtMs: number): boolean {
    glideMs += dtMs;
    sinceLiveMs += dtMs;
    const u = Math.min(1, glideMs / GLIDE_DURATION_MS);
    const s = u * u * (3 - 2 * u);
    for (let k = 0; k < 2; k++)
      for (let c = 0; c < 4; c++) at[k][c] = from[k][c] + (to[k][c] - from[k][c]) * s;
    // q passes near 0 only if it glides through it: keep the last frame there.
    const qBig = Math.max(Math.abs(at[1][0]), Math.abs(at[1][1]), Math.abs(at[1][2]), Math.abs(at[1][3]));
    if (u >= 1) {
      stopGlide = null;
      ctx.live(null);
      ctx.setParams({ p: copy4(to[0]), q: copy4(to[1]) });
      return false;
    }
    if (qBig > 1e-6) {
      fillFrame(at[0], at[1], frame);
      const text = sinceLiveMs >= LIVE_THROTTLE_MS;
      view.showFrame(frame, text);
      if (text) {
        sinceLiveMs = 0;
        ctx.live({ p: copy4(at[0]), q: copy4(at[1]) });
      }
    }
    return true;
  }

  /** Glides p and q to the step's preset (a jump under reduced motion); returns the target pair. */
  function towardsPreset(next: AlgebraSnapshot): [Quat, Quat] {
    const preset = STEPS[next.step - 1]?.preset ?? {};
    const p = preset.p ?? next.params.p;
    const q = preset.q ?? next.params.q;
    const units = preset.u1 !== undefined || preset.u2 !== undefined;
    if (units && (preset.u1 !== next.params.u1 || preset.u2 !== next.params.u2))
      ctx.setParams({ u1: preset.u1 ?? next.params.u1, u2: preset.u2 ?? next.params.u2 });
    if (sameQuat(p, next.params.p) && sameQuat(q, next.params.q)) return [p, q];
    if (next.reducedMotion) {
      ctx.setParams({ p, q });
      return [p, q];
    }
    for (let c = 0; c < 4; c++) {
      from[0][c] = next.params.p[c];
      from[1][c] = next.params.q[c];
      to[0][c] = p[c];
      to[1][c] = q[c];
    }
    glideMs = 0;
    sinceLiveMs = LIVE_THROTTLE_MS;
    stopGlide = viewport.animate(glideFrame);
    return [p, q];
  }

  /**
   * Frames what the step is about, for the pair p, q it ends with. At a rotation step the camera
   * turns towards the tip of n, where the turn is seen counter-clockwise and the arc θ face on.
   */
  function frameStep(step: number, p: Quat, q: Quat, u1: Unit, u2: Unit, animate: boolean): void {
    fillFrame(p, q, target);
    const pts = stepPoints(step, target, [UNIT_QUAT[u1], UNIT_QUAT[u2], current.model.unitProduct]);
    let direction: [number, number, number] | undefined;
    if (shows(step).rotation) {
      const { position, target: look } = viewport.getView();
      const d = [position[0] - look[0], position[1] - look[1], position[2] - look[2]];
      const len = Math.hypot(d[0], d[1], d[2]) || 1;
      const n = target.turn.axis;
      direction = [
        d[0] / len + TOWARDS_N * n[0],
        d[1] / len + TOWARDS_N * n[1],
        d[2] / len + TOWARDS_N * n[2],
      ];
    }
    viewport.frameBox(boxOfPoints(pts), { fill: STEP_FILL, animate, direction });
  }

  /** At a rotation step the body turns from 1 to q/|q| (at once under reduced motion). */
  function startTurn(next: AlgebraSnapshot): void {
    stopTurn?.();
    stopTurn = null;
    if (!shows(next.step).rotation || next.reducedMotion) {
      view.setTurn(1);
      return;
    }
    let t = 0;
    view.setTurn(0);
    stopTurn = viewport.animate((dtMs) => {
      t = Math.min(1, t + dtMs / TURN_DURATION_MS);
      view.setTurn(t);
      if (t < 1) return true;
      stopTurn = null;
      return false;
    });
  }

  frameStep(snap.step, snap.params.p, snap.params.q, snap.params.u1, snap.params.u2, false);
  startTurn(snap);

  return {
    update(next) {
      const stepChanged = next.step !== current.step;
      const paramsChanged = !sameParams(next.params, current.params);
      current = next;
      // A change from elsewhere (a control, a message) wins over a glide in progress.
      if (paramsChanged && stopGlide && !stepChanged) {
        endGlide();
        ctx.live(null);
      }
      view.update(next);
      panel.update(next);
      if (!stepChanged) return;
      endGlide();
      // A message that sets the step and parameters together is shown as written.
      const [p, q] = paramsChanged ? [next.params.p, next.params.q] : towardsPreset(next);
      const preset = STEPS[next.step - 1]?.preset ?? {};
      frameStep(
        next.step,
        p,
        q,
        preset.u1 ?? next.params.u1,
        preset.u2 ?? next.params.u2,
        !next.reducedMotion,
      );
      startTurn(next);
    },
    dispose() {
      endGlide();
      stopTurn?.();
      view.dispose();
      panel.dispose();
    },
  };
};
