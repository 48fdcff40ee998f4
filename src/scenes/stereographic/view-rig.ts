/**
 * One "sphere over its plane" rig of steps 2–4: the unit sphere, the pole it projects from, the plane
 * through its centre perpendicular to the pole, a picture on that plane (a square grid and the letter
 * F) and the same picture lifted onto the sphere. `setRotation(q)` turns the sphere's picture by R_q
 * and moves the plane's by the Möbius map of q seen from this pole (src/math): the plane picture is
 * always the shadow of the sphere picture. Step 2's circle C, its image and a few projecting rays
 * live here too. The picture is drawn by picture-mesh.ts. Everything is preallocated; updates write
 * in place.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import {
  mobiusOfQuatFromPole,
  poleFrame,
  rotate,
  stereographicFromPole,
  type MutComplex,
  type MutQuat,
  type MutVec3,
  type Quat,
  type Vec3,
} from '../../math';
import { COLORS } from '../../render/colors';
import { LABEL_PRIORITY, type LabelLayer, setLabelColor } from '../../render/labels';
import { createPolyline, type Polyline } from '../../render/polyline';
import { disposeObject } from '../../render/dispose';
import { createCircleFigure, PLANE_R } from './view-rig-circle';
import { createPictureMesh } from './view-picture';

export interface RigColors {
  grid: string;
  ghost: string;
  text: string;
}

export interface Rig {
  readonly group: THREE.Group;
  readonly sphere: THREE.Mesh;
  setPole(pole: Vec3): void;
  setRotation(q: Quat): void;
  /** Step 2: the circle n·x = d (in this rig's own frame, pole N) and its image; null hides it. */
  setCircle(normal: Vec3 | null, offset: number): void;
  setColors(c: RigColors, widthPx: number): void;
  /** The grid and the F (hidden at step 2, where the circle is the picture). */
  setPictureVisible(v: boolean): void;
  labels(): readonly CSS2DObject[];
  dispose(): void;
}

const _z: MutComplex = [0, 0];
const _w: MutComplex = [0, 0];
const _x: MutVec3 = [0, 0, 0];
const _y: MutVec3 = [0, 0, 0];
const _m: number[] = [1, 0, 0, 0, 0, 0, 1, 0];
const ID: Quat = [1, 0, 0, 0];

/**
 * The axis of q through the sphere (dashed), its label u, and where its two ends project: the
 * Möbius map's fixed points p(u) and p(−u), each with its label, where they fall inside the disc.
 */
function createAxisMarks(
  group: THREE.Group,
  layer: LabelLayer,
  dot: THREE.BufferGeometry,
  text: { u: string; pu: string; pmu: string },
) {
  const axisMat = new THREE.MeshBasicMaterial({ color: COLORS.axis });
  const fixA = new THREE.Mesh(dot, axisMat);
  const fixB = new THREE.Mesh(dot, axisMat);
  group.add(fixA, fixB);
  const axisLine = createPolyline({
    color: COLORS.axis,
    maxPoints: 2,
    widthPx: 2,
    dashed: true,
    dashSize: 0.08,
  });
  group.add(axisLine.object);
  const uLabel = layer.add(group, text.u, COLORS.axis);
  const fixALabel = layer.add(group, text.pu, COLORS.axis, undefined, { priority: LABEL_PRIORITY.key });
  const fixBLabel = layer.add(group, text.pmu, COLORS.axis, undefined, { priority: LABEL_PRIORITY.key });
  const ends = new Float32Array(6);

  /** The image of the axis's end sign·u (in `_y`), where it falls inside the drawn disc. */
  function placeFixedPoint(
    sign: 1 | -1,
    mesh: THREE.Object3D,
    label: CSS2DObject,
    poleR: Quat,
    toPlane: (w: MutComplex, out: MutVec3) => MutVec3,
  ): void {
    _x[0] = sign * _y[0];
    _x[1] = sign * _y[1];
    _x[2] = sign * _y[2];
    const z = stereographicFromPole(poleR, _x, _z);
    if (z === null || z[0] * z[0] + z[1] * z[1] > PLANE_R * PLANE_R) return;
    toPlane(z, _x);
    mesh.position.set(_x[0], _x[1], _x[2]);
    mesh.visible = true;
    label.visible = true;
    label.position.set(_x[0] + 0.1, _x[1], _x[2] + (sign > 0 ? 0.2 : -0.22));
  }

  return {
    labels: [uLabel, fixALabel, fixBLabel],
    /** The axis of q, and its ends' images from the pole whose frame is `poleR`. */
    set(q: Quat, poleR: Quat, toPlane: (w: MutComplex, out: MutVec3) => MutVec3): void {
      // The axis of q (through the sphere), its ends' images: the fixed points.
      const sn = Math.hypot(q[1], q[2], q[3]);
      const still = sn < 1e-12;
      axisLine.object.visible = !still;
      fixA.visible = fixB.visible = false;
      uLabel.visible = fixALabel.visible = fixBLabel.visible = false;
      if (still) return;
      const s = q[0] < 0 ? -1 : 1;
      _y[0] = (s * q[1]) / sn;
      _y[1] = (s * q[2]) / sn;
      _y[2] = (s * q[3]) / sn;
      ends[0] = -1.45 * _y[0];
      ends[1] = -1.45 * _y[1];
      ends[2] = -1.45 * _y[2];
      ends[3] = 1.45 * _y[0];
      ends[4] = 1.45 * _y[1];
      ends[5] = 1.45 * _y[2];
      axisLine.setPoints(ends, 2);
      uLabel.visible = true;
      uLabel.position.set(1.52 * _y[0], 1.52 * _y[1], 1.52 * _y[2] + 0.08);
      placeFixedPoint(1, fixA, fixALabel, poleR, toPlane);
      placeFixedPoint(-1, fixB, fixBLabel, poleR, toPlane);
    },
    setWidth(px: number): void {
      axisLine.setWidth(px);
    },
    dispose(): void {
      axisLine.dispose();
    },
  };
}

