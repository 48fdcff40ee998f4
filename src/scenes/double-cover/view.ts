/**
 * The three.js side of the double-cover scene: the projected S³ (src/render/s3-frame) with q, −q,
 * their line through 1 and their traces, and beside it the chiral body hanging from a wall on a
 * belt. `setPose` runs once per animation frame and allocates nothing: module scratch objects,
 * geometry made once and updated in place, the traces computed once per axis and revealed as far as
 * the animation has gone, labels written only when their text changes.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import type { Lang } from '../../kit/types';
import type { MutQuat, MutVec3, Vec3 } from '../../math';
import { antipode, beltFrame, perpendicularTowards, polarQuatDeg } from '../../math/double-cover';
import { toThreeQuaternion } from '../../render/adapters';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, THEME_VIEW, type ThemeName } from '../../render/colors';
import type { Box3Like } from '../../render/framing';
import { LABEL_PRIORITY, type LabelLayer, setLabelColor } from '../../render/labels';
import { createPolyline } from '../../render/polyline';
import { createS3Frame, createS3Trace, type S3ProjectStatus } from '../../render/s3-frame';
import { disposeObject } from '../../render/dispose';
import type { Viewport } from '../../render/viewport';
import type { DoubleCoverSnapshot } from './model';
import { createBelt } from './belt';
import { fillAttemptPath, fillLoopPath } from './paths';
import { VIEW_TEXT } from './strings';

/**
 * Where things sit in the world. The frame and the bench (wall, belt, body) are translated only,
 * never rotated, so i, j, k point the same way in both. Side by side on a wide view, stacked on a
 * tall one (a phone).
 */
const FRAME_BOUND = 2.4;
const BELT_LENGTH = 3;
interface Layout {
  readonly frame: readonly [number, number, number];
  /** The point where the belt meets the wall; the body hangs BELT_LENGTH below it. */
  readonly wall: readonly [number, number, number];
  /** Direction from the look-at point towards the camera. */
  readonly cameraDir: readonly [number, number, number];
}
// The camera looks from −y (a little from +x and above): x runs to the right, so the body's letter F
// reads the right way round, and the belt's front face looks at the reader.
const WIDE: Layout = { frame: [-2.2, 0, 0], wall: [1.7, 0, 1.9], cameraDir: [0.28, -1, 0.36] };
const TALL: Layout = { frame: [0, 0, -2.6], wall: [0, 0, 4.8], cameraDir: [0.3, -1, 0.2] };
/** The frame's extent around its centre (its labels reach a little beyond the bounded region). */
const FRAME_HALF = [FRAME_BOUND + 0.1, 0.5, FRAME_BOUND + 0.5] as const;
/** The bench's extent around the wall point: the wall above, the body below, the belt's swing. */
const BENCH_MIN = [-1.0, -0.5, -BELT_LENGTH - 1.0] as const;
const BENCH_MAX = [1.0, 0.5, 0.6] as const;
/**
 * What each presenter step frames: the S³ alone (the bench is not drawn), or the S³ and the bench
 * (the body's rotation, the loop, the belt beside the points that drive them).
 */
const STEP_FRAMES: readonly ('frame' | 'both')[] = ['frame', 'both', 'both', 'both', 'both', 'frame'];
/** Share of the view's shorter side the framed objects fill. */
const FILL = 0.98;

/** The untwist swings the second axis towards this side (in the picture's plane). */
const TILT_TOWARDS: Vec3 = [1, 0, 0];
/** The loop's trace: q(θ') for θ' = 0°, 1°, ..., 720° (computed once per axis). */
const LOOP_POINTS = 721;
/** The attempt at 360°: the body's end f(τ', 1) for τ' from 0 to 1 (computed once per axis). */
const ATTEMPT_POINTS = 61;
const MARKER_Q_RADIUS = 0.11;
const MARKER_MQ_RADIUS = 0.15;
/** How far the point labels sit beside their point, across the line along u. */
const LABEL_SIDE = 0.5;

