/**
 * The gimbal scene's 3D view (three.js only, no DOM panel): the rig (view-rig.ts) carrying the
 * aircraft, the ghost of the other order (step 2), the quaternion twin with its four components as
 * bars (view-twin.ts), the lock highlight and the lost axis, the world axes, and the labels.
 * `update(snap)` shows a stored state; `pose(anglesDeg, q)` shows an animation frame and allocates
 * nothing (scratch objects below).
 */
import * as THREE from 'three';
import { fill } from '../../kit/format';
import { tr, type Snapshot } from '../../kit/types';
import {
  fromEuler,
  isGimbalLock,
  lostAxis,
  parseEulerOrder,
  shortestTurn,
  type EulerOrder,
  type MutQuat,
  type MutVec3,
  type Quat,
  type Vec3,
} from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { COLORS, THEME_VIEW } from '../../render/colors';
import { disposeObject } from '../../render/dispose';
import { createLabelLayer, LABEL_PRIORITY, type LabelLayer } from '../../render/labels';
import type { Viewport } from '../../render/viewport';
import { createAircraft, setAircraftTheme } from './view-aircraft';
import { DEG, type GimbalModel } from './model';
import type { Params } from './params';
import { createRig, AXIS_COLORS, OUTER_AXIS_LENGTH, type Rig } from './view-rig';
import { createRingLabels } from './view-ring-labels';
import { createTwin } from './view-twin';
import { VIEW } from './strings';

/**
 * What the camera frames: the rig (radius about 2.45 at the origin) and the twin beside it, about
 * FRAME_HALF_WIDE across the screen and FRAME_HALF_TALL up it from FRAME_CENTRE. frameBox fits a
 * sphere to the view's shorter side, so the sphere asked for is the one whose fit leaves room for
 * both extents at this view's shape (a wide view needs only the height; a tall one the width).
 */
const FRAME_CENTRE = [0.2, 1.3, 0] as const;
const FRAME_HALF_TALL = 3.1;
const FRAME_HALF_WIDE = 3.9;
const FRAME_DIR = [6.0, 2.75, 3.15] as const;
const FRAME_FILL = 0.95;
/** The viewport's own starting camera: a view still there was not moved by the reader. */
const DEFAULT_CAMERA = [4.5, 3.2, 5.5] as const;
const Y_AXIS: Vec3 = [0, 1, 0];
/** The lost axis's label stands this far out along it, past the arrow's head. */
const LOST_LABEL_AT = 3.5;

type Snap = Snapshot<Params, GimbalModel>;

export interface View {
  /** Shows the stored state (rebuilds the rig when the order changed). */
  update(snap: Snap): void;
  /** Shows an animation frame: these angles (degrees) and, when given, this quaternion for the twin. */
  pose(anglesDeg: ArrayLike<number>, q: Quat | null, inFrame: boolean): void;
  dispose(): void;
}

/** The box the camera frames for the view's present shape (see FRAME_HALF_TALL). */
function frameBox(viewport: Viewport): { min: [number, number, number]; max: [number, number, number] } {
  const w = viewport.host.clientWidth;
  const h = viewport.host.clientHeight;
  const aspect = w > 0 && h > 0 ? w / h : 1;
  const r =
    aspect >= 1
      ? Math.max(FRAME_HALF_TALL, FRAME_HALF_WIDE / aspect)
      : Math.max(FRAME_HALF_WIDE, FRAME_HALF_TALL * aspect);
  const a = r / Math.sqrt(3);
  const c = FRAME_CENTRE;
  return { min: [c[0] - a, c[1] - a, c[2] - a], max: [c[0] + a, c[1] + a, c[2] + a] };
}

/** The lost axis (at the lock) as an arrow, its label, and the "aligned axes" marker. */
function createLockMarks(world: THREE.Group, labels: LabelLayer) {
  const arrow = new THREE.Group();
  const mat = new THREE.MeshStandardMaterial({ color: COLORS.lock, roughness: 0.4 });
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.035, 0.035, 2.6, 12), mat);
  shaft.position.y = 1.3;
  const head = new THREE.Mesh(new THREE.ConeGeometry(0.11, 0.3, 16), mat);
  head.position.y = 2.75;
  arrow.add(shaft, head);
  world.add(arrow);
  const lost = labels.add(world, '', COLORS.lock, undefined, { priority: LABEL_PRIORITY.key });
  const aligned = labels.add(world, '', COLORS.lock, undefined, { priority: LABEL_PRIORITY.key });
  // Scratch (pose allocates nothing).
  const axis: MutVec3 = [0, 0, 0];
  const turn: MutQuat = [1, 0, 0, 0];
  return {
    lost,
    aligned,
    /** Shows the marks at the lock (hides them elsewhere). */
    pose(rad: Vec3, order: EulerOrder, locked: boolean): void {
      arrow.visible = locked;
      lost.visible = locked;
      aligned.visible = locked;
      if (!locked) return;
      lostAxis(rad, order, axis);
      // An axis is a line: draw the half of it that faces the default camera.
      const facing = axis[0] * FRAME_DIR[0] + axis[1] * FRAME_DIR[1] + axis[2] * FRAME_DIR[2] < 0 ? -1 : 1;
      axis[0] *= facing;
      axis[1] *= facing;
      axis[2] *= facing;
      toThreeQuaternion(shortestTurn(Y_AXIS, axis, null, turn), arrow.quaternion);
      lost.position.set(axis[0] * LOST_LABEL_AT, axis[1] * LOST_LABEL_AT, axis[2] * LOST_LABEL_AT);
      // At the tip of the aligned axes' line (the end facing the default camera), clear of the
      // rings' labels, which stand to the left of the rig.
      const ax = parseEulerOrder(order).outer.axis;
      const r = (FRAME_DIR[ax] < 0 ? -1 : 1) * (OUTER_AXIS_LENGTH + 0.05);
      aligned.position.set(ax === 0 ? r : 0, ax === 1 ? r : 0, ax === 2 ? r : 0);
    },
  };
}

