/**
 * Scene `stereographic`: the module the shell loads (its own chunk). It wires the view (view.ts) and
 * the panel (panel.ts) to the state, owns the animations (a step reached by keys plays towards its
 * preset: the point of S¹, the circle, the rotation from the identity; the pole gliding onto the
 * axis) and the drags (the point of S¹, the circle on S², clicks on the small S²). An animation's
 * values go to `ctx.live` (throttled) and are committed with `ctx.setParams` when it ends or pauses.
 */
import { LIVE_THROTTLE_MS, type SceneMount } from '../../kit/types';
import {
  shortestTurn,
  slerp,
  stereographicS1,
  type MutQuat,
  type MutVec3,
  type Quat,
  type Vec3,
} from '../../math';
import { createLabelLayer } from '../../render/labels';
import { capturePointers } from '../../render/pointer';
import { circlePlane, type StereoModel, type StereoSnapshot } from './model';
import { createPanel, type BasePreset } from './panel';
import { STEPS, type Params } from './params';
import { createStereoView, type StereoView } from './view';
import './stereographic.css';

export { model, derive } from './model';
import { placeFor, round, sameNumbers } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** How long each step's animation plays. */
const DURATION_MS = { angle: 2500, place: 2000, q: 3000, pole: 1500 } as const;
/** Where step 1's point and step 2's circle start their animations. */
const ANGLE_FROM_DEG = -90;
const PLACE_FROM_DEG = -60;
/** A pointer that moves less than this between down and up is a click. */
const CLICK_SLOP_PX = 6;

type AnimKind = keyof typeof DURATION_MS;
interface Anim {
  kind: AnimKind;
  elapsedMs: number;
  /** Numbers for angle/place; unit quaternions (q) or vectors (pole) as arrays. */
  from: number | Quat | Vec3;
  to: number | Quat | Vec3;
  /** Committed together with the animated value at the end (a step's whole preset). */
  extra: Partial<Params>;
}

const ID: Quat = [1, 0, 0, 0];
const _q: MutQuat = [1, 0, 0, 0];
const _qa: MutQuat = [1, 0, 0, 0];
const _qb: MutQuat = [1, 0, 0, 0];
const _pole: MutVec3 = [0, 0, 1];

function sameParams(a: Params, b: Params): boolean {
  for (const k of Object.keys(a) as (keyof Params)[]) {
    const x = a[k];
    const y = b[k];
    if (Array.isArray(x) && Array.isArray(y)) {
      if (!sameNumbers(x, y)) return false;
    } else if (x !== y) return false;
  }
  return true;
}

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

