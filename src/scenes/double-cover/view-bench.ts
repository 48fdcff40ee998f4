/**
 * The double-cover view's bench: the chiral body hanging from a wall on Dirac's belt (view-belt.ts),
 * the rotation's axis u drawn through the body, and the labels "wall" and "body: R_q = R_−q". The
 * bench is translated only, never rotated, so i, j, k point the same way as in the projected S³
 * beside it. Nothing allocates per pose.
 */
import * as THREE from 'three';
import type { Quat, Vec3 } from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, THEME_VIEW, type ThemeName } from '../../render/colors';
import type { LabelLayer } from '../../render/labels';
import { createPolyline } from '../../render/polyline';
import { createBelt } from './view-belt';
import type { ViewKey } from './strings';

/** The belt's length: the body hangs this far below the point where the belt meets the wall. */
export const BELT_LENGTH = 3;
/** How far the axis is drawn each way from the body's centre. */
const AXIS_HALF = 1.15;

export interface BenchPart {
  /** Its origin is the point where the belt meets the wall. */
  readonly group: THREE.Group;
  /** The axis u through the body (once per axis: `u` unchanged does nothing). */
  setAxis(u: Vec3): void;
  /** The body at R_q, the belt of the rotation by angleRad about u at the trick's progress tau (w ⊥ u its tilt). */
  setPose(q: Quat, u: Vec3, w: Vec3, angleRad: number, tau: number): void;
  setTheme(theme: ThemeName): void;
  setText(text: (key: ViewKey) => string): void;
  dispose(): void;
}

/** The body's label, "body: R_q = R_−q", its subscripts set as subscripts by the label layer. */
function bodyText(body: string): string {
  return `${body}: R_q = R_{−q}`;
}

const _v = new THREE.Vector3();
const _threeQ = new THREE.Quaternion();
const _two = new Float64Array(6);
const Y_UP = new THREE.Vector3(0, 1, 0);

export function createBenchPart(labels: LabelLayer, text: (key: ViewKey) => string): BenchPart {
  const bench = new THREE.Group();
  bench.name = 'belt-bench';
  const bodyRoot = new THREE.Group();
  bodyRoot.position.set(0, 0, -BELT_LENGTH);
  bench.add(bodyRoot);
  const body = createChiralBody({ scale: 1.2 });
  bodyRoot.add(body);

  const axisLine = createPolyline({ color: COLORS.axis, maxPoints: 2, widthPx: 2 });
  bodyRoot.add(axisLine.object);
  const axisHead = new THREE.Mesh(
    new THREE.ConeGeometry(0.07, 0.22, 16),
    new THREE.MeshBasicMaterial({ color: COLORS.axis }),
  );
  bodyRoot.add(axisHead);
  const axisLabel = labels.add(axisHead, 'u', COLORS.axis, new THREE.Vector3(0, 0.22, 0));

  const wall = new THREE.Mesh(
    new THREE.BoxGeometry(1.25, 1.1, 0.12),
    new THREE.MeshStandardMaterial({ color: COLORS.body, roughness: 0.8 }),
  );
  wall.position.set(0, 0, 0.06);
  bench.add(wall);
  const wallLabel = labels.add(wall, text('wall'), undefined, new THREE.Vector3(0, 0, 0.3));
  const bodyLabel = labels.add(bodyRoot, bodyText(text('body')), undefined, new THREE.Vector3(0, 0, -1.05));
  // No label is drawn over the body.
  labels.avoid([body]);

  const belt = createBelt(BELT_LENGTH);
  bench.add(belt.object);

  let lastU0 = NaN;
  let lastU1 = NaN;
  let lastU2 = NaN;

  return {
    group: bench,
    setAxis(u) {
      if (u[0] === lastU0 && u[1] === lastU1 && u[2] === lastU2) return;
      lastU0 = u[0];
      lastU1 = u[1];
      lastU2 = u[2];
      for (let i = 0; i < 3; i++) {
        _two[i] = -AXIS_HALF * u[i];
        _two[3 + i] = AXIS_HALF * u[i];
      }
      axisLine.setPoints(_two, 2);
      _v.set(u[0], u[1], u[2]);
      axisHead.position.copy(_v).multiplyScalar(AXIS_HALF);
      axisHead.quaternion.setFromUnitVectors(Y_UP, _v);
    },
    setPose(q, u, w, angleRad, tau) {
      // The body: R_q (= R_−q).
      body.quaternion.copy(toThreeQuaternion(q, _threeQ));
      // The belt: its framing F(s) (beltFrame), bent along, from the wall down to the body.
      belt.update(u, w, angleRad, tau);
    },
    setTheme(t) {
      axisLine.setWidth(THEME_VIEW[t].lineWidthPx);
    },
    setText(say) {
      labels.setText(wallLabel, say('wall'));
      labels.setText(bodyLabel, bodyText(say('body')));
    },
    dispose() {
      axisLine.dispose();
      for (const l of [axisLabel, wallLabel, bodyLabel]) {
        l.removeFromParent();
        l.element.remove();
      }
    },
  };
}
