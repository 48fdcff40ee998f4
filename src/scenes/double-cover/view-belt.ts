/**
 * Dirac's belt (three.js): a strip of quads hanging from the wall (at the origin of its parent)
 * down to the body, its framing the path F(s) of `beltCurve` (src/math/double-cover). The strip is
 * made once; `update` rewrites its positions and normals in place (no allocation).
 */
import * as THREE from 'three';
import type { Vec3 } from '../../math';
import { BELT_SAMPLE_STRIDE, beltCurve, type BeltBasis } from '../../math/double-cover';
import { MATERIAL_COLORS } from '../../render/colors';
import { fillBeltStrip } from './model-paths';

const BELT_WIDTH = 0.55;
const BELT_SAMPLES = 96;
/** How much the belt's centre line follows its frames (see beltCurve); 1 is "as the frames say". */
const BELT_BEND = 1.6;
/** The belt hangs down from the wall; its front face, (0, 0, −1) × (1, 0, 0) = −y, looks at the camera. */
const BELT_BASIS: BeltBasis = { along: [0, 0, -1], across: [1, 0, 0] };

export interface Belt {
  /** The front (banded) and back (brown) faces. */
  readonly object: THREE.Group;
  /** The belt of the rotation by angleRad about u, the belt trick at progress tau (w ⊥ u its tilt). */
  update(u: Vec3, w: Vec3, angleRad: number, tau: number): void;
}

export function createBelt(length: number): Belt {
  const vertices = 2 * (BELT_SAMPLES + 1);
  const positions = new Float32Array(3 * vertices);
  const normals = new Float32Array(3 * vertices);
  const colors = new Float32Array(3 * vertices);
  const samples = new Float64Array(BELT_SAMPLE_STRIDE * (BELT_SAMPLES + 1));
  const index: number[] = [];
  for (let i = 0; i < BELT_SAMPLES; i++) {
    const a = 2 * i;
    index.push(a, a + 2, a + 1, a + 1, a + 2, a + 3);
  }
  // Bands across the front face (a second cue beside its colour): the twist is easy to count.
  const bandA = new THREE.Color(MATERIAL_COLORS.beltFront);
  const bandB = new THREE.Color(MATERIAL_COLORS.beltBand);
  for (let i = 0; i <= BELT_SAMPLES; i++) {
    const c = Math.floor(i / 8) % 2 === 0 ? bandA : bandB;
    for (let e = 0; e < 2; e++) c.toArray(colors, 3 * (2 * i + e));
  }
  const geometry = new THREE.BufferGeometry();
  const posAttr = new THREE.BufferAttribute(positions, 3);
  const normAttr = new THREE.BufferAttribute(normals, 3);
  posAttr.setUsage(THREE.DynamicDrawUsage);
  normAttr.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', posAttr);
  geometry.setAttribute('normal', normAttr);
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  geometry.setIndex(index);
  const front = new THREE.Mesh(
    geometry,
    new THREE.MeshStandardMaterial({ vertexColors: true, side: THREE.FrontSide, roughness: 0.6 }),
  );
  const back = new THREE.Mesh(
    geometry,
    new THREE.MeshStandardMaterial({ color: MATERIAL_COLORS.beltBack, side: THREE.BackSide, roughness: 0.6 }),
  );
  // The strip is rewritten in place, so a stale bounding sphere would cull it: never cull.
  front.frustumCulled = false;
  back.frustumCulled = false;
  front.name = 'belt-front';
  back.name = 'belt-back';
  const object = new THREE.Group();
  object.add(front, back);

  return {
    object,
    update(u, w, angleRad, tau) {
      beltCurve(u, w, angleRad, tau, BELT_BASIS, BELT_SAMPLES, BELT_BEND, samples);
      fillBeltStrip(samples, BELT_SAMPLES, length, BELT_WIDTH, positions, normals);
      posAttr.needsUpdate = true;
      normAttr.needsUpdate = true;
    },
  };
}
