/**
 * The three.js view of `reflections`: the chiral body, up to four plane gizmos, the body's images,
 * the axis, the arcs φ and of the turn played, the translation arrow and the trace (arc, segment or
 * helix) that a point of the body follows as the composite plays. Everything is drawn from the
 * model: where things stand comes from its layout (layout.ts); the body is placed by the composed
 * matrix itself (or the screw at time t), never by an axis recomputed here, so nearly parallel
 * planes keep the view steady (docs/lecture-notes.md §4.8).
 *
 * `setTime` runs every animation frame and allocates nothing: it writes the motion into a
 * preallocated Float64Array, converts it into a scratch THREE.Matrix4 and moves draw ranges.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { lectureMat4ToThree } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, cssColor, THEME_VIEW, type ThemeName } from '../../render/colors';
import { createLabelLayer, type LabelLayer } from '../../render/labels';
import { createPlaneGizmo, type PlaneGizmo } from '../../render/plane-gizmo';
import { createPolyline, type Polyline } from '../../render/polyline';
import { disposeObject } from '../../render/dispose';
import type { Viewport } from '../../render/viewport';
import { tr, type Lang } from '../../kit/types';
import { fromAxisAngle, mat4MulPoint, reflectionMatrix, rotate, type Vec3 } from '../../math';
import { BODY_RADIUS, BODY_SCALE, FRAME_SHARE } from './layout';
import { PLANE_COUNT } from './params';
import { motionMatrix, VIEW_RADIUS, type Model } from './model';
import { STR } from './strings';

const TRACE_SAMPLES = 129;
const ARC_SAMPLES = 65;
const AXIS_HALF_LENGTH = 3;
const PLANE_COLORS = [COLORS.plane1, COLORS.plane2, COLORS.plane3, COLORS.plane4];
const SUB = '₀₁₂₃₄';
/** Labels of the copies stand this far above their centres. */
const LABEL_LIFT = BODY_RADIUS + 0.3;

const _m = new Float64Array(16);
const _m4 = new THREE.Matrix4();
const _up = new THREE.Vector3(0, 1, 0);
const _dir = new THREE.Vector3();

/** "S₂∘S₁(F)" for `count` planes. */
function composedName(count: number): string {
  const parts: string[] = [];
  for (let i = count; i >= 1; i--) parts.push(`S${SUB[i]}`);
  return `${parts.join('∘')}(F)`;
}

function bodyRoot(opts: Parameters<typeof createChiralBody>[0]): THREE.Group {
  const root = new THREE.Group();
  root.matrixAutoUpdate = false;
  root.add(createChiralBody({ scale: BODY_SCALE, ...opts }));
  return root;
}

function setLectureMatrix(obj: THREE.Object3D, m: ArrayLike<number>): void {
  lectureMat4ToThree(m, obj.matrix);
  obj.matrixWorldNeedsUpdate = true;
}

type Label = CSS2DObject;

export class ReflectionsView {
  readonly root = new THREE.Group();
  readonly gizmos: PlaneGizmo[] = [];
  private readonly labels: LabelLayer;
  private readonly viewport: Viewport;
  private readonly startSolid = bodyRoot({});
  private readonly startGhost = bodyRoot({ opacity: 0.4 });
  private readonly moving = bodyRoot({});
  private readonly mirrorImage = bodyRoot({ color: COLORS.mirrored, accent: COLORS.body });
  private readonly s1Ghost = bodyRoot({ color: COLORS.mirrored, opacity: 0.35 });
  private readonly endGhost = bodyRoot({ opacity: 0.2 });
  private readonly bodies: THREE.Group[];
  private readonly axisLine: Polyline;
  private readonly phiArc: Polyline;
  private readonly turnArc: Polyline;
  private readonly traceFull: Polyline;
  private readonly traceDone: Polyline;
  private readonly arrowLine: Polyline;
  private readonly arrowHead: THREE.Mesh;
  private readonly planeLabels: Label[] = [];
  private readonly startLabel: Label;
  private readonly mirrorLabel: Label;
  private readonly s1Label: Label;
  private readonly imageLabel: Label;
  private readonly axisLabel: Label;
  private readonly phiLabel: Label;
  private readonly turnLabel: Label;
  private readonly arrowLabel: Label;
  private model: Model | null = null;
  private drawnCount = 0;
  private readonly scratch = new Float64Array(3 * TRACE_SAMPLES);

