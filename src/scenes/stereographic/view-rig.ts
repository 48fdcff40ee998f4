/**
 * One "sphere over its plane" rig of steps 2–4: the plane x₃ = 0 (a disc about ζ = 0, its rim), a
 * picture on it (a square grid and the letter F, view-picture.ts), and a unit sphere whose centre
 * sits over a point c of the plane (c = 0 but at step 4's right, the sphere over c): the sphere, its
 * top N that it projects from, the image of its equator (|ζ − c| = 1, dashed), and the picture lifted
 * onto it. `setMotion(q, m)` turns the sphere's picture by R_q about the sphere's centre and moves the
 * plane's by the Möbius map m, the same motion seen through the projection (src/math for the one
 * projection, model-centre.ts for the sphere over c): the plane picture is always the shadow of the
 * sphere picture. Step 2's circle C, its image and a few projecting rays live here too
 * (view-rig-circle.ts). Everything is preallocated; updates write in place.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import {
  stereographicS2,
  type Complex,
  type Mobius,
  type MutComplex,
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
  ghost: string;
  text: string;
}

/** How the two fixed points are named: the ends of the axis, or the centre c and −1/c̄. */
export type FixedNames = 'axis' | 'centre';

export interface Rig {
  readonly group: THREE.Group;
  readonly sphere: THREE.Mesh;
  /** Puts the sphere's centre over the point c of the plane. */
  setCentre(c: Complex): void;
  /** The sphere turned by R_q about its centre, the plane's picture moved by m (the same motion seen in the plane). */
  setMotion(q: Quat, m: Mobius): void;
  /** Step 2: the circle n·x = d (in this rig's own frame, pole N) and its image; null hides it. */
  setCircle(normal: Vec3 | null, offset: number): void;
  setColors(c: RigColors, widthPx: number): void;
  /** The grid and the F (hidden at step 2, where the circle is the picture). */
  setPictureVisible(v: boolean): void;
  /** Names the fixed points p(u), p(−u) (`axis`) or c and −1/c̄ (`centre`). */
  setFixedNames(names: FixedNames): void;
  labels(): readonly CSS2DObject[];
  dispose(): void;
}

export interface RigText {
  pole: string;
  plane: string;
  u: string;
  pu: string;
  pmu: string;
  centre: string;
  antiCentre: string;
  c: string;
  pc: string;
}

const _z: MutComplex = [0, 0];
const _x: MutVec3 = [0, 0, 0];
const _y: MutVec3 = [0, 0, 0];

/**
 * The axis of q through the sphere (dashed), its label u, and where its two ends project: the
 * Möbius map's fixed points, each with its label, where they fall inside the disc. In the sphere's
 * own frame (the plane x₃ = 0 through its centre; a point of the plane at ζ − c).
 */
function createAxisMarks(group: THREE.Group, layer: LabelLayer, dot: THREE.BufferGeometry, text: RigText) {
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
  let names: FixedNames = 'axis';
  // The label each end has now (written only when it changes).
  let textA = text.pu;
  let textB = text.pmu;

  /** The image of the axis's end sign·u (in `_y`), where it falls inside the drawn disc; `c` is the sphere's centre. */
  function placeFixedPoint(sign: 1 | -1, mesh: THREE.Object3D, label: CSS2DObject, c: Complex): void {
    _x[0] = sign * _y[0];
    _x[1] = sign * _y[1];
    _x[2] = sign * _y[2];
    const z = stereographicS2(_x, _z);
    if (z === null) return;
    const px = z[0] + c[0];
    const py = z[1] + c[1];
    if (px * px + py * py > PLANE_R * PLANE_R) return;
    mesh.position.set(z[0], z[1], 0);
    mesh.visible = true;
    label.visible = true;
    label.position.set(z[0] + 0.1, z[1], sign * _y[2] <= 0 ? -0.22 : 0.2);
  }

  function name(label: CSS2DObject, want: string, was: string): string {
    if (want !== was) layer.setText(label, want);
    return want;
  }

  return {
    labels: [uLabel, fixALabel, fixBLabel],
    setNames(n: FixedNames): void {
      names = n;
    },
    /** The axis of q through the sphere, and its ends' images (the sphere's centre over c). */
    set(q: Quat, c: Complex): void {
      const sn = Math.hypot(q[1], q[2], q[3]);
      const still = sn < 1e-12;
      axisLine.object.visible = !still;
      fixA.visible = fixB.visible = false;
      uLabel.visible = fixALabel.visible = fixBLabel.visible = false;
      if (still) return;
      const s = q[0] < 0 ? -1 : 1;
      for (let k = 0; k < 3; k++) {
        _y[k] = (s * q[k + 1]) / sn;
        ends[k] = -1.45 * _y[k];
        ends[3 + k] = 1.45 * _y[k];
      }
      axisLine.setPoints(ends, 2);
      uLabel.visible = true;
      uLabel.position.set(1.52 * _y[0], 1.52 * _y[1], 1.52 * _y[2] + 0.08);
      // Named by the end: u's own, or c for the lower end (the fixed point in the unit disc).
      const lowerIsA = _y[2] <= 0;
      textA = name(fixALabel, names === 'axis' ? text.pu : lowerIsA ? text.centre : text.antiCentre, textA);
      textB = name(fixBLabel, names === 'axis' ? text.pmu : lowerIsA ? text.antiCentre : text.centre, textB);
      placeFixedPoint(1, fixA, fixALabel, c);
      placeFixedPoint(-1, fixB, fixBLabel, c);
    },
    setWidth(px: number): void {
      axisLine.setWidth(px);
    },
    dispose(): void {
      axisLine.dispose();
    },
  };
}

