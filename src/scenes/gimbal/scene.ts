/**
 * Scene `gimbal`: wires the view (view.ts), the panel (panel.ts) and the model, and owns the
 * animations' time: a glide to a step's figure, "go to the lock", the sweep at the lock, and a small
 * rotation about x, y or z. The live angles are degrees, like the state; while an animation plays the
 * frame's values go to `ctx.live` and the panel (throttled), and the end is committed with
 * `ctx.setParams`. The frame callback allocates nothing but the throttled live patch.
 */
import type { SceneMount, Snapshot } from '../../kit/types';
import { LIVE_THROTTLE_MS } from '../../kit/types';
import {
  dot,
  fromAxisAngle,
  mul,
  nearestEulerAngles,
  parseEulerOrder,
  toEuler,
  wrapAngle,
  type EulerResult,
  type MutQuat,
  type MutVec3,
  type Vec3,
} from '../../math';
import './gimbal.css';
import { DEG, model, type Angles, type GimbalModel } from './model';
import { createGimbalPanel, type NudgeReport } from './panel';
import { STEPS, type Params } from './params';
import { createGimbalView } from './view';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** How long each animation plays: the glide to a step's figure, to the lock, the sweep, a nudge. */
const DURATION_MS = { step: 1400, toLock: 1600, sweep: 3200, nudge: 1400 } as const;
/** How far a nudge turns the body, and how far the sweep turns the outer ring (the inner one back). */
const NUDGE_DEG = 10;
const SWEEP_DEG = 120;
/** Substeps used to follow a small rotation when motion is reduced (no frames drawn between). */
const REDUCED_SUBSTEPS = 120;
const UNIT_AXES: readonly Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

type Snap = Snapshot<Params, GimbalModel>;

type Anim =
  | { kind: 'glide'; elapsed: number; from: Angles; to: Angles }
  | { kind: 'sweep'; elapsed: number; from: Angles; sign: 1 | -1 }
  | {
      kind: 'nudge';
      elapsed: number;
      axis: 0 | 1 | 2;
      from: Angles;
      q0: MutQuat;
      lastE: number;
      maxRatio: number;
    };

function ease(u: number): number {
  return u <= 0 ? 0 : u >= 1 ? 1 : u * u * (3 - 2 * u);
}

/** Degrees rounded to 1e-6 and wrapped into (−180°, 180°]: what a finished animation commits. */
function commitDeg(deg: number): number {
  return Math.round((wrapAngle(deg * DEG) / DEG) * 1e6) / 1e6;
}

/**
 * The angles of a step's figure for the order shown: the step's preset, with the middle angle moved
 * to the same distance from this order's lock (proper Euler orders lock at 0°, not at 90°).
 */
function stepTarget(step: number, m: GimbalModel): Angles | null {
  const p = STEPS[step - 1]?.preset;
  if (!p || p.yaw === undefined || p.pitch === undefined || p.roll === undefined) return null;
  return [p.yaw, m.seq.proper ? 90 - p.pitch : p.pitch, p.roll];
}

