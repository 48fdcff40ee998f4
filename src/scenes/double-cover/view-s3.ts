/**
 * The double-cover view's projected S³ (src/render/s3-frame): q and −q as a sphere and a diamond
 * with their labels, the dashed line through 1 along u on which both lie, and the traces of the
 * loop (q(θ′) for θ′ from 0° to 720°) and of the attempt at 360°, computed once per axis and
 * revealed as far as the motion has gone. Nothing allocates per pose.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import type { MutVec3, Quat, Vec3 } from '../../math';
import { perpendicularTowards } from '../../math/double-cover';
import { COLORS, THEME_VIEW, type ThemeName } from '../../render/colors';
import { LABEL_PRIORITY, type LabelLayer, setLabelColor } from '../../render/labels';
import { createPolyline } from '../../render/polyline';
import { createS3Frame, createS3Trace, type S3Frame, type S3ProjectStatus } from '../../render/s3-frame';
import { fillAttemptPath, fillLoopPath } from './model-paths';
import type { ViewKey } from './strings';

/**
 * Radius of the frame's bounded region (world units; the pure unit quaternions are the unit
 * sphere). 1.8 keeps the sphere, the lecture's central picture, large in the view: the frame's
 * height is its axes' 2 × 1.8 and their labels, and the sphere is 2 of it. p(−q) of the default
 * 120° (1/tan 30° ≈ 1.73) still lies inside.
 */
export const FRAME_BOUND = 1.8;
/** The untwist swings the second axis towards this side (in the picture's plane). */
export const TILT_TOWARDS: Vec3 = [1, 0, 0];
/** The loop's trace: q(θ') for θ' = 0°, 1°, ..., 720° (computed once per axis). */
const LOOP_POINTS = 721;
/** The attempt at 360°: the body's end f(τ', 1) for τ' from 0 to 1 (computed once per axis). */
const ATTEMPT_POINTS = 61;
const MARKER_Q_RADIUS = 0.11;
const MARKER_MQ_RADIUS = 0.15;
/** How far the point labels sit beside their point, across the line along u. */
const LABEL_SIDE = 0.5;

export type PointName = 'q' | '-q';

export interface S3Part {
  readonly group: THREE.Group;
  /** The two markers (what a click may pick), each with `userData.point` its PointName. */
  readonly pickables: readonly THREE.Mesh[];
  /** The line along u, the label offsets and the traces (once per axis: `u` unchanged does nothing). */
  setAxis(u: Vec3): void;
  /**
   * The points q and −q (`mq`), and the traces up to θ = angleDeg (and, in the attempt, up to τ).
   * `attempt`: the belt trick at 360°, whose trace follows the body's end f(τ, 1).
   */
  setPoints(q: Quat, mq: Quat, angleDeg: number, tau: number, attempt: boolean): void;
  setTheme(theme: ThemeName): void;
  /** The labels in the language's words (the point labels are rewritten at the next pose). */
  setText(text: (key: ViewKey) => string): void;
  dispose(): void;
}

const _side: MutVec3 = [1, 0, 0];
const _w: MutVec3 = [1, 0, 0];
const _two = new Float64Array(6);

/**
 * The traces of q and −q: the loop q(θ′) for θ′ = 0°, 1°, …, 720° and the attempt at 360°, the
 * body's end f(τ′, 1) for τ′ from 0 to 1, computed once per axis and revealed as far as the motion
 * has gone. q's solid, −q's dashed and drawn over it.
 */
