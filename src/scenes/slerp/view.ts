/**
 * The three.js side of the `slerp` scene (no DOM panel): the project's chiral body turned three ways
 * in a row (NLERP, SLERP in the middle, Euler-angle LERP), each in its colour and labelled; outlines
 * of q_s and q_f at each; a cloud of points on the SLERP body moved by x ↦ q_t x q̄_t (src/math
 * `rotatePoints` into the Points geometry's own Float32Array); the i, j, k axes. At steps 2 and 4 the
 * projected S³ (src/render/s3-frame) with the SLERP arc, the arc not taken, q_s, q_f, −q_f and the
 * moving q_t, in the view's second panel (split.ts).
 *
 * `setFrame` is the frame loop's hot path: it writes module-level scratch objects and preallocated
 * buffers only. The camera frames the step's objects with `viewport.frameBox` when the step or what
 * is shown changes (gliding on a step change, unless motion is reduced), never otherwise: the
 * reader's orbit is kept within a step.
 */
import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { rotatePoints, type Quat } from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, THEME_VIEW, type ThemeName } from '../../render/colors';
import { createLabelLayer, LABEL_PRIORITY } from '../../render/labels';
import { createS3Frame, createS3Trace } from '../../render/s3-frame';
import { disposeObject } from '../../render/dispose';
import type { Viewport } from '../../render/viewport';
import { sampleBodySurface } from './cloud';
import { SAMPLES, showsEuler, showsNlerp, type Sample, type SlerpSnapshot } from './model';
import { S3_STEPS } from './params';
import { createSplit, type Split, type SplitMode } from './split';
import { TEXT } from './strings';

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
/** Points in the cloud on the SLERP body. */
export const CLOUD_POINTS = 260;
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

