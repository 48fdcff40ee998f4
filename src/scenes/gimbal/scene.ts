/**
 * Scene `gimbal`: wires the view (view.ts), the panel (panel.ts) and the model, and owns the
 * animations' time: a glide to a step's figure, "go to the lock", the sweep at the lock, and a small
 * rotation about x, y or z, each a motion on the motion clock (`host.motion`). The live angles are
 * degrees, like the state; while a motion plays the frame's angles are its live values (the
 * derivation, `qlab:state` and, at the shell's tick, the panel follow them), and its end is
 * committed. A small rotation follows a path (the nearest Euler triple frame by frame), so under
 * reduced motion its frames are still computed, undrawn. The frames allocate nothing.
 */
import type { Motion, MotionSpec } from '../../kit/motion';
import type { SceneChange, SceneMount, Snapshot } from '../../kit/types';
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
import { DEG, type Angles, type GimbalModel } from './model';
import { createPanel, type NudgeReport, type PanelState } from './panel';
import { STEPS, type Params } from './params';
import { createView } from './view';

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

/** What a motion of the scene needs besides its frames. */
interface GimbalMotion {
  readonly durationMs: number;
  /** Writes the frame's angles (degrees) at eased progress s into `live`. */
  frame(s: number): void;
  /** The quaternion the twin shows (a small rotation's), or null: the angles' own. */
  readonly q: MutQuat | null;
  /** Frames computed under reduced motion (a path-dependent end). */
  readonly reducedSubsteps?: number;
  /** Called at the end, before the angles are committed. */
  ended?(): void;
}

/** A glide of the three angles from `from` to `to` (a step's figure, the lock), written into `live`. */
function glide(live: MutVec3, from: Angles, to: Angles, durationMs: number): GimbalMotion {
  return {
    durationMs,
    q: null,
    frame(s) {
      for (let k = 0; k < 3; k++) live[k] = s >= 1 ? to[k] : from[k] + (to[k] - from[k]) * s;
    },
  };
}

/** At the lock: the outer ring turns one way and the inner the other; the body stays still. */
function sweep(live: MutVec3, m: GimbalModel): GimbalMotion {
  const from: Angles = [...m.anglesDeg];
  const sign = m.lock.sign;
  const seq = parseEulerOrder(m.order);
  return {
    durationMs: DURATION_MS.sweep,
    q: null,
    frame(s) {
      const t = SWEEP_DEG * s;
      live[0] = from[0];
      live[1] = from[1];
      live[2] = from[2];
      live[seq.outer.angleIndex] += t;
      live[seq.inner.angleIndex] -= sign * t;
    },
  };
}

// Scratch of a small rotation's frames.
const _prevRad: MutVec3 = [0, 0, 0];
const _liveRad: MutVec3 = [0, 0, 0];
const _stepQ: MutQuat = [1, 0, 0, 0];
const _eul: EulerResult = { angles: [0, 0, 0], gimbalLock: false };

/**
 * A small rotation of the body about a world axis; the rings follow the Euler triple nearest the
 * last frame's. At its end `report` hears what it did to the angles and to q.
 */
function nudge(
  live: MutVec3,
  m: GimbalModel,
  axis: 0 | 1 | 2,
  report: (r: NudgeReport) => void,
): GimbalMotion {
  const from: Angles = [...m.anglesDeg];
  const q0: MutQuat = [...m.quaternion];
  const q: MutQuat = [...m.quaternion];
  const order = m.order;
  let lastS = 0;
  let maxRatio = 0;
  return {
    durationMs: DURATION_MS.nudge,
    q,
    reducedSubsteps: REDUCED_SUBSTEPS,
    frame(s) {
      fromAxisAngle(UNIT_AXES[axis], NUDGE_DEG * DEG * s, _stepQ);
      // Space-frame rotation: applied after the current orientation, q(t) = q_axis(δ t) q0.
      mul(_stepQ, q0, q);
      toEuler(q, order, _eul);
      for (let k = 0; k < 3; k++) _prevRad[k] = live[k] * DEG;
      nearestEulerAngles(_eul.angles, _prevRad, order, _liveRad);
      const dBody = NUDGE_DEG * DEG * (s - lastS);
      if (dBody > 1e-9) {
        let dRing = 0;
        for (let k = 0; k < 3; k++) dRing = Math.max(dRing, Math.abs(_liveRad[k] - _prevRad[k]));
        maxRatio = Math.max(maxRatio, dRing / dBody);
      }
      lastS = s;
      for (let k = 0; k < 3; k++) live[k] = _liveRad[k] / DEG;
    },
    ended() {
      const sgn = dot(q, q0) < 0 ? -1 : 1;
      let dq2 = 0;
      for (let k = 0; k < 4; k++) dq2 += (q[k] - sgn * q0[k]) ** 2;
      report({
        axis,
        deltaDeg: NUDGE_DEG,
        jumpsDeg: [live[0] - from[0], live[1] - from[1], live[2] - from[2]],
        dq: Math.sqrt(dq2),
        maxSpeedRatio: maxRatio,
      });
    },
  };
}