  constructor(viewport: Viewport, theme: ThemeName) {
    this.viewport = viewport;
    this.root.name = 'reflections';
    viewport.scene.add(this.root);
    this.labels = createLabelLayer(viewport);
    this.root.add(createAxes(1.6));
    this.bodies = [
      this.startSolid,
      this.startGhost,
      this.moving,
      this.mirrorImage,
      this.s1Ghost,
      this.endGhost,
    ];
    for (const b of this.bodies) this.root.add(b);
    // Ghosts draw after the discs: translucent bodies over translucent discs, never fighting.
    for (const b of [this.startGhost, this.s1Ghost, this.endGhost]) b.traverse((o) => (o.renderOrder = 2));
    for (let i = 0; i < PLANE_COUNT; i++) {
      const g = createPlaneGizmo({
        color: PLANE_COLORS[i],
        name: `plane-${i + 1}`,
        radius: 1.8,
        opacity: 0.14,
      });
      g.group.userData.planeIndex = i;
      this.gizmos.push(g);
      this.root.add(g.group);
      // Beyond the normal's tip, clear of the tilt handle: "n₁" names the arrow as the derivation does.
      this.planeLabels.push(this.tag(g.group, PLANE_COLORS[i], new THREE.Vector3(0, 0, g.arrowLength + 0.5)));
    }
    const w = THEME_VIEW[theme].lineWidthPx;
    this.axisLine = createPolyline({
      color: COLORS.axis,
      maxPoints: 2,
      widthPx: w,
      dashed: true,
      dashSize: 0.16,
    });
    this.phiArc = createPolyline({ color: COLORS.plane2, maxPoints: ARC_SAMPLES, widthPx: w + 1 });
    this.turnArc = createPolyline({ color: COLORS.axis, maxPoints: ARC_SAMPLES, widthPx: w + 1 });
    this.traceFull = createPolyline({
      color: COLORS.bodyAccent,
      maxPoints: TRACE_SAMPLES,
      widthPx: Math.max(1, w - 1),
      dashed: true,
      dashSize: 0.08,
      opacity: 0.6,
    });
    this.traceDone = createPolyline({ color: COLORS.bodyAccent, maxPoints: TRACE_SAMPLES, widthPx: w + 1 });
    this.arrowLine = createPolyline({ color: COLORS.translation, maxPoints: 2, widthPx: w + 1 });
    this.arrowHead = new THREE.Mesh(
      new THREE.ConeGeometry(0.09, 0.26, 16),
      new THREE.MeshStandardMaterial({ color: COLORS.translation }),
    );
    for (const l of this.lines()) this.root.add(l.object);
    this.root.add(this.arrowHead);
    this.startLabel = this.tag(this.root, COLORS.body);
    this.mirrorLabel = this.tag(this.root, COLORS.mirrored);
    this.s1Label = this.tag(this.root, COLORS.mirrored);
    this.imageLabel = this.tag(this.root, COLORS.body);
    this.axisLabel = this.tag(this.root, COLORS.axis);
    this.phiLabel = this.tag(this.root, COLORS.plane2);
    this.turnLabel = this.tag(this.root, COLORS.axis);
    this.arrowLabel = this.tag(this.root, COLORS.translation);
    this.setTheme(theme);
  }

  /** A label in the theme's text colour, marked with its object's colour (readable on any ground). */
  private tag(parent: THREE.Object3D, color: string, at?: THREE.Vector3): Label {
    const l = this.labels.add(parent, '', undefined, at);
    l.element.classList.add('refl-tag');
    l.element.style.borderLeftColor = cssColor(color, 'line');
    return l;
  }