/** The default camera's left on the screen, in the world (the view looks along −FRAME_DIR, z up). */
const SCREEN_LEFT = new THREE.Vector3(FRAME_DIR[1], -FRAME_DIR[0], 0).normalize();

export function createView(viewport: Viewport, initial: Snap): View {
  const world = new THREE.Group();
  world.name = 'gimbal-scene';
  viewport.scene.add(world);
  const labels = createLabelLayer(viewport);

  // Every step is about the rig and the twin beside it: framed at mount (unless the shell restored
  // the reader's camera on a remount) and again, gliding, when the step changes; the reader's orbit
  // is kept within a step.
  const v = viewport.getView();
  const untouched = v.position.every((c, k) => Math.abs(c - DEFAULT_CAMERA[k]) < 1e-6);
  if (untouched) viewport.frameBox(frameBox(viewport), { direction: FRAME_DIR, fill: FRAME_FILL });
  let step = initial.step;

  // World axes, small, between the rig and the twin, below them.
  const axes = createAxes(0.8);
  axes.position.set(0.6, 2.5, -2.0);
  world.add(axes);
  (['x (i)', 'y (j)', 'z (k)'] as const).forEach((t, k) => {
    const p = new THREE.Vector3(k === 0 ? 1.1 : 0, k === 1 ? 1.1 : 0, k === 2 ? 1.1 : 0);
    labels.add(axes, t, AXIS_COLORS[k], p, { priority: LABEL_PRIORITY.axis });
  });

  // The rig, rebuilt when the order changes.
  let order: EulerOrder = initial.model.order;
  let rig: Rig = createRig(initial.model.seq);
  world.add(rig.root);
  const ringLabels = createRingLabels(viewport, labels, world);
  ringLabels.build(rig);

  // Ghost of the other order (step 2): same angles, product reversed.
  const ghost = createAircraft({ length: 1.7, opacity: 0.5, color: COLORS.euler, accent: COLORS.euler });
  world.add(ghost);
  // Above the ghost's fin, away from the inner ring's label; it gives way to the rings' labels.
  const ghostLabel = labels.add(ghost, '', COLORS.euler, new THREE.Vector3(-0.5, 0, 0.75), { priority: -1 });

  const twin = createTwin(world, labels);
  const lock = createLockMarks(world, labels);

  // Scratch (pose allocates nothing).
  const rad: MutVec3 = [0, 0, 0];
  const quat: MutQuat = [1, 0, 0, 0];

  function pose(anglesDeg: ArrayLike<number>, q: Quat | null, inFrame: boolean): void {
    rad[0] = anglesDeg[0] * DEG;
    rad[1] = anglesDeg[1] * DEG;
    rad[2] = anglesDeg[2] * DEG;
    rig.setAngles(rad);
    ringLabels.follow(SCREEN_LEFT);
    // The twin shows the same orientation from the quaternion alone.
    twin.pose(q ?? fromEuler(rad, order, quat));
    const locked = isGimbalLock(rad, order);
    rig.outer.setHighlight(locked);
    rig.inner.setHighlight(locked);
    lock.pose(rad, order, locked);
    // Inside a frame callback the viewport draws anyway; asking for another frame there would
    // schedule a second animation frame on top of the loop's own.
    if (!inFrame) viewport.requestRender();
  }

  function update(snap: Snap): void {
    const m = snap.model;
    if (snap.step !== step) {
      step = snap.step;
      viewport.frameBox(frameBox(viewport), {
        direction: FRAME_DIR,
        fill: FRAME_FILL,
        animate: !snap.reducedMotion,
      });
    }
    if (m.order !== order) {
      order = m.order;
      rig.dispose();
      rig = createRig(m.seq);
      world.add(rig.root);
      ringLabels.build(rig);
    }
    const px = THEME_VIEW[snap.theme].lineWidthPx + 0.5;
    rig.outer.setAxisWidth(px);
    rig.middle.setAxisWidth(px);
    rig.inner.setAxisWidth(px);
    ringLabels.setTexts(snap);
    labels.setText(ghostLabel, fill(tr(VIEW.ghost, snap.lang), { order: m.ghostOrder }));
    labels.setText(twin.label, tr(VIEW.twin, snap.lang));
    labels.setText(lock.lost, tr(VIEW.lost, snap.lang));
    labels.setText(lock.aligned, tr(VIEW.aligned, snap.lang));
    for (const body of [rig.body, twin.body, ghost]) setAircraftTheme(body, snap.theme);
    pose(m.anglesDeg, m.quaternion, false);
    ringLabels.arrange(SCREEN_LEFT);
    ghost.visible = snap.step === 2;
    ghostLabel.visible = ghost.visible;
    toThreeQuaternion(m.ghostQuaternion, ghost.quaternion);
  }

  update(initial);

  return {
    update,
    pose,
    dispose() {
      ringLabels.dispose();
      labels.dispose();
      rig.dispose();
      disposeObject(world);
      world.removeFromParent();
    },
  };
}
