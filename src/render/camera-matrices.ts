/**
 * A camera whose world matrix (and its inverse, the view matrix) is recomputed only when it moved.
 * three.js's renderer calls `camera.updateMatrixWorld()` before every render: for a camera that is a
 * compose, a decompose and a 4x4 inverse, once a frame per camera. Code called that rarely stays in
 * V8's first tiers through a motion of a few seconds, where every arithmetic result is a new heap
 * number: 2.7 to 3.7 kB a frame in every animated step of `npm run bench:frames` (with `--profiles`),
 * for a camera that, while a figure animates, does not move.
 *
 * `updateOnlyWhenMoved(camera)` gives the camera its own `updateMatrixWorld`: it does the work as
 * three.js does when it is asked with `force`, when `matrixWorldNeedsUpdate` is set, when the camera
 * has a parent or keeps its matrix by hand (`matrixAutoUpdate` false), or when its position,
 * quaternion or scale differ from what they were at its last update; otherwise it returns. Every
 * other way of reading the camera (updateWorldMatrix, lookAt, getWorldPosition) is three.js's own.
 */
import type * as THREE from 'three';

/** Position (3), quaternion (4) and scale (3) at the last update; NaN: none yet. */
type Pose = Float64Array;

function stillAt(c: THREE.Object3D, last: Pose): boolean {
  const p = c.position;
  const q = c.quaternion;
  const s = c.scale;
  return (
    p.x === last[0] &&
    p.y === last[1] &&
    p.z === last[2] &&
    q.x === last[3] &&
    q.y === last[4] &&
    q.z === last[5] &&
    q.w === last[6] &&
    s.x === last[7] &&
    s.y === last[8] &&
    s.z === last[9]
  );
}

function keep(c: THREE.Object3D, last: Pose): void {
  last[0] = c.position.x;
  last[1] = c.position.y;
  last[2] = c.position.z;
  last[3] = c.quaternion.x;
  last[4] = c.quaternion.y;
  last[5] = c.quaternion.z;
  last[6] = c.quaternion.w;
  last[7] = c.scale.x;
  last[8] = c.scale.y;
  last[9] = c.scale.z;
}

/** Makes `camera.updateMatrixWorld()` skip its work while the camera has not moved; returns the camera. */
export function updateOnlyWhenMoved<C extends THREE.Camera>(camera: C): C {
  const last: Pose = new Float64Array(10).fill(NaN);
  const update = camera.updateMatrixWorld;
  camera.updateMatrixWorld = function updateMatrixWorldWhenMoved(this: C, force?: boolean): void {
    if (
      !force &&
      !this.matrixWorldNeedsUpdate &&
      this.matrixAutoUpdate &&
      this.parent === null &&
      stillAt(this, last)
    )
      return;
    update.call(this, force);
    keep(this, last);
  };
  return camera;
}