  private lines(): Polyline[] {
    return [this.axisLine, this.phiArc, this.turnArc, this.traceFull, this.traceDone, this.arrowLine];
  }

  /** The meshes a pointer can grab (the acting planes' handles). */
  handles(): THREE.Object3D[] {
    const list: THREE.Object3D[] = [];
    for (const g of this.gizmos) if (g.group.visible) list.push(...g.handles);
    return list;
  }

  setTheme(theme: ThemeName): void {
    const w = THEME_VIEW[theme].lineWidthPx;
    this.axisLine.setWidth(w);
    this.phiArc.setWidth(w + 1);
    this.turnArc.setWidth(w + 1);
    this.traceFull.setWidth(Math.max(1, w - 1));
    this.traceDone.setWidth(w + 1);
    this.arrowLine.setWidth(w + 1);
    for (const g of this.gizmos) g.setBold(theme === 'projector');
  }

  /** Frames the step's objects (the body, its images, the discs' centres): glides unless `animate` is false. */
  frame(m: Model, animate: boolean): void {
    this.viewport.frameBox(m.layout.box, { animate, fill: FRAME_SHARE });
  }

  /** Draws the model (everything but the moving body's time). */
  setModel(c: Model, lang: Lang): void {
    this.model = c;
    const L = c.layout;
    const odd = c.determinant === -1;
    for (const b of this.bodies) b.children[0].position.set(L.body[0], L.body[1], L.body[2]);
    for (let i = 0; i < PLANE_COUNT; i++) {
      const g = this.gizmos[i];
      const active = i < c.count;
      g.group.visible = active;
      const p = c.allPlanes[i];
      if (active) {
        g.set(p.normal, p.offset, L.discCentres[i]);
        g.setRadius(L.discRadii[i]);
      }
      this.labels.setText(this.planeLabels[i], active ? `n${SUB[i + 1]}` : '');
    }
    this.startSolid.visible = odd;
    this.startGhost.visible = !odd;
    this.moving.visible = !odd;
    this.mirrorImage.visible = odd;
    const lift = (l: Label, x: readonly number[]): void => {
      l.position.set(x[0], x[1], x[2] + LABEL_LIFT);
    };
    lift(this.startLabel, L.body);
    this.labels.setText(this.startLabel, 'F');
    this.labels.setText(
      this.mirrorLabel,
      odd ? `${composedName(c.count)}: ${tr(STR.labelMirror, lang)}` : '',
    );
    lift(this.mirrorLabel, L.image);
    if (odd) setLectureMatrix(this.mirrorImage, c.matrix);
    // S₁(F): the first mirror image, so that two mirror images are seen to make one motion.
    const showS1 = !odd && c.count >= 2;
    this.s1Ghost.visible = showS1;
    this.labels.setText(this.s1Label, showS1 ? 'S₁(F)' : '');
    lift(this.s1Label, L.s1);
    if (showS1) setLectureMatrix(this.s1Ghost, reflectionMatrix(c.planes[0]));
    const moves = !odd && c.info.type !== 'identity';
    this.endGhost.visible = moves;
    setLectureMatrix(this.endGhost, c.matrix);
    this.labels.setText(this.imageLabel, moves ? composedName(c.count) : '');
    lift(this.imageLabel, L.image);

    this.drawAxis(c, lang);
    this.drawArcs(c);
    this.drawTrace(c);
    this.drawArrow(c);
  }

