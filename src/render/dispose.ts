/**
 * The one way the lab lets go of three.js objects: everything a scene, a gizmo or the viewport built
 * is disposed through `disposeObject` (three.js frees no GPU memory on its own).
 */
import * as THREE from 'three';

/** Disposes the geometries, materials and textures under `root` (three.js does not do it for us). */
export function disposeObject(root: THREE.Object3D): void {
  root.traverse((obj) => {
    const mesh = obj as Partial<THREE.Mesh>;
    mesh.geometry?.dispose();
    const mat = mesh.material;
    const mats = Array.isArray(mat) ? mat : mat ? [mat] : [];
    for (const m of mats) {
      for (const value of Object.values(m)) if (value instanceof THREE.Texture) value.dispose();
      m.dispose();
    }
  });
}
