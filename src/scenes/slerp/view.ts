/**
 * The three.js side of the `slerp` scene: three copies of the project's chiral body in a row (NLERP,
 * SLERP in the middle, Euler-angle LERP), each in its colour and labelled, playing in sync; outlines
 * of q_s and q_f at each; a cloud of points on the SLERP body moved by x ↦ q_t x q̄_t (src/math
 * `rotatePoints` into the Points geometry's own Float32Array); the fixed i, j, k axes.
 *
 * `setOrientations` is the frame loop's hot path: it writes module-level scratch objects and
 * preallocated buffers only.
 */
import * as THREE from 'three';
import { rotatePoints, type Quat } from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { createAxes } from '../../render/axes';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, THEME_VIEW, type ThemeName } from '../../render/colors';
import { createLabelLayer, type LabelLayer } from '../../render/labels';
import { disposeObject, type Viewport } from '../../render/viewport';
import type { Lang } from '../../app/types';
import { createS3Frame, createS3Trace } from '../../render/s3-frame';
import { SAMPLES, type PathModel, type Sample } from './model';
import { TEXT } from './text';

/** Where the three bodies stand (world x); the camera looks from +y, so +x is on the screen's left. */
const SPACING = 3.0;
const POS = { nlerp: SPACING, slerp: 0, euler: -SPACING } as const;
/** Points in the cloud on the SLERP body. */
export const CLOUD_POINTS = 260;

const _q = new THREE.Quaternion();
const _v = new THREE.Vector3();

/** Outlines (edges) of the chiral body, for the q_s and q_f ghosts. */
function createOutline(color: string, opacity: number): THREE.Group {
  const src = createChiralBody();
  const group = new THREE.Group();
  const material = new THREE.LineBasicMaterial({ color, transparent: true, opacity, depthWrite: false });
  src.traverse((obj) => {
    const mesh = obj as THREE.Mesh;
    if (!mesh.isMesh) return;
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry, 20), material);
    edges.position.copy(mesh.position);
    edges.quaternion.copy(mesh.quaternion);
    group.add(edges);
  });
  disposeObject(src);
  return group;
}

/** Deterministic points on the body's surface, pushed out a little so that they sit on top of it. */
function sampleBodySurface(count: number): Float64Array {
  const src = createChiralBody();
  src.updateMatrixWorld(true);
  const tris: { a: THREE.Vector3; b: THREE.Vector3; c: THREE.Vector3; n: THREE.Vector3; area: number }[] = [];
  src.traverse((obj) => {
    const mesh = obj as THREE.Mesh;
    if (!mesh.isMesh) return;
    const geo = mesh.geometry.index ? mesh.geometry.toNonIndexed() : mesh.geometry;
    const pos = geo.getAttribute('position');
    for (let i = 0; i + 2 < pos.count; i += 3) {
      const a = new THREE.Vector3().fromBufferAttribute(pos, i).applyMatrix4(mesh.matrixWorld);
      const b = new THREE.Vector3().fromBufferAttribute(pos, i + 1).applyMatrix4(mesh.matrixWorld);
      const c = new THREE.Vector3().fromBufferAttribute(pos, i + 2).applyMatrix4(mesh.matrixWorld);
      const n = new THREE.Vector3().subVectors(b, a).cross(new THREE.Vector3().subVectors(c, a));
      const area = n.length() / 2;
      if (area > 1e-9) tris.push({ a, b, c, n: n.normalize(), area });
    }
    if (geo !== mesh.geometry) geo.dispose();
  });
  disposeObject(src);
  const total = tris.reduce((s, t) => s + t.area, 0);
  // A small linear congruential generator: the same cloud on every load (tests, screenshots).
  let seed = 12345;
  const rand = (): number => {
    seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
    return seed / 4294967296;
  };
  const out = new Float64Array(count * 3);
  for (let k = 0; k < count; k++) {
    let r = rand() * total;
    let tri = tris[tris.length - 1];
    for (const t of tris) {
      r -= t.area;
      if (r <= 0) {
        tri = t;
        break;
      }
    }
    let u = rand();
    let v = rand();
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const p = tri.a
      .clone()
      .addScaledVector(new THREE.Vector3().subVectors(tri.b, tri.a), u)
      .addScaledVector(new THREE.Vector3().subVectors(tri.c, tri.a), v)
      .addScaledVector(tri.n, 0.018);
    out[3 * k] = p.x;
    out[3 * k + 1] = p.y;
    out[3 * k + 2] = p.z;
  }
  return out;
}