/** The rig's glass sphere (front and back), the plane's disc, its rim and its unit circle, in `group`. */
function createSphereAndPlane(group: THREE.Group) {
  // The glass sphere seen from both sides: its back faces, then its front faces, as two meshes. This
  // is what three.js's own transparent DoubleSide draws, but three.js does it by flipping `side` and
  // `needsUpdate` twice per draw, which rebuilds the program's parameters every frame (kilobytes of
  // garbage a frame while the sphere turns). The front mesh is the one that is picked. 40 × 26
  // facets, drawn twice: within a pixel of round at its rim on a projector, and 45 % fewer triangles
  // than 48 × 32 (about 4 ms of the Möbius map's render in software WebGL).
  const sphereGeometry = new THREE.SphereGeometry(1, 40, 26);
  const glass = { color: COLORS.body, transparent: true, opacity: 0.22, depthWrite: false };
  const sphereBack = new THREE.Mesh(
    sphereGeometry,
    new THREE.MeshPhongMaterial({ ...glass, side: THREE.BackSide }),
  );
  sphereBack.renderOrder = -1.5;
  const sphere = new THREE.Mesh(sphereGeometry, new THREE.MeshPhongMaterial(glass));
  sphere.renderOrder = -1;
  group.add(sphereBack, sphere);
  const disc = new THREE.Mesh(
    new THREE.CircleGeometry(PLANE_R, 64),
    new THREE.MeshBasicMaterial({
      color: COLORS.body,
      transparent: true,
      opacity: 0.08,
      depthWrite: false,
      side: THREE.DoubleSide,
      // A flat disc covers each pixel once: one pass draws it as three.js's two passes would.
      forceSinglePass: true,
    }),
  );
  disc.renderOrder = -2;
  group.add(disc);
  const rim = createPolyline({ color: COLORS.body, maxPoints: 97, widthPx: 1 });
  const unitCircle = createPolyline({ color: COLORS.body, maxPoints: 97, widthPx: 1, dashed: true });
  group.add(rim.object, unitCircle.object);

  return { sphere, disc, rim, unitCircle };
}

