/**
 * The point cloud of the `slerp` view: deterministic points on the chiral body's surface (three.js
 * geometry, no DOM), pushed out a little so that they sit on top of it, moved each frame by
 * x ↦ q_t x q̄_t (src/math `rotatePoints` into the Points geometry's own Float32Array). Built once
 * at mount.
 */
import * as THREE from 'three';
import { rotatePoints, type Quat } from '../../math';
import { createChiralBody } from '../../render/chiral-body';
import { THEME_VIEW, type ThemeName } from '../../render/colors';
import { disposeObject } from '../../render/dispose';

/** Points in the cloud on the SLERP body. */
export const CLOUD_POINTS = 260;

interface Triangle {
  a: THREE.Vector3;
  b: THREE.Vector3;
  c: THREE.Vector3;
  n: THREE.Vector3;
  area: number;
}

/** `count` points (x, y, z flat) on the body's surface, the same on every load (tests, screenshots). */
export function sampleBodySurface(count: number): Float64Array {
  const src = createChiralBody({ pieces: true });
  src.updateMatrixWorld(true);
  const tris: Triangle[] = [];
  const ab = new THREE.Vector3();
  const ac = new THREE.Vector3();
  src.traverse((obj) => {
    const mesh = obj as THREE.Mesh;
    if (!mesh.isMesh) return;
    const geo = mesh.geometry.index ? mesh.geometry.toNonIndexed() : mesh.geometry;
    const pos = geo.getAttribute('position');
    for (let i = 0; i + 2 < pos.count; i += 3) {
      const a = new THREE.Vector3().fromBufferAttribute(pos, i).applyMatrix4(mesh.matrixWorld);
      const b = new THREE.Vector3().fromBufferAttribute(pos, i + 1).applyMatrix4(mesh.matrixWorld);
      const c = new THREE.Vector3().fromBufferAttribute(pos, i + 2).applyMatrix4(mesh.matrixWorld);
      const n = new THREE.Vector3().crossVectors(ab.subVectors(b, a), ac.subVectors(c, a));
      const area = n.length() / 2;
      if (area > 1e-9) tris.push({ a, b, c, n: n.normalize(), area });
    }
    if (geo !== mesh.geometry) geo.dispose();
  });
  disposeObject(src);
  const total = tris.reduce((s, t) => s + t.area, 0);
  // A small linear congruential generator: the same cloud on every load.
  let seed = 12345;
  const rand = (): number => {
    seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
    return seed / 4294967296;
  };
  const out = new Float64Array(count * 3);
  const p = new THREE.Vector3();
  for (let k = 0; k < count; k++) {
    let r = rand() * total;
    let tri = tris[tris.length - 1];
    for (const t of tris) {
      r -= t.area;
      if (r <= 0) {
        tri = t;
        break;
      }
    }
    let u = rand();
    let v = rand();
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    p.copy(tri.a)
      .addScaledVector(ab.subVectors(tri.b, tri.a), u)
      .addScaledVector(ac.subVectors(tri.c, tri.a), v)
      .addScaledVector(tri.n, 0.018);
    out[3 * k] = p.x;
    out[3 * k + 1] = p.y;
    out[3 * k + 2] = p.z;
  }
  return out;
}

/**
 * The cloud as three.js Points (to be added to the SLERP body's anchor; disposed with it). Its
 * orientation is set per frame without allocation.
 */
export function createCloud() {
  const base = sampleBodySurface(CLOUD_POINTS);
  const positions = new Float32Array(CLOUD_POINTS * 3);
  const geometry = new THREE.BufferGeometry();
  const attr = new THREE.BufferAttribute(positions, 3);
  attr.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', attr);
  geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), 1.6);
  const material = new THREE.PointsMaterial({ size: 4, sizeAttenuation: false });
  const points = new THREE.Points(geometry, material);
  points.name = 'slerp-cloud';
  return {
    points,
    /** Every point turned by x ↦ q x q̄ (q unit). Allocation-free. */
    setOrientation(q: Quat): void {
      rotatePoints(q, base, positions, CLOUD_POINTS);
      attr.needsUpdate = true;
    },
    setTheme(th: ThemeName): void {
      material.color.set(THEME_VIEW[th].text);
      material.size = th === 'projector' ? 5 : 3.5;
    },
  };
}