/** The rig's glass sphere (front and back) and the image of its equator, in `group` (the sphere's frame). */
function createGlassSphere(group: THREE.Group) {
  // The glass sphere seen from both sides: its back faces, then its front faces, as two meshes. This
  // is what three.js's own transparent DoubleSide draws, but three.js does it by flipping `side` and
  // `needsUpdate` twice per draw, which rebuilds the program's parameters every frame (kilobytes of
  // garbage a frame while the sphere turns). The front mesh is the one that is picked. 40 × 26
  // facets, drawn twice: within a pixel of round at its rim on a projector, and 45 % fewer triangles
  // than 48 × 32 (about 4 ms of the Möbius map's render in software WebGL).
  const sphereGeometry = new THREE.SphereGeometry(1, 40, 26);
  const glass = { color: COLORS.body, transparent: true, opacity: 0.16, depthWrite: false };
  const sphereBack = new THREE.Mesh(
    sphereGeometry,
    new THREE.MeshPhongMaterial({ ...glass, side: THREE.BackSide }),
  );
  sphereBack.renderOrder = -1.5;
  const sphere = new THREE.Mesh(sphereGeometry, new THREE.MeshPhongMaterial(glass));
  sphere.renderOrder = -1;
  group.add(sphereBack, sphere);
  // The equator lies in the plane: its image is itself, the unit circle about the sphere's centre.
  const unitCircle = createPolyline({ color: COLORS.body, maxPoints: 97, widthPx: 1, dashed: true });
  ringPoints(1, unitCircle);
  group.add(unitCircle.object);
  return { sphere, unitCircle };
}

/** The disc of the plane about ζ = 0 and its rim, in `group`. */
function createPlane(group: THREE.Group) {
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
  ringPoints(PLANE_R, rim);
  group.add(rim.object);
  return { rim };
}

/** A circle of radius r about 0 in the plane x₃ = 0, as 97 points. */
function ringPoints(r: number, target: Polyline): void {
  const flat = new Float32Array(3 * 97);
  for (let i = 0; i <= 96; i++) {
    const t = (2 * Math.PI * i) / 96;
    flat[3 * i] = r * Math.cos(t);
    flat[3 * i + 1] = r * Math.sin(t);
  }
  target.setPoints(flat, 97);
}

export function createRig(layer: LabelLayer, text: RigText): Rig {
  const group = new THREE.Group();
  /** The sphere's own frame: its centre over c (translated only). */
  const ball = new THREE.Group();
  group.add(ball);
  const { sphere, unitCircle } = createGlassSphere(ball);
  const { rim } = createPlane(group);
  const centre: MutComplex = [0, 0];

  const dot = new THREE.SphereGeometry(0.055, 16, 12);
  const poleDot = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: COLORS.k }));
  poleDot.position.set(0, 0, 1);
  ball.add(poleDot);
  const poleLabel = layer.add(ball, text.pole, COLORS.k, new THREE.Vector3(0.12, 0, 1.16), {
    priority: LABEL_PRIORITY.key,
  });
  const planeLabel = layer.add(
    group,
    text.plane,
    undefined,
    new THREE.Vector3(PLANE_R * 0.72, -PLANE_R * 0.72, 0),
    { priority: LABEL_PRIORITY.axis },
  );
  const axis = createAxisMarks(ball, layer, dot, text);
  const all = [poleLabel, planeLabel, ...axis.labels];

  // ---- The picture -------------------------------------------------------------------------
  /** The sphere's picture, every piece drawn as lifted: R_q turns this group (setMotion). */
  const spherePicture = new THREE.Group();
  ball.add(spherePicture);
  const picture = createPictureMesh(group, spherePicture);

  // ---- Step 2: the circle C, its image and rays from N ---------------------------------------
  const circle = createCircleFigure(group, layer, { c: text.c, pc: text.pc });

  let rotation: Quat = [1, 0, 0, 0];

  function setCentre(c: Complex): void {
    centre[0] = c[0];
    centre[1] = c[1];
    ball.position.set(c[0], c[1], 0);
    picture.lift(centre);
    axis.set(rotation, centre);
  }

  function setMotion(q: Quat, m: Mobius): void {
    rotation = q;
    picture.move(m, PLANE_R);
    // R_q on the sphere is a rigid turn: the picture's rotation (three.js turns by q x q⁻¹ too,
    // with the scalar last), not 1,100 points written again every frame.
    spherePicture.quaternion.set(q[1], q[2], q[3], q[0]).normalize();
    axis.set(q, centre);
  }

  setCentre(centre);
  circle.set(null, 0);

  return {
    group,
    sphere,
    setCentre,
    setMotion,
    setCircle: circle.set,
    setColors(c, w) {
      rim.setColor(c.ghost);
      unitCircle.setColor(c.ghost);
      picture.setWidth(w);
      circle.setWidth(w + 1);
      axis.setWidth(w);
      setLabelColor(planeLabel, c.text);
    },
    setPictureVisible(v) {
      picture.setVisible(v);
    },
    setFixedNames(names) {
      axis.setNames(names);
      axis.set(rotation, centre);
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
