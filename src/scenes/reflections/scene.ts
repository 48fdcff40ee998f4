/**
 * Scene `reflections`, the loaded chunk: `mount` wires the view, the panel, plane dragging and the
 * motion; `model`, `derive`, `derivation` and `describe` are the pure parts the shell calls. State
 * flows one way: the shell's validated params -> `model` (once per state) -> view, panel,
 * derivation. A drag or the panel changes the planes through `ctx.setParams` only; the motion's time
 * stays inside the scene while it plays (shown with `ctx.live`) and is committed (`t`) when it ends
 * or pauses.
 */
import * as THREE from 'three';
import { LIVE_THROTTLE_MS, type SceneMount } from '../../kit/types';
import { h } from '../../kit/dom';
import { offsetFromRay, tiltFromRay, type PlaneHandle } from '../../render/plane-gizmo';
import { capturePointers } from '../../render/pointer';
import { compose, decomposeMotion, type Model } from './model';
import type { Layout } from './layout';
import { describeModel, detailOf, kindOf, notesOf } from './describe';
import { createPanel } from './panel';
import { PLANE_PARAM_NAMES, STEPS, type Params } from './params';
import { ReflectionsView } from './view';
import './reflections.css';

export { model, derive } from './model';
export { derivation } from './derivation';
export { describe } from './describe';

/** How long the motion plays, in milliseconds (four planes get a little longer). */
const PLAY_MS = 2600;
const PLAY_MS_SCREW = 3400;
/** While dragging, the URL and the shell hear of the planes at most this often. */
const DRAG_COMMIT_MS = 120;
/** The step whose derivation is the proof of Theorem 2.1 (its panel links to the statement). */
const PROOF_STEP = 6;

function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
  return a === b;
}

function planeParamsChanged(a: Params, b: Params): boolean {
  return PLANE_PARAM_NAMES.some((k) => !sameValue(a[k], b[k]));
}

const _ray = new THREE.Raycaster();
const _ndc = new THREE.Vector2();
const _camDir = new THREE.Vector3();
const _n = new THREE.Vector3();

