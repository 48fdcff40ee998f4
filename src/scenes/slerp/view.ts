/**
 * The three.js side of the `slerp` scene (no DOM panel): the project's chiral body turned three ways
 * in a row (NLERP, SLERP in the middle, Euler-angle LERP), each in its colour and labelled; outlines
 * of q_s and q_f at each; a cloud of points on the SLERP body moved by x ↦ q_t x q̄_t (src/math
 * `rotatePoints` into the Points geometry's own Float32Array); the i, j, k axes. At steps 2 and 4 the
 * projected S³ (src/render/s3-frame) with the SLERP arc, the arc not taken, q_s, q_f, −q_f and the
 * moving q_t, in the view's second panel (view-split.ts).
 *
 * `setFrame` is the frame loop's hot path: it writes module-level scratch objects and preallocated
 * buffers only. The camera frames the step's objects with `viewport.frameBox` when the step or what
 * is shown changes (gliding on a step change, unless motion is reduced), never otherwise: the
 * reader's orbit is kept within a step.
 */
import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import type { Quat } from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, THEME_VIEW, type ThemeName } from '../../render/colors';
import { createLabelLayer, LABEL_PRIORITY, type LabelLayer } from '../../render/labels';
import { createS3Frame, createS3Trace } from '../../render/s3-frame';
import { disposeObject } from '../../render/dispose';
import type { Viewport } from '../../render/viewport';
import { createCloud } from './view-cloud';
import { SAMPLES, showsEuler, showsNlerp, type Sample, type SlerpSnapshot } from './model';
import { S3_STEPS } from './params';
import { createSplit, type Split, type SplitMode } from './view-split';
import { VIEW } from './strings';

/** Where the three bodies stand (world x); the camera looks from +y, so +x is on the screen's left. */
const SPACING = 3.0;
const POS = { nlerp: SPACING, slerp: 0, euler: -SPACING } as const;
/** Half the size of the box around one body and its label (world units). */
const BODY_HALF = 1.3;
const BODY_BELOW = 1.8;
/** Half the size of the box around the SLERP body's axes and their labels. */
const AXES_HALF = 1.95;
/** Share of the bodies' part the row fills (of its width or its height, whichever binds). */
const FILL = 0.92;
/** The S³ frame's bounded region (radius), and the radius its panel frames (the labels included). */
const S3_BOUND = 1.5;
const S3_RADIUS = 1.45;
/** The direction the camera looks at the bodies from: the front (+y), a little right and above. */
const VIEW_DIR = [0.09, 0.97, 0.24] as const;

const _q = new THREE.Quaternion();
const _v = new THREE.Vector3();

/**
 * Outlines (edges) of the chiral body, for the q_s and q_f ghosts: each piece's edges where the piece
 * sits, merged into one set of line segments (one draw an outline, not one a piece).
 */
function createOutline(material: THREE.LineBasicMaterial): THREE.Group {
  const src = createChiralBody({ pieces: true });
  const parts: THREE.BufferGeometry[] = [];
  src.traverse((obj) => {
    const mesh = obj as THREE.Mesh;
    if (!mesh.isMesh) return;
    mesh.updateMatrix();
    parts.push(new THREE.EdgesGeometry(mesh.geometry, 20).applyMatrix4(mesh.matrix));
  });
  disposeObject(src);
  const group = new THREE.Group();
  group.add(new THREE.LineSegments(mergeGeometries(parts), material));
  for (const g of parts) g.dispose();
  return group;
}

export interface View {
  update(snap: SlerpSnapshot): void;
  /** The frame on screen. Allocation-free. */
  setFrame(sample: Sample): void;
  /** The view's second panel (scene.ts puts a chart there at steps 3 and 5). */
  readonly split: Split;
  dispose(): void;
}

type Method = 'slerp' | 'nlerp' | 'euler';
const METHODS: readonly Method[] = ['slerp', 'nlerp', 'euler'];

/**
 * The three bodies in a row, each on its anchor with the grey outlines of q_s and q_f and its
 * method's label; q_s and q_f named at the SLERP body's outlines.
 */
