/**
 * The three.js side of the double-cover scene: the projected S³ with q, −q, their line through 1
 * and their traces (view-s3.ts), and beside it the chiral body hanging from a wall on a belt
 * (view-bench.ts). This module places the two, frames each presenter step, poses both from one
 * angle and picks a point under the pointer. `setPose` runs once per animation frame and allocates
 * nothing: module scratch objects, geometry made once and updated in place, the traces computed
 * once per axis and revealed as far as the animation has gone, labels written only when their text
 * changes.
 */
import * as THREE from 'three';
import type { Lang } from '../../kit/types';
import type { MutQuat, MutVec3, Vec3 } from '../../math';
import { antipode, beltFrame, perpendicularTowards, polarQuatDeg } from '../../math/double-cover';
import type { ThemeName } from '../../render/colors';
import type { Box3Like } from '../../render/framing';
import type { LabelLayer } from '../../render/labels';
import { disposeObject } from '../../render/dispose';
import type { Viewport } from '../../render/viewport';
import type { DoubleCoverSnapshot } from './model';
import { BELT_LENGTH, createBenchPart } from './view-bench';
import { createS3Part, FRAME_BOUND, TILT_TOWARDS, type PointName } from './view-s3';
import { VIEW, type ViewKey } from './strings';

export type { PointName } from './view-s3';

/**
 * Where things sit in the world. The frame and the bench (wall, belt, body) are translated only,
 * never rotated, so i, j, k point the same way in both. Side by side on a wide view, stacked on a
 * tall one (a phone).
 */
export interface Layout {
  readonly frame: readonly [number, number, number];
  /** The point where the belt meets the wall; the body hangs BELT_LENGTH below it. */
  readonly wall: readonly [number, number, number];
  /** Direction from the look-at point towards the camera. */
  readonly cameraDir: readonly [number, number, number];
}
// The camera looks from −y (a little from +x and above): x runs to the right, so the body's letter F
// reads the right way round, and the belt's front face looks at the reader. The bench stands as tall
// as the frame, so the frame sets the height the view is fitted to.
export const WIDE: Layout = { frame: [-1.65, 0, 0], wall: [1.3, 0, 1.7], cameraDir: [0.05, -1, 0.32] };
export const TALL: Layout = { frame: [0, 0, -2.1], wall: [0, 0, 4.0], cameraDir: [0.3, -1, 0.2] };
/** The frame's extent around its centre (its labels reach a little beyond the bounded region). */
const FRAME_HALF = [FRAME_BOUND + 0.1, 0.5, FRAME_BOUND + 0.3] as const;
/**
 * The bench is drawn at this scale beside the frame (the two are pictures of different spaces that
 * share only their directions), so that the frame's sphere can fill most of the view's height.
 */
const BENCH_SCALE = 0.72;
/** The bench's extent around the wall point: the wall above, the body below, the belt's swing. */
const BENCH_MIN = [-BENCH_SCALE, -0.5 * BENCH_SCALE, -(BELT_LENGTH + 1.0) * BENCH_SCALE] as const;
const BENCH_MAX = [BENCH_SCALE, 0.5 * BENCH_SCALE, 0.6 * BENCH_SCALE] as const;
/**
 * What each presenter step frames: the S³ alone (the bench is not drawn), or the S³ and the bench
 * (the body's rotation, the loop, the belt beside the points that drive them).
 */
const STEP_FRAMES: readonly ('frame' | 'both')[] = ['frame', 'both', 'both', 'both', 'both', 'frame'];
/** Share of the view's shorter side the framed objects fill (a margin for the perspective and labels). */
const FILL = 0.95;

export interface View {
  /** Theme and language of the state (the pose is `setPose`'s). */
  update(snap: DoubleCoverSnapshot): void;
  /** Draws the rotation θ = angleDeg about the unit axis u, with the belt trick at progress tau. */
  setPose(angleDeg: number, u: Vec3, tau: number): void;
  /** Frames what presenter step `step` is about (gliding there when `animate`). */
  frameStep(step: number, animate: boolean): void;
  /** Which point (if any) is under the canvas pixel (clientX, clientY). */
  pick(clientX: number, clientY: number): PointName | null;
  dispose(): void;
}

// Scratch, shared by every frame (nothing allocates in setPose).
const _qBody: MutQuat = [1, 0, 0, 0];
const _mq: MutQuat = [-1, 0, 0, 0];
const _w: MutVec3 = [1, 0, 0];
const _v = new THREE.Vector3();
const _ndc = new THREE.Vector2();
const _hits: THREE.Intersection[] = [];

/** What step `step` frames. */
function framed(step: number): 'frame' | 'both' {
  return STEP_FRAMES[Math.min(STEP_FRAMES.length, Math.max(1, step)) - 1];
}

/**
 * What `frameBox` fits for a step: a box whose bounding sphere is the step's objects' extent along
 * the view's longer side counted by the view's aspect, or along its shorter side, whichever is the
 * larger. frameBox fits a bounding sphere to the view's shorter side; the box's own bounding sphere
 * (its half-diagonal) would leave the figure at two thirds of it, the projected S³ with it.
 */
