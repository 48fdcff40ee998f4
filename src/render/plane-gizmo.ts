/**
 * A plane x·n = d drawn as a translucent disc with a rim, its normal arrow, and two drag handles:
 * a sphere at the arrow's tip (tilts the normal) and a puck at the disc's centre (slides the offset d
 * along n). The gizmo only draws; the caller raycasts `handles` and turns the drag into new (n, d)
 * with `tiltFromRay` and `offsetFromRay`, which are plain geometry on the pointer's ray.
 *
 * The disc is centred on the plane's point nearest `focus` (by default the origin, i.e. d·n), so it
 * always sits where the action is. `set` allocates nothing and may run every frame.
 */
import * as THREE from 'three';
import { disposeObject } from './dispose';

export interface PlaneGizmoOptions {
  color: THREE.ColorRepresentation;
  /** Disc radius in world units. Default 2.2. */
  radius?: number;
  /** Normal arrow length. Default 1.1. */
  arrowLength?: number;
  /** Disc opacity. Default 0.2. */
  opacity?: number;
  name?: string;
}

export type PlaneHandle = 'tilt' | 'slide';

export interface PlaneGizmo {
  readonly group: THREE.Group;
  /** The meshes a pointer can grab; `userData.handle` is 'tilt' or 'slide'. */
  readonly handles: readonly THREE.Mesh[];
  /** Places the gizmo on the plane x·n = d (n a unit vector), centred nearest `focus` (default 0). */
  set(normal: ArrayLike<number>, offset: number, focus?: ArrayLike<number>): void;
  /** The disc centre in world coordinates (after the last `set`). */
  readonly centre: THREE.Vector3;
  /** The unit normal (after the last `set`). */
  readonly normal: THREE.Vector3;
  readonly arrowLength: number;
  /** Resizes the disc and its rim (world units); the handles keep their size. */
  setRadius(radius: number): void;
  /** Emphasises a handle (hover or drag), or none. */
  highlight(handle: PlaneHandle | null): void;
  /** Thicker rim and arrow for the projector theme. */
  setBold(bold: boolean): void;
  dispose(): void;
}

const _z = new THREE.Vector3(0, 0, 1);
const _v = new THREE.Vector3();
const _w = new THREE.Vector3();
const _plane = new THREE.Plane();

