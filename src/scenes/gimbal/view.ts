/**
 * The gimbal scene's 3D view (three.js only, no DOM panel): the rig (rig.ts) carrying the aircraft,
 * the ghost of the other order (step 2), the quaternion twin with its four components as bars, the
 * lock highlight and the lost axis, the world axes, and the labels. `update(snap)` shows a stored
 * state; `pose(anglesDeg, q)` shows an animation frame and allocates nothing (scratch objects below).
 */
import * as THREE from 'three';
import { fill } from '../../kit/format';
import { tr, type Snapshot } from '../../kit/types';
import {
  fromEuler,
  isGimbalLock,
  lostAxis,
  parseEulerOrder,
  type EulerOrder,
  type MutQuat,
  type MutVec3,
  type Quat,
} from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { COLORS, cssColor, THEME_VIEW } from '../../render/colors';
import { createLabelLayer, LABEL_PRIORITY, setLabelColor } from '../../render/labels';
import type { Viewport } from '../../render/viewport';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { createAircraft } from './aircraft';
import { ANGLE_SYMBOLS, AXIS_NAMES, DEG, type GimbalModel } from './model';
import type { Params } from './params';
import { createRig, AXIS_COLORS, R_OUTER, type Rig } from './rig';
import { LABELS, RING_NAMES } from './strings';

/** Where the quaternion twin sits, beside the rig. */
const TWIN_POS = new THREE.Vector3(0.4, 4.0, 0.3);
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
const Y_AXIS = new THREE.Vector3(0, 1, 0);
/** The bars' base (twin frame, z) and how far from it a component's name sits. */
const BAR_BASE_Z = -1.2;
const BAR_LABEL_BELOW = BAR_BASE_Z - 0.22;
const BAR_LABEL_ABOVE = BAR_BASE_Z + 0.22;
/** Ring labels sit this far outside their ring, so that they never lie on the tube. */
const RING_LABEL_OUT = 0.42;

export interface GimbalView {
  /** Shows the stored state (rebuilds the rig when the order changed). */
  update(snap: Snapshot<Params, GimbalModel>): void;
  /** Shows an animation frame: these angles (degrees) and, when given, this quaternion for the twin. */
  pose(anglesDeg: ArrayLike<number>, q: Quat | null, inFrame: boolean): void;
  dispose(): void;
}