  private drawAxis(c: Model, lang: Lang): void {
    const info = c.info;
    const hasAxis =
      (info.type === 'rotation' || info.type === 'screw' || info.type === 'rotoreflection') &&
      info.axisPoint !== undefined &&
      info.axisDirection !== undefined;
    const inView = hasAxis && (c.axisDistance ?? Infinity) <= VIEW_RADIUS;
    this.axisLine.object.visible = inView;
    this.labels.setText(this.axisLabel, inView ? tr(STR.labelAxis, lang) : '');
    if (!inView) return;
    const p = info.axisPoint!;
    const u = info.axisDirection!;
    // Centre the drawn segment between the body's and the image's feet on the axis, where the action is.
    const b = c.layout.body;
    const im = c.layout.image;
    const mid: Vec3 = [(b[0] + im[0]) / 2, (b[1] + im[1]) / 2, (b[2] + im[2]) / 2];
    const s = (mid[0] - p[0]) * u[0] + (mid[1] - p[1]) * u[1] + (mid[2] - p[2]) * u[2];
    const buf = this.scratch;
    for (let k = 0; k < 2; k++) {
      const a = s + (k === 0 ? -AXIS_HALF_LENGTH : AXIS_HALF_LENGTH);
      buf[3 * k] = p[0] + a * u[0];
      buf[3 * k + 1] = p[1] + a * u[1];
      buf[3 * k + 2] = p[2] + a * u[2];
    }
    this.axisLine.setPoints(buf, 2);
    this.axisLabel.position.set(buf[3] + 0.15 * u[0], buf[4] + 0.15 * u[1], buf[5] + 0.15 * u[2]);
  }

  /**
   * For two planes that meet: φ between the planes' half-planes, and the turn the motion plays (2φ
   * about u, or 360° − 2φ about −u when φ > 90°), from the body to its image, outside the copies.
   */
  private drawArcs(c: Model): void {
    const L = c.layout;
    const show =
      c.count === 2 &&
      c.pair === 'intersecting' &&
      c.pairAxis !== null &&
      c.phiRad !== null &&
      c.screw !== null &&
      L.axisFoot !== null &&
      !c.illConditioned;
    this.phiArc.object.visible = show;
    this.turnArc.object.visible = show;
    this.labels.setText(this.phiLabel, show ? 'φ' : '');
    this.labels.setText(this.turnLabel, show ? (c.phiRad! > Math.PI / 2 ? '360° − 2φ' : '2φ') : '');
    if (!show) return;
    const u = c.pairAxis!;
    const foot = L.axisFoot!;
    const n1 = c.planes[0].normal;
    // Plane 1's half-plane direction w = u × n1; φ runs from it to plane 2's, about u.
    const w: Vec3 = [u[1] * n1[2] - u[2] * n1[1], u[2] * n1[0] - u[0] * n1[2], u[0] * n1[1] - u[1] * n1[0]];
    const phiR = Math.max(1.2, 0.5 * L.ringRadius);
    this.arcPoints(this.phiArc, foot, w, u, 0, c.phiRad!, phiR);
    this.placeOnArc(this.phiLabel, foot, w, u, c.phiRad! / 2, phiR + 0.3);
    // The turn played: the screw's angle about its own axis direction, from the body's direction.
    const b = L.body;
    const rb: Vec3 = [b[0] - foot[0], b[1] - foot[1], b[2] - foot[2]];
    const r = Math.hypot(rb[0], rb[1], rb[2]);
    const dirB: Vec3 = [rb[0] / r, rb[1] / r, rb[2] / r];
    const su = c.screw!.axisDirection ?? u;
    const turnR = r + BODY_RADIUS + 0.35;
    this.arcPoints(this.turnArc, foot, dirB, su, 0, c.screw!.angleRad, turnR);
    this.placeOnArc(this.turnLabel, foot, dirB, su, c.screw!.angleRad / 2, turnR + 0.5);
  }

  private arcPoints(
    line: Polyline,
    centre: Vec3,
    w: Vec3,
    u: Vec3,
    from: number,
    angle: number,
    r: number,
  ): void {
    const buf = this.scratch;
    const x: [number, number, number] = [0, 0, 0];
    for (let k = 0; k < ARC_SAMPLES; k++) {
      rotate(fromAxisAngle(u, from + (angle * k) / (ARC_SAMPLES - 1)), w, x);
      buf[3 * k] = centre[0] + r * x[0];
      buf[3 * k + 1] = centre[1] + r * x[1];
      buf[3 * k + 2] = centre[2] + r * x[2];
    }
    line.setPoints(buf, ARC_SAMPLES);
  }