export const mount: SceneMount<Params, GimbalModel> = (host, initial) => {
  const { viewport, motion } = host;
  let snap = initial;
  const view = createView(viewport, snap);

  // The frame's angles, degrees (the frames allocate nothing).
  const live: MutVec3 = [0, 0, 0];
  const livePatch = { yaw: 0, pitch: 0, roll: 0 };

  let running: Motion<Params> | null = null;

  const panel = createPanel(host.panel, {
    toLock: () => {
      const m = snap.model;
      const from: Angles = [...m.anglesDeg];
      start(from, glide(live, from, [from[0], m.lockAngleDeg, from[2]], DURATION_MS.toLock));
    },
    sweep: () => {
      if (snap.model.gimbalLock) start(snap.model.anglesDeg, sweep(live, snap.model));
    },
    nudge: (axis) =>
      start(
        snap.model.anglesDeg,
        nudge(live, snap.model, axis, (r) => panel.setNudge(r)),
      ),
  });

  const panelState = (busy: boolean, isLive = false): PanelState => ({
    lang: snap.lang,
    projector: snap.theme === 'projector',
    busy,
    live: isLive,
  });

  /** Plays a motion on the clock (unless one is playing); its end commits the angles reached. */
  function start(from: Readonly<Angles>, g: GimbalMotion): void {
    if (running?.running) return;
    live[0] = from[0];
    live[1] = from[1];
    live[2] = from[2];
    panel.update(snap.model, panelState(true));
    const spec: MotionSpec<Params, Snap> = {
      durationMs: g.durationMs,
      reducedSubsteps: g.reducedSubsteps,
      frame(s) {
        g.frame(s);
        view.pose(live, g.q, true);
      },
      live() {
        livePatch.yaw = live[0];
        livePatch.pitch = live[1];
        livePatch.roll = live[2];
        return livePatch;
      },
      // The frame's model, built by the shell at its tick: the panel's numbers follow the
      // animation (a panel out of view waits: see panel.ts).
      shown: (shown) => panel.update(shown.model, panelState(true, true)),
      end: () => {
        running = null;
        g.ended?.();
        return finish();
      },
    };
    running = motion.play(spec);
  }

  /** The angles a finished motion commits (nothing when they are the stored ones). */
  function finish(): Partial<Params> | null {
    const patch = { yaw: commitDeg(live[0]), pitch: commitDeg(live[1]), roll: commitDeg(live[2]) };
    const m = snap.model;
    if (patch.yaw === m.anglesDeg[0] && patch.pitch === m.anglesDeg[1] && patch.roll === m.anglesDeg[2]) {
      // Nothing to store (a glide to where we are): show the stored state again.
      view.update(snap);
      panel.update(m, panelState(false));
      return null;
    }
    return patch;
  }

  function update(next: Snap, change?: SceneChange<Params>): void {
    snap = next;
    if (running?.running) running.stop();
    running = null;
    if (change?.params.has('order')) panel.setNudge(null);
    view.update(next);
    panel.update(next.model, panelState(false));
    // A step reached by keys or messages (the parameters untouched) plays towards its figure.
    if (change?.onlyStep) {
      const to = stepTarget(next.step, next.model);
      const at = next.model.anglesDeg;
      if (to && (to[0] !== at[0] || to[1] !== at[1] || to[2] !== at[2]))
        start(at, glide(live, [...at], to, DURATION_MS.step));
    }
  }

  panel.update(snap.model, panelState(false));

  return {
    update,
    dispose() {
      panel.dispose();
      view.dispose();
    },
  };
};