function createTraces(frame: S3Frame, widthPx: number) {
  const options = (color: string, width: number, dashed: boolean, points: number) => ({
    color,
    maxPoints: points,
    widthPx: width,
    dashed,
    dashSize: 0.16,
  });
  const qLoop = createS3Trace(frame, options(COLORS.q, widthPx + 2, false, LOOP_POINTS));
  const mqLoop = createS3Trace(frame, options(COLORS.minusQ, widthPx + 1, true, LOOP_POINTS));
  const qAttempt = createS3Trace(frame, options(COLORS.q, widthPx + 2, false, ATTEMPT_POINTS));
  const mqAttempt = createS3Trace(frame, options(COLORS.minusQ, widthPx + 1, true, ATTEMPT_POINTS));
  const all = [qLoop, mqLoop, qAttempt, mqAttempt];
  mqLoop.object.renderOrder = 1;
  mqAttempt.object.renderOrder = 1;
  for (const t of all) frame.group.add(t.object);
  const pathQ = new Float64Array(4 * LOOP_POINTS);
  const pathMinusQ = new Float64Array(4 * LOOP_POINTS);
  return {
    setAxis(u: Vec3): void {
      perpendicularTowards(u, TILT_TOWARDS, _w);
      fillLoopPath(u, 1, LOOP_POINTS, pathQ, pathMinusQ);
      qLoop.setPath(pathQ, LOOP_POINTS);
      mqLoop.setPath(pathMinusQ, LOOP_POINTS);
      fillAttemptPath(u, _w, 2 * Math.PI, ATTEMPT_POINTS, pathQ, pathMinusQ);
      qAttempt.setPath(pathQ, ATTEMPT_POINTS);
      mqAttempt.setPath(pathMinusQ, ATTEMPT_POINTS);
    },
    /** q(θ′) and −q(θ′) for θ′ from 0 to θ, then (the attempt) f(τ′, 1) for τ′ ≤ τ. */
    reveal(angleDeg: number, tau: number, attempt: boolean): void {
      const loopCount = angleDeg > 0 ? Math.floor(angleDeg) + 1 : 0;
      qLoop.reveal(loopCount);
      mqLoop.reveal(loopCount);
      const attemptCount = attempt ? Math.floor(tau * (ATTEMPT_POINTS - 1)) + 1 : 0;
      qAttempt.reveal(attemptCount);
      mqAttempt.reveal(attemptCount);
    },
    setWidth(px: number): void {
      qLoop.setWidth(px + 2);
      qAttempt.setWidth(px + 2);
      mqLoop.setWidth(px + 1);
      mqAttempt.setWidth(px + 1);
    },
    dispose(): void {
      for (const t of all) t.dispose();
    },
  };
}

/** q as a sphere and −q as a diamond (octahedron), in their colours, with their labels: colour, shape and name. */
function createMarkers(group: THREE.Group, labels: LabelLayer, say: (key: ViewKey) => string) {
  // q: a sphere; −q: a diamond (octahedron). Colour and shape and label.
  const qMarker = new THREE.Mesh(
    new THREE.SphereGeometry(MARKER_Q_RADIUS, 24, 16),
    new THREE.MeshStandardMaterial({ color: COLORS.q, roughness: 0.4 }),
  );
  qMarker.name = 'point-q';
  qMarker.userData.point = 'q';
  const mqMarker = new THREE.Mesh(
    new THREE.OctahedronGeometry(MARKER_MQ_RADIUS),
    new THREE.MeshStandardMaterial({ color: COLORS.minusQ, roughness: 0.4, flatShading: true }),
  );
  mqMarker.name = 'point-minus-q';
  mqMarker.userData.point = '-q';
  group.add(qMarker, mqMarker);
  // The two points' names win a contested spot over every other label.
  const key = { priority: LABEL_PRIORITY.key };
  const qLabel = labels.add(qMarker, say('q'), COLORS.q, undefined, key);
  const mqLabel = labels.add(mqMarker, say('minusQ'), COLORS.minusQ, undefined, key);

  return { qMarker, mqMarker, qLabel, mqLabel };
}

