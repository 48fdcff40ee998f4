/**
 * Rigid parts of one material drawn as one mesh. Each object drawn costs three.js its own work every
 * frame (its matrices, normal matrix, culling test, uniforms and draw call), and on software WebGL
 * a draw of its own: a body built from primitives (a gimbal ring is a tube, two collars, two shafts
 * and two housings; the aircraft eight pieces in three materials) is drawn once per material.
 */
import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

/**
 * `parts` (meshes placed by their own position, rotation and scale, none of them in the scene) as
 * one mesh of `material`: their geometries moved to where they sit, then merged (three.js's
 * mergeGeometries). The parts' geometries are used up (moved in place, then disposed).
 */
export function mergedMesh(parts: readonly THREE.Mesh[], material: THREE.Material, name = ''): THREE.Mesh {
  const placed = parts.map((m) => {
    m.updateMatrix();
    return m.geometry.applyMatrix4(m.matrix);
  });
  const mesh = new THREE.Mesh(mergeGeometries(placed), material);
  mesh.name = name;
  for (const g of placed) g.dispose();
  return mesh;
}

/**
 * Replaces `group`'s mesh children by one mesh per material (in the order each material first
 * appears; other children stay). Returns `group`.
 */
export function mergeChildrenByMaterial(group: THREE.Group): THREE.Group {
  const byMaterial = new Map<THREE.Material, THREE.Mesh[]>();
  for (const c of [...group.children]) {
    const m = c as THREE.Mesh;
    if (!m.isMesh || Array.isArray(m.material) || m.children.length > 0) continue;
    const list = byMaterial.get(m.material) ?? [];
    list.push(m);
    byMaterial.set(m.material, list);
    group.remove(m);
  }
  for (const [material, parts] of byMaterial) group.add(mergedMesh(parts, material, `${group.name}-part`));
  return group;
}