export interface View3D {
  setOrientations(sample: Sample): void;
  /** The SLERP path (and the arc not taken) on the projected S³, q_f and −q_f marked. */
  setPath(model: PathModel): void;
  /** Steps 2 and 4 (the arc on S³): the projected S³ takes the place of the comparisons. */
  setShowS3(show: boolean): void;
  setEnds(qs: Quat, qf: Quat): void;
  setCompare(nlerp: boolean, euler: boolean): void;
  setTheme(theme: ThemeName): void;
  setLang(lang: Lang): void;
  dispose(): void;
}

export function createView3D(viewport: Viewport, theme: ThemeName, lang: Lang): View3D {
  const root = new THREE.Group();
  root.name = 'slerp-scene';
  viewport.scene.add(root);

  // Camera: from the front (+y) and a little above, the row of bodies across the screen.
  const camera = viewport.camera;
  const savedCamera = camera.position.clone();
  camera.position.set(1.2, 12.5, 3.2);
  camera.up.set(0, 0, 1);
  viewport.controls.target.set(0, 0, 0);
  viewport.controls.update();
  let lastAspect = -1;
  const fit = (): void => {
    // Keep the whole row in view on narrow screens (a phone): move the camera back along its ray.
    if (camera.aspect === lastAspect) return;
    lastAspect = camera.aspect;
    const halfWidth = SPACING + 1.15;
    const vHalf = THREE.MathUtils.degToRad(camera.fov / 2);
    const needH = halfWidth / (Math.tan(vHalf) * camera.aspect);
    const needV = 1.9 / Math.tan(vHalf);
    const dist = Math.max(needH, needV);
    _v.copy(camera.position).sub(viewport.controls.target).setLength(dist);
    camera.position.copy(viewport.controls.target).add(_v);
    viewport.controls.update();
    viewport.requestRender();
  };
  const stopFit = viewport.onAfterRender(fit);

  const labels: LabelLayer = createLabelLayer(viewport);

  const anchors = {
    slerp: new THREE.Group(),
    nlerp: new THREE.Group(),
    euler: new THREE.Group(),
  };
  const bodies = {
    slerp: createChiralBody({ color: COLORS.slerp, accent: COLORS.slerp }),
    nlerp: createChiralBody({ color: COLORS.nlerp, accent: COLORS.nlerp }),
    euler: createChiralBody({ color: COLORS.euler, accent: COLORS.euler }),
  };
  const ghostsS: THREE.Group[] = [];
  const ghostsF: THREE.Group[] = [];
  const methodLabels: Record<'slerp' | 'nlerp' | 'euler', ReturnType<LabelLayer['add']>> = {} as never;
  for (const key of ['slerp', 'nlerp', 'euler'] as const) {
    const a = anchors[key];
    a.position.set(POS[key], 0, 0);
    a.add(bodies[key]);
    const gs = createOutline('#7a7f88', 0.35);
    const gf = createOutline('#7a7f88', 0.7);
    ghostsS.push(gs);
    ghostsF.push(gf);
    a.add(gs, gf);
    root.add(a);
    const l = labels.add(a, TEXT.method[key][lang], COLORS[key], new THREE.Vector3(0, 0, -1.55));
    l.element.style.fontWeight = '700';
    l.element.style.borderBottom = `4px ${key === 'slerp' ? 'solid' : key === 'nlerp' ? 'dashed' : 'dotted'} ${COLORS[key]}`;
    l.element.dataset.method = key;
    methodLabels[key] = l;
  }
  // Labels of the two key orientations, on the tips of the SLERP row's outlines.
  const labelS = labels.add(ghostsS[0], 'q_s', undefined, new THREE.Vector3(0.75, 0, 0.75));
  const labelF = labels.add(ghostsF[0], 'q_f', undefined, new THREE.Vector3(0.75, 0, 0.75));

  const axes = createAxes(1.5);
  root.add(axes);
  const axisLabels = (['i', 'j', 'k'] as const).map((name, i) =>
    labels.add(
      axes,
      name,
      COLORS[name],
      new THREE.Vector3(i === 0 ? 1.68 : 0, i === 1 ? 1.68 : 0, i === 2 ? 1.68 : 0),
    ),
  );

  // The point cloud of the "double family" x ↦ q_t x q̄_t on the SLERP body.
  const cloudBase = sampleBodySurface(CLOUD_POINTS);
  const cloudPositions = new Float32Array(CLOUD_POINTS * 3);
  const cloudGeometry = new THREE.BufferGeometry();
  const cloudAttr = new THREE.BufferAttribute(cloudPositions, 3);
  cloudAttr.setUsage(THREE.DynamicDrawUsage);
  cloudGeometry.setAttribute('position', cloudAttr);
  cloudGeometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), 1.6);
  const cloudMaterial = new THREE.PointsMaterial({ size: 4, sizeAttenuation: false, color: 0x111111 });
  const cloud = new THREE.Points(cloudGeometry, cloudMaterial);
  cloud.name = 'slerp-cloud';
  anchors.slerp.add(cloud);

  // The projected S³ (src/render/s3-frame, from −1): the SLERP arc, the arc not taken, ±q_f, q_t.
  const S3_SCALE = 1;
  const s3 = createS3Frame({
    bound: 1.5,
    labels,
    lineWidthPx: THEME_VIEW[theme].lineWidthPx,
    infinityText: TEXT.infinity[lang],
  });
  s3.group.scale.setScalar(S3_SCALE);
  s3.group.position.set(POS.euler, 0, 0);
  s3.group.visible = false;
  root.add(s3.group);
  const trace = createS3Trace(s3, {
    color: COLORS.slerp,
    maxPoints: SAMPLES,
    widthPx: THEME_VIEW[theme].lineWidthPx + 2,
  });
  const otherTrace = createS3Trace(s3, {
    color: '#8a8f98',
    maxPoints: SAMPLES,
    widthPx: THEME_VIEW[theme].lineWidthPx,
    dashed: true,
    dashSize: 0.1,
  });
  s3.group.add(trace.object, otherTrace.object);
  const dotGeometry = new THREE.SphereGeometry(0.11, 20, 14);
  const mkDot = (color: string, label: string | null): THREE.Mesh => {
    const m = new THREE.Mesh(dotGeometry, new THREE.MeshBasicMaterial({ color }));
    s3.group.add(m);
    if (label) labels.add(m, label, color, new THREE.Vector3(0, 0, 0.32));
    return m;
  };
  const dotQs = mkDot(COLORS.body, 'q_s');
  const dotQf = mkDot(COLORS.q, 'q_f');
  const dotMinusQf = mkDot(COLORS.minusQ, '−q_f');
  const dotQt = mkDot(COLORS.slerp, null);
  dotQt.scale.setScalar(1.4);
  let s3Shown = false;
  const place = (m: THREE.Mesh, q: Quat): void => {
    m.visible = s3.project(q, _v) !== 'infinity';
    m.position.copy(_v);
  };

  function setTheme(th: ThemeName): void {
    const dark = th !== 'light';
    cloudMaterial.color.set(dark ? 0xffffff : 0x111111);
    cloudMaterial.size = th === 'projector' ? 5 : 3.5;
    for (const l of [labelS, labelF]) l.element.style.color = THEME_VIEW[th].text;
    for (const l of axisLabels) l.element.style.fontWeight = '700';
    viewport.requestRender();
  }
  setTheme(theme);

  return {
    setOrientations(s) {
      toThreeQuaternion(s.body, _q);
      bodies.slerp.quaternion.copy(_q);
      toThreeQuaternion(s.nlerp, _q);
      bodies.nlerp.quaternion.copy(_q);
      toThreeQuaternion(s.euler, _q);
      bodies.euler.quaternion.copy(_q);
      if (s3Shown) place(dotQt, s.slerp);
      rotatePoints(s.body, cloudBase, cloudPositions, CLOUD_POINTS);
      cloudAttr.needsUpdate = true;
      viewport.requestRender();
    },
    setEnds(qs, qf) {
      toThreeQuaternion(qs, _q);
      for (const g of ghostsS) g.quaternion.copy(_q);
      toThreeQuaternion(qf, _q);
      for (const g of ghostsF) g.quaternion.copy(_q);
      viewport.requestRender();
    },
    setPath(m) {
      trace.setPath(m.slerpQuats, SAMPLES);
      if (m.otherQuats) otherTrace.setPath(m.otherQuats, SAMPLES);
      otherTrace.object.visible = m.otherQuats !== null;
      place(dotQs, m.qs);
      place(dotQf, m.qf);
      place(dotMinusQf, m.minusQf);
      viewport.requestRender();
    },
    setShowS3(show) {
      s3Shown = show;
      s3.group.visible = show;
      viewport.requestRender();
    },
    setCompare(nlerp, euler) {
      anchors.nlerp.visible = nlerp;
      anchors.euler.visible = euler;
      methodLabels.nlerp.visible = nlerp;
      methodLabels.euler.visible = euler;
      viewport.requestRender();
    },
    setTheme,
    setLang(l) {
      for (const key of ['slerp', 'nlerp', 'euler'] as const)
        labels.setText(methodLabels[key], TEXT.method[key][l]);
      s3.setInfinityText(TEXT.infinity[l]);
      viewport.requestRender();
    },
    dispose() {
      stopFit();
      trace.dispose();
      otherTrace.dispose();
      s3.dispose();
      labels.dispose();
      root.removeFromParent();
      disposeObject(root);
      camera.position.copy(savedCamera);
      viewport.controls.update();
    },
  };
}
