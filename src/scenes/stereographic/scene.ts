/**
 * Scene `stereographic`: the module the shell loads (its own chunk). It wires the view (view.ts) and
 * the panel (panel.ts) to the state and says what moves, on the view's motion clock (`host.motion`):
 * a step reached by keys plays towards its preset (the point of S¹, the circle, the rotation from
 * the identity), and a drag (the point of S¹, the circle on S²) is a
 * motion that runs until the pointer lets go. The clock owns the time, the live values (the
 * derivation, the readout and `qlab:state` follow the frame) and the commit at the end; a pause
 * commits the frame on screen. Clicks on the small S² of step 5 add base points.
 */
import type { Motion, MotionClock } from '../../kit/motion';
import type { SceneChange, SceneMount } from '../../kit/types';
import { slerp, stereographicS1, type MutQuat, type Quat } from '../../math';
import { createLabelLayer } from '../../render/labels';
import { capturePointers } from '../../render/pointer';
import type { Viewport } from '../../render/viewport';
import { circlePlane, placeFor, round, sameNumbers, type StereoModel, type StereoSnapshot } from './model';
import { createPanel, type BasePreset } from './panel';
import { STEPS, type Params } from './params';
import { createView, type View } from './view';
import './stereographic.css';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** How long each step's animation plays. */
const DURATION_MS = { angle: 2500, place: 2000, q: 3000 } as const;
/** Where step 1's point and step 2's circle start their animations. */
const ANGLE_FROM_DEG = -90;
const PLACE_FROM_DEG = -60;
/** A pointer that moves less than this between down and up is a click. */
const CLICK_SLOP_PX = 6;

type GlideKind = keyof typeof DURATION_MS;
/** A glide of one parameter from `from` to `to`; `extra` is committed with it (a step's whole preset). */
interface Glide {
  readonly kind: GlideKind;
  /** Numbers for angle/place; unit quaternions (q) as arrays. */
  readonly from: number | Quat;
  readonly to: number | Quat;
  readonly extra: Partial<Params>;
}

const ID: Quat = [1, 0, 0, 0];
const _part: MutQuat = [1, 0, 0, 0];

function basePreset(kind: BasePreset): number[] {
  if (kind === 'clear') return [];
  if (kind === 'one') return [0, 0.6, 0.8];
  if (kind === 'few') return [...(STEPS[4].preset?.base ?? [])];
  const out: number[] = [];
  const lat = Math.PI / 6;
  for (let k = 0; k < 8; k++) {
    const t = (2 * Math.PI * k) / 8;
    out.push(round(Math.cos(lat) * Math.cos(t), 6), round(Math.cos(lat) * Math.sin(t), 6), 0.5);
  }
  return out;
}

/**
 * The frame's values as parameters, rewritten in place each frame (the clock's `live`). The shell
 * keeps the array it was given at its live tick (the snapshot shown), so after each tick the next
 * frames write q into the other of two arrays: the one shown is never written under it.
 */
function createLiveValues() {
  const qs: [MutQuat, MutQuat] = [
    [1, 0, 0, 0],
    [1, 0, 0, 0],
  ];
  let side = 0;
  const patch: Partial<{ -readonly [K in keyof Params]: Params[K] }> = {};
  return {
    patch,
    clear(extra: Partial<Params>): void {
      for (const k of Object.keys(patch) as (keyof Params)[]) delete patch[k];
      Object.assign(patch, extra);
    },
    q(q: Quat): void {
      const out = qs[side];
      for (let i = 0; i < 4; i++) out[i] = round(q[i], 6);
      patch.q = out;
    },
    /** The shell took the arrays at its tick: write the next frames into the others. */
    ticked(): void {
      side = 1 - side;
    },
  };
}

