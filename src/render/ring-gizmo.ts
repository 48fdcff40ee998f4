/**
 * A gimbal ring that looks like a machined part: a torus with two shafts on its pivot axis (the
 * shafts it turns on, reaching out to its parent's bearings), two bearing housings where its own
 * child's shafts enter, and its pivot axis drawn as a thick line (thick-segments.ts, width in CSS pixels, dashed
 * until highlighted, so the highlight has a second cue besides colour). `object` turns about
 * `pivotAxis` with `setAngle`; the child goes into `object`. Also `createGimbalStand`, the fixed fork
 * that holds an outer ring. Used by the gimbal scene; any scene that needs a ring may reuse it.
 */
import * as THREE from 'three';
import type { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { COLORS, MATERIAL_COLORS } from './colors';
import { disposeObject } from './dispose';
import { mergedMesh } from './merge';
import { lineMaterial } from './polyline';
import { fixedThickSegments } from './thick-segments';

export interface GimbalRingOptions {
  /** Centre-line radius of the torus. */
  radius: number;
  /** Tube radius of the torus. */
  tube: number;
  color: THREE.ColorRepresentation;
  /** Unit axis the ring turns about, in its parent's frame (it is fixed by the ring's own turning). */
  pivotAxis: THREE.Vector3;
  /** Unit normal of the ring's plane (perpendicular to `pivotAxis`). */
  normal: THREE.Vector3;
  /** The parent's radius: the shafts reach from this ring out to there. Default radius + 0.25. */
  shaftTo?: number;
  /** Unit axis (in this ring's frame, in its plane) where a child ring is pivoted: bearing housings go there. */
  childAxis?: THREE.Vector3;
  /** Half length of the drawn pivot axis line. Default radius + 0.6. */
  axisLength?: number;
  /** Axis line width in CSS pixels. Default 2.5. */
  axisWidthPx?: number;
}

export interface GimbalRing {
  /** Turns about `pivotAxis`; add the child here. */
  readonly object: THREE.Group;
  /** Sets the ring's angle (radians) about its pivot axis. */
  setAngle(angleRad: number): void;
  /** Glow and a solid, thicker axis line (aligned axes at the lock). */
  setHighlight(on: boolean): void;
  setAxisWidth(px: number): void;
  setAxisVisible(visible: boolean): void;
  dispose(): void;
}

const UP = new THREE.Vector3(0, 1, 0);
const Z = new THREE.Vector3(0, 0, 1);
const METAL = MATERIAL_COLORS.metal;

function cylinderAlong(
  axis: THREE.Vector3,
  from: number,
  to: number,
  radius: number,
  material: THREE.Material,
): THREE.Mesh {
  const len = Math.abs(to - from);
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, len, 20), material);
  mesh.quaternion.setFromUnitVectors(UP, axis);
  mesh.position.copy(axis).multiplyScalar((from + to) / 2);
  return mesh;
}

function axisLine(
  axis: THREE.Vector3,
  half: number,
  color: THREE.ColorRepresentation,
  widthPx: number,
): { line: THREE.Mesh; material: LineMaterial } {
  const material = lineMaterial({ color, widthPx, dashed: true, dashSize: 0.14, gapSize: 0.1 });
  const ends = [-axis.x * half, -axis.y * half, -axis.z * half, axis.x * half, axis.y * half, axis.z * half];
  // Dashed: no caps (its shader discards them anyway).
  const segments = fixedThickSegments(ends, material, { caps: false, dashed: true });
  return { line: segments.object, material };
}

/**
 * The ring's tube: 8 facets round it and 72 along it, 1,152 triangles. A ring 250 px in radius is
 * then within 0.25 px of a circle, and a tube 10 px thick within 0.4 px of round (the side-by-side
 * screenshots at 1920x1080 differ in 5 pixels of 2 million). Software WebGL pays for every triangle
 * each frame: a ring of 12 × 96 cost about 5 ms of the gimbal's render, and 18 × 120 more.
 */
const RING_RADIAL_SEGMENTS = 8;
const RING_TUBULAR_SEGMENTS = 72;

