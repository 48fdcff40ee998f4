/**
 * The algebra scene's three.js view. It draws what the model (src/math) returned: the i, j, k axes,
 * the vector parts of p, q and pq (step 1), x, y and x + y (step 2), x×y, pq and qp, the axis n and
 * angle θ of q with the body turned by q/|q|, R_q(x), and the pair of units picked in the table.
 * Arrows, arcs and the parallelogram's edges are meshes (thick on a projector; three.js core only, so
 * that the first scene's chunk carries no line shader).
 * Renders on demand; the scene owns animation time and hands the view a frame's numbers
 * (`showFrame`) and the body's turn (`setTurn`). Nothing is allocated per frame.
 */
import * as THREE from 'three';
import { fromAxisAngle, rotate, vec3Length } from '../../math';
import type { MutQuat, MutVec3, Quat } from '../../math/types';
import { fill, fmt } from '../../kit/format';
import { tr } from '../../kit/types';
import { toThreeQuaternion } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, THEME_VIEW } from '../../render/colors';
import { createLabelLayer, LABEL_PRIORITY, type LabelLayer } from '../../render/labels';
import { disposeObject } from '../../render/dispose';
import type { Viewport } from '../../render/viewport';
import { ROTATION_STEPS, UNIT_STEP } from './describe';
import { UNIT_QUAT, unitName, type AlgebraSnapshot, type Frame } from './model';
import { VIEW } from './strings';
import { Arc, MeshArrow, perpendicular, Rod } from './view-shapes';

/** The axes reach this far past the step's longest arrow (and never shorter than MIN_AXIS). */
const AXIS_MARGIN = 1.12;
const MIN_AXIS = 1.6;
const AXIS_BUILT = 2.2;
/** The axis n is drawn this long; the angle arc has this radius and sits this far along n. */
const N_LENGTH = 1.9;
const ARC_RADIUS = 1;
const ARC_LIFT = 0.9;
/** The half-size of the body (the F is 1.4 tall), for framing. */
const BODY_RADIUS = 0.8;

const _tq = new THREE.Quaternion();
const _q: MutQuat = [1, 0, 0, 0];
const _v: MutVec3 = [0, 0, 0];
const _w: MutVec3 = [0, 0, 0];
const _s: MutVec3 = [0, 0, 0];

/** Which objects a step shows. */
export interface StepShows {
  pqArrows: boolean;
  x: boolean;
  y: boolean;
  cross: boolean;
  sum: boolean;
  products: boolean;
  rotation: boolean;
  rx: boolean;
  units: boolean;
}

export function shows(step: number): StepShows {
  const rotation = ROTATION_STEPS.includes(step);
  return {
    pqArrows: step === 1,
    x: step === 2 || step === 4 || step === 5 || step === 6 || step === 8 || step === 9,
    y: step === 2 || step === 4 || step === 5 || step === 6 || step === 8,
    cross: step === 4 || step === 6,
    sum: step === 2,
    products: step === 4 || step === 8,
    rotation,
    rx: step === 9,
    units: step === UNIT_STEP,
  };
}

/**
 * The points a step is about (arrow tips, the body's extent, the arc), for framing: the origin, and
 * the axes' tips as they are drawn for that step.
 */
export function stepPoints(step: number, f: Frame, units: readonly Quat[] = []): number[][] {
  const s = shows(step);
  const pts: number[][] = [[0, 0, 0]];
  const vec = (q: ArrayLike<number>): number[] => [q[1], q[2], q[3]];
  if (s.pqArrows) pts.push(vec(f.p), vec(f.q), vec(f.pq));
  if (s.x) pts.push([...f.x]);
  if (s.y) pts.push([...f.y]);
  if (s.cross) pts.push([...f.cross]);
  if (s.sum) pts.push(vec(f.sum));
  if (s.products) pts.push(vec(f.pq), vec(f.qp));
  if (s.rx) pts.push([...f.rx]);
  if (s.rotation) {
    const n = f.turn.axis;
    pts.push([n[0] * N_LENGTH, n[1] * N_LENGTH, n[2] * N_LENGTH]);
    for (const sign of [-1, 1]) pts.push([sign * BODY_RADIUS, sign * BODY_RADIUS, sign * BODY_RADIUS]);
  }
  if (s.units) for (const u of units) pts.push([u[1] * 1.65, u[2] * 1.65, u[3] * 1.65]);
  const len = stepReach(step, f);
  pts.push([len, 0, 0], [0, len, 0], [0, 0, len]);
  return pts;
}