export const mount: SceneMount<Params, StereoModel> = (host, first, ctx) => {
  const { viewport } = host;
  let snap = first;
  const labels = createLabelLayer(viewport);
  let view: StereoView = createStereoView(viewport, labels, snap.theme, snap.lang);
  let anim: Anim | null = null;
  let stopLoop: (() => void) | null = null;
  let sinceLiveMs = 0;

  const panel = createPanel(host.panel, {
    play() {
      if (anim) {
        pause();
        return;
      }
      replay();
    },
    followAxis() {
      const u = snap.model.axis;
      const p = snap.model.pole;
      const s = u[0] * p[0] + u[1] * p[1] + u[2] * p[2] < 0 ? -1 : 1;
      start({ kind: 'pole', elapsedMs: 0, from: [...p], to: [s * u[0], s * u[1], s * u[2]], extra: {} });
    },
    poleNorth() {
      start({ kind: 'pole', elapsedMs: 0, from: [...snap.model.pole], to: [0, 0, 1], extra: {} });
    },
    basePreset(kind) {
      stop();
      ctx.setParams({ base: basePreset(kind) });
    },
  });

  // ---- Drawing a state (stored or live) -----------------------------------------------------
  function drawAll(m: StereoModel): void {
    view.show(snap.step);
    view.setS1(m.s1.angleRad, m.s1.image);
    view.setCircle(m.circle.normal, m.circle.offset);
    view.setPole(m.pole);
    view.setRotation(m.q);
    view.setBase(m.base);
  }

  /** The frame of an animation at progress u ∈ [0, 1]: drawn, and (throttled) shown as live values. */
  function drawFrame(a: Anim, u: number, forceLive: boolean): Partial<Params> {
    const s = u * u * (3 - 2 * u);
    let patch: Partial<Params>;
    if (a.kind === 'angle' || a.kind === 'place') {
      const v = (a.from as number) + ((a.to as number) - (a.from as number)) * s;
      if (a.kind === 'angle') {
        const r = (v * Math.PI) / 180;
        view.setS1(r, Math.abs(v - 90) < 1e-9 ? null : stereographicS1(Math.cos(r), Math.sin(r)));
        patch = { angle: round(v, 2) };
      } else {
        const kind = (a.extra.circle ?? snap.params.circle) as Params['circle'];
        const c = circlePlane(kind, v);
        view.setCircle(c.normal, c.offset);
        patch = { place: round(v, 2), circle: kind };
      }
    } else if (a.kind === 'q') {
      slerp(a.from as Quat, a.to as Quat, s, undefined, _q);
      view.setRotation(_q);
      patch = { q: [round(_q[0], 6), round(_q[1], 6), round(_q[2], 6), round(_q[3], 6)] };
    } else {
      shortestTurn(a.from as Vec3, a.to as Vec3, null, _qa);
      slerp(ID, _qa, s, undefined, _qb);
      const f = a.from as Vec3;
      const x = _qb;
      // R(x) f, inline
      const cx = x[2] * f[2] - x[3] * f[1];
      const cy = x[3] * f[0] - x[1] * f[2];
      const cz = x[1] * f[1] - x[2] * f[0];
      _pole[0] = f[0] + 2 * (x[0] * cx + x[2] * cz - x[3] * cy);
      _pole[1] = f[1] + 2 * (x[0] * cy + x[3] * cx - x[1] * cz);
      _pole[2] = f[2] + 2 * (x[0] * cz + x[1] * cy - x[2] * cx);
      view.setPole(_pole);
      patch = { pole: [round(_pole[0], 6), round(_pole[1], 6), round(_pole[2], 6)] };
    }
    if (forceLive || sinceLiveMs >= LIVE_THROTTLE_MS) {
      sinceLiveMs = 0;
      ctx.live({ ...a.extra, ...patch });
    }
    return patch;
  }

  function tick(dtMs: number): boolean {
    const a = anim;
    if (!a) return false;
    a.elapsedMs += dtMs;
    sinceLiveMs += dtMs;
    const u = Math.min(1, a.elapsedMs / DURATION_MS[a.kind]);
    drawFrame(a, u, false);
    if (u < 1) return true;
    finish(a);
    return false;
  }

  function finish(a: Anim): void {
    anim = null;
    stopLoop = null;
    ctx.live(null);
    const end: Partial<Params> =
      a.kind === 'angle'
        ? { angle: a.to as number }
        : a.kind === 'place'
          ? { place: a.to as number }
          : a.kind === 'q'
            ? { q: a.to as Quat }
            : {
                pole: [round((a.to as Vec3)[0], 6), round((a.to as Vec3)[1], 6), round((a.to as Vec3)[2], 6)],
              };
    ctx.setParams({ ...a.extra, ...end });
    panel.update(snap, false);
  }

  function start(a: Anim): void {
    stop();
    if (snap.reducedMotion) {
      finish(a);
      return;
    }
    anim = a;
    sinceLiveMs = LIVE_THROTTLE_MS;
    drawFrame(a, 0, true);
    stopLoop = viewport.animate(tick);
    panel.update(snap, true);
  }

  function stop(): void {
    stopLoop?.();
    stopLoop = null;
    if (anim) ctx.live(null);
    anim = null;
  }

  /** Pause: the frame reached becomes the state. */
  function pause(): void {
    const a = anim;
    if (!a) return;
    const patch = drawFrame(a, Math.min(1, a.elapsedMs / DURATION_MS[a.kind]), false);
    stop();
    ctx.setParams({ ...a.extra, ...patch });
    panel.update(snap, false);
  }

  /** The current step's animation, from its start to the values the state holds now. */
  function replay(): void {
    const p = snap.params;
    if (snap.step === 1) start({ kind: 'angle', elapsedMs: 0, from: ANGLE_FROM_DEG, to: p.angle, extra: {} });
    else if (snap.step === 2)
      start({ kind: 'place', elapsedMs: 0, from: PLACE_FROM_DEG, to: p.place, extra: {} });
    else if (snap.step <= 4)
      start({ kind: 'q', elapsedMs: 0, from: ID, to: [...p.q] as unknown as Quat, extra: {} });
  }

  /** A step reached by keys or a message with only `step`: play towards the step's preset. */
  function playStep(step: number): void {
    const pre = STEPS[step - 1]?.preset ?? {};
    const p = snap.params;
    if (step === 1)
      start({ kind: 'angle', elapsedMs: 0, from: ANGLE_FROM_DEG, to: pre.angle ?? p.angle, extra: {} });
    else if (step === 2)
      start({
        kind: 'place',
        elapsedMs: 0,
        from: PLACE_FROM_DEG,
        to: pre.place ?? p.place,
        extra: { circle: pre.circle ?? p.circle },
      });
    else if (step === 3 || step === 4)
      start({
        kind: 'q',
        elapsedMs: 0,
        from: ID,
        to: (pre.q ?? p.q) as Quat,
        extra: step === 4 ? { pole: pre.pole ?? p.pole } : {},
      });
    else if (pre.base && !sameNumbers(pre.base, p.base)) ctx.setParams({ base: [...pre.base] });
  }

  // ---- Drags and clicks --------------------------------------------------------------------
  let drag: 'angle' | 'place' | null = null;
  let downX = 0;
  let downY = 0;
  let dragValue = 0;
  const onDown = (e: PointerEvent): void => {
    downX = e.clientX;
    downY = e.clientY;
    if (snap.step === 1 && view.pickS1(e.clientX, e.clientY) !== null) drag = 'angle';
    else if (snap.step === 2 && view.pickSphere(e.clientX, e.clientY)) drag = 'place';
    else return;
    stop();
    viewport.controls.enabled = false;
    onMove(e);
  };
  const onMove = (e: PointerEvent): void => {
    if (!drag) return;
    if (drag === 'angle') {
      const r = view.pickS1(e.clientX, e.clientY);
      if (r === null) return;
      dragValue = round((r * 180) / Math.PI, 1);
      const a: Anim = { kind: 'angle', elapsedMs: 0, from: dragValue, to: dragValue, extra: {} };
      sinceLiveMs += 16;
      drawFrame(a, 1, false);
    } else {
      const x = view.pickSphere(e.clientX, e.clientY);
      if (!x) return;
      dragValue = placeFor(snap.params.circle, x);
      const a: Anim = { kind: 'place', elapsedMs: 0, from: dragValue, to: dragValue, extra: {} };
      sinceLiveMs += 16;
      drawFrame(a, 1, false);
    }
  };
  const onUp = (e: PointerEvent): void => {
    if (drag) {
      const which = drag;
      drag = null;
      viewport.controls.enabled = true;
      ctx.live(null);
      ctx.setParams(which === 'angle' ? { angle: dragValue } : { place: dragValue });
      return;
    }
    if (snap.step !== 5 || Math.hypot(e.clientX - downX, e.clientY - downY) > CLICK_SLOP_PX) return;
    const b = view.pickBase(e.clientX, e.clientY);
    if (!b) return;
    const l = Math.hypot(b[0], b[1], b[2]);
    const next = [...snap.params.base, round(b[0] / l, 4), round(b[1] / l, 4), round(b[2] / l, 4)];
    ctx.setParams({ base: next.length > 48 ? next.slice(3) : next });
  };
  const releasePointers = capturePointers(viewport, { down: onDown, move: onMove, up: onUp });

  // ---- Updates -------------------------------------------------------------------------------
  function apply(next: StereoSnapshot, isFirst: boolean): void {
    const prev = snap;
    snap = next;
    if (!isFirst && next.lang !== prev.lang) {
      stop();
      view.dispose();
      view = createStereoView(viewport, labels, next.theme, next.lang);
    } else if (!isFirst && next.theme !== prev.theme) view.setTheme(next.theme);
    const paramsChanged = !sameParams(prev.params, next.params);
    const stepChanged = next.step !== prev.step;
    // Someone else moved a parameter (a control, a message): theirs wins over a running animation.
    if (paramsChanged && anim && !drag) stop();
    if (!anim && !drag) drawAll(next.model);
    else view.show(next.step);
    if (isFirst) view.frame(next.step, false);
    else if (stepChanged) {
      view.frame(next.step, !next.reducedMotion);
      if (!paramsChanged) playStep(next.step);
    }
    panel.update(next, anim !== null);
  }
  apply(first, true);

  return {
    update(next) {
      apply(next, false);
    },
    dispose() {
      stop();
      releasePointers();
      view.dispose();
      labels.dispose();
      panel.dispose();
    },
  };
};
