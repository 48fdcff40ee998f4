/**
 * Where the label layer's (src/render/labels.ts) bodies fall on screen: each body labels keep clear
 * of is rigid, so its box is taken once in its own frame (`localBounds`) and each frame only the
 * box's 8 corners are moved and projected (`projectObstacles`). No allocation per frame.
 */
import * as THREE from 'three';

const _v = new THREE.Vector3();
const _m = new THREE.Matrix4();
const _inv = new THREE.Matrix4();
const _part = new THREE.Box3();

/** The size of the element the labels are laid over (px), kept by the layer's ResizeObserver. */
export interface LayerSize {
  width: number;
  height: number;
}

/**
 * The screen boxes (x0, y0, x1, y1, px) of the visible bodies labels keep clear of, into `out`
 * (grown when too short; returned with their count in `count`): each body's own box (taken once,
 * into `boxes`) has its 8 corners moved and projected. No allocation once the boxes are taken.
 */
export function projectObstacles(
  bodies: readonly THREE.Object3D[],
  boxes: (THREE.Box3 | null)[],
  camera: THREE.Camera,
  size: LayerSize,
  out: { boxes: Float64Array; count: number },
): void {
  if (out.boxes.length < bodies.length * 4) out.boxes = new Float64Array(bodies.length * 8);
  const obstacles = out.boxes;
  let n = 0;
  for (let k = 0; k < bodies.length; k++) {
    const o = bodies[k];
    if (!reallyVisible(o)) continue;
    const box = (boxes[k] ??= localBounds(o, new THREE.Box3()));
    if (box.isEmpty()) continue;
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    for (let c = 0; c < 8; c++) {
      _v.set(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z);
      _v.applyMatrix4(o.matrixWorld);
      _v.project(camera);
      const sx = (_v.x * 0.5 + 0.5) * size.width;
      const sy = (-_v.y * 0.5 + 0.5) * size.height;
      if (sx < x0) x0 = sx;
      if (sx > x1) x1 = sx;
      if (sy < y0) y0 = sy;
      if (sy > y1) y1 = sy;
    }
    obstacles[n * 4] = x0;
    obstacles[n * 4 + 1] = y0;
    obstacles[n * 4 + 2] = x1;
    obstacles[n * 4 + 3] = y1;
    n++;
  }
  out.count = n;
}

/**
 * The box of `o`'s geometry (its meshes', lines' and points' bounding boxes, as Box3.setFromObject
 * takes them) in `o`'s own frame, written into `out`. The layer takes it once for each body it keeps
 * labels off: a body is rigid, so each frame only the box's 8 corners are moved and projected, not
 * every part's box. Empty when `o` has no geometry.
 */
export function localBounds(o: THREE.Object3D, out: THREE.Box3): THREE.Box3 {
  out.makeEmpty();
  o.updateWorldMatrix(true, true);
  _inv.copy(o.matrixWorld).invert();
  o.traverse((c) => {
    const g = (c as Partial<THREE.Mesh>).geometry;
    if (!g) return;
    if (!g.boundingBox) g.computeBoundingBox();
    if (!g.boundingBox || g.boundingBox.isEmpty()) return;
    out.union(_part.copy(g.boundingBox).applyMatrix4(_m.multiplyMatrices(_inv, c.matrixWorld)));
  });
  return out;
}

/** Whether an object and all its ancestors are visible. */
export function reallyVisible(o: THREE.Object3D | null): boolean {
  for (let a = o; a; a = a.parent) if (!a.visible) return false;
  return true;
}