/** The axes' length for a step: a little past its farthest object (allocation-free). */
export function stepReach(step: number, f: Frame): number {
  const s = shows(step);
  const v4 = (q: ArrayLike<number>): number => Math.hypot(q[1], q[2], q[3]);
  let r = 0;
  if (s.pqArrows) r = Math.max(r, v4(f.p), v4(f.q), v4(f.pq));
  if (s.x) r = Math.max(r, vec3Length(f.x));
  if (s.y) r = Math.max(r, vec3Length(f.y));
  if (s.cross) r = Math.max(r, vec3Length(f.cross));
  if (s.sum) r = Math.max(r, v4(f.sum));
  if (s.products) r = Math.max(r, v4(f.pq), v4(f.qp));
  if (s.rx) r = Math.max(r, vec3Length(f.rx));
  if (s.rotation) r = Math.max(r, N_LENGTH, BODY_RADIUS * Math.sqrt(3));
  if (s.units) r = Math.max(r, 1.65);
  return Math.max(MIN_AXIS, r * AXIS_MARGIN);
}

export interface View {
  /** A new state: what the step shows, with the state's own numbers. */
  update(snap: AlgebraSnapshot): void;
  /**
   * The numbers of an animation frame (p and q on their way to a step's preset); `withText` also
   * rewrites the labels' numbers (the scene asks for it at the motion clock's live tick).
   */
  showFrame(frame: Frame, withText: boolean): void;
  /** The body's turn from 1 to q/|q| at the rotation steps, t in [0, 1]. */
  setTurn(t: number): void;
  dispose(): void;
}

/** The i, j, k axes with their labels (drawn at AXIS_BUILT; `draw` scales them to the step). */
function createAxesWithLabels(labels: LabelLayer): THREE.Group {
  const axes = createAxes(AXIS_BUILT);
  for (const [name, color, tip] of [
    ['i', COLORS.i, [1, 0, 0]],
    ['j', COLORS.j, [0, 1, 0]],
    ['k', COLORS.k, [0, 0, 1]],
  ] as const) {
    const d = AXIS_BUILT + 0.18;
    labels.add(axes, name, color, new THREE.Vector3(tip[0] * d, tip[1] * d, tip[2] * d), {
      priority: LABEL_PRIORITY.axis,
    });
  }
  return axes;
}

/**
 * The view's meshes, each with its label: the arrows of x, y, x×y, x + y, pq, qp, n, R_q(x) and of
 * the two units and their product; the arcs of θ and of the right-hand rule; the parallelogram's
 * edges. Added to `root`; `text` is the theme's text colour (the sum and the edges).
 */
function createParts(root: THREE.Group, labels: LabelLayer, text: string) {
  const shaftGeo = new THREE.CylinderGeometry(1, 1, 1, 14);
  const headGeo = new THREE.ConeGeometry(1, 1, 18);
  const labelled =
    (s: string, color: string, priority: number = LABEL_PRIORITY.key) =>
    (parent: THREE.Object3D) =>
      labels.add(parent, s, color, undefined, { priority });
  const arrow = (color: string, label: string, priority?: number, opacity?: number): MeshArrow =>
    new MeshArrow(shaftGeo, headGeo, color, labelled(label, color, priority), opacity);
  const parts = {
    labels,
    shaftGeo,
    headGeo,
    x: arrow(COLORS.p, 'x'),
    y: arrow(COLORS.q, 'y'),
    cross: arrow(COLORS.cross, 'x×y'),
    sum: arrow(text, 'x + y'),
    pq: arrow(COLORS.pq, 'pq'),
    qp: arrow(COLORS.pq, 'qp', LABEL_PRIORITY.normal, 0.45),
    axis: arrow(COLORS.axis, 'n', LABEL_PRIORITY.normal),
    rx: arrow(COLORS.p, 'q x q⁻¹'),
    u1: arrow(COLORS.i, ''),
    u2: arrow(COLORS.j, ''),
    up: arrow(COLORS.k, ''),
    angleArc: new Arc(COLORS.axis, headGeo),
    handArc: new Arc(COLORS.cross, headGeo),
    angleLabel: labels.add(root, '', COLORS.axis, undefined, { priority: LABEL_PRIORITY.normal }),
    edgeX: new Rod(shaftGeo, text),
    edgeY: new Rod(shaftGeo, text),
  };
  for (const a of [parts.x, parts.y, parts.cross, parts.sum, parts.pq, parts.qp, parts.axis, parts.rx])
    root.add(a.group);
  root.add(parts.u1.group, parts.u2.group, parts.up.group);
  root.add(parts.angleArc.group, parts.handArc.group, parts.edgeX.mesh, parts.edgeY.mesh);
  return parts;
}

