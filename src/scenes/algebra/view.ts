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
import { createLabelLayer, LABEL_PRIORITY } from '../../render/labels';
import { disposeObject } from '../../render/dispose';
import type { Viewport } from '../../render/viewport';
import { ROTATION_STEPS, UNIT_STEP } from './describe';
import { UNIT_QUAT, unitName, type AlgebraSnapshot, type Frame } from './model';
import { LABELS } from './strings';
import { Arc, MeshArrow, perpendicular, Rod } from './shapes';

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

export interface AlgebraView {
  /** A new state: what the step shows, with the state's own numbers. */
  update(snap: AlgebraSnapshot): void;
  /**
   * The numbers of an animation frame (p and q on their way to a step's preset); `withText` also
   * rewrites the labels' numbers (the scene asks for it about every LIVE_THROTTLE_MS).
   */
  showFrame(frame: Frame, withText: boolean): void;
  /** The body's turn from 1 to q/|q| at the rotation steps, t in [0, 1]. */
  setTurn(t: number): void;
  dispose(): void;
}

export function createView(viewport: Viewport, snap: AlgebraSnapshot): AlgebraView {
  const root = new THREE.Group();
  root.name = 'algebra';
  viewport.scene.add(root);
  const labels = createLabelLayer(viewport);

  const axes = createAxes(AXIS_BUILT);
  root.add(axes);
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

  const body = createChiralBody();
  root.add(body);
  labels.avoid([body]);

  let current = snap;
  let frame = snap.model.frame;
  let turnT = 1;

  const shaftGeo = new THREE.CylinderGeometry(1, 1, 1, 14);
  const headGeo = new THREE.ConeGeometry(1, 1, 18);
  const text = (): string => THEME_VIEW[current.theme].text;
  const labelled =
    (s: string, color: string, priority: number = LABEL_PRIORITY.key) =>
    (parent: THREE.Object3D) =>
      labels.add(parent, s, color, undefined, { priority });
  const arrowX = new MeshArrow(shaftGeo, headGeo, COLORS.p, labelled('x', COLORS.p));
  const arrowY = new MeshArrow(shaftGeo, headGeo, COLORS.q, labelled('y', COLORS.q));
  const arrowCross = new MeshArrow(shaftGeo, headGeo, COLORS.cross, labelled('x×y', COLORS.cross));
  const arrowSum = new MeshArrow(shaftGeo, headGeo, text(), labelled('x + y', text()));
  const arrowPQ = new MeshArrow(shaftGeo, headGeo, COLORS.pq, labelled('pq', COLORS.pq));
  const arrowQP = new MeshArrow(
    shaftGeo,
    headGeo,
    COLORS.pq,
    labelled('qp', COLORS.pq, LABEL_PRIORITY.normal),
    0.45,
  );
  const arrowAxis = new MeshArrow(
    shaftGeo,
    headGeo,
    COLORS.axis,
    labelled('n', COLORS.axis, LABEL_PRIORITY.normal),
  );
  const arrowRx = new MeshArrow(shaftGeo, headGeo, COLORS.p, labelled('q x q⁻¹', COLORS.p));
  const arrowU1 = new MeshArrow(shaftGeo, headGeo, COLORS.i, labelled('', COLORS.i));
  const arrowU2 = new MeshArrow(shaftGeo, headGeo, COLORS.j, labelled('', COLORS.j));
  const arrowUP = new MeshArrow(shaftGeo, headGeo, COLORS.k, labelled('', COLORS.k));
  for (const a of [
    arrowX,
    arrowY,
    arrowCross,
    arrowSum,
    arrowPQ,
    arrowQP,
    arrowAxis,
    arrowRx,
    arrowU1,
    arrowU2,
    arrowUP,
  ])
    root.add(a.group);
  const angleArc = new Arc(COLORS.axis, headGeo);
  const handArc = new Arc(COLORS.cross, headGeo);
  root.add(angleArc.group, handArc.group);
  const angleLabel = labels.add(root, '', COLORS.axis, undefined, { priority: LABEL_PRIORITY.normal });
  const edgeX = new Rod(shaftGeo, text());
  const edgeY = new Rod(shaftGeo, text());
  root.add(edgeX.mesh, edgeY.mesh);

  function colorOf(u: string): string {
    return u === 'i' ? COLORS.i : u === 'j' ? COLORS.j : u === 'k' ? COLORS.k : text();
  }

  /** The body turned by tθ about n: the great-circle arc of S³ from 1 to q/|q|. */
  function placeBody(): void {
    fromAxisAngle(frame.turn.axis, turnT * frame.turn.angleRad, _q);
    body.quaternion.copy(toThreeQuaternion(_q, _tq));
  }

  /** The angle θ of q/|q|: the arc, its arrowhead where the body's turn has reached, and its label. */
  function placeArc(tube: number, withText: boolean): void {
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
    const lang = current.lang;
    const projector = current.theme === 'projector';
    const r = projector ? 0.045 : 0.026;
    const tube = projector ? 0.05 : 0.03;
    const f = frame;

    // The axes reach just past the step's objects, so that the arrows fill the view.
    axes.scale.setScalar(stepReach(current.step, f) / AXIS_BUILT);

    body.visible = s.rotation;
    // Step 1 draws p, q and pq themselves (vector parts, the scalar part in the label).
    arrowX.set(f.x, r, s.x || s.pqArrows);
    arrowY.set(f.y, r, s.y || s.pqArrows);
    if (withText) {
      labels.setText(arrowX.label, s.pqArrows ? fill(tr(LABELS.p, lang), { s: fmt(f.p[0]) }) : 'x');
      labels.setText(arrowY.label, s.pqArrows ? fill(tr(LABELS.q, lang), { s: fmt(f.q[0]) }) : 'y');
      labels.setText(arrowPQ.label, s.pqArrows ? fill(tr(LABELS.pq, lang), { s: fmt(f.pq[0]) }) : 'pq');
    }
    arrowCross.set(f.cross, r, s.cross);
    _v[0] = f.sum[1];
    _v[1] = f.sum[2];
    _v[2] = f.sum[3];
    arrowSum.set(_v, r * 0.8, s.sum);
    _v[0] = f.pq[1];
    _v[1] = f.pq[2];
    _v[2] = f.pq[3];
    arrowPQ.set(_v, r * 0.8, s.products || s.pqArrows);
    _v[0] = f.qp[1];
    _v[1] = f.qp[2];
    _v[2] = f.qp[3];
    arrowQP.set(_v, r * 0.8, s.products);
    arrowSum.paint(text());
    arrowRx.set(f.rx, r, s.rx);

    // The parallelogram of the sum: x → x + y ← y.
    edgeX.mesh.visible = s.sum;
    edgeY.mesh.visible = s.sum;
    if (s.sum) {
      _s[0] = f.sum[1];
      _s[1] = f.sum[2];
      _s[2] = f.sum[3];
      edgeX.set(f.x, _s, r * 0.35);
      edgeY.set(f.y, _s, r * 0.35);
      edgeX.paint(text());
      edgeY.paint(text());
    }

    // The axis n of q/|q|, its angle θ, and the body turned by it.
    const n = f.turn.axis;
    _v[0] = n[0] * N_LENGTH;
    _v[1] = n[1] * N_LENGTH;
    _v[2] = n[2] * N_LENGTH;
    arrowAxis.set(_v, r, s.rotation);
    placeArc(tube, withText);
    if (s.rotation) placeBody();
    else body.quaternion.identity();

    // The two units picked and their product, with the right-hand-rule arc.
    const u1 = UNIT_QUAT[current.model.u1];
    const u2 = UNIT_QUAT[current.model.u2];
    const up = current.model.unitProduct;
    _v[0] = u1[1] * 1.2;
    _v[1] = u1[2] * 1.2;
    _v[2] = u1[3] * 1.2;
    arrowU1.set(_v, r * 1.4, s.units);
    _v[0] = u2[1] * 1.2;
    _v[1] = u2[2] * 1.2;
    _v[2] = u2[3] * 1.2;
    arrowU2.set(_v, r * 1.4, s.units);
    _v[0] = up[1] * 1.65;
    _v[1] = up[2] * 1.65;
    _v[2] = up[3] * 1.65;
    arrowUP.set(_v, r * 1.4, s.units);
    const prodName = unitName(up);
    arrowU1.paint(colorOf(current.model.u1));
    arrowU2.paint(colorOf(current.model.u2));
    arrowUP.paint(colorOf(prodName.replace('−', '')));
    // Hidden labels keep no text (a hidden "i" is not the axis' i).
    labels.setText(arrowU1.label, s.units ? current.model.u1 : '');
    labels.setText(arrowU2.label, s.units ? current.model.u2 : '');
    labels.setText(arrowUP.label, s.units ? `${current.model.u1}${current.model.u2} = ${prodName}` : '');
    const handOn =
      s.units && arrowU1.group.visible && arrowU2.group.visible && current.model.u1 !== current.model.u2;
    handArc.group.visible = handOn;
    if (handOn) {
      _v[0] = up[1];
      _v[1] = up[2];
      _v[2] = up[3];
      _w[0] = u1[1];
      _w[1] = u1[2];
      _w[2] = u1[3];
      handArc.set(_v, _w, 0.9, Math.PI / 2, 0, tube);
    }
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
      angleArc.reveal(t);
      viewport.requestRender();
    },
    dispose() {
      angleArc.dispose();
      handArc.dispose();
      labels.dispose();
      root.removeFromParent();
      disposeObject(root);
      shaftGeo.dispose();
      headGeo.dispose();
    },
  };
}
