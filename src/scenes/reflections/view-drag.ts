/**
 * Plane dragging in the reflections view (three.js only): a pointer on an acting plane's handle (the
 * sphere at the normal's tip tilts it, the puck at the disc's centre slides it) takes the pointer
 * from the orbit controls until it lets go. The dragged plane overrides the state's until it is
 * committed, at most every DRAG_COMMIT_MS while it moves and once more when the pointer lets go.
 */
import * as THREE from 'three';
import { offsetFromRay, tiltFromRay, type PlaneHandle } from '../../render/plane-gizmo';
import { capturePointers } from '../../render/pointer';
import type { Viewport } from '../../render/viewport';
import type { Model } from './model';
import type { Layout } from './model-layout';
import type { Params } from './params';
import type { View } from './view';

/** While dragging, the URL and the shell hear of the planes at most this often. */
const DRAG_COMMIT_MS = 120;

const _ray = new THREE.Raycaster();
const _ndc = new THREE.Vector2();
const _camDir = new THREE.Vector3();
const _n = new THREE.Vector3();

/** A drag of one plane's handle: its planes override the state's until committed. */
export interface Drag {
  index: number;
  handle: PlaneHandle;
  pointerId: number;
  grab: THREE.Vector3;
  normal: [number, number, number];
  offset: number;
  lastCommit: number;
  /** The figure when the drag began: it stays put until the pointer lets go. */
  layout: Layout;
}

export interface DragHooks {
  /** The model the drag starts from (the state's). */
  model(): Model;
  /** The layout of the figure shown now. */
  layout(): Layout;
  /** A drag begins: the motion stops. */
  begin(): void;
  /** The dragged planes moved (or the drag ended): draw them. */
  moved(): void;
  /** Commits the dragged plane's parameters. */
  commit(patch: Partial<Params>): void;
}

/**
 * Plane dragging: raycasts the acting planes' handles; the view's orbit stops while a handle is held.
 * `current()` is the drag in progress (null when none); `release` takes the listeners off.
 */
export function createPlaneDrag(viewport: Viewport, view: View, hooks: DragHooks) {
  const canvas = viewport.canvas;
  let drag: Drag | null = null;
  let hover: { index: number; handle: PlaneHandle } | null = null;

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
  function setHover(next: { index: number; handle: PlaneHandle } | null): void {
    if (hover?.index === next?.index && hover?.handle === next?.handle) return;
    if (hover) view.gizmos[hover.index].highlight(null);
    hover = next;
    if (next) view.gizmos[next.index].highlight(next.handle);
    canvas.style.cursor = next ? 'grab' : '';
    viewport.requestRender();
  }
  function commit(): void {
    if (!drag) return;
    drag.lastCommit = performance.now();
    const i = drag.index + 1;
    const r4 = (x: number): number => Math.round(x * 1e4) / 1e4;
    hooks.commit({
      [`n${i}`]: [r4(drag.normal[0]), r4(drag.normal[1]), r4(drag.normal[2])],
      [`d${i}`]: Math.round(drag.offset * 1000) / 1000,
    });
  }

  const down = (e: PointerEvent): void => {
    if (e.button !== 0 && e.pointerType === 'mouse') return;
    const p = pick(e);
    if (!p) return;
    // Ours: the orbit controls never see this pointer.
    e.stopPropagation();
    e.preventDefault();
    hooks.begin();
    const plane = hooks.model().allPlanes[p.index];
    drag = {
      index: p.index,
      handle: p.handle,
      pointerId: e.pointerId,
      grab: p.point,
      normal: [plane.normal[0], plane.normal[1], plane.normal[2]],
      offset: plane.offset,
      lastCommit: 0,
      layout: hooks.layout(),
    };
    viewport.controls.enabled = false;
    canvas.setPointerCapture(e.pointerId);
    canvas.style.cursor = 'grabbing';
  };
  const move = (e: PointerEvent): void => {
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
    hooks.moved();
    if (performance.now() - drag.lastCommit >= DRAG_COMMIT_MS) commit();
  };
  const up = (e: PointerEvent): void => {
    if (!drag || e.pointerId !== drag.pointerId) return;
    e.stopPropagation();
    commit();
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    drag = null;
    viewport.controls.enabled = true;
    canvas.style.cursor = '';
    hooks.moved();
  };
  // Capture phase on the host: these run before OrbitControls' listeners on the canvas.
  const release = capturePointers(viewport, { down, move, up, cancel: up });
  return { current: (): Drag | null => drag, release };
}

/** The state's parameters with a drag's plane in place of the stored one. */
export function dragParams(params: Params, drag: Drag | null): Params {
  if (!drag) return params;
  const i = drag.index + 1;
  return { ...params, [`n${i}`]: drag.normal, [`d${i}`]: drag.offset };
}