type Parts = ReturnType<typeof createParts>;

/** The vector part of a quaternion into `out`. */
function vectorPart(q: ArrayLike<number>, out: MutVec3, scale = 1): MutVec3 {
  out[0] = q[1] * scale;
  out[1] = q[2] * scale;
  out[2] = q[3] * scale;
  return out;
}

/**
 * The arrows of the frame's numbers: step 1's p, q and pq (their scalar parts in the labels when
 * `withText`), x, y, x×y, the sum with its parallelogram, pq and qp, and R_q(x).
 */
function drawVectors(parts: Parts, snap: AlgebraSnapshot, f: Frame, r: number, withText: boolean): void {
  const { labels } = parts;
  const s = shows(snap.step);
  const text = THEME_VIEW[snap.theme].text;
  // Step 1 draws p, q and pq themselves (vector parts, the scalar part in the label).
  parts.x.set(f.x, r, s.x || s.pqArrows);
  parts.y.set(f.y, r, s.y || s.pqArrows);
  if (withText) {
    const lang = snap.lang;
    labels.setText(parts.x.label, s.pqArrows ? fill(tr(VIEW.p, lang), { s: fmt(f.p[0]) }) : 'x');
    labels.setText(parts.y.label, s.pqArrows ? fill(tr(VIEW.q, lang), { s: fmt(f.q[0]) }) : 'y');
    labels.setText(parts.pq.label, s.pqArrows ? fill(tr(VIEW.pq, lang), { s: fmt(f.pq[0]) }) : 'pq');
  }
  parts.cross.set(f.cross, r, s.cross);
  parts.sum.set(vectorPart(f.sum, _v), r * 0.8, s.sum);
  parts.pq.set(vectorPart(f.pq, _v), r * 0.8, s.products || s.pqArrows);
  parts.qp.set(vectorPart(f.qp, _v), r * 0.8, s.products);
  parts.sum.paint(text);
  parts.rx.set(f.rx, r, s.rx);

  // The parallelogram of the sum: x → x + y ← y.
  parts.edgeX.mesh.visible = s.sum;
  parts.edgeY.mesh.visible = s.sum;
  if (s.sum) {
    vectorPart(f.sum, _s);
    parts.edgeX.set(f.x, _s, r * 0.35);
    parts.edgeY.set(f.y, _s, r * 0.35);
    parts.edgeX.paint(text);
    parts.edgeY.paint(text);
  }
}

/** The two units picked in the table and their product, with the right-hand-rule arc (step 7). */
function drawUnits(parts: Parts, snap: AlgebraSnapshot, r: number, tube: number): void {
  const { labels } = parts;
  const on = shows(snap.step).units;
  const m = snap.model;
  const text = THEME_VIEW[snap.theme].text;
  const colorOf = (u: string): string =>
    u === 'i' ? COLORS.i : u === 'j' ? COLORS.j : u === 'k' ? COLORS.k : text;
  const u1 = UNIT_QUAT[m.u1];
  const u2 = UNIT_QUAT[m.u2];
  const up = m.unitProduct;
  parts.u1.set(vectorPart(u1, _v, 1.2), r * 1.4, on);
  parts.u2.set(vectorPart(u2, _v, 1.2), r * 1.4, on);
  parts.up.set(vectorPart(up, _v, 1.65), r * 1.4, on);
  const prodName = unitName(up);
  parts.u1.paint(colorOf(m.u1));
  parts.u2.paint(colorOf(m.u2));
  parts.up.paint(colorOf(prodName.replace('−', '')));
  // Hidden labels keep no text (a hidden "i" is not the axis' i).
  labels.setText(parts.u1.label, on ? m.u1 : '');
  labels.setText(parts.u2.label, on ? m.u2 : '');
  labels.setText(parts.up.label, on ? `${m.u1}${m.u2} = ${prodName}` : '');
  const handOn = on && parts.u1.group.visible && parts.u2.group.visible && m.u1 !== m.u2;
  parts.handArc.group.visible = handOn;
  if (handOn) parts.handArc.set(vectorPart(up, _v), vectorPart(u1, _w), 0.9, Math.PI / 2, 0, tube);
}

