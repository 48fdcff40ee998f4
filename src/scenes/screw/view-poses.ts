/**
 * The `screw` view's poses (steps 1–5), three.js only: the chiral body at pose A with the identity's
 * outline and t_A's arrow (step 1); σ_A and σ_B as outlines and the two products σ₂σ₁ and σ₁σ₂
 * (step 2); the body moving from A to B by ScLERP with its marked point's helix, the screw axis and
 * the slide along it (steps 3–5), beside SLERP + LERP and its other curve (step 4) or the long way
 * round to −σ_B (step 5). Everything is placed from the model's numbers (poses as rotation and
 * translation, trails as points); `setFrame` writes preallocated objects only.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import type { Quat, RotationTranslation, Vec3 } from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, type ColorToken } from '../../render/colors';
import { disposeObject } from '../../render/dispose';
import { LABEL_PRIORITY, type LabelLayer } from '../../render/labels';
import { createPolyline, type Polyline } from '../../render/polyline';
import type { Model } from './model';
import { BODY_SCALE, SAMPLES, WHOLE_SAMPLES, type Sample } from './model-path';
import type { Lang } from '../../kit/types';
import { VIEW } from './strings';

const _q = new THREE.Quaternion();
const _a = new THREE.Vector3();
const _b = new THREE.Vector3();
const UP = new THREE.Vector3(0, 1, 0);

/** The body's edges, merged into one set of line segments (a pose's outline). */
function createOutline(color: string, opacity: number): THREE.Group {
  const src = createChiralBody({ pieces: true, scale: BODY_SCALE });
  const parts: THREE.BufferGeometry[] = [];
  src.traverse((obj) => {
    const mesh = obj as THREE.Mesh;
    if (!mesh.isMesh) return;
    mesh.updateMatrix();
    parts.push(new THREE.EdgesGeometry(mesh.geometry, 20).applyMatrix4(mesh.matrix));
  });
  disposeObject(src);
  const material = new THREE.LineBasicMaterial({ color, transparent: true, opacity, depthWrite: false });
  const group = new THREE.Group();
  group.add(new THREE.LineSegments(mergeGeometries(parts), material));
  for (const g of parts) g.dispose();
  return group;
}

function place(o: THREE.Object3D, q: Quat, t: Vec3): void {
  toThreeQuaternion(q, _q);
  o.quaternion.copy(_q);
  o.position.set(t[0], t[1], t[2]);
}

function placePose(o: THREE.Object3D, p: RotationTranslation): void {
  place(o, p.rotation, p.translation);
}

/** A trail: its whole path thin and faint, the part done so far thick. */
interface Trail {
  readonly group: THREE.Group;
  readonly done: Polyline;
  readonly all: Polyline;
  set(xyz: Float64Array): void;
  show(t: number): void;
  setWidth(px: number): void;
  dispose(): void;
}

function createTrail(color: ColorToken, dashed: boolean): Trail {
  const all = createPolyline({ color: COLORS[color], maxPoints: SAMPLES, widthPx: 2, opacity: 0.55, dashed });
  const done = createPolyline({
    color: COLORS[color],
    maxPoints: SAMPLES,
    widthPx: 4,
    dashed,
    dashSize: 0.14,
  });
  const group = new THREE.Group();
  group.add(all.object, done.object);
  return {
    group,
    done,
    all,
    set(xyz) {
      all.setPoints(xyz, SAMPLES);
      done.setPoints(xyz, SAMPLES);
    },
    show(t) {
      done.setVisibleCount(1 + Math.round(t * (SAMPLES - 1)));
    },
    setWidth(px) {
      all.setWidth(Math.max(1, px - 1));
      done.setWidth(px + 2);
    },
    dispose() {
      all.dispose();
      done.dispose();
    },
  };
}

/** A small sphere at a marked point. */
function createDot(color: string, geometry: THREE.SphereGeometry): THREE.Mesh {
  return new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color }));
}

export interface PoseFigure {
  readonly root: THREE.Group;
  /** The bodies labels keep clear of. */
  readonly bodies: readonly THREE.Object3D[];
  /** Shows what the step needs, placed from the model. */
  update(m: Model, step: number, lang: Lang): void;
  /** The moving bodies, dots and trails at this sample. Allocation-free. */
  setFrame(s: Sample, t: number): void;
  setLineWidth(px: number): void;
  dispose(): void;
}