function createBodies(root: THREE.Group, labels: LabelLayer) {
  const anchors = { slerp: new THREE.Group(), nlerp: new THREE.Group(), euler: new THREE.Group() };
  const bodies = {
    slerp: createChiralBody({ color: COLORS.slerp, accent: COLORS.slerp }),
    nlerp: createChiralBody({ color: COLORS.nlerp, accent: COLORS.nlerp }),
    euler: createChiralBody({ color: COLORS.euler, accent: COLORS.euler }),
  };
  const ghost = (opacity: number): THREE.LineBasicMaterial =>
    new THREE.LineBasicMaterial({ color: COLORS.body, transparent: true, opacity, depthWrite: false });
  const ghostStart = ghost(0.35);
  const ghostEnd = ghost(0.7);
  const ghostsS: THREE.Group[] = [];
  const ghostsF: THREE.Group[] = [];
  const methodLabels = {} as Record<Method, ReturnType<LabelLayer['add']>>;
  for (const key of METHODS) {
    const a = anchors[key];
    a.position.set(POS[key], 0, 0);
    a.add(bodies[key]);
    const gs = createOutline(ghostStart);
    const gf = createOutline(ghostEnd);
    ghostsS.push(gs);
    ghostsF.push(gf);
    a.add(gs, gf);
    root.add(a);
    const l = labels.add(a, VIEW.method[key].en, COLORS[key], new THREE.Vector3(0, 0, -1.5), {
      priority: LABEL_PRIORITY.key,
    });
    l.element.classList.add('slerp-method-label');
    l.element.dataset.method = key;
    methodLabels[key] = l;
  }
  // The two key orientations, named at the tips of the SLERP body's outlines.
  const labelS = labels.add(ghostsS[0], 'q_s', undefined, new THREE.Vector3(0.75, 0, 0.75));
  const labelF = labels.add(ghostsF[0], 'q_f', undefined, new THREE.Vector3(0.75, 0, 0.75));
  labelS.element.classList.add('slerp-end-label');
  labelF.element.classList.add('slerp-end-label');
  return { anchors, bodies, ghostsS, ghostsF, methodLabels };
}

/** The i, j, k axes at the SLERP body, with their labels. */
function createLabelledAxes(root: THREE.Group, labels: LabelLayer): void {
  const axes = createAxes(1.5);
  root.add(axes);
  for (const [i, name] of (['i', 'j', 'k'] as const).entries()) {
    const l = labels.add(
      axes,
      name,
      COLORS[name],
      new THREE.Vector3(i === 0 ? 1.68 : 0, i === 1 ? 1.68 : 0, i === 2 ? 1.68 : 0),
    );
    l.element.classList.add('slerp-axis-label');
  }
}

/**
 * The projected S³ in the second panel: the SLERP arc, the arc not taken, the ends and q_t. It
 * leaves out "−1 (at infinity)": SLERP's arcs never go there, and on a phone the label fell over the
 * bodies' labels. The double-cover scene is where −1 at infinity is explained.
 */
function createS3Panel(split: Split) {
  const s3 = createS3Frame({ bound: S3_BOUND, labels: split.labels, infinityText: '' });
  split.scene.add(s3.group);
  const trace = createS3Trace(s3, { color: COLORS.slerp, maxPoints: SAMPLES, widthPx: 4 });
  const otherTrace = createS3Trace(s3, {
    color: COLORS.body,
    maxPoints: SAMPLES,
    widthPx: 2,
    dashed: true,
    dashSize: 0.1,
  });
  s3.group.add(trace.object, otherTrace.object);
  const dotGeometry = new THREE.SphereGeometry(0.075, 20, 14);
  const mkDot = (color: string, label: string): THREE.Mesh => {
    const m = new THREE.Mesh(dotGeometry, new THREE.MeshBasicMaterial({ color }));
    s3.group.add(m);
    const l = split.labels.add(m, label, color, new THREE.Vector3(0.14, 0, 0.16), {
      priority: LABEL_PRIORITY.key,
    });
    l.element.classList.add('slerp-s3-label');
    return m;
  };
  const dots = {
    qs: mkDot(COLORS.q, 'q_s'),
    qf: mkDot(COLORS.q, 'q_f'),
    minusQf: mkDot(COLORS.minusQ, '−q_f'),
    qt: mkDot(COLORS.slerp, 'q_t'),
  };
  dots.qt.scale.setScalar(1.3);
  const place = (m: THREE.Mesh, q: Quat): void => {
    m.visible = s3.project(q, _v) !== 'infinity';
    m.position.copy(_v);
  };
  return {
    dots,
    place,
    /** The paths and the ends of a new pair of ends. */
    setPath(path: SlerpSnapshot['model']['path']): void {
      trace.setPath(path.slerpQuats, SAMPLES);
      if (path.otherQuats) otherTrace.setPath(path.otherQuats, SAMPLES);
      otherTrace.object.visible = path.otherQuats !== null;
      place(dots.qs, path.qs);
      place(dots.qf, path.qf);
      place(dots.minusQf, path.minusQf);
    },
    setTheme(th: ThemeName): void {
      const px = THEME_VIEW[th].lineWidthPx;
      s3.setLineWidth(px);
      trace.setWidth(px + 2);
      otherTrace.setWidth(px);
    },
    dispose(): void {
      trace.dispose();
      otherTrace.dispose();
      s3.dispose();
      dotGeometry.dispose();
    },
  };
}

/**
 * Frames the visible bodies (and their labels) in the bodies' part of the view (`animate`: a
 * glide; `canonical`: from VIEW_DIR, else from where the reader looks).
 */