export const mount: SceneMount<Params, GimbalModel> = (host, initial, ctx) => {
  const { viewport } = host;
  let snap = initial;
  const view = createGimbalView(viewport, snap);

  // Scratch (the frame callback allocates nothing).
  const live: MutVec3 = [0, 0, 0];
  const prevRad: MutVec3 = [0, 0, 0];
  const liveRad: MutVec3 = [0, 0, 0];
  const liveQ: MutQuat = [1, 0, 0, 0];
  const stepQ: MutQuat = [1, 0, 0, 0];
  const eul: EulerResult = { angles: [0, 0, 0], gimbalLock: false };

  let anim: Anim | null = null;
  let stopAnim: (() => void) | null = null;
  let sinceLiveMs = 0;

  const panel = createGimbalPanel(host.panel, {
    toLock: () => {
      const m = snap.model;
      const to: Angles = [m.anglesDeg[0], m.lockAngleDeg, m.anglesDeg[2]];
      start({ kind: 'glide', elapsed: 0, from: [...m.anglesDeg], to }, DURATION_MS.toLock);
    },
    sweep: () => {
      const m = snap.model;
      if (m.gimbalLock)
        start({ kind: 'sweep', elapsed: 0, from: [...m.anglesDeg], sign: m.lock.sign }, DURATION_MS.sweep);
    },
    nudge: (axis) => {
      const m = snap.model;
      const a: Anim = {
        kind: 'nudge',
        elapsed: 0,
        axis,
        from: [...m.anglesDeg],
        q0: [...m.quaternion],
        lastE: 0,
        maxRatio: 0,
      };
      start(a, DURATION_MS.nudge);
    },
  });

  const panelView = (busy: boolean, live = false) => ({
    lang: snap.lang,
    projector: snap.theme === 'projector',
    busy,
    live,
  });

  /** Advances the running animation to progress u in [0, 1]; writes `live` (degrees), and `liveQ` for a nudge. */
  function advance(a: Anim, u: number): void {
    const e = ease(u);
    if (a.kind === 'glide') {
      for (let k = 0; k < 3; k++) live[k] = u >= 1 ? a.to[k] : a.from[k] + (a.to[k] - a.from[k]) * e;
    } else if (a.kind === 'sweep') {
      const s = parseEulerOrder(snap.model.order);
      const t = SWEEP_DEG * e;
      live[0] = a.from[0];
      live[1] = a.from[1];
      live[2] = a.from[2];
      live[s.outer.angleIndex] += t;
      live[s.inner.angleIndex] -= a.sign * t;
    } else {
      fromAxisAngle(UNIT_AXES[a.axis], NUDGE_DEG * DEG * e, stepQ);
      // Space-frame rotation: applied after the current orientation, q(t) = q_axis(δ t) q0.
      mul(stepQ, a.q0, liveQ);
      toEuler(liveQ, snap.model.order, eul);
      for (let k = 0; k < 3; k++) prevRad[k] = live[k] * DEG;
      nearestEulerAngles(eul.angles, prevRad, snap.model.order, liveRad);
      const dBody = NUDGE_DEG * DEG * (e - a.lastE);
      if (dBody > 1e-9) {
        let dRing = 0;
        for (let k = 0; k < 3; k++) dRing = Math.max(dRing, Math.abs(liveRad[k] - prevRad[k]));
        a.maxRatio = Math.max(a.maxRatio, dRing / dBody);
      }
      a.lastE = e;
      for (let k = 0; k < 3; k++) live[k] = liveRad[k] / DEG;
    }
  }

  /** The frame on screen, in the panel and (throttled by the shell) the derivation and `qlab:state`. */
  function showLive(): void {
    const patch = { yaw: live[0], pitch: live[1], roll: live[2] };
    // A model of the frame's state, not the stored one (built once, by the shell, for the derivation
    // too): the panel's numbers follow the animation (a panel out of view waits: see panel.ts).
    const shown = ctx.live(patch);
    panel.update(
      shown?.model ?? model({ ...snap, params: { ...snap.params, ...patch } }),
      panelView(true, true),
    );
  }

  function start(a: Anim, durationMs: number): void {
    if (anim) return;
    anim = a;
    live[0] = a.from[0];
    live[1] = a.from[1];
    live[2] = a.from[2];
    panel.update(snap.model, panelView(true));
    if (snap.reducedMotion) {
      const n = a.kind === 'nudge' ? REDUCED_SUBSTEPS : 1;
      for (let k = 1; k <= n; k++) advance(a, k / n);
      finish();
      return;
    }
    sinceLiveMs = 0;
    stopAnim = viewport.animate((dt) => {
      if (!anim) return false;
      anim.elapsed += dt;
      const u = Math.min(1, anim.elapsed / durationMs);
      advance(anim, u);
      view.pose(live, anim.kind === 'nudge' ? liveQ : null, true);
      if (u >= 1) {
        finish();
        return false;
      }
      sinceLiveMs += dt;
      if (sinceLiveMs >= LIVE_THROTTLE_MS) {
        sinceLiveMs = 0;
        showLive();
      }
      return true;
    });
  }

  function finish(): void {
    const a = anim;
    if (!a) return;
    anim = null;
    stopAnim = null;
    if (a.kind === 'nudge') {
      const s = dot(liveQ, a.q0) < 0 ? -1 : 1;
      let dq2 = 0;
      for (let k = 0; k < 4; k++) dq2 += (liveQ[k] - s * a.q0[k]) ** 2;
      const report: NudgeReport = {
        axis: a.axis,
        deltaDeg: NUDGE_DEG,
        jumpsDeg: [live[0] - a.from[0], live[1] - a.from[1], live[2] - a.from[2]],
        dq: Math.sqrt(dq2),
        maxSpeedRatio: a.maxRatio,
      };
      panel.setNudge(report);
    }
    const patch = { yaw: commitDeg(live[0]), pitch: commitDeg(live[1]), roll: commitDeg(live[2]) };
    const m = snap.model;
    if (patch.yaw === m.anglesDeg[0] && patch.pitch === m.anglesDeg[1] && patch.roll === m.anglesDeg[2]) {
      // Nothing to store (a glide to where we are): show the stored state again.
      view.update(snap);
      panel.update(m, panelView(false));
      return;
    }
    ctx.setParams(patch);
  }

  function cancelAnim(): void {
    stopAnim?.();
    stopAnim = null;
    anim = null;
  }

  function update(next: Snap): void {
    const prev = snap;
    snap = next;
    cancelAnim();
    if (next.model.order !== prev.model.order) panel.setNudge(null);
    view.update(next);
    panel.update(next.model, panelView(false));
    // A step reached by keys or messages (the parameters untouched) plays towards its figure.
    const same =
      next.params === prev.params ||
      (['yaw', 'pitch', 'roll', 'order'] as const).every((k) => next.params[k] === prev.params[k]);
    if (next.step !== prev.step && same) {
      const to = stepTarget(next.step, next.model);
      const at = next.model.anglesDeg;
      if (to && (to[0] !== at[0] || to[1] !== at[1] || to[2] !== at[2]))
        start({ kind: 'glide', elapsed: 0, from: [...at], to }, DURATION_MS.step);
    }
  }

  panel.update(snap.model, panelView(false));

  return {
    update,
    dispose() {
      cancelAnim();
      panel.dispose();
      view.dispose();
    },
  };
};