export function stepBox(layout: Layout, step: number, aspect: number = 1): Box3Like {
  const what = framed(step);
  const min: [number, number, number] = [0, 0, 0];
  const max: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    min[i] = layout.frame[i] - FRAME_HALF[i];
    max[i] = layout.frame[i] + FRAME_HALF[i];
    if (what === 'both') {
      min[i] = Math.min(min[i], layout.wall[i] + BENCH_MIN[i]);
      max[i] = Math.max(max[i], layout.wall[i] + BENCH_MAX[i]);
    }
  }
  // x runs across the screen and z up it; y is the depth.
  const a = Math.max(aspect, 1e-6);
  const halfAcross = (max[0] - min[0]) / 2 / Math.max(1, a);
  const halfUp = ((max[2] - min[2]) / 2) * Math.min(1, a);
  const r = Math.max(halfAcross, halfUp, (max[1] - min[1]) / 2);
  const c = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2] as const;
  return { min: [c[0], c[1], c[2] - r], max: [c[0], c[1], c[2] + r] };
}

/** The point under a pointer: a marker hit by the ray, else one the ray passes near (they are small). */
function pickPoint(
  viewport: Viewport,
  pickables: readonly THREE.Mesh[],
  clientX: number,
  clientY: number,
): PointName | null {
  const rect = viewport.canvas.getBoundingClientRect();
  if (rect.width === 0 || rect.height === 0) return null;
  _ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(_ndc, viewport.camera);
  _hits.length = 0;
  raycaster.intersectObjects(pickables as THREE.Mesh[], false, _hits);
  if (_hits.length > 0) return (_hits[0].object.userData.point as PointName) ?? null;
  let best: PointName | null = null;
  let bestD = 0.25;
  for (const m of pickables) {
    if (!m.visible) continue;
    m.getWorldPosition(_v);
    const d = raycaster.ray.distanceToPoint(_v);
    if (d < bestD) {
      bestD = d;
      best = m.userData.point as PointName;
    }
  }
  return best;
}
const raycaster = new THREE.Raycaster();

export function createView(viewport: Viewport, labels: LabelLayer, initial: DoubleCoverSnapshot): View {
  const root = new THREE.Group();
  root.name = 'double-cover';
  viewport.scene.add(root);
  let lang: Lang = initial.lang;
  let theme: ThemeName = initial.theme;
  const say = (key: ViewKey): string => VIEW[key][lang];

  const s3 = createS3Part(labels, say, theme);
  const bench = createBenchPart(labels, say);
  bench.group.scale.setScalar(BENCH_SCALE);
  root.add(s3.group, bench.group);

  // ---- Layout and framing -----------------------------------------------------------------
  // Each step is framed once (animated when the step changes); the reader's orbit or zoom is then
  // kept until the next step, and a resize re-frames only while the reader has not moved the view.
  let userMoved = false;
  const onControlsStart = (): void => {
    userMoved = true;
  };
  viewport.controls.addEventListener('start', onControlsStart);
  let layout: Layout | null = null;
  let framedStep = initial.step;
  function applyLayout(): boolean {
    const w = Math.max(1, viewport.host.clientWidth);
    const hgt = Math.max(1, viewport.host.clientHeight);
    const next = w / hgt < 0.75 ? TALL : WIDE;
    if (next === layout) return false;
    layout = next;
    s3.group.position.set(next.frame[0], next.frame[1], next.frame[2]);
    bench.group.position.set(next.wall[0], next.wall[1], next.wall[2]);
    return true;
  }
  function frameStep(step: number, animate: boolean): void {
    applyLayout();
    framedStep = step;
    userMoved = false;
    bench.group.visible = framed(step) === 'both';
    const l = layout ?? WIDE;
    const aspect = viewport.host.clientWidth / Math.max(1, viewport.host.clientHeight);
    viewport.frameBox(stepBox(l, step, aspect), { fill: FILL, animate, direction: l.cameraDir });
  }
  const resizeObserver = new ResizeObserver(() => {
    const changed = applyLayout();
    if (!userMoved || changed) frameStep(framedStep, false);
  });
  resizeObserver.observe(viewport.host);
  frameStep(initial.step, false);

  function setPose(angleDeg: number, u: Vec3, tau: number): void {
    s3.setAxis(u);
    bench.setAxis(u);
    perpendicularTowards(u, TILT_TOWARDS, _w);
    const angleRad = (angleDeg * Math.PI) / 180;
    // The body hangs at the belt's end, f(τ, 1) (beltFrame): q itself while τ = 0, and exactly 1 at
    // 720° for every τ (computed exactly there). Only the attempt at 360° moves it with τ: the belt
    // comes flat only if the body turns once more, and q travels on from −1 back to 1.
    const attempt = tau > 0 && angleDeg % 720 !== 0;
    if (attempt) beltFrame(u, _w, angleRad, tau, 1, _qBody);
    else polarQuatDeg(u, angleDeg, _qBody);
    antipode(_qBody, _mq);
    s3.setPoints(_qBody, _mq, angleDeg, tau, attempt);
    bench.setPose(_qBody, u, _w, angleRad, tau);
    viewport.requestRender();
  }

  function setTheme(t: ThemeName): void {
    theme = t;
    s3.setTheme(t);
    bench.setTheme(t);
    viewport.requestRender();
  }

  setTheme(theme);

  return {
    update(snap) {
      if (snap.theme !== theme) setTheme(snap.theme);
      if (snap.lang !== lang) {
        lang = snap.lang;
        s3.setText(say);
        bench.setText(say);
        viewport.requestRender();
      }
    },
    setPose,
    frameStep,
    pick: (clientX, clientY) => pickPoint(viewport, s3.pickables, clientX, clientY),
    dispose() {
      resizeObserver.disconnect();
      viewport.controls.removeEventListener('start', onControlsStart);
      s3.dispose();
      bench.dispose();
      root.removeFromParent();
      disposeObject(root);
    },
  };
}