export const mount: SceneMount<Params, Model> = (host, initial, ctx) => {
  const viewport = host.viewport;
  let snap = initial;
  const view = new ReflectionsView(viewport, snap.theme);
  /** What is drawn: the state's model, or during a drag the model of the dragged planes. */
  let shown: Model = snap.model;

  // The motion: its time lives here while it plays (ctx.setParams only when it ends or pauses).
  let playing = false;
  let repeating = false;
  let direction = 1;
  let tNow = snap.params.t;
  let stopLoop: (() => void) | null = null;
  let lastLive = 0;

  // A drag in progress overrides its plane's params until it is committed.
  let drag: {
    index: number;
    handle: PlaneHandle;
    pointerId: number;
    grab: THREE.Vector3;
    normal: [number, number, number];
    offset: number;
    lastCommit: number;
    /** The figure when the drag began: it stays put until the pointer lets go. */
    layout: Layout;
  } | null = null;

  const panel = createPanel(host.panel, snap.lang, {
    play: () => play(),
    toggleRepeat: () => {
      if (repeating) stopMotion(true);
      else {
        repeating = true;
        play();
      }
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

  function dragParams(): Params {
    if (!drag) return snap.params;
    const i = drag.index + 1;
    return { ...snap.params, [`n${i}`]: drag.normal, [`d${i}`]: drag.offset };
  }

  function redraw(): void {
    // During a drag the planes on screen are not the state's yet: their model is built here, from
    // the dragged planes, once per pointer move (the shell's model is of the committed state).
    shown = drag ? compose(dragParams(), drag.layout) : snap.model;
    view.setModel(shown, snap.lang);
    view.setTime(playing ? tNow : snap.params.t);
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
    panel.setMotion(canPlay(), playing, repeating);
    panel.setProofLink(snap.step === PROOF_STEP);
    viewport.canvas.setAttribute('aria-label', describeModel(shown, lang));
  }

  const canPlay = (): boolean => shown.screw !== null && shown.info.type !== 'identity';
  const durationMs = (): number => (shown.count === 4 ? PLAY_MS_SCREW : PLAY_MS);

  function frame(dtMs: number, nowMs: number): boolean {
    if (!playing) return false;
    tNow += (direction * dtMs) / durationMs();
    if (tNow >= 1) {
      tNow = 1;
      if (repeating) direction = -1;
    } else if (tNow <= 0) {
      tNow = 0;
      direction = 1;
    }
    view.setTime(tNow);
    if (tNow === 1 && !repeating) {
      playing = false;
      stopLoop = null;
      ctx.live(null);
      ctx.setParams({ t: 1 });
      syncPanel();
      return false;
    }
    if (nowMs - lastLive >= LIVE_THROTTLE_MS) {
      lastLive = nowMs;
      ctx.live({ t: Math.round(tNow * 1000) / 1000 });
    }
    return true;
  }

  function play(): void {
    if (!canPlay()) return;
    if (snap.reducedMotion) {
      // prefers-reduced-motion: the motion becomes a jump to its end.
      repeating = false;
      tNow = 1;
      view.setTime(1);
      ctx.setParams({ t: 1 });
      viewport.requestRender();
      syncPanel();
      return;
    }
    stopLoop?.();
    playing = true;
    direction = 1;
    tNow = 0;
    lastLive = 0;
    view.setTime(0);
    stopLoop = viewport.animate(frame);
    syncPanel();
  }

  /** Stops the motion; with `commit`, the time reached becomes the state's `t`. */
  function stopMotion(commit: boolean): void {
    const was = playing;
    playing = false;
    repeating = false;
    stopLoop?.();
    stopLoop = null;
    if (was) ctx.live(null);
    if (was && commit) ctx.setParams({ t: Math.round(tNow * 1000) / 1000 });
    syncPanel();
  }

  // ---- Plane dragging: raycast the handles; the view's orbit stops while a handle is held. ----
  const canvas = viewport.canvas;
  function rayFrom(e: PointerEvent): THREE.Ray {
    const r = canvas.getBoundingClientRect();
    _ndc.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    _ray.setFromCamera(_ndc, viewport.camera);
    return _ray.ray;
  }
  function pick(e: PointerEvent): { index: number; handle: PlaneHandle; point: THREE.Vector3 } | null {
    rayFrom(e);
    const hit = _ray.intersectObjects(view.handles(), false)[0];
    if (!hit) return null;
    return {
      index: hit.object.parent!.userData.planeIndex as number,
      handle: hit.object.userData.handle as PlaneHandle,
      point: hit.point.clone(),
    };
  }
  let hover: { index: number; handle: PlaneHandle } | null = null;
  function setHover(next: { index: number; handle: PlaneHandle } | null): void {
    if (hover?.index === next?.index && hover?.handle === next?.handle) return;
    if (hover) view.gizmos[hover.index].highlight(null);
    hover = next;
    if (next) view.gizmos[next.index].highlight(next.handle);
    canvas.style.cursor = next ? 'grab' : '';
    viewport.requestRender();
  }

  function commitDrag(): void {
    if (!drag) return;
    drag.lastCommit = performance.now();
    const i = drag.index + 1;
    const r4 = (x: number): number => Math.round(x * 1e4) / 1e4;
    ctx.setParams({
      [`n${i}`]: [r4(drag.normal[0]), r4(drag.normal[1]), r4(drag.normal[2])],
      [`d${i}`]: Math.round(drag.offset * 1000) / 1000,
    });
  }

  const onPointerDown = (e: PointerEvent): void => {
    if (e.button !== 0 && e.pointerType === 'mouse') return;
    const p = pick(e);
    if (!p) return;
    // Ours: the orbit controls never see this pointer.
    e.stopPropagation();
    e.preventDefault();
    stopMotion(false);
    const plane = snap.model.allPlanes[p.index];
    drag = {
      index: p.index,
      handle: p.handle,
      pointerId: e.pointerId,
      grab: p.point,
      normal: [plane.normal[0], plane.normal[1], plane.normal[2]],
      offset: plane.offset,
      lastCommit: 0,
      layout: shown.layout,
    };
    viewport.controls.enabled = false;
    canvas.setPointerCapture(e.pointerId);
    canvas.style.cursor = 'grabbing';
  };
  const onPointerMove = (e: PointerEvent): void => {
    if (!drag) {
      if (e.buttons === 0) {
        const p = pick(e);
        setHover(p ? { index: p.index, handle: p.handle } : null);
      }
      return;
    }
    if (e.pointerId !== drag.pointerId) return;
    e.stopPropagation();
    const ray = rayFrom(e);
    const g = view.gizmos[drag.index];
    if (drag.handle === 'tilt') {
      viewport.camera.getWorldDirection(_camDir);
      if (tiltFromRay(ray, g.centre, drag.grab, _camDir, _n)) drag.normal = [_n.x, _n.y, _n.z];
    } else {
      const d = offsetFromRay(ray, g.centre, g.normal);
      if (Number.isFinite(d)) drag.offset = Math.max(-5, Math.min(5, d));
    }
    redraw();
    if (performance.now() - drag.lastCommit >= DRAG_COMMIT_MS) commitDrag();
  };
  const onPointerUp = (e: PointerEvent): void => {
    if (!drag || e.pointerId !== drag.pointerId) return;
    e.stopPropagation();
    commitDrag();
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    drag = null;
    viewport.controls.enabled = true;
    canvas.style.cursor = '';
    redraw();
  };
  // Capture phase on the host: these run before OrbitControls' listeners on the canvas.
  const releasePointers = capturePointers(viewport, {
    down: onPointerDown,
    move: onPointerMove,
    up: onPointerUp,
    cancel: onPointerUp,
  });

  // Planes set by the scene itself (a step's preset, a decomposition) play their motion once the
  // shell hands them back through `update`.
  let playWhenPlanesArrive = false;
  function setPlanesThenPlay(patch: Partial<Params>): void {
    const changes = (Object.keys(patch) as (keyof Params)[]).some(
      (k) => !sameValue(snap.params[k], patch[k]),
    );
    if (!changes) {
      view.frame(snap.model, !snap.reducedMotion);
      play();
      return;
    }
    playWhenPlanesArrive = true;
    ctx.setParams(patch);
  }

  redraw();
  view.frame(snap.model, false);

  return {
    update(next) {
      const prev = snap;
      snap = next;
      if (next.theme !== prev.theme) view.setTheme(next.theme);
      if (next.lang !== prev.lang) panel.setLang(next.lang);
      const planesChanged = planeParamsChanged(prev.params, next.params);
      // New planes, or a time set from outside: the motion in progress no longer applies.
      if (playing && !drag && (planesChanged || !sameValue(prev.params.t, next.params.t))) stopMotion(false);
      if (!playing) tNow = next.params.t;
      redraw();
      const stepChanged = next.step !== prev.step;
      const glide = !next.reducedMotion;
      // A step change that comes alone moves to the step's planes: the shell queues this change
      // and hands it back through `update`, where the figure is framed and the motion plays.
      const preset = STEPS[next.step - 1]?.preset;
      if (stepChanged && !planesChanged && preset) setPlanesThenPlay(preset);
      else if (stepChanged) view.frame(next.model, glide);
      else if (planesChanged && playWhenPlanesArrive) {
        playWhenPlanesArrive = false;
        view.frame(next.model, glide);
        play();
      }
    },
    dispose() {
      stopMotion(false);
      releasePointers();
      viewNote.remove();
      panel.dispose();
      view.dispose();
    },
  };
};