export type PointName = 'q' | '-q';

export interface DoubleCoverView {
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
const _side: MutVec3 = [1, 0, 0];
const _v = new THREE.Vector3();
const _threeQ = new THREE.Quaternion();
const _ndc = new THREE.Vector2();
const _hits: THREE.Intersection[] = [];
const _two = new Float64Array(6);
const Y_UP = new THREE.Vector3(0, 1, 0);

/** The box of a step's objects; on a wide view (aspect > 1) its width (x, across the screen) counts
 * 1/aspect, so the figure fills the view's height (frameBox fits a sphere to the shorter side). */
function stepBox(layout: Layout, step: number, aspect: number = 1): Box3Like {
  const what = STEP_FRAMES[Math.min(STEP_FRAMES.length, Math.max(1, step)) - 1];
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
  const mid = (min[0] + max[0]) / 2;
  const half = (max[0] - min[0]) / 2 / Math.max(1, aspect);
  min[0] = mid - half;
  max[0] = mid + half;
  return { min, max };
}

/** The body's label, "body: R_q = R_−q", its subscripts set as subscripts by the label layer. */
function bodyText(body: string): string {
  return `${body}: R_q = R_{−q}`;
}

export function createDoubleCoverView(
  viewport: Viewport,
  labels: LabelLayer,
  initial: DoubleCoverSnapshot,
): DoubleCoverView {
  const root = new THREE.Group();
  root.name = 'double-cover';
  viewport.scene.add(root);
  let lang: Lang = initial.lang;
  let theme: ThemeName = initial.theme;
  let text = VIEW_TEXT[lang];
  let widthPx: number = THEME_VIEW[theme].lineWidthPx;

  // ---- The projected S³ -------------------------------------------------------------------
  const frame = createS3Frame({
    bound: FRAME_BOUND,
    labels,
    lineWidthPx: widthPx,
    infinityText: text.infinity,
    neutralColor: COLORS.body,
  });
  root.add(frame.group);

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
  const lineLabel = labels.add(lineTip, text.line, THEME_VIEW[theme].text);

  const traceOptions = (color: string, width: number, dashed: boolean, points: number) => ({
    color,
    maxPoints: points,
    widthPx: width,
    dashed,
    dashSize: 0.16,
  });
  const qLoop = createS3Trace(frame, traceOptions(COLORS.q, widthPx + 2, false, LOOP_POINTS));
  const mqLoop = createS3Trace(frame, traceOptions(COLORS.minusQ, widthPx + 1, true, LOOP_POINTS));
  const qAttempt = createS3Trace(frame, traceOptions(COLORS.q, widthPx + 2, false, ATTEMPT_POINTS));
  const mqAttempt = createS3Trace(frame, traceOptions(COLORS.minusQ, widthPx + 1, true, ATTEMPT_POINTS));
  const traces = [qLoop, mqLoop, qAttempt, mqAttempt];
  mqLoop.object.renderOrder = 1;
  mqAttempt.object.renderOrder = 1;
  for (const t of traces) frame.group.add(t.object);
  const pathQ = new Float64Array(4 * LOOP_POINTS);
  const pathMinusQ = new Float64Array(4 * LOOP_POINTS);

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
  frame.group.add(qMarker, mqMarker);
  // The two points' names win a contested spot over every other label.
  const key = { priority: LABEL_PRIORITY.key };
  const qLabel = labels.add(qMarker, text.q, COLORS.q, undefined, key);
  const mqLabel = labels.add(mqMarker, text.minusQ, COLORS.minusQ, undefined, key);

  // ---- The body, the wall and the belt ------------------------------------------------------
  const bench = new THREE.Group();
  bench.name = 'belt-bench';
  root.add(bench);
  const bodyRoot = new THREE.Group();
  bodyRoot.position.set(0, 0, -BELT_LENGTH);
  bench.add(bodyRoot);
  const body = createChiralBody({ scale: 1.2 });
  bodyRoot.add(body);

  const axisLine = createPolyline({ color: COLORS.axis, maxPoints: 2, widthPx });
  bodyRoot.add(axisLine.object);
  const axisHead = new THREE.Mesh(
    new THREE.ConeGeometry(0.07, 0.22, 16),
    new THREE.MeshBasicMaterial({ color: COLORS.axis }),
  );
  bodyRoot.add(axisHead);
  const axisLabel = labels.add(axisHead, 'u', COLORS.axis, new THREE.Vector3(0, 0.22, 0));

  const wall = new THREE.Mesh(
    new THREE.BoxGeometry(1.6, 1.1, 0.12),
    new THREE.MeshStandardMaterial({ color: COLORS.body, roughness: 0.8 }),
  );
  wall.position.set(0, 0, 0.06);
  bench.add(wall);
  const wallLabel = labels.add(wall, text.wall, undefined, new THREE.Vector3(0, 0, 0.3));
  const bodyLabel = labels.add(bodyRoot, bodyText(text.body), undefined, new THREE.Vector3(0, 0, -1.05));
  // No label is drawn over the body.
  labels.avoid([body]);

  const belt = createBelt(BELT_LENGTH);
  bench.add(belt.object);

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
    frame.group.position.set(next.frame[0], next.frame[1], next.frame[2]);
    bench.position.set(next.wall[0], next.wall[1], next.wall[2]);
    return true;
  }
  function frameStep(step: number, animate: boolean): void {
    applyLayout();
    framedStep = step;
    userMoved = false;
    bench.visible = STEP_FRAMES[Math.min(STEP_FRAMES.length, Math.max(1, step)) - 1] === 'both';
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

  // ---- The pose ---------------------------------------------------------------------------
  let lastU0 = NaN;
  let lastU1 = NaN;
  let lastU2 = NaN;
  let qStatus: S3ProjectStatus | '' = '';
  let mqStatus: S3ProjectStatus | '' = '';

  /** The line along u, the axis arrow, the label offsets and the traces: once per axis. */
  function placeAxis(u: Vec3): void {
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
    const a = 1.15;
    for (let i = 0; i < 6; i++) _two[i] *= a / b;
    axisLine.setPoints(_two, 2);
    _v.set(u[0], u[1], u[2]);
    axisHead.position.copy(_v).multiplyScalar(a);
    axisHead.quaternion.setFromUnitVectors(Y_UP, _v);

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

    // The loop's traces, 0° to 720° in whole degrees, and the attempt at 360°.
    perpendicularTowards(u, TILT_TOWARDS, _w);
    fillLoopPath(u, 1, LOOP_POINTS, pathQ, pathMinusQ);
    qLoop.setPath(pathQ, LOOP_POINTS);
    mqLoop.setPath(pathMinusQ, LOOP_POINTS);
    fillAttemptPath(u, _w, 2 * Math.PI, ATTEMPT_POINTS, pathQ, pathMinusQ);
    qAttempt.setPath(pathQ, ATTEMPT_POINTS);
    mqAttempt.setPath(pathMinusQ, ATTEMPT_POINTS);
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
    if (status === 'infinity') marker.position.set(0, 0, FRAME_BOUND + 0.3);
    if (status !== previous) {
      labels.setText(label, status === 'clamped' ? edgeText : finiteText);
      label.visible = status !== 'infinity';
    }
  }

  function setPose(angleDeg: number, u: Vec3, tau: number): void {
    placeAxis(u);
    const angleRad = (angleDeg * Math.PI) / 180;
    // The body hangs at the belt's end, f(τ, 1) (beltFrame): q itself while τ = 0, and exactly 1 at
    // 720° for every τ (computed exactly there). Only the attempt at 360° moves it with τ: the belt
    // comes flat only if the body turns once more, and q travels on from −1 back to 1.
    const attempt = tau > 0 && angleDeg % 720 !== 0;
    if (attempt) beltFrame(u, _w, angleRad, tau, 1, _qBody);
    else polarQuatDeg(u, angleDeg, _qBody);
    antipode(_qBody, _mq);

    // The two points and their labels.
    const qs = frame.project(_qBody, qMarker.position);
    const ms = frame.project(_mq, mqMarker.position);
    placeMarker(qMarker, qLabel, qs, qStatus, text.q, text.qEdge);
    placeMarker(mqMarker, mqLabel, ms, mqStatus, text.minusQ, text.minusQEdge);
    if (qs !== qStatus || ms !== mqStatus) {
      frame.setInfinityText(
        qs === 'infinity' ? text.qInfinity : ms === 'infinity' ? text.minusQInfinity : text.infinity,
      );
    }
    qStatus = qs;
    mqStatus = ms;

    // The traces: q(θ') and −q(θ') for θ' from 0 to θ, then (the attempt) f(τ', 1) for τ' ≤ τ.
    const loopCount = angleDeg > 0 ? Math.floor(angleDeg) + 1 : 0;
    qLoop.reveal(loopCount);
    mqLoop.reveal(loopCount);
    const attemptCount = attempt ? Math.floor(tau * (ATTEMPT_POINTS - 1)) + 1 : 0;
    qAttempt.reveal(attemptCount);
    mqAttempt.reveal(attemptCount);

    // The body: R_q (= R_−q).
    body.quaternion.copy(toThreeQuaternion(_qBody, _threeQ));

    // The belt: its framing F(s) (beltFrame), bent along, from the wall down to the body.
    belt.update(u, _w, angleRad, tau);
    viewport.requestRender();
  }

  function setTheme(t: ThemeName): void {
    theme = t;
    widthPx = THEME_VIEW[t].lineWidthPx;
    frame.setLineWidth(widthPx);
    frame.setNeutralColor(COLORS.body, THEME_VIEW[t].text);
    setLabelColor(lineLabel, THEME_VIEW[t].text);
    uLine.setWidth(Math.max(1, widthPx / 2));
    axisLine.setWidth(widthPx);
    qLoop.setWidth(widthPx + 2);
    qAttempt.setWidth(widthPx + 2);
    mqLoop.setWidth(widthPx + 1);
    mqAttempt.setWidth(widthPx + 1);
    viewport.requestRender();
  }

  function setLang(l: Lang): void {
    lang = l;
    text = VIEW_TEXT[l];
    labels.setText(wallLabel, text.wall);
    labels.setText(lineLabel, text.line);
    labels.setText(bodyLabel, bodyText(text.body));
    // The point labels are rewritten at the next pose.
    qStatus = '';
    mqStatus = '';
    viewport.requestRender();
  }

  const raycaster = new THREE.Raycaster();
  const pickables = [qMarker, mqMarker];
  function pick(clientX: number, clientY: number): PointName | null {
    const rect = viewport.canvas.getBoundingClientRect();
    if (rect.width === 0 || rect.height === 0) return null;
    _ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(_ndc, viewport.camera);
    _hits.length = 0;
    raycaster.intersectObjects(pickables, false, _hits);
    if (_hits.length > 0) return (_hits[0].object.userData.point as PointName) ?? null;
    // A generous pick: the markers are small, so a ray that passes near one picks it too.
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

  setTheme(theme);

  return {
    update(snap) {
      if (snap.theme !== theme) setTheme(snap.theme);
      if (snap.lang !== lang) setLang(snap.lang);
    },
    setPose,
    frameStep,
    pick,
    dispose() {
      resizeObserver.disconnect();
      viewport.controls.removeEventListener('start', onControlsStart);
      for (const t of traces) t.dispose();
      uLine.dispose();
      axisLine.dispose();
      frame.dispose();
      for (const l of [qLabel, mqLabel, axisLabel, wallLabel, bodyLabel, lineLabel]) {
        l.removeFromParent();
        l.element.remove();
      }
      root.removeFromParent();
      disposeObject(root);
    },
  };
}