export function createPlaneGizmo(options: PlaneGizmoOptions): PlaneGizmo {
  const radius = options.radius ?? 2.2;
  const arrowLength = options.arrowLength ?? 1.1;
  const color = new THREE.Color(options.color);
  const group = new THREE.Group();
  group.name = options.name ?? 'plane-gizmo';

  const discMat = new THREE.MeshBasicMaterial({
    color,
    transparent: true,
    opacity: options.opacity ?? 0.2,
    side: THREE.DoubleSide,
    depthWrite: false,
    // A flat disc covers each pixel once, so one pass draws both sides as three.js's two passes
    // would; those two passes flip `side` and `needsUpdate` on every draw, which rebuilds the
    // program's parameters (kilobytes of garbage a frame while the planes move).
    forceSinglePass: true,
  });
  const disc = new THREE.Mesh(new THREE.CircleGeometry(radius, 64), discMat);
  disc.renderOrder = 1;
  group.add(disc);

  const rimMat = new THREE.MeshBasicMaterial({ color });
  // 72 segments: within 0.25 px of a circle 250 px across, a quarter fewer triangles than 96.
  const rim = new THREE.Mesh(new THREE.TorusGeometry(radius, 0.012, 6, 72), rimMat);
  group.add(rim);

  const solid = new THREE.MeshStandardMaterial({ color, roughness: 0.5 });
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.025, 0.025, arrowLength - 0.18, 12), solid);
  shaft.rotation.x = Math.PI / 2; // cylinders stand on y; the gizmo's normal is local z
  shaft.position.z = (arrowLength - 0.18) / 2;
  group.add(shaft);
  const head = new THREE.Mesh(new THREE.ConeGeometry(0.07, 0.18, 16), solid);
  head.rotation.x = Math.PI / 2;
  head.position.z = arrowLength - 0.09;
  group.add(head);

  const handleMat = new THREE.MeshStandardMaterial({ color, roughness: 0.3, emissive: 0x000000 });
  const tilt = new THREE.Mesh(new THREE.SphereGeometry(0.11, 20, 14), handleMat);
  tilt.position.z = arrowLength + 0.06;
  tilt.userData.handle = 'tilt';
  tilt.name = 'tilt-handle';
  group.add(tilt);
  const slideMat = handleMat.clone();
  // A puck rather than a ring: its centre, where the pointer naturally goes, is solid.
  const slide = new THREE.Mesh(new THREE.CylinderGeometry(0.19, 0.19, 0.07, 32), slideMat);
  slide.rotation.x = Math.PI / 2;
  slide.userData.handle = 'slide';
  slide.name = 'slide-handle';
  group.add(slide);

  const centre = new THREE.Vector3();
  const normal = new THREE.Vector3(0, 0, 1);

  return {
    group,
    handles: [tilt, slide],
    centre,
    normal,
    arrowLength,
    set(n, d, focus) {
      normal.set(n[0], n[1], n[2]);
      // The plane's point nearest `focus`: f + (d − f·n) n.
      if (focus) _v.set(focus[0], focus[1], focus[2]);
      else _v.set(0, 0, 0);
      const s = d - _v.dot(normal);
      centre.copy(_v).addScaledVector(normal, s);
      group.position.copy(centre);
      group.quaternion.setFromUnitVectors(_z, normal);
      group.updateMatrixWorld(true);
    },
    setRadius(r) {
      const k = r / radius;
      disc.scale.set(k, k, 1);
      rim.scale.set(k, k, rim.scale.z);
    },
    highlight(handle) {
      handleMat.emissive.setHex(handle === 'tilt' ? 0x555555 : 0x000000);
      slideMat.emissive.setHex(handle === 'slide' ? 0x555555 : 0x000000);
    },
    setBold(bold) {
      const k = bold ? 2.2 : 1;
      rim.scale.z = k;
      shaft.scale.set(k, 1, k);
    },
    dispose() {
      disposeObject(group);
      group.removeFromParent();
    },
  };
}

/**
 * The new unit normal when the tilt handle is dragged: the pointer ray meets the camera-facing plane
 * through the handle's grab point; the normal points from the disc centre to that point. Returns
 * false (and leaves `out`) when the ray misses or the point is the centre itself.
 */
export function tiltFromRay(
  ray: THREE.Ray,
  centre: THREE.Vector3,
  grabPoint: THREE.Vector3,
  cameraDirection: THREE.Vector3,
  out: THREE.Vector3,
): boolean {
  _plane.setFromNormalAndCoplanarPoint(cameraDirection, grabPoint);
  if (ray.intersectPlane(_plane, _w) === null) return false;
  _w.sub(centre);
  const len = _w.length();
  if (!(len > 1e-6)) return false;
  out.copy(_w).divideScalar(len);
  return true;
}

/**
 * The new offset d when the slide handle is dragged: the point of the line centre + s·n nearest the
 * pointer ray, projected on n (d = x·n). Returns NaN when the ray runs along the line.
 */
export function offsetFromRay(ray: THREE.Ray, centre: THREE.Vector3, normal: THREE.Vector3): number {
  // Closest points of two lines: ray o + t r and line c + s n.
  const r = ray.direction;
  _v.copy(ray.origin).sub(centre);
  const b = r.dot(normal);
  const denom = 1 - b * b;
  if (denom < 1e-6) return Number.NaN;
  const s = (_v.dot(normal) - b * _v.dot(r)) / denom;
  _w.copy(centre).addScaledVector(normal, s);
  return _w.dot(normal);
}