export function createView(viewport: Viewport, snap: AlgebraSnapshot): View {
  const root = new THREE.Group();
  root.name = 'algebra';
  viewport.scene.add(root);
  const labels = createLabelLayer(viewport);
  const axes = createAxesWithLabels(labels);
  root.add(axes);
  const body = createChiralBody();
  root.add(body);
  labels.avoid([body]);
  const parts = createParts(root, labels, THEME_VIEW[snap.theme].text);

  let current = snap;
  let frame = snap.model.frame;
  let turnT = 1;

  /** The body turned by tθ about n: the great-circle arc of S³ from 1 to q/|q|. */
  function placeBody(): void {
    fromAxisAngle(frame.turn.axis, turnT * frame.turn.angleRad, _q);
    body.quaternion.copy(toThreeQuaternion(_q, _tq));
  }

  /** The angle θ of q/|q|: the arc, its arrowhead where the body's turn has reached, and its label. */
  function placeArc(tube: number, withText: boolean): void {
    const { angleArc, angleLabel } = parts;
    const on = shows(current.step).rotation && frame.turn.angleRad > 1e-9;
    angleArc.group.visible = on;
    angleLabel.visible = on;
    if (!on) return;
    const n = frame.turn.axis;
    perpendicular(n, _v);
    angleArc.set(n, _v, ARC_RADIUS, frame.turn.angleRad, ARC_LIFT, tube);
    angleArc.reveal(turnT);
    // The label beside the middle of the arc: its start turned by θ/2 about n, a little outside.
    fromAxisAngle(n, frame.turn.angleRad / 2, _q);
    rotate(_q, _v, _w);
    const out = ARC_RADIUS + 0.6;
    angleLabel.position.set(
      _w[0] * out + n[0] * ARC_LIFT,
      _w[1] * out + n[1] * ARC_LIFT,
      _w[2] * out + n[2] * ARC_LIFT,
    );
    if (withText) labels.setText(angleLabel, `θ = ${fmt((frame.turn.angleRad * 180) / Math.PI, 1)}°`);
  }

  /** Draws the current frame; `withText` rewrites the labels' numbers (not every animation frame). */
  function draw(withText: boolean): void {
    const s = shows(current.step);
    const projector = current.theme === 'projector';
    const r = projector ? 0.045 : 0.026;
    const tube = projector ? 0.05 : 0.03;
    // The axes reach just past the step's objects, so that the arrows fill the view.
    axes.scale.setScalar(stepReach(current.step, frame) / AXIS_BUILT);
    body.visible = s.rotation;
    drawVectors(parts, current, frame, r, withText);
    // The axis n of q/|q|, its angle θ, and the body turned by it.
    const n = frame.turn.axis;
    _v[0] = n[0] * N_LENGTH;
    _v[1] = n[1] * N_LENGTH;
    _v[2] = n[2] * N_LENGTH;
    parts.axis.set(_v, r, s.rotation);
    placeArc(tube, withText);
    if (s.rotation) placeBody();
    else body.quaternion.identity();
    drawUnits(parts, current, r, tube);
    viewport.requestRender();
  }

  draw(true);

  return {
    update(next) {
      current = next;
      frame = next.model.frame;
      draw(true);
    },
    showFrame(f, withText) {
      frame = f;
      draw(withText);
    },
    setTurn(t) {
      turnT = t;
      if (!shows(current.step).rotation) return;
      placeBody();
      parts.angleArc.reveal(t);
      viewport.requestRender();
    },
    dispose() {
      parts.angleArc.dispose();
      parts.handArc.dispose();
      labels.dispose();
      root.removeFromParent();
      disposeObject(root);
      parts.shaftGeo.dispose();
      parts.headGeo.dispose();
    },
  };
}
