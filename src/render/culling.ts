/**
 * No frustum culling. Before each render three.js tests every drawn object's bounding sphere
 * against the camera's frustum (`intersectsObject`: the sphere moved by the object's matrix, its
 * largest scale, six plane distances). The scenes frame their figures to be in view, so the test
 * culls nothing, and in a motion of a few seconds it runs in V8's first tiers, where each of its
 * numbers is a new heap number: 5.6 kB a frame of the gimbal's sweep and 9.5 kB of the Möbius map
 * (`npm run bench:frames --profiles`). An object drawn outside the view costs its vertices only.
 * The viewport calls `drawWithoutCulling` on its scene before each render, so objects added at any
 * time are covered; it allocates nothing (one callback, made once).
 */
import type * as THREE from 'three';

function noCull(o: THREE.Object3D): void {
  if (o.frustumCulled) o.frustumCulled = false;
}

/** Turns off frustum culling on every object under `root`. */
export function drawWithoutCulling(root: THREE.Object3D): void {
  root.traverse(noCull);
}