/** The glides of the steps' parameters, on the clock; `draw` puts a frame's value on the view. */
function createGlides(
  motion: MotionClock<Params, StereoSnapshot>,
  view: () => View,
  circleKind: () => Params['circle'],
  onChange: (playing: boolean) => void,
) {
  const values = createLiveValues();
  let playing: Motion<Params> | null = null;

  /** Draws the glide at eased progress s, and writes its value into the live patch. */
  function draw(g: Glide, s: number): void {
    if (g.kind === 'angle' || g.kind === 'place') {
      const v = (g.from as number) + ((g.to as number) - (g.from as number)) * s;
      if (g.kind === 'angle') {
        const r = (v * Math.PI) / 180;
        view().setS1(r, Math.abs(v - 90) < 1e-9 ? null : stereographicS1(Math.cos(r), Math.sin(r)));
        values.patch.angle = round(v, 2);
      } else {
        const kind = (g.extra.circle ?? circleKind()) as Params['circle'];
        const c = circlePlane(kind, v);
        view().setCircle(c.normal, c.offset);
        values.patch.place = round(v, 2);
        values.patch.circle = kind;
      }
    } else {
      slerp(g.from as Quat, g.to as Quat, s, undefined, _part);
      view().setRotation(_part);
      values.q(_part);
    }
  }

  function endOf(g: Glide): Partial<Params> {
    if (g.kind === 'angle') return { ...g.extra, angle: g.to as number };
    if (g.kind === 'place') return { ...g.extra, place: g.to as number };
    return { ...g.extra, q: g.to as Quat };
  }

  return {
    get playing(): boolean {
      return playing?.running === true;
    },
    start(g: Glide): void {
      values.clear(g.extra);
      const m = motion.play({
        durationMs: DURATION_MS[g.kind],
        frame: (s) => draw(g, s),
        live: () => values.patch,
        shown: () => values.ticked(),
        end() {
          playing = null;
          onChange(false);
          return endOf(g);
        },
      });
      playing = m.running ? m : null;
      onChange(playing !== null);
    },
    /** Stops the glide; `commit` stores the frame reached (a pause). */
    stop(commit: boolean): void {
      const m = playing;
      playing = null;
      if (m?.running) m.stop(commit ? { ...values.patch } : null);
      onChange(false);
    },
  };
}

/**
 * The drags of steps 1 and 2 (the point of S¹, the circle on S²) as motions that run until the
 * pointer lets go, which commits the value reached; and step 5's clicks on the small S², which add
 * a base point. `get` is the state now.
 */
function listenForDrags(
  viewport: Viewport,
  motion: MotionClock<Params, StereoSnapshot>,
  view: () => View,
  get: () => StereoSnapshot,
  commit: (patch: Partial<Params>) => void,
  beforeDrag: () => void,
): { dragging(): boolean; release(): void } {
  let drag: 'angle' | 'place' | null = null;
  let dragging: Motion<Params> | null = null;
  let downX = 0;
  let downY = 0;
  let value = 0;
  let drawn = NaN;
  const patch: { angle?: number; place?: number } = {};

  function draw(): void {
    if (value === drawn) return;
    drawn = value;
    if (drag === 'angle') {
      const r = (value * Math.PI) / 180;
      view().setS1(r, Math.abs(value - 90) < 1e-9 ? null : stereographicS1(Math.cos(r), Math.sin(r)));
    } else {
      const c = circlePlane(get().params.circle, value);
      view().setCircle(c.normal, c.offset);
    }
  }
  const live = (): Partial<Params> => {
    if (drag === 'angle') patch.angle = value;
    else patch.place = value;
    return patch;
  };
  const committed = (): Partial<Params> => (drag === 'angle' ? { angle: value } : { place: value });

  /** The value under the pointer, or null where the pointer is off the figure. */
  function valueAt(e: PointerEvent): number | null {
    if (drag === 'angle') {
      const r = view().pickS1(e.clientX, e.clientY);
      return r === null ? null : round((r * 180) / Math.PI, 1);
    }
    const x = view().pickSphere(e.clientX, e.clientY);
    return x ? placeFor(get().params.circle, x) : null;
  }

  const onMove = (e: PointerEvent): void => {
    if (!drag) return;
    const v = valueAt(e);
    if (v === null) return;
    value = v;
    // Under reduced motion a drag runs no motion: each move is committed as it comes.
    if (!dragging?.running)
      dragging = motion.loop({
        frame: draw,
        live,
        reduced() {
          draw();
          return committed();
        },
      });
  };
  const onDown = (e: PointerEvent): void => {
    downX = e.clientX;
    downY = e.clientY;
    const step = get().step;
    if (step === 1 && view().pickS1(e.clientX, e.clientY) !== null) drag = 'angle';
    else if (step === 2 && view().pickSphere(e.clientX, e.clientY)) drag = 'place';
    else return;
    for (const k of Object.keys(patch) as (keyof typeof patch)[]) delete patch[k];
    drawn = NaN;
    beforeDrag();
    viewport.controls.enabled = false;
    onMove(e);
  };
  const onUp = (e: PointerEvent): void => {
    if (drag) {
      const end = committed();
      const m = dragging;
      dragging = null;
      viewport.controls.enabled = true;
      if (m?.running) m.stop(end);
      else commit(end);
      drag = null;
      return;
    }
    const snap = get();
    if (snap.step !== 5 || Math.hypot(e.clientX - downX, e.clientY - downY) > CLICK_SLOP_PX) return;
    const b = view().pickBase(e.clientX, e.clientY);
    if (!b) return;
    const l = Math.hypot(b[0], b[1], b[2]);
    const next = [...snap.params.base, round(b[0] / l, 4), round(b[1] / l, 4), round(b[2] / l, 4)];
    commit({ base: next.length > 48 ? next.slice(3) : next });
  };
  const release = capturePointers(viewport, { down: onDown, move: onMove, up: onUp });
  return {
    dragging: () => drag !== null,
    release() {
      dragging?.stop();
      release();
    },
  };
}

