/**
 * The guides of the reflections view (three.js only): the axis, the arcs φ and of the turn played,
 * the translation arrow and the trace (arc, segment or helix) that a point of the body follows as
 * the composite plays, with their labels. Drawn from the model; `setTime` runs every animation frame
 * and allocates nothing: it moves draw ranges.
 */
import * as THREE from 'three';
import { toThreeQuaternion } from '../../render/adapters';
import { COLORS, THEME_VIEW, type ThemeName } from '../../render/colors';
import type { LabelLayer } from '../../render/labels';
import { createPolyline, type Polyline } from '../../render/polyline';
import { tr, type Lang } from '../../kit/types';
import { fromAxisAngle, mat4MulPoint, rotate, shortestTurn, type MutQuat, type Vec3 } from '../../math';
import { BODY_RADIUS } from './model-layout';
import { motionMatrix, VIEW_RADIUS, type Model } from './model';
import { VIEW } from './strings';
import { LABEL_LIFT, tag, type Label } from './view-bodies';

const TRACE_SAMPLES = 129;
const ARC_SAMPLES = 65;
const AXIS_HALF_LENGTH = 3;

const _m = new Float64Array(16);
const _up: Vec3 = [0, 1, 0];
const _turn: MutQuat = [1, 0, 0, 0];

interface Lines {
  readonly axisLine: Polyline;
  readonly phiArc: Polyline;
  readonly turnArc: Polyline;
  readonly traceFull: Polyline;
  readonly traceDone: Polyline;
  readonly arrowLine: Polyline;
  readonly arrowHead: THREE.Mesh;
  readonly scratch: Float64Array;
  /** Points of the trace drawn (0: no trace). */
  drawnCount: number;
}

interface Labels {
  readonly layer: LabelLayer;
  readonly axis: Label;
  readonly phi: Label;
  readonly turn: Label;
  readonly arrow: Label;
}

export interface Guides {
  /** Makes the guides' labels (after the bodies'). */
  label(labels: LabelLayer, root: THREE.Group): void;
  set(c: Model, lang: Lang): void;
  /** Grows the trace and the turn's arc to time t. No allocation. */
  setTime(t: number): void;
  setTheme(theme: ThemeName): void;
  dispose(): void;
}

export function createGuides(root: THREE.Group, theme: ThemeName): Guides {
  const w = THEME_VIEW[theme].lineWidthPx;
  const g: Lines = {
    axisLine: createPolyline({ color: COLORS.axis, maxPoints: 2, widthPx: w, dashed: true, dashSize: 0.16 }),
    phiArc: createPolyline({ color: COLORS.plane2, maxPoints: ARC_SAMPLES, widthPx: w + 1 }),
    turnArc: createPolyline({ color: COLORS.axis, maxPoints: ARC_SAMPLES, widthPx: w + 1 }),
    traceFull: createPolyline({
      color: COLORS.bodyAccent,
      maxPoints: TRACE_SAMPLES,
      widthPx: Math.max(1, w - 1),
      dashed: true,
      dashSize: 0.08,
      opacity: 0.6,
    }),
    traceDone: createPolyline({ color: COLORS.bodyAccent, maxPoints: TRACE_SAMPLES, widthPx: w + 1 }),
    arrowLine: createPolyline({ color: COLORS.translation, maxPoints: 2, widthPx: w + 1 }),
    arrowHead: new THREE.Mesh(
      new THREE.ConeGeometry(0.09, 0.26, 16),
      new THREE.MeshStandardMaterial({ color: COLORS.translation }),
    ),
    scratch: new Float64Array(3 * TRACE_SAMPLES),
    drawnCount: 0,
  };
  const lines = [g.axisLine, g.phiArc, g.turnArc, g.traceFull, g.traceDone, g.arrowLine];
  for (const l of lines) root.add(l.object);
  root.add(g.arrowHead);
  let labels: Labels | null = null;

  return {
    label(layer, parent) {
      labels = {
        layer,
        axis: tag(layer, parent, COLORS.axis),
        phi: tag(layer, parent, COLORS.plane2),
        turn: tag(layer, parent, COLORS.axis),
        arrow: tag(layer, parent, COLORS.translation),
      };
    },
    set(c, lang) {
      if (!labels) return;
      drawAxis(g, labels, c, lang);
      drawArcs(g, labels, c);
      drawTrace(g, c);
      drawArrow(g, labels, c);
    },
    setTime(t) {
      if (g.drawnCount > 0) g.traceDone.setVisibleCount(Math.round(t * (TRACE_SAMPLES - 1)) + 1);
      g.turnArc.setVisibleCount(Math.round(t * (ARC_SAMPLES - 1)) + 1);
    },
    setTheme(next) {
      const px = THEME_VIEW[next].lineWidthPx;
      g.axisLine.setWidth(px);
      g.phiArc.setWidth(px + 1);
      g.turnArc.setWidth(px + 1);
      g.traceFull.setWidth(Math.max(1, px - 1));
      g.traceDone.setWidth(px + 1);
      g.arrowLine.setWidth(px + 1);
    },
    dispose() {
      for (const l of lines) l.dispose();
    },
  };
}