export function createS3Part(labels: LabelLayer, text: (key: ViewKey) => string, theme: ThemeName): S3Part {
  let say = text;
  let widthPx: number = THEME_VIEW[theme].lineWidthPx;
  const frame = createS3Frame({
    bound: FRAME_BOUND,
    labels,
    lineWidthPx: widthPx,
    // The frame's own "−1 (at infinity)" stands high above the k axis's arrowhead; this view draws
    // its own beside the arrowhead, so the sphere can fill more of the view's height.
    infinityText: '',
    neutralColor: COLORS.body,
  });
  const infinityLabel = labels.add(
    frame.group,
    say('infinity'),
    THEME_VIEW[theme].text,
    new THREE.Vector3(1.1, 0, FRAME_BOUND + 0.12),
    // The longest label of the frame, and the least needed: it gives way to every other.
    { priority: LABEL_PRIORITY.axis - 10 },
  );

  // The line through 1 along u: p(q) and p(−q) both lie on it (the great circle of q, projected).
  const uLine = createPolyline({
    color: COLORS.body,
    maxPoints: 2,
    widthPx: Math.max(1, widthPx / 2),
    dashed: true,
    dashSize: 0.12,
  });
  frame.group.add(uLine.object);
  // Its label sits beside the line, near its −u end, across from where −q's label goes.
  const lineTip = new THREE.Object3D();
  frame.group.add(lineTip);
  const lineLabel = labels.add(lineTip, say('line'), THEME_VIEW[theme].text);

  const traces = createTraces(frame, widthPx);

  const { qMarker, mqMarker, qLabel, mqLabel } = createMarkers(frame.group, labels, say);

  let lastU0 = NaN;
  let lastU1 = NaN;
  let lastU2 = NaN;
  let qStatus: S3ProjectStatus | '' = '';
  let mqStatus: S3ProjectStatus | '' = '';

  function setAxis(u: Vec3): void {
    if (u[0] === lastU0 && u[1] === lastU1 && u[2] === lastU2) return;
    lastU0 = u[0];
    lastU1 = u[1];
    lastU2 = u[2];
    const b = FRAME_BOUND;
    for (let i = 0; i < 3; i++) {
      _two[i] = -b * u[i];
      _two[3 + i] = b * u[i];
    }
    uLine.setPoints(_two, 2);

    // Labels beside the line, never on it: q's on one side, −q's and the line's on the other.
    perpendicularTowards(u, TILT_TOWARDS, _side);
    const s = LABEL_SIDE;
    qLabel.position.set(s * _side[0], s * _side[1], s * _side[2]);
    mqLabel.position.set(-s * _side[0], -s * _side[1], -s * _side[2]);
    lineTip.position.set(
      -0.85 * b * u[0] + 1.6 * s * _side[0],
      -0.85 * b * u[1] + 1.6 * s * _side[1],
      -0.85 * b * u[2] + 1.6 * s * _side[2],
    );

    traces.setAxis(u);
  }

  function placeMarker(
    marker: THREE.Mesh,
    label: CSS2DObject,
    status: S3ProjectStatus,
    previous: S3ProjectStatus | '',
    finiteText: string,
    edgeText: string,
  ): void {
    // Beyond the bounded region the point is drawn on its edge, smaller, and says so; at −1 itself
    // it sits on the frame's "−1 (at infinity)" mark, which then names it.
    marker.scale.setScalar(status === 'finite' ? 1 : 0.75);
    if (status === 'infinity') marker.position.set(0, 0, FRAME_BOUND + 0.14);
    if (status !== previous) {
      labels.setText(label, status === 'clamped' ? edgeText : finiteText);
      label.visible = status !== 'infinity';
    }
  }

  function setPoints(q: Quat, mq: Quat, angleDeg: number, tau: number, attempt: boolean): void {
    const qs = frame.project(q, qMarker.position);
    const ms = frame.project(mq, mqMarker.position);
    placeMarker(qMarker, qLabel, qs, qStatus, say('q'), say('qEdge'));
    placeMarker(mqMarker, mqLabel, ms, mqStatus, say('minusQ'), say('minusQEdge'));
    if (qs !== qStatus || ms !== mqStatus) {
      labels.setText(
        infinityLabel,
        qs === 'infinity' ? say('qInfinity') : ms === 'infinity' ? say('minusQInfinity') : say('infinity'),
      );
    }
    qStatus = qs;
    mqStatus = ms;

    traces.reveal(angleDeg, tau, attempt);
  }

  function setTheme(t: ThemeName): void {
    widthPx = THEME_VIEW[t].lineWidthPx;
    frame.setLineWidth(widthPx);
    frame.setNeutralColor(COLORS.body, THEME_VIEW[t].text);
    setLabelColor(lineLabel, THEME_VIEW[t].text);
    setLabelColor(infinityLabel, THEME_VIEW[t].text);
    uLine.setWidth(Math.max(1, widthPx / 2));
    traces.setWidth(widthPx);
  }

  return {
    group: frame.group,
    pickables: [qMarker, mqMarker],
    setAxis,
    setPoints,
    setTheme,
    setText(next) {
      say = next;
      labels.setText(lineLabel, say('line'));
      qStatus = '';
      mqStatus = '';
    },
    dispose() {
      traces.dispose();
      uLine.dispose();
      for (const l of [qLabel, mqLabel, lineLabel, infinityLabel]) {
        l.removeFromParent();
        l.element.remove();
      }
      frame.dispose();
    },
  };
}