function frameBodies(
  viewport: Viewport,
  split: Split,
  anchors: Record<Method, THREE.Group>,
  animate: boolean,
  canonical: boolean,
): void {
  let x0 = Infinity;
  let x1 = -Infinity;
  for (const key of METHODS)
    if (anchors[key].visible) {
      // The SLERP body carries the i, j, k axes and their labels: a little more room.
      const half = key === 'slerp' ? AXES_HALF : BODY_HALF;
      x0 = Math.min(x0, POS[key] - half);
      x1 = Math.max(x1, POS[key] + half);
    }
  const b = split.bodies;
  const w = Math.max(1, viewport.host.clientWidth);
  const h = Math.max(1, viewport.host.clientHeight);
  // The row is wide and short: frame a sphere (frameBox fits one to the shorter side) of the radius
  // at which the row's half-width fits the bodies' part's width and its half-height its height.
  const halfW = (x1 - x0) / 2;
  const halfH = (AXES_HALF + BODY_BELOW) / 2;
  const S = Math.min(b.w, b.h);
  const R = Math.max((halfW * S) / b.w, (halfH * S) / b.h);
  const cx = (x0 + x1) / 2;
  const cz = (AXES_HALF - BODY_BELOW) / 2;
  const fill = Math.min(1, (FILL * S) / Math.min(w, h));
  viewport.frameBox(
    { min: [cx - R, 0, cz], max: [cx + R, 0, cz] },
    { fill, animate, durationMs: 700, direction: canonical ? VIEW_DIR : undefined },
  );
}

export function createView(viewport: Viewport): View {
  const root = new THREE.Group();
  root.name = 'slerp-scene';
  viewport.scene.add(root);
  const savedView = viewport.getView();
  const labels = createLabelLayer(viewport);
  const split = createSplit(viewport, S3_RADIUS);
  const { anchors, bodies, ghostsS, ghostsF, methodLabels } = createBodies(root, labels);
  createLabelledAxes(root, labels);
  // The point cloud of the "double family" x ↦ q_t x q̄_t on the SLERP body.
  const cloud = createCloud();
  anchors.slerp.add(cloud.points);
  // Labels keep off the bodies.
  labels.avoid([bodies.slerp, bodies.nlerp, bodies.euler]);
  const s3 = createS3Panel(split);

  let pathKey = '';
  let shownKey = '';
  let lastStep = -1;
  let lastLang = '';
  let lastTheme = '';
  let lastW = -1;
  let lastH = -1;

  function frame(animate: boolean, canonical: boolean): void {
    frameBodies(viewport, split, anchors, animate, canonical);
    lastW = Math.max(1, viewport.host.clientWidth);
    lastH = Math.max(1, viewport.host.clientHeight);
  }
  // A resize (or the split) changes the space: frame again, from where the reader looks.
  const stopResize = viewport.onAfterRender(() => {
    const w = viewport.host.clientWidth;
    const h = viewport.host.clientHeight;
    if ((w !== lastW || h !== lastH) && lastW > 0) frame(false, false);
  });

  return {
    split,
    update(snap) {
      const { params, step, lang, theme, model: m } = snap;
      if (theme !== lastTheme) {
        lastTheme = theme;
        cloud.setTheme(theme);
        s3.setTheme(theme);
        split.setTheme(theme);
      }
      if (lang !== lastLang) {
        lastLang = lang;
        for (const key of METHODS) labels.setText(methodLabels[key], VIEW.method[key][lang]);
      }
      if (m.path.key !== pathKey) {
        pathKey = m.path.key;
        toThreeQuaternion(params.qs, _q);
        for (const g of ghostsS) g.quaternion.copy(_q);
        toThreeQuaternion(params.qf, _q);
        for (const g of ghostsF) g.quaternion.copy(_q);
        s3.setPath(m.path);
      }
      const s3Step = S3_STEPS.includes(step);
      const nlerp = showsNlerp(params.compare);
      // At the S³ steps the Euler body gives way (its path leaves the great circle).
      const euler = showsEuler(params.compare) && !s3Step;
      anchors.nlerp.visible = nlerp;
      anchors.euler.visible = euler;
      methodLabels.nlerp.visible = nlerp;
      methodLabels.euler.visible = euler;
      const mode: SplitMode = s3Step ? 's3' : step === 3 || step === 5 ? 'chart' : 'off';
      const key = `${nlerp}|${euler}|${mode}`;
      if (step !== lastStep || key !== shownKey) {
        split.setMode(mode);
        frame(step !== lastStep && lastStep !== -1 && !snap.reducedMotion, step !== lastStep);
        lastStep = step;
        shownKey = key;
      }
      viewport.requestRender();
    },
    setFrame(s) {
      toThreeQuaternion(s.body, _q);
      bodies.slerp.quaternion.copy(_q);
      toThreeQuaternion(s.nlerp, _q);
      bodies.nlerp.quaternion.copy(_q);
      toThreeQuaternion(s.euler, _q);
      bodies.euler.quaternion.copy(_q);
      if (split.mode === 's3') s3.place(s3.dots.qt, s.slerp);
      cloud.setOrientation(s.body);
      viewport.requestRender();
    },
    dispose() {
      stopResize();
      s3.dispose();
      split.dispose();
      labels.dispose();
      root.removeFromParent();
      disposeObject(root);
      viewport.setView(savedView);
    },
  };
}