export const mount: SceneMount<Params, StereoModel> = (host, first, ctx) => {
  const { viewport, motion } = host;
  let snap = first;
  const labels = createLabelLayer(viewport);
  let view: View = createView(viewport, labels, snap.theme, snap.lang);
  const glides = createGlides(
    motion,
    () => view,
    () => snap.params.circle,
    (playing) => panel.update(snap, playing),
  );

  const panel = createPanel(host.panel, {
    play() {
      if (glides.playing) glides.stop(true);
      else replay();
    },
    basePreset(kind) {
      glides.stop(false);
      ctx.setParams({ base: basePreset(kind) });
    },
  });

  const drags = listenForDrags(
    viewport,
    motion,
    () => view,
    () => snap,
    (patch) => ctx.setParams(patch),
    () => glides.stop(false),
  );

  /** Draws a stored state. */
  function drawAll(m: StereoModel): void {
    view.show(snap.step);
    view.setS1(m.s1.angleRad, m.s1.image);
    view.setCircle(m.circle.normal, m.circle.offset);
    view.setRotation(m.q);
    view.setBase(m.base);
  }

  /** The current step's animation, from its start to the values the state holds now. */
  function replay(): void {
    const p = snap.params;
    if (snap.step === 1) glides.start({ kind: 'angle', from: ANGLE_FROM_DEG, to: p.angle, extra: {} });
    else if (snap.step === 2) glides.start({ kind: 'place', from: PLACE_FROM_DEG, to: p.place, extra: {} });
    else if (snap.step <= 4)
      glides.start({ kind: 'q', from: ID, to: [...p.q] as unknown as Quat, extra: {} });
  }

  /** A step reached by keys or a message with only `step`: play towards the step's preset. */
  function playStep(step: number): void {
    const pre = STEPS[step - 1]?.preset ?? {};
    const p = snap.params;
    if (step === 1)
      glides.start({ kind: 'angle', from: ANGLE_FROM_DEG, to: pre.angle ?? p.angle, extra: {} });
    else if (step === 2)
      glides.start({
        kind: 'place',
        from: PLACE_FROM_DEG,
        to: pre.place ?? p.place,
        extra: { circle: pre.circle ?? p.circle },
      });
    else if (step === 3 || step === 4)
      glides.start({ kind: 'q', from: ID, to: (pre.q ?? p.q) as Quat, extra: {} });
    else if (pre.base && !sameNumbers(pre.base, p.base)) ctx.setParams({ base: [...pre.base] });
  }

  function update(next: StereoSnapshot, change?: SceneChange<Params>): void {
    snap = next;
    if (change?.lang) {
      glides.stop(false);
      view.dispose();
      view = createView(viewport, labels, next.theme, next.lang);
    } else if (change?.theme) view.setTheme(next.theme);
    // Someone else moved a parameter (a control, a message): theirs wins over a running glide.
    if (change && change.params.size > 0 && glides.playing && !drags.dragging()) glides.stop(false);
    if (!glides.playing && !drags.dragging()) drawAll(next.model);
    else view.show(next.step);
    if (!change) view.frame(next.step, false);
    else if (change.step) {
      view.frame(next.step, !next.reducedMotion);
      if (change.onlyStep) playStep(next.step);
    }
    panel.update(next, glides.playing);
  }
  update(first);

  return {
    update,
    dispose() {
      glides.stop(false);
      drags.release();
      view.dispose();
      labels.dispose();
      panel.dispose();
    },
  };
};