function drawAxis(g: Lines, labels: Labels, c: Model, lang: Lang): void {
  const info = c.info;
  const hasAxis =
    (info.type === 'rotation' || info.type === 'screw' || info.type === 'rotoreflection') &&
    info.axisPoint !== undefined &&
    info.axisDirection !== undefined;
  const inView = hasAxis && (c.axisDistance ?? Infinity) <= VIEW_RADIUS;
  g.axisLine.object.visible = inView;
  labels.layer.setText(labels.axis, inView ? tr(VIEW.axis, lang) : '');
  if (!inView) return;
  const p = info.axisPoint!;
  const u = info.axisDirection!;
  // Centre the drawn segment between the body's and the image's feet on the axis, where the action is.
  const b = c.layout.body;
  const im = c.layout.image;
  const mid: Vec3 = [(b[0] + im[0]) / 2, (b[1] + im[1]) / 2, (b[2] + im[2]) / 2];
  const s = (mid[0] - p[0]) * u[0] + (mid[1] - p[1]) * u[1] + (mid[2] - p[2]) * u[2];
  const buf = g.scratch;
  for (let k = 0; k < 2; k++) {
    const a = s + (k === 0 ? -AXIS_HALF_LENGTH : AXIS_HALF_LENGTH);
    buf[3 * k] = p[0] + a * u[0];
    buf[3 * k + 1] = p[1] + a * u[1];
    buf[3 * k + 2] = p[2] + a * u[2];
  }
  g.axisLine.setPoints(buf, 2);
  labels.axis.position.set(buf[3] + 0.15 * u[0], buf[4] + 0.15 * u[1], buf[5] + 0.15 * u[2]);
}

/**
 * For two planes that meet: φ between the planes' half-planes, and the turn the motion plays (2φ
 * about u, or 360° − 2φ about −u when φ > 90°), from the body to its image, outside the copies.
 */
function drawArcs(g: Lines, labels: Labels, c: Model): void {
  const L = c.layout;
  const show =
    c.count === 2 &&
    c.pair === 'intersecting' &&
    c.pairAxis !== null &&
    c.phiRad !== null &&
    c.screw !== null &&
    L.axisFoot !== null &&
    !c.illConditioned;
  g.phiArc.object.visible = show;
  g.turnArc.object.visible = show;
  labels.layer.setText(labels.phi, show ? 'φ' : '');
  labels.layer.setText(labels.turn, show ? (c.phiRad! > Math.PI / 2 ? '360° − 2φ' : '2φ') : '');
  if (!show) return;
  const u = c.pairAxis!;
  const foot = L.axisFoot!;
  const n1 = c.planes[0].normal;
  // Plane 1's half-plane direction w = u × n1; φ runs from it to plane 2's, about u.
  const w: Vec3 = [u[1] * n1[2] - u[2] * n1[1], u[2] * n1[0] - u[0] * n1[2], u[0] * n1[1] - u[1] * n1[0]];
  const phiR = Math.max(1.2, 0.5 * L.ringRadius);
  arcPoints(g, g.phiArc, foot, w, u, c.phiRad!, phiR);
  placeOnArc(labels.phi, foot, w, u, c.phiRad! / 2, phiR + 0.3);
  // The turn played: the screw's angle about its own axis direction, from the body's direction.
  const b = L.body;
  const rb: Vec3 = [b[0] - foot[0], b[1] - foot[1], b[2] - foot[2]];
  const r = Math.hypot(rb[0], rb[1], rb[2]);
  const dirB: Vec3 = [rb[0] / r, rb[1] / r, rb[2] / r];
  const su = c.screw!.axisDirection ?? u;
  const turnR = r + BODY_RADIUS + 0.35;
  arcPoints(g, g.turnArc, foot, dirB, su, c.screw!.angleRad, turnR);
  placeOnArc(labels.turn, foot, dirB, su, c.screw!.angleRad / 2, turnR + 0.5);
}

