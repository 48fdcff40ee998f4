/**
 * The three.js side of the scene: step 1's S¹ figure, the sphere-over-plane rigs of steps 2–4 (the
 * one projection from N; at step 4 beside it the sphere placed over the centre c, turned about its
 * vertical axis), and step 5's Hopf figure. Each step shows only its own objects and frames them
 * (viewport.frameBox). Updates allocate nothing.
 */
import * as THREE from 'three';
import type { Lang } from '../../kit/types';
import { mobiusOfQuat, type MutComplex, type MutQuat, type MutVec3, type Quat, type Vec3 } from '../../math';
import { THEME_VIEW, type ThemeName } from '../../render/colors';
import type { Box3Like } from '../../render/framing';
import { setLabelColor, type LabelLayer } from '../../render/labels';
import type { Viewport } from '../../render/viewport';
import { BASE_CENTRE, BASE_RADIUS, createHopfFigure, S3_BOUND } from './view-hopf';
import { centreOf, rotationAbout, turnAt, verticalTurn } from './model-centre';
import { createRig, type Rig } from './view-rig';
import { createS1Figure } from './view-s1';
import { VIEW } from './strings';

export interface View {
  show(step: number): void;
  setS1(angleRad: number, image: number | null): void;
  setCircle(normal: Vec3, offset: number): void;
  /** The rotation q: the one projection's rig, and at step 4 the sphere over q's centre c. */
  setRotation(q: Quat): void;
  setBase(base: readonly Vec3[]): void;
  setTheme(theme: ThemeName): void;
  /** Frames the step's objects (a glide unless `animate` is false). */
  frame(step: number, animate: boolean): void;
  /** The point of S¹ (as an angle, radians) under the pointer at step 1, or null. */
  pickS1(clientX: number, clientY: number): number | null;
  /** The point of the main sphere under the pointer (steps 2–3), or null. */
  pickSphere(clientX: number, clientY: number): MutVec3 | null;
  /** The point of the small S² of base points under the pointer (step 5), or null. */
  pickBase(clientX: number, clientY: number): MutVec3 | null;
  dispose(): void;
}

/**
 * Where each step's camera looks from. Steps 3 and 4 look down on the plane from about 50° above,
 * so that its picture reads flat and large, the sphere standing on it.
 */
const STEP_DIR: readonly (readonly [number, number, number])[] = [
  [0, -1, 0.08],
  [0.35, -1, 0.62],
  [0.2, -0.8, 1],
  [0, -0.8, 1],
  [0.45, -1, 0.42],
];
/** Step 4's two rigs stand this far either side of the middle (their discs nearly touch). */
const RIG_GAP = 2.5;
const ID: Quat = [1, 0, 0, 0];
const S3_HALF = S3_BOUND;

const _ray = new THREE.Raycaster();
const _ndc = new THREE.Vector2();
const _hits: THREE.Intersection[] = [];
const _plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
const _p = new THREE.Vector3();

function box(min: [number, number, number], max: [number, number, number]): Box3Like {
  return { min, max };
}

/**
 * A box whose bounding sphere (what frameBox fits to the view's shorter side) is the extent across
 * the screen (x) counted by the view's aspect, or the extent up the screen, whichever is larger:
 * a wide figure in a wide view fills it instead of two thirds of its height. `up` is the half
 * extent up the screen.
 */
function wideBox(
  cx: number,
  cy: number,
  cz: number,
  halfAcross: number,
  up: number,
  aspect: number,
): Box3Like {
  const r = Math.max(halfAcross / Math.max(1, aspect), up * Math.min(1, aspect));
  return box([cx, cy, cz - r], [cx, cy, cz + r]);
}