export function createGimbalView(viewport: Viewport, initial: Snapshot<Params, GimbalModel>): GimbalView {
  const world = new THREE.Group();
  world.name = 'gimbal-scene';
  viewport.scene.add(world);
  const labels = createLabelLayer(viewport);

  // Every step is about the rig and the twin beside it: framed at mount (unless the shell restored
  // the reader's camera on a remount) and again, gliding, when the step changes; the reader's orbit
  // is kept within a step.
  const v = viewport.getView();
  const untouched = v.position.every((c, k) => Math.abs(c - DEFAULT_CAMERA[k]) < 1e-6);
  function frameBox(): { min: [number, number, number]; max: [number, number, number] } {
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
  if (untouched) viewport.frameBox(frameBox(), { direction: FRAME_DIR, fill: FRAME_FILL });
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
  let ringLabels: CSS2DObject[] = [];

  // Ghost of the other order (step 2): same angles, product reversed.
  const ghost = createAircraft({ length: 1.7, opacity: 0.5, color: COLORS.euler, accent: COLORS.euler });
  world.add(ghost);
  // Above the ghost's fin, away from the inner ring's label; it gives way to the rings' labels.
  const ghostLabel = labels.add(ghost, '', COLORS.euler, new THREE.Vector3(-0.5, 0, 0.75), { priority: -1 });

  // The quaternion twin: the same orientation from q alone, and q's components as bars.
  const twinGroup = new THREE.Group();
  twinGroup.position.copy(TWIN_POS);
  world.add(twinGroup);
  const twin = createAircraft({ length: 1.7 });
  twinGroup.add(twin);
  const twinLabel = labels.add(twinGroup, '', COLORS.q, new THREE.Vector3(0, 0, 1.2), {
    priority: LABEL_PRIORITY.key,
  });
  const barColors = [COLORS.q, COLORS.i, COLORS.j, COLORS.k];
  const barGeom = new THREE.BoxGeometry(0.22, 0.22, 1);
  const bars = barColors.map((c, k) => {
    const mesh = new THREE.Mesh(barGeom, new THREE.MeshStandardMaterial({ color: c, roughness: 0.5 }));
    mesh.position.set(0, -0.84 + k * 0.56, -1.2);
    twinGroup.add(mesh);
    return mesh;
  });
  // Each component's name at its bar's foot, on the side the bar does not grow to (pose moves it).
  const barLabels = barColors.map((c, k) =>
    labels.add(twinGroup, `a_${k}`, c, new THREE.Vector3(0, -0.84 + k * 0.56, BAR_LABEL_BELOW)),
  );
  const barBase = new THREE.Mesh(
    new THREE.BoxGeometry(0.5, 2.2, 0.02),
    new THREE.MeshStandardMaterial({ color: COLORS.body, transparent: true, opacity: 0.5 }),
  );
  barBase.position.set(0, 0, -1.2);
  twinGroup.add(barBase);

  // The lost axis (at the lock) and the "aligned" marker.
  const lostArrow = new THREE.Group();
  {
    const mat = new THREE.MeshStandardMaterial({ color: COLORS.lock, roughness: 0.4 });
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.035, 0.035, 2.6, 12), mat);
    shaft.position.y = 1.3;
    const head = new THREE.Mesh(new THREE.ConeGeometry(0.11, 0.3, 16), mat);
    head.position.y = 2.75;
    lostArrow.add(shaft, head);
  }
  world.add(lostArrow);
  const lostLabel = labels.add(world, '', COLORS.lock, undefined, { priority: LABEL_PRIORITY.key });
  const alignedLabel = labels.add(world, '', COLORS.lock, undefined, { priority: LABEL_PRIORITY.key });

  // Scratch (pose allocates nothing).
  const rad: MutVec3 = [0, 0, 0];
  const quat: MutQuat = [1, 0, 0, 0];
  const lost: MutVec3 = [0, 0, 0];
  const tq = new THREE.Quaternion();
  const tv = new THREE.Vector3();

  function buildRingLabels(): void {
    for (const l of ringLabels) {
      l.removeFromParent();
      l.element.remove();
    }
    ringLabels = [rig.outer, rig.middle, rig.inner].map((ring, k) => {
      const at = rig.labelAnchors[k].clone();
      at.setLength(at.length() + RING_LABEL_OUT);
      return labels.add(ring.object, '', undefined, at, { priority: 1 });
    });
    labels.avoid([rig.body]);
    coloredFor = null;
  }
  /** The order the ring labels were coloured for (their colours follow the axes, so the order). */
  let coloredFor: string | null = null;
  buildRingLabels();

  function setTexts(snap: Snapshot<Params, GimbalModel>): void {
    const { lang, model: m } = snap;
    const recolor = coloredFor !== m.order;
    coloredFor = m.order;
    [m.seq.outer, m.seq.middle, m.seq.inner].forEach((g, k) => {
      const l = ringLabels[k];
      labels.setText(
        l,
        fill(tr(LABELS.ring, lang), {
          sym: ANGLE_SYMBOLS[g.angleIndex],
          axis: AXIS_NAMES[g.axis],
          ring: tr(RING_NAMES[k], lang),
        }),
      );
      if (recolor) {
        setLabelColor(l, cssColor(AXIS_COLORS[g.axis]));
        l.element.style.fontWeight = '700';
      }
    });
    labels.setText(ghostLabel, fill(tr(LABELS.ghost, lang), { order: m.ghostOrder }));
    labels.setText(twinLabel, tr(LABELS.twin, lang));
    labels.setText(lostLabel, tr(LABELS.lost, lang));
    labels.setText(alignedLabel, tr(LABELS.aligned, lang));
  }

  function pose(anglesDeg: ArrayLike<number>, q: Quat | null, inFrame: boolean): void {
    rad[0] = anglesDeg[0] * DEG;
    rad[1] = anglesDeg[1] * DEG;
    rad[2] = anglesDeg[2] * DEG;
    rig.setAngles(rad);
    // The twin shows the same orientation from the quaternion alone.
    const qq = q ?? fromEuler(rad, order, quat);
    twin.quaternion.copy(toThreeQuaternion(qq, tq));
    for (let k = 0; k < 4; k++) {
      const c = qq[k];
      bars[k].scale.z = Math.max(Math.abs(c), 0.004);
      bars[k].position.z = BAR_BASE_Z + c / 2;
      barLabels[k].position.z = c >= 0 ? BAR_LABEL_BELOW : BAR_LABEL_ABOVE;
    }
    const locked = isGimbalLock(rad, order);
    rig.outer.setHighlight(locked);
    rig.inner.setHighlight(locked);
    lostArrow.visible = locked;
    lostLabel.visible = locked;
    alignedLabel.visible = locked;
    if (locked) {
      lostAxis(rad, order, lost);
      // An axis is a line: draw the half of it that faces the default camera.
      const facing = lost[0] * FRAME_DIR[0] + lost[1] * FRAME_DIR[1] + lost[2] * FRAME_DIR[2] < 0 ? -1 : 1;
      tv.set(lost[0] * facing, lost[1] * facing, lost[2] * facing);
      lostArrow.quaternion.setFromUnitVectors(Y_AXIS, tv);
      lostLabel.position.copy(tv).multiplyScalar(3.25);
      const ax = parseEulerOrder(order).outer.axis;
      const r = R_OUTER + 0.3;
      alignedLabel.position.set(ax === 0 ? r : 0.25, ax === 1 ? r : 0.25, ax === 2 ? r : 0.25);
    }
    // Inside a frame callback the viewport draws anyway; asking for another frame there would
    // schedule a second animation frame on top of the loop's own.
    if (!inFrame) viewport.requestRender();
  }

  function update(snap: Snapshot<Params, GimbalModel>): void {
    const m = snap.model;
    if (snap.step !== step) {
      step = snap.step;
      viewport.frameBox(frameBox(), { direction: FRAME_DIR, fill: FRAME_FILL, animate: !snap.reducedMotion });
    }
    if (m.order !== order) {
      order = m.order;
      rig.dispose();
      rig = createRig(m.seq);
      world.add(rig.root);
      buildRingLabels();
    }
    const px = THEME_VIEW[snap.theme].lineWidthPx + 0.5;
    rig.outer.setAxisWidth(px);
    rig.middle.setAxisWidth(px);
    rig.inner.setAxisWidth(px);
    setTexts(snap);
    pose(m.anglesDeg, m.quaternion, false);
    ghost.visible = snap.step === 2;
    ghostLabel.visible = ghost.visible;
    ghost.quaternion.copy(toThreeQuaternion(m.ghostQuaternion, tq));
  }

  update(initial);

  return {
    update,
    pose,
    dispose() {
      for (const l of ringLabels) l.removeFromParent();
      labels.dispose();
      rig.dispose();
      world.traverse((o) => {
        const mesh = o as Partial<THREE.Mesh>;
        mesh.geometry?.dispose();
        const mat = mesh.material;
        (Array.isArray(mat) ? mat : mat ? [mat] : []).forEach((x) => x.dispose());
      });
      world.removeFromParent();
    },
  };
}