/** Every object of the figure, made once. */
function createParts() {
  const root = new THREE.Group();
  root.name = 'screw-poses';
  const dotGeometry = new THREE.SphereGeometry(0.07, 16, 12);
  const body = (color: string, opacity = 1): THREE.Group =>
    createChiralBody({ scale: BODY_SCALE, color, accent: COLORS.bodyAccent, opacity });
  const parts = {
    root,
    dotGeometry,
    // Step 1: the identity's outline, the axes, t_A's arrow and the body at A.
    identity: createOutline(COLORS.body, 0.45),
    axes: createAxes(1.1),
    arrow: createPolyline({ color: COLORS.translation, maxPoints: 2, widthPx: 3 }),
    head: new THREE.Mesh(
      new THREE.ConeGeometry(0.08, 0.24, 16),
      new THREE.MeshBasicMaterial({ color: COLORS.translation }),
    ),
    still: createChiralBody({ scale: BODY_SCALE }),
    // Steps 2–5: the poses as outlines; step 2: the products.
    outlineA: createOutline(COLORS.body, 0.5),
    outlineB: createOutline(COLORS.body, 0.85),
    ba: body(COLORS.pq),
    ab: body(COLORS.pq, 0.45),
    // Steps 3–5: the moving bodies, their marked points, trails, the axis and the slide.
    main: body(COLORS.slerp),
    lerp: body(COLORS.euler, 0.6),
    long: body(COLORS.minusQ, 0.6),
    dots: [
      createDot(COLORS.slerp, dotGeometry),
      createDot(COLORS.euler, dotGeometry),
      createDot(COLORS.minusQ, dotGeometry),
    ],
    trails: {
      sclerp: createTrail('slerp', false),
      lerp: createTrail('euler', true),
      long: createTrail('minusQ', true),
    },
    whole: createPolyline({
      color: COLORS.slerp,
      maxPoints: WHOLE_SAMPLES,
      widthPx: 2,
      dashed: true,
      dashSize: 0.1,
      opacity: 0.7,
    }),
    axisLine: createPolyline({ color: COLORS.axis, maxPoints: 2, widthPx: 2, dashed: true, dashSize: 0.12 }),
    slide: createPolyline({ color: COLORS.translation, maxPoints: 2, widthPx: 5 }),
    tAnchor: new THREE.Object3D(),
    axisAnchor: new THREE.Object3D(),
    slideAnchor: new THREE.Object3D(),
    /** Whether t_A is long enough for its arrow's head. */
    headFits: false,
  };
  const o = parts;
  root.add(o.identity, o.axes, o.arrow.object, o.head, o.still, o.outlineA, o.outlineB, o.ba, o.ab);
  root.add(o.main, o.lerp, o.long, ...o.dots, o.whole.object, o.axisLine.object, o.slide.object);
  root.add(o.trails.sclerp.group, o.trails.lerp.group, o.trails.long.group);
  root.add(o.tAnchor, o.axisAnchor, o.slideAnchor);
  return parts;
}

type Parts = ReturnType<typeof createParts>;

/** The labels: made once, their words set per language and step by the function returned. */
function createTags(labels: LabelLayer, o: Parts): (lang: Lang, step: number) => void {
  const at = (x: number, y: number, z: number): THREE.Vector3 => new THREE.Vector3(x, y, z);
  const tip = at(0.2 * BODY_SCALE, 0, 0.75 * BODY_SCALE);
  const below = at(0, 0, -0.55 * BODY_SCALE);
  const key = { priority: LABEL_PRIORITY.key };
  const tags: [CSS2DObject, keyof typeof VIEW][] = [
    [labels.add(o.identity, '', COLORS.body, below), 'identity'],
    [labels.add(o.tAnchor, '', COLORS.translation, at(0, 0, 0.12)), 'translation'],
    [labels.add(o.still, '', undefined, tip, key), 'poseA'],
    [labels.add(o.ba, '', COLORS.pq, tip, key), 'ba'],
    [labels.add(o.ab, '', COLORS.pq, tip, key), 'ab'],
    [labels.add(o.main, '', COLORS.slerp, below, key), 'sclerp'],
    [labels.add(o.lerp, '', COLORS.euler, below, key), 'lerp'],
    [labels.add(o.long, '', COLORS.minusQ, below, key), 'long'],
    [labels.add(o.axisAnchor, '', COLORS.axis, at(0, 0, 0)), 'axis'],
  ];
  labels.add(o.slideAnchor, 'h', COLORS.translation, at(0, 0, 0));
  (['i', 'j', 'k'] as const).forEach((name, i) => {
    labels.add(o.axes, name, COLORS[name], at(i === 0 ? 1.25 : 0, i === 1 ? 1.25 : 0, i === 2 ? 1.25 : 0), {
      priority: LABEL_PRIORITY.axis,
    });
  });
  // The poses' outlines are the factors σ₁ and σ₂ at step 2.
  const a = labels.add(o.outlineA, '', undefined, tip);
  const b = labels.add(o.outlineB, '', undefined, tip);
  return (lang, step) => {
    for (const [tag, k] of tags) labels.setText(tag, VIEW[k][lang]);
    labels.setText(a, VIEW[step === 2 ? 'factorA' : 'poseA'][lang]);
    labels.setText(b, VIEW[step === 2 ? 'factorB' : 'poseB'][lang]);
  };
}

const _line = new Float64Array(6);