/** Sets the picking ray through the canvas pixel (clientX, clientY). */
function ndc(viewport: Viewport, clientX: number, clientY: number): void {
  const r = viewport.canvas.getBoundingClientRect();
  _ndc.set(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
  _ray.setFromCamera(_ndc, viewport.camera);
}

/** Where the picking ray first meets `mesh`, in the frame of a sphere of `radius` about `centre`. */
function hitLocal(mesh: THREE.Mesh, centre: THREE.Vector3, radius: number): MutVec3 | null {
  _hits.length = 0;
  _ray.intersectObject(mesh, false, _hits);
  if (_hits.length === 0) return null;
  const h = _hits[0].point;
  return [(h.x - centre.x) / radius, (h.y - centre.y) / radius, (h.z - centre.z) / radius];
}

/** What frameBox fits for a step (the view's shape: `tall`, `aspect` = width / height). */
function boxOfStep(step: number, tall: boolean, aspect: number): Box3Like {
  switch (step) {
    case 1:
      return box([-3, -0.1, -1.1], [3, 0.1, 1.4]);
    case 2:
      return box([-2, -2, -0.3], [2, 2, 1.1]);
    case 3:
      return wideBox(0, -0.15, 0.2, 2.4, 2.75, aspect);
    case 4:
      // Up the screen: the discs (seen from about 50° above) and the spheres with their captions.
      return tall
        ? wideBox(0, -0.4, 0.3, 2.4, 5, aspect)
        : wideBox(0, -0.15, 0.2, RIG_GAP + 2.4, 2.65, aspect);
    default:
      return box([-S3_HALF, -1.5, -1.8], [BASE_CENTRE.x + BASE_RADIUS, 1.5, 1.8]);
  }
}

export function createView(viewport: Viewport, layer: LabelLayer, theme: ThemeName, lang: Lang): View {
  const t = (k: keyof typeof VIEW): string => VIEW[k][lang];
  const root = new THREE.Group();
  root.name = 'stereographic';
  viewport.scene.add(root);
  const s1 = createS1Figure(layer, { pole: t('pole'), x: t('x'), px: t('px'), line: t('line') });
  const rigText = {
    pole: 'N',
    plane: t('plane'),
    u: t('axis'),
    pu: t('fixedU'),
    pmu: t('fixedMinusU'),
    centre: t('centre'),
    antiCentre: t('antiCentre'),
    c: t('circle'),
    pc: t('image'),
  };
  const rigA = createRig(layer, rigText);
  const rigB = createRig(layer, { ...rigText, pole: t('poleOverC'), u: '' });
  rigB.setFixedNames('centre');
  const hopf = createHopfFigure(
    layer,
    { base: t('base'), infinity: t('infinity') },
    THEME_VIEW[theme].lineWidthPx,
  );
  root.add(s1.group, rigA.group, rigB.group, hopf.group);
  const captionA = layer.add(rigA.group, t('onePole'), undefined, new THREE.Vector3(0, 0, 1.75));
  const captionB = layer.add(rigB.group, t('sphereOverC'), undefined, new THREE.Vector3(0, 0, 1.75));
  const centres = createCentreMotion(rigA, rigB);
  let step = 1;

  function tall(): boolean {
    return viewport.host.clientHeight > viewport.host.clientWidth * 1.1;
  }
  function aspect(): number {
    return viewport.host.clientWidth / Math.max(1, viewport.host.clientHeight);
  }

  function layout(): void {
    if (step === 4) {
      // Side by side; on a tall view one behind the other, which the camera from above shows one
      // over the other.
      if (tall()) {
        rigA.group.position.set(0, RIG_GAP, 0);
        rigB.group.position.set(0, -RIG_GAP, 0);
      } else {
        rigA.group.position.set(-RIG_GAP, 0, 0);
        rigB.group.position.set(RIG_GAP, 0, 0);
      }
    } else rigA.group.position.set(0, 0, 0);
  }

  const stepBox = (): Box3Like => boxOfStep(step, tall(), aspect());

  function applyTheme(th: ThemeName): void {
    const v = THEME_VIEW[th];
    const colors = { ghost: v.grid, text: v.text };
    rigA.setColors(colors, v.lineWidthPx);
    rigB.setColors(colors, v.lineWidthPx);
    s1.setColors(v.text, v.lineWidthPx);
    hopf.setWidth(v.lineWidthPx);
    hopf.setNeutral(v.text);
    setLabelColor(captionA, v.text);
    setLabelColor(captionB, v.text);
    viewport.requestRender();
  }
  applyTheme(theme);

  return {
    show(s) {
      step = s;
      s1.group.visible = s === 1;
      rigA.group.visible = s >= 2 && s <= 4;
      rigB.group.visible = s === 4;
      hopf.group.visible = s === 5;
      captionA.visible = captionB.visible = s === 4;
      rigA.setPictureVisible(s !== 2);
      rigA.setFixedNames(s === 4 ? 'centre' : 'axis');
      layout();
      viewport.requestRender();
    },
    setS1(angleRad, image) {
      s1.set(angleRad, image);
      viewport.requestRender();
    },
    setCircle(n, d) {
      rigA.setCircle(step === 2 ? n : null, d);
      viewport.requestRender();
    },
    setRotation(q) {
      centres.set(step >= 3 ? q : ID);
      viewport.requestRender();
    },
    setBase(base) {
      hopf.setBase(base);
      viewport.requestRender();
    },
    setTheme: applyTheme,
    frame(s, animate) {
      step = s;
      layout();
      const d = STEP_DIR[s - 1] ?? STEP_DIR[1];
      viewport.frameBox(stepBox(), {
        fill: s === 3 || s === 4 ? 0.96 : 1,
        animate,
        durationMs: 700,
        direction: d,
      });
    },
    pickS1(clientX, clientY) {
      ndc(viewport, clientX, clientY);
      if (!_ray.ray.intersectPlane(_plane, _p)) return null;
      const r = Math.hypot(_p.x, _p.z);
      if (Math.abs(r - 1) > 0.35) return null;
      return Math.atan2(_p.z, _p.x);
    },
    pickSphere(clientX, clientY) {
      ndc(viewport, clientX, clientY);
      return hitLocal(rigA.sphere, rigA.group.position, 1);
    },
    pickBase(clientX, clientY) {
      ndc(viewport, clientX, clientY);
      return hitLocal(hopf.baseSphere, BASE_CENTRE, BASE_RADIUS);
    },
    dispose() {
      for (const c of [captionA, captionB]) {
        c.removeFromParent();
        c.element.remove();
      }
      s1.dispose();
      rigA.dispose();
      rigB.dispose();
      hopf.dispose();
      root.removeFromParent();
    },
  };
}

const _m: number[] = [1, 0, 0, 0, 0, 0, 1, 0];
const _mc: number[] = [1, 0, 0, 0, 0, 0, 1, 0];
const _qc: MutQuat = [1, 0, 0, 0];
const _c: MutComplex = [0, 0];

/**
 * One rotation q on both rigs: the one projection's (q itself, its map M_q), and the sphere over
 * q's centre c, turned about its vertical axis by the angle α that M_q turns by at c
 * (model-centre.ts). A rotation with no axis (q = ±1, the start of a glide) keeps the sphere over
 * the centre it had. Allocation-free.
 */
function createCentreMotion(one: Rig, over: Rig) {
  const centre: MutComplex = [0, 0];
  return {
    set(q: Quat): void {
      mobiusOfQuat(q, _m);
      one.setMotion(q, _m);
      const c = centreOf(q, _c);
      if (c !== null && (c[0] !== centre[0] || c[1] !== centre[1])) {
        centre[0] = c[0];
        centre[1] = c[1];
        over.setCentre(centre);
      }
      const alpha = c === null ? 0 : turnAt(_m, centre);
      over.setMotion(verticalTurn(alpha, _qc), rotationAbout(centre, alpha, _mc));
    },
  };
}