export function createView(viewport: Viewport): View {
  const root = new THREE.Group();
  root.name = 'slerp-scene';
  viewport.scene.add(root);
  const savedView = viewport.getView();
  const labels = createLabelLayer(viewport);
  const split = createSplit(viewport, S3_RADIUS);

  const anchors = { slerp: new THREE.Group(), nlerp: new THREE.Group(), euler: new THREE.Group() };
  const bodies = {
    slerp: createChiralBody({ color: COLORS.slerp, accent: COLORS.slerp }),
    nlerp: createChiralBody({ color: COLORS.nlerp, accent: COLORS.nlerp }),
    euler: createChiralBody({ color: COLORS.euler, accent: COLORS.euler }),
  };
  const ghostStart = new THREE.LineBasicMaterial({
    color: COLORS.body,
    transparent: true,
    opacity: 0.35,
    depthWrite: false,
  });
  const ghostEnd = new THREE.LineBasicMaterial({
    color: COLORS.body,
    transparent: true,
    opacity: 0.7,
    depthWrite: false,
  });
  const ghostsS: THREE.Group[] = [];
  const ghostsF: THREE.Group[] = [];
  const methodLabels = {} as Record<'slerp' | 'nlerp' | 'euler', ReturnType<typeof labels.add>>;
  for (const key of ['slerp', 'nlerp', 'euler'] as const) {
    const a = anchors[key];
    a.position.set(POS[key], 0, 0);
    a.add(bodies[key]);
    const gs = createOutline(ghostStart);
    const gf = createOutline(ghostEnd);
    ghostsS.push(gs);
    ghostsF.push(gf);
    a.add(gs, gf);
    root.add(a);
    const l = labels.add(a, TEXT.method[key].en, COLORS[key], new THREE.Vector3(0, 0, -1.5), {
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

  // The point cloud of the "double family" x ↦ q_t x q̄_t on the SLERP body.
  const cloudBase = sampleBodySurface(CLOUD_POINTS);
  const cloudPositions = new Float32Array(CLOUD_POINTS * 3);
  const cloudGeometry = new THREE.BufferGeometry();
  const cloudAttr = new THREE.BufferAttribute(cloudPositions, 3);
  cloudAttr.setUsage(THREE.DynamicDrawUsage);
  cloudGeometry.setAttribute('position', cloudAttr);
  cloudGeometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), 1.6);
  const cloudMaterial = new THREE.PointsMaterial({ size: 4, sizeAttenuation: false });
  const cloud = new THREE.Points(cloudGeometry, cloudMaterial);
  cloud.name = 'slerp-cloud';
  anchors.slerp.add(cloud);
  // Labels keep off the bodies.
  labels.avoid([bodies.slerp, bodies.nlerp, bodies.euler]);

  // The projected S³ in the second panel: the SLERP arc, the arc not taken, the ends and q_t.
  // The S³ panel leaves out "−1 (at infinity)": SLERP's arcs never go there, and on a phone the
  // label fell over the bodies' labels. The double-cover scene is where −1 at infinity is explained.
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
  const mkDot = (color: string, label: string | null): THREE.Mesh => {
    const m = new THREE.Mesh(dotGeometry, new THREE.MeshBasicMaterial({ color }));
    s3.group.add(m);
    if (label) {
      const l = split.labels.add(m, label, color, new THREE.Vector3(0.14, 0, 0.16), {
        priority: LABEL_PRIORITY.key,
      });
      l.element.classList.add('slerp-s3-label');
    }
    return m;
  };
  const dotQs = mkDot(COLORS.q, 'q_s');
  const dotQf = mkDot(COLORS.q, 'q_f');
  const dotMinusQf = mkDot(COLORS.minusQ, '−q_f');
  const dotQt = mkDot(COLORS.slerp, 'q_t');
  dotQt.scale.setScalar(1.3);
  const place = (m: THREE.Mesh, q: Quat): void => {
    m.visible = s3.project(q, _v) !== 'infinity';
    m.position.copy(_v);
  };

  let pathKey = '';
  let shownKey = '';
  let lastStep = -1;
  let lastLang = '';
  let lastTheme = '';
  let lastW = -1;
  let lastH = -1;

  /** Frames the visible bodies (and their labels) in the bodies' part of the view. */
  function frame(animate: boolean, canonical: boolean): void {
    let x0 = Infinity;
    let x1 = -Infinity;
    for (const key of ['slerp', 'nlerp', 'euler'] as const)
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
    lastW = w;
    lastH = h;
  }
  // A resize (or the split) changes the space: frame again, from where the reader looks.
  const stopResize = viewport.onAfterRender(() => {
    const w = viewport.host.clientWidth;
    const h = viewport.host.clientHeight;
    if ((w !== lastW || h !== lastH) && lastW > 0) frame(false, false);
  });

  function setTheme(th: ThemeName): void {
    cloudMaterial.color.set(THEME_VIEW[th].text);
    cloudMaterial.size = th === 'projector' ? 5 : 3.5;
    const px = THEME_VIEW[th].lineWidthPx;
    s3.setLineWidth(px);
    trace.setWidth(px + 2);
    otherTrace.setWidth(px);
    split.setTheme(th);
  }

  return {
    split,
    update(snap) {
      const { params, step, lang, theme, model: m } = snap;
      if (theme !== lastTheme) {
        lastTheme = theme;
        setTheme(theme);
      }
      if (lang !== lastLang) {
        lastLang = lang;
        for (const key of ['slerp', 'nlerp', 'euler'] as const)
          labels.setText(methodLabels[key], TEXT.method[key][lang]);
        s3.setInfinityText(TEXT.infinity[lang]);
      }
      if (m.path.key !== pathKey) {
        pathKey = m.path.key;
        toThreeQuaternion(params.qs, _q);
        for (const g of ghostsS) g.quaternion.copy(_q);
        toThreeQuaternion(params.qf, _q);
        for (const g of ghostsF) g.quaternion.copy(_q);
        trace.setPath(m.path.slerpQuats, SAMPLES);
        if (m.path.otherQuats) otherTrace.setPath(m.path.otherQuats, SAMPLES);
        otherTrace.object.visible = m.path.otherQuats !== null;
        place(dotQs, m.path.qs);
        place(dotQf, m.path.qf);
        place(dotMinusQf, m.path.minusQf);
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
      if (split.mode === 's3') place(dotQt, s.slerp);
      rotatePoints(s.body, cloudBase, cloudPositions, CLOUD_POINTS);
      cloudAttr.needsUpdate = true;
      viewport.requestRender();
    },
    dispose() {
      stopResize();
      trace.dispose();
      otherTrace.dispose();
      s3.dispose();
      split.dispose();
      labels.dispose();
      dotGeometry.dispose();
      root.removeFromParent();
      disposeObject(root);
      viewport.setView(savedView);
    },
  };
}