export function createRig(
  layer: LabelLayer,
  text: { pole: string; plane: string; u: string; pu: string; pmu: string; c: string; pc: string },
): Rig {
  const group = new THREE.Group();
  const e1: MutVec3 = [1, 0, 0];
  const e2: MutVec3 = [0, 1, 0];
  const en: MutVec3 = [0, 0, 1];
  let pole: MutVec3 = [0, 0, 1];
  /** The rotation that carries N to the pole (poleFrame), kept with it. */
  const poleR: MutQuat = [1, 0, 0, 0];

  const { sphere, disc, rim, unitCircle } = createSphereAndPlane(group);

  const dot = new THREE.SphereGeometry(0.055, 16, 12);
  const poleMat = new THREE.MeshBasicMaterial({ color: COLORS.k });
  const poleDot = new THREE.Mesh(dot, poleMat);
  group.add(poleDot);

  const poleLabel = layer.add(group, text.pole, COLORS.k, undefined, { priority: LABEL_PRIORITY.key });
  const planeLabel = layer.add(group, text.plane, undefined, undefined, { priority: LABEL_PRIORITY.axis });
  const axis = createAxisMarks(group, layer, dot, text);
  const all = [poleLabel, planeLabel, ...axis.labels];

  // ---- The picture -------------------------------------------------------------------------
  /** The sphere's picture, every piece drawn as lifted: R_q turns this group (setRotation). */
  const spherePicture = new THREE.Group();
  group.add(spherePicture);
  const picture = createPictureMesh(group, spherePicture);
  // Scratch for the rim's 97 points (the axis's two fit in it too).
  const flat = new Float32Array(3 * 97);

  // ---- Step 2: the circle C, its image and rays from N ---------------------------------------
  const circle = createCircleFigure(group, layer, { c: text.c, pc: text.pc });

  function toPlane(w: MutComplex, out: MutVec3): MutVec3 {
    out[0] = e1[0] * w[0] + e2[0] * w[1];
    out[1] = e1[1] * w[0] + e2[1] * w[1];
    out[2] = e1[2] * w[0] + e2[2] * w[1];
    return out;
  }

  function ringPoints(r: number, target: Polyline): void {
    for (let i = 0; i <= 96; i++) {
      const t = (2 * Math.PI * i) / 96;
      _w[0] = r * Math.cos(t);
      _w[1] = r * Math.sin(t);
      toPlane(_w, _x);
      flat[3 * i] = _x[0];
      flat[3 * i + 1] = _x[1];
      flat[3 * i + 2] = _x[2];
    }
    target.setPoints(flat, 97);
  }

  function place(label: CSS2DObject, p: Vec3, dx = 0, dy = 0, dz = 0): void {
    label.position.set(p[0] + dx, p[1] + dy, p[2] + dz);
  }

  let rotation: Quat = ID;

  function setPole(p: Vec3): void {
    pole = [p[0], p[1], p[2]];
    const r = poleFrame(pole, poleR);
    rotate(r, [1, 0, 0], e1);
    rotate(r, [0, 1, 0], e2);
    rotate(r, [0, 0, 1], en);
    disc.quaternion.set(r[1], r[2], r[3], r[0]);
    ringPoints(PLANE_R, rim);
    ringPoints(1, unitCircle);
    poleDot.position.set(en[0], en[1], en[2]);
    place(poleLabel, en, 0.12, 0, 0.16);
    _w[0] = PLANE_R * 0.72;
    _w[1] = -PLANE_R * 0.72;
    place(planeLabel, toPlane(_w, _x));
    picture.lift(e1, e2, en, toPlane);
    setRotation(rotation);
  }

  function setRotation(q: Quat): void {
    rotation = q;
    mobiusOfQuatFromPole(q, pole, _m);
    picture.move(_m, PLANE_R, toPlane);
    // R_q on the sphere is a rigid turn: the picture's rotation (three.js turns by q x q⁻¹ too,
    // with the scalar last), not 1,100 points written again every frame.
    spherePicture.quaternion.set(q[1], q[2], q[3], q[0]).normalize();
    axis.set(q, poleR, toPlane);
  }

  setPole([0, 0, 1]);
  circle.set(null, 0);

  return {
    group,
    sphere,
    setPole,
    setRotation,
    setCircle: circle.set,
    setColors(c, w) {
      rim.setColor(c.ghost);
      unitCircle.setColor(c.ghost);
      picture.setColors(c.grid, c.ghost, w);
      circle.setWidth(w + 1);
      axis.setWidth(w);
      setLabelColor(planeLabel, c.text);
    },
    setPictureVisible(v) {
      picture.setVisible(v);
    },
    labels: () => all,
    dispose() {
      picture.dispose();
      circle.dispose();
      rim.dispose();
      unitCircle.dispose();
      axis.dispose();
      for (const l of all) {
        l.removeFromParent();
        l.element.remove();
      }
      group.removeFromParent();
      disposeObject(group);
    },
  };
}