/** The arc of radius r round `centre` from w, turning about u by `angle`. */
function arcPoints(g: Lines, line: Polyline, centre: Vec3, w: Vec3, u: Vec3, angle: number, r: number): void {
  const buf = g.scratch;
  const x: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < ARC_SAMPLES; k++) {
    rotate(fromAxisAngle(u, (angle * k) / (ARC_SAMPLES - 1)), w, x);
    buf[3 * k] = centre[0] + r * x[0];
    buf[3 * k + 1] = centre[1] + r * x[1];
    buf[3 * k + 2] = centre[2] + r * x[2];
  }
  line.setPoints(buf, ARC_SAMPLES);
}

function placeOnArc(label: Label, centre: Vec3, w: Vec3, u: Vec3, angle: number, r: number): void {
  const x = rotate(fromAxisAngle(u, angle), w);
  label.position.set(centre[0] + r * x[0], centre[1] + r * x[1], centre[2] + r * x[2]);
}

/** The path of the traced point under the motion: an arc, a segment or a helix. */
function drawTrace(g: Lines, c: Model): void {
  const show = c.screw !== null && c.info.type !== 'identity';
  g.traceFull.object.visible = show;
  g.traceDone.object.visible = show;
  g.drawnCount = 0;
  if (!show) return;
  const buf = g.scratch;
  const x: [number, number, number] = [0, 0, 0];
  const tp = c.layout.tracePoint;
  for (let k = 0; k < TRACE_SAMPLES; k++) {
    const t = k / (TRACE_SAMPLES - 1);
    if (k === TRACE_SAMPLES - 1) mat4MulPoint(c.matrix, tp, x);
    else mat4MulPoint(motionMatrix(c.screw!, t, _m), tp, x);
    buf[3 * k] = x[0];
    buf[3 * k + 1] = x[1];
    buf[3 * k + 2] = x[2];
  }
  g.traceFull.setPoints(buf, TRACE_SAMPLES);
  g.traceDone.setPoints(buf, TRACE_SAMPLES);
  g.drawnCount = TRACE_SAMPLES;
}

/** A translation: the arrow v from the body to its image, above both. */
function drawArrow(g: Lines, labels: Labels, c: Model): void {
  const show = c.info.type === 'translation' && c.info.translation !== undefined;
  g.arrowLine.object.visible = show;
  g.arrowHead.visible = show;
  labels.layer.setText(labels.arrow, show ? 'v = 2(d₂ − d₁)n' : '');
  if (!show) return;
  const v = c.info.translation!;
  const len = Math.hypot(v[0], v[1], v[2]);
  const b = c.layout.body;
  const o: Vec3 = [b[0], b[1], b[2] + LABEL_LIFT + 0.35];
  const headLen = Math.min(0.26, len * 0.5);
  const k = (len - headLen) / len;
  const buf = g.scratch;
  buf[0] = o[0];
  buf[1] = o[1];
  buf[2] = o[2];
  buf[3] = o[0] + k * v[0];
  buf[4] = o[1] + k * v[1];
  buf[5] = o[2] + k * v[2];
  g.arrowLine.setPoints(buf, 2);
  g.arrowHead.scale.setScalar(headLen / 0.26);
  g.arrowHead.position.set(
    o[0] + (len - headLen / 2) * (v[0] / len),
    o[1] + (len - headLen / 2) * (v[1] / len),
    o[2] + (len - headLen / 2) * (v[2] / len),
  );
  toThreeQuaternion(shortestTurn(_up, v, null, _turn), g.arrowHead.quaternion);
  labels.arrow.position.set(o[0] + v[0] / 2, o[1] + v[1] / 2, o[2] + v[2] / 2 + 0.3);
}
