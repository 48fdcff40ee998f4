/**
 * The physical gimbal for an Euler order (three.js objects only; no DOM, no renderer, so a unit test
 * can check that the body ends up where fromEuler says).
 *
 * Why the rings nest as they do: every order, extrinsic or intrinsic, is one matrix product
 * M = R_outer(α_o) · R_middle(α_m) · R_inner(α_i) (src/math/euler-rates.ts). Nest three groups,
 * outer ⊃ middle ⊃ inner ⊃ body, each turning about its own axis in its parent's frame: the body's
 * world orientation is then the product of the three, left to right, which is M. So the outer ring
 * (pivoted on the fixed stand) is the leftmost factor: for an extrinsic order 'abc' (fixed axes,
 * M = R_c R_b R_a) that is the axis applied LAST, c; for an intrinsic order 'ABC' (moving axes,
 * M = R_A R_B R_C) it is the first letter, A. The inner ring, carrying the body, is the axis applied
 * first with fixed axes and last with moving axes. A fixed-axes rotation applied last turns
 * everything, stand-side; a moving-axes rotation applied first does too: the two descriptions meet.
 *
 * Ring planes: a ring's plane holds its own pivot axis and its child's pivot axis (the shafts sit on
 * the ring), so its normal is pivot × child. For three distinct axes the three planes are mutually
 * perpendicular at zero angles; when the middle angle reaches ±90° the middle ring's plane turns into
 * the outer ring's plane and the inner axis into the outer axis: the lock. For a proper Euler order
 * (outer axis = inner axis) the outer and middle planes coincide at a middle angle of 0: locked.
 */
import * as THREE from 'three';
import { shortestTurn, type EulerSequence } from '../../math';
import { toThreeQuaternion } from '../../render/adapters';
import { COLORS, MATERIAL_COLORS } from '../../render/colors';
import { disposeObject } from '../../render/dispose';
import { createGimbalRing, createGimbalStand, type GimbalRing } from '../../render/ring-gizmo';
import { createAircraft } from './view-aircraft';

export const R_OUTER = 2.0;
export const R_MIDDLE = 1.62;
export const R_INNER = 1.26;
export const R_STAND = 2.34;
/** How far the outer ring's axis line reaches from the centre (past the stand's bearings). */
export const OUTER_AXIS_LENGTH = R_STAND + 0.55;
const TUBE = 0.055;
export const AXIS_COLORS = [COLORS.i, COLORS.j, COLORS.k] as const;

export interface Rig {
  readonly root: THREE.Group;
  readonly outer: GimbalRing;
  readonly middle: GimbalRing;
  readonly inner: GimbalRing;
  readonly body: THREE.Group;
  /** Each ring's plane normal in its own frame (outer, middle, inner), unit. */
  readonly ringNormals: readonly [THREE.Vector3, THREE.Vector3, THREE.Vector3];
  /** Each ring's radius (outer, middle, inner). */
  readonly ringRadii: readonly [number, number, number];
  /** Sets the three ring angles from the angle list (radians, in the order's list order). */
  setAngles(anglesRad: ArrayLike<number>): void;
  dispose(): void;
}

function unit(axis: number): THREE.Vector3 {
  return new THREE.Vector3(axis === 0 ? 1 : 0, axis === 1 ? 1 : 0, axis === 2 ? 1 : 0);
}

export function createRig(seq: EulerSequence, options: { axisWidthPx?: number } = {}): Rig {
  const eo = unit(seq.outer.axis);
  const em = unit(seq.middle.axis);
  const ei = unit(seq.inner.axis);
  const outerNormal = new THREE.Vector3().crossVectors(eo, em).normalize();
  const middleNormal = new THREE.Vector3().crossVectors(em, ei).normalize();
  // The inner ring holds the body by two struts perpendicular to its pivot: its plane is ⊥ e_middle.
  const innerNormal = em.clone();
  const width = options.axisWidthPx;

  const root = new THREE.Group();
  root.name = 'gimbal-rig';
  // The fork bows away from the default camera (which sits at +x, +y, +z).
  const stand = createGimbalStand({
    axis: eo,
    radius: R_STAND,
    away: new THREE.Vector3(-1, -0.8, -0.5),
    tube: 0.07,
  });
  root.add(stand.object);
  // Outer, middle, inner: each ring's shafts reach out to its parent (the stand, then the ring above).
  const ring = (
    g: { axis: number },
    pivot: THREE.Vector3,
    normal: THREE.Vector3,
    radius: number,
    parentRadius: number,
    axisOut: number,
    child?: THREE.Vector3,
  ): GimbalRing =>
    createGimbalRing({
      radius,
      tube: TUBE,
      color: AXIS_COLORS[g.axis],
      pivotAxis: pivot,
      normal,
      shaftTo: parentRadius,
      childAxis: child,
      axisLength: parentRadius + axisOut,
      axisWidthPx: width,
    });
  const outer = ring(seq.outer, eo, outerNormal, R_OUTER, R_STAND, OUTER_AXIS_LENGTH - R_STAND, em);
  const middle = ring(seq.middle, em, middleNormal, R_MIDDLE, R_OUTER, 0.35, ei);
  const inner = ring(seq.inner, ei, innerNormal, R_INNER, R_MIDDLE, 0.3);
  root.add(outer.object);
  outer.object.add(middle.object);
  middle.object.add(inner.object);

  const body = createAircraft({ length: 1.7 });
  inner.object.add(body);
  // Struts from the body to the inner ring, in the ring's plane, perpendicular to its pivot.
  const strutDir = new THREE.Vector3().crossVectors(ei, innerNormal).normalize();
  const strutMat = new THREE.MeshStandardMaterial({
    color: MATERIAL_COLORS.metal,
    roughness: 0.3,
    metalness: 0.7,
  });
  const struts: THREE.Mesh[] = [];
  for (const s of [1, -1]) {
    const len = R_INNER - 0.1;
    const strut = new THREE.Mesh(new THREE.CylinderGeometry(0.022, 0.022, len, 10), strutMat);
    toThreeQuaternion(
      shortestTurn([0, 1, 0], [s * strutDir.x, s * strutDir.y, s * strutDir.z]),
      strut.quaternion,
    );
    strut.position.copy(strutDir).multiplyScalar((s * (len + 0.1)) / 2 + s * 0.05);
    inner.object.add(strut);
    struts.push(strut);
  }

  return {
    root,
    outer,
    middle,
    inner,
    body,
    ringNormals: [outerNormal, middleNormal, innerNormal],
    ringRadii: [R_OUTER, R_MIDDLE, R_INNER],
    setAngles(a) {
      outer.setAngle(a[seq.outer.angleIndex]);
      middle.setAngle(a[1]);
      inner.setAngle(a[seq.inner.angleIndex]);
    },
    dispose() {
      disposeObject(body);
      for (const strut of struts) disposeObject(strut);
      inner.dispose();
      middle.dispose();
      outer.dispose();
      stand.dispose();
      root.removeFromParent();
    },
  };
}
