/**
 * The project's chiral body: a block letter F standing in the xz-plane (k up) with a nose that sticks
 * out of its front face (+y). The F alone would be its own mirror image in 3D (its mid-plane is a
 * plane of symmetry); the nose breaks that, so any reflection of this body is visibly "the other
 * hand" and no rotation can undo it. Every scene reuses it.
 */
import * as THREE from 'three';
import { COLORS } from './colors';
import { mergeChildrenByMaterial } from './merge';
import { markBody } from './theme-shades';

export interface ChiralBodyOptions {
  color?: THREE.ColorRepresentation;
  accent?: THREE.ColorRepresentation;
  opacity?: number;
  /** Overall size: the F is `scale` units tall. Default 1.4. */
  scale?: number;
  wireframe?: boolean;
  /**
   * Keep the four pieces (three boxes and the nose) as meshes of their own, for code that reads
   * each one (an outline's edges, points sampled on the surface). By default they are drawn as one
   * mesh per material (src/render/merge.ts).
   */
  pieces?: boolean;
}

/** Boxes of the F, as [centre x, y, z, size x, y, z] in units of the letter's height (1). */
const F_BOXES: readonly (readonly number[])[] = [
  [-0.2, 0, 0, 0.2, 0.16, 1.0], // stem
  [0.1, 0, 0.4, 0.4, 0.16, 0.2], // top bar
  [0.02, 0, 0.02, 0.24, 0.16, 0.18], // middle bar
];

/**
 * Points on the body (in its own frame, letter height 1 scaled by `scale`) for scenes that trace a
 * point of the body (helices, point clouds): the tip of the top bar and the tip of the nose.
 */
export function chiralBodyMarkers(scale = 1.4): {
  barTip: [number, number, number];
  noseTip: [number, number, number];
} {
  return { barTip: [0.3 * scale, 0, 0.4 * scale], noseTip: [0.1 * scale, 0.36 * scale, 0.4 * scale] };
}

export function createChiralBody(options: ChiralBodyOptions = {}): THREE.Group {
  const scale = options.scale ?? 1.4;
  const opacity = options.opacity ?? 1;
  const transparent = opacity < 1;
  // Bodies in any token's hue (slerp's three) glow on dark themes as the body's grey does.
  const material = markBody(
    new THREE.MeshStandardMaterial({
      color: options.color ?? COLORS.body,
      roughness: 0.55,
      metalness: 0.05,
      transparent,
      opacity,
      depthWrite: !transparent,
      wireframe: options.wireframe ?? false,
    }),
  );
  const accent = markBody(
    new THREE.MeshStandardMaterial({
      color: options.accent ?? COLORS.bodyAccent,
      roughness: 0.45,
      transparent,
      opacity,
      depthWrite: !transparent,
      wireframe: options.wireframe ?? false,
    }),
  );
  const group = new THREE.Group();
  group.name = 'chiral-body';
  for (const [x, y, z, sx, sy, sz] of F_BOXES) {
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(sx * scale, sy * scale, sz * scale), material);
    mesh.position.set(x * scale, y * scale, z * scale);
    group.add(mesh);
  }
  // The nose: a cone (its axis is +y already) on the front face of the top bar.
  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.09 * scale, 0.28 * scale, 20), accent);
  nose.position.set(0.1 * scale, 0.22 * scale, 0.4 * scale);
  nose.name = 'nose';
  group.add(nose);
  return options.pieces ? group : mergeChildrenByMaterial(group);
}