/** Places everything that depends on the poses only (outlines, products, trails, axis, slide, t_A). */
function placePath(o: Parts, m: Model): void {
  const p = m.path;
  place(o.outlineA, p.qa, p.ta);
  place(o.outlineB, p.qb, p.tb);
  place(o.still, p.qa, p.ta);
  placePose(o.ba, m.poses.compose.baPose);
  placePose(o.ab, m.poses.compose.abPose);
  o.trails.sclerp.set(p.trails.sclerp);
  o.trails.lerp.set(p.trails.lerp);
  o.trails.long.set(p.trails.long);
  o.whole.setPoints(p.trails.whole, WHOLE_SAMPLES);
  _line.set(p.axisFrom, 0);
  _line.set(p.axisTo, 3);
  o.axisLine.setPoints(_line, 2);
  o.axisAnchor.position.set(p.axisTo[0], p.axisTo[1], p.axisTo[2]);
  // The slide: from the marked point's foot on the axis at A to its foot at B.
  const u = p.screw.axisDirection;
  const c = p.screw.axisPoint;
  const foot = (x: Vec3, at: number): void => {
    const h = (x[0] - c[0]) * u[0] + (x[1] - c[1]) * u[1] + (x[2] - c[2]) * u[2];
    for (let i = 0; i < 3; i++) _line[at + i] = c[i] + h * u[i];
  };
  foot(p.markerA, 0);
  foot(p.markerB, 3);
  o.slide.setPoints(_line, 2);
  o.slideAnchor.position.set((_line[0] + _line[3]) / 2, (_line[1] + _line[4]) / 2, (_line[2] + _line[5]) / 2);
  // t_A's arrow from the origin, its head on the tip, its name half way.
  _line.fill(0);
  _line.set(p.ta, 3);
  o.arrow.setPoints(_line, 2);
  _a.set(p.ta[0], p.ta[1], p.ta[2]);
  const len = _a.length();
  o.headFits = len > 0.3;
  o.tAnchor.position.copy(_a).multiplyScalar(0.5);
  if (len > 0) {
    o.head.position.copy(_a).multiplyScalar((len - 0.12) / len);
    o.head.quaternion.setFromUnitVectors(UP, _b.copy(_a).normalize());
  }
}

/** What each step shows. */
function showStep(o: Parts, m: Model, step: number): void {
  const moving = step >= 3 && step <= 5;
  const poses = step >= 2 && step <= 5;
  o.identity.visible = step === 1;
  o.axes.visible = step === 1;
  o.arrow.object.visible = step === 1;
  o.tAnchor.visible = step === 1;
  o.head.visible = step === 1 && o.headFits;
  o.still.visible = step === 1;
  o.outlineA.visible = poses;
  o.outlineB.visible = poses;
  o.ba.visible = step === 2;
  o.ab.visible = step === 2 && !m.poses.compose.commute;
  o.main.visible = moving;
  o.dots[0].visible = moving;
  o.trails.sclerp.group.visible = moving;
  for (const [body, dot, trail, at] of [
    [o.lerp, o.dots[1], o.trails.lerp, 4],
    [o.long, o.dots[2], o.trails.long, 5],
  ] as const) {
    body.visible = step === at;
    dot.visible = step === at;
    trail.group.visible = step === at;
  }
  const sc = m.path.screw;
  const hasAxis = sc.angleRad > 0;
  o.axisLine.object.visible = moving && hasAxis;
  o.axisAnchor.visible = moving && hasAxis;
  o.slide.object.visible = step === 3 && hasAxis && Math.abs(sc.slide) > 1e-6;
  o.whole.object.visible = step === 3;
  o.slideAnchor.visible = o.slide.object.visible;
}

export function createPoseFigure(labels: LabelLayer): PoseFigure {
  const o = createParts();
  const setWords = createTags(labels, o);
  let lastWords = '';
  let pathKey = '';
  const trails = [o.trails.sclerp, o.trails.lerp, o.trails.long];

  return {
    root: o.root,
    bodies: [o.still, o.outlineA, o.outlineB, o.ba, o.ab, o.main, o.lerp, o.long],
    update(m, step, lang) {
      if (m.path.key !== pathKey) {
        pathKey = m.path.key;
        placePath(o, m);
      }
      const words = `${lang}|${step === 2}`;
      if (words !== lastWords) {
        lastWords = words;
        setWords(lang, step);
      }
      showStep(o, m, step);
    },
    setFrame(s, t) {
      placePose(o.main, s.pose);
      place(o.lerp, s.lerpRotation, s.lerpTranslation);
      placePose(o.long, s.longPose);
      o.dots[0].position.set(s.point[0], s.point[1], s.point[2]);
      o.dots[1].position.set(s.lerpPoint[0], s.lerpPoint[1], s.lerpPoint[2]);
      o.dots[2].position.set(s.longPoint[0], s.longPoint[1], s.longPoint[2]);
      for (let i = 0; i < trails.length; i++) trails[i].show(t);
    },
    setLineWidth(px) {
      for (const tr of trails) tr.setWidth(px);
      o.axisLine.setWidth(px);
      o.whole.setWidth(Math.max(2, px - 1));
      o.slide.setWidth(px + 3);
      o.arrow.setWidth(px + 1);
    },
    dispose() {
      for (const tr of trails) tr.dispose();
      o.axisLine.dispose();
      o.whole.dispose();
      o.slide.dispose();
      o.arrow.dispose();
      o.dotGeometry.dispose();
      o.root.removeFromParent();
      disposeObject(o.root);
    },
  };
}