  private placeOnArc(label: Label, centre: Vec3, w: Vec3, u: Vec3, angle: number, r: number): void {
    const x = rotate(fromAxisAngle(u, angle), w);
    label.position.set(centre[0] + r * x[0], centre[1] + r * x[1], centre[2] + r * x[2]);
  }

  /** The path of the traced point under the motion: an arc, a segment or a helix. */
  private drawTrace(c: Model): void {
    const show = c.screw !== null && c.info.type !== 'identity';
    this.traceFull.object.visible = show;
    this.traceDone.object.visible = show;
    this.drawnCount = 0;
    if (!show) return;
    const buf = this.scratch;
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
    this.traceFull.setPoints(buf, TRACE_SAMPLES);
    this.traceDone.setPoints(buf, TRACE_SAMPLES);
    this.drawnCount = TRACE_SAMPLES;
  }

  /** A translation: the arrow v from the body to its image, above both. */
  private drawArrow(c: Model): void {
    const show = c.info.type === 'translation' && c.info.translation !== undefined;
    this.arrowLine.object.visible = show;
    this.arrowHead.visible = show;
    this.labels.setText(this.arrowLabel, show ? 'v = 2(d₂ − d₁)n' : '');
    if (!show) return;
    const v = c.info.translation!;
    const len = Math.hypot(v[0], v[1], v[2]);
    const b = c.layout.body;
    const o: Vec3 = [b[0], b[1], b[2] + LABEL_LIFT + 0.35];
    const headLen = Math.min(0.26, len * 0.5);
    const k = (len - headLen) / len;
    const buf = this.scratch;
    buf[0] = o[0];
    buf[1] = o[1];
    buf[2] = o[2];
    buf[3] = o[0] + k * v[0];
    buf[4] = o[1] + k * v[1];
    buf[5] = o[2] + k * v[2];
    this.arrowLine.setPoints(buf, 2);
    this.arrowHead.scale.setScalar(headLen / 0.26);
    this.arrowHead.position.set(
      o[0] + (len - headLen / 2) * (v[0] / len),
      o[1] + (len - headLen / 2) * (v[1] / len),
      o[2] + (len - headLen / 2) * (v[2] / len),
    );
    this.arrowHead.quaternion.setFromUnitVectors(_up, _dir.set(v[0] / len, v[1] / len, v[2] / len));
    this.arrowLabel.position.set(o[0] + v[0] / 2, o[1] + v[1] / 2, o[2] + v[2] / 2 + 0.3);
  }

  /**
   * Places the moving body at time t of the motion (t = 1: the composed matrix itself) and grows the
   * trace and the turn's arc with it. Runs every frame: no allocation. Outside an animation the
   * caller asks for a frame (`viewport.requestRender()`).
   */
  setTime(t: number): void {
    const c = this.model;
    if (!c || !c.screw) return;
    if (t >= 1) {
      for (let i = 0; i < 16; i++) _m[i] = c.matrix[i];
    } else motionMatrix(c.screw, t, _m);
    lectureMat4ToThree(_m, _m4);
    this.moving.matrix.copy(_m4);
    this.moving.matrixWorldNeedsUpdate = true;
    this.endGhost.visible = t < 0.995 && c.info.type !== 'identity';
    if (this.drawnCount > 0) this.traceDone.setVisibleCount(Math.round(t * (TRACE_SAMPLES - 1)) + 1);
    this.turnArc.setVisibleCount(Math.round(t * (ARC_SAMPLES - 1)) + 1);
  }

  dispose(): void {
    for (const g of this.gizmos) g.dispose();
    for (const l of this.lines()) l.dispose();
    this.labels.dispose();
    this.root.removeFromParent();
    disposeObject(this.root);
  }
}