export function createGimbalRing(options: GimbalRingOptions): GimbalRing {
  const { radius, tube, pivotAxis, normal } = options;
  const pivot = pivotAxis.clone().normalize();
  const object = new THREE.Group();
  object.name = 'gimbal-ring';
  const color = new THREE.Color(options.color);
  const ringMaterial = new THREE.MeshStandardMaterial({ color, roughness: 0.35, metalness: 0.35 });
  const metal = new THREE.MeshStandardMaterial({ color: METAL, roughness: 0.3, metalness: 0.7 });

  const torus = new THREE.Mesh(
    new THREE.TorusGeometry(radius, tube, RING_RADIAL_SEGMENTS, RING_TUBULAR_SEGMENTS),
    ringMaterial,
  );
  torus.quaternion.setFromUnitVectors(Z, normal.clone().normalize());
  const ringParts: THREE.Mesh[] = [torus];
  const metalParts: THREE.Mesh[] = [];

  // The shafts this ring turns on, out to the parent's bearings, with a collar at the ring.
  const shaftTo = options.shaftTo ?? radius + 0.25;
  for (const s of [1, -1]) {
    const dir = pivot.clone().multiplyScalar(s);
    metalParts.push(cylinderAlong(dir, radius, shaftTo, tube * 0.45, metal));
    ringParts.push(cylinderAlong(dir, radius - tube * 1.2, radius + tube * 1.2, tube * 1.35, ringMaterial));
  }
  // Bearing housings where the child's shafts enter.
  if (options.childAxis) {
    const c = options.childAxis.clone().normalize();
    for (const s of [1, -1]) {
      const dir = c.clone().multiplyScalar(s);
      metalParts.push(cylinderAlong(dir, radius - tube * 1.6, radius + tube * 1.6, tube * 1.75, metal));
    }
  }
  const width = options.axisWidthPx ?? 2.5;
  const ax = axisLine(pivot, options.axisLength ?? radius + 0.6, color, width);
  /** The ring's own parts (a child ring or body added to `object` is its owner's to dispose). */
  const parts = [
    mergedMesh(ringParts, ringMaterial, 'gimbal-ring-tube'),
    mergedMesh(metalParts, metal, 'gimbal-ring-metal'),
    ax.line,
  ];
  object.add(...parts);
  let axisWidth = width;
  let highlighted = false;

  const apply = (): void => {
    ax.material.dashed = !highlighted;
    ax.material.linewidth = highlighted ? axisWidth * 2 : axisWidth;
    ax.material.color.set(highlighted ? COLORS.lock : color);
    if (highlighted) ringMaterial.emissive.copy(color);
    else ringMaterial.emissive.setScalar(0);
    ringMaterial.emissiveIntensity = highlighted ? 0.45 : 0;
    ax.material.needsUpdate = true;
  };

  return {
    object,
    setAngle(angleRad) {
      object.quaternion.setFromAxisAngle(pivot, angleRad);
    },
    setHighlight(on) {
      if (on === highlighted) return;
      highlighted = on;
      apply();
    },
    setAxisWidth(px) {
      axisWidth = px;
      apply();
    },
    setAxisVisible(visible) {
      ax.line.visible = visible;
    },
    dispose() {
      for (const part of parts) disposeObject(part);
      object.removeFromParent();
    },
  };
}

export interface GimbalStandOptions {
  /** Unit axis of the outer ring (fixed). */
  axis: THREE.Vector3;
  /** Radius at which the outer ring's shafts meet the stand's bearings. */
  radius: number;
  /** Unit direction (perpendicular to `axis`) the fork bows towards, away from the viewer. */
  away: THREE.Vector3;
  tube: number;
}

/**
 * The fixed fork holding the outer ring: a half ring from one bearing to the other, bowing towards
 * `away`, with a bearing housing at each end. It does not move.
 */
export function createGimbalStand(options: GimbalStandOptions): { object: THREE.Group; dispose(): void } {
  const { axis, radius, tube } = options;
  const a = axis.clone().normalize();
  const f = options.away.clone().addScaledVector(a, -options.away.dot(a)).normalize();
  const object = new THREE.Group();
  object.name = 'gimbal-stand';
  const metal = new THREE.MeshStandardMaterial({
    color: MATERIAL_COLORS.darkMetal,
    roughness: 0.45,
    metalness: 0.6,
  });
  // TorusGeometry's arc starts at +X and turns towards +Y: with the basis X → axis, Y → away the arc
  // runs from +axis through `away` to −axis.
  const arc = new THREE.Mesh(new THREE.TorusGeometry(radius, tube, 8, 36, Math.PI), metal);
  const basis = new THREE.Matrix4().makeBasis(a, f, new THREE.Vector3().crossVectors(a, f));
  arc.quaternion.setFromRotationMatrix(basis);
  const parts: THREE.Mesh[] = [arc];
  for (const s of [1, -1]) {
    const dir = a.clone().multiplyScalar(s);
    parts.push(cylinderAlong(dir, radius - tube * 1.8, radius + tube * 1.8, tube * 1.6, metal));
  }
  object.add(mergedMesh(parts, metal, 'gimbal-stand-metal'));
  return {
    object,
    dispose() {
      disposeObject(object);
      object.removeFromParent();
    },
  };
}
