/** drawWithoutCulling: every object under the root, however deep and whenever added, is drawn uncut. */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { drawWithoutCulling } from '../../src/render/culling';

describe('drawWithoutCulling', () => {
  it('turns frustum culling off on every object under the root, added later too', () => {
    const root = new THREE.Scene();
    const group = new THREE.Group();
    const deep = new THREE.Mesh(new THREE.BoxGeometry(), new THREE.MeshBasicMaterial());
    group.add(deep);
    root.add(group, new THREE.Line(), new THREE.Points());
    expect(deep.frustumCulled).toBe(true);
    drawWithoutCulling(root);
    const all: THREE.Object3D[] = [];
    root.traverse((o) => all.push(o));
    expect(all.length).toBe(5);
    for (const o of all) expect(o.frustumCulled).toBe(false);

    const later = new THREE.Mesh();
    deep.add(later);
    expect(later.frustumCulled).toBe(true);
    drawWithoutCulling(root);
    expect(later.frustumCulled).toBe(false);
  });

  it('draws an object the frustum test would have cut', () => {
    const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 10);
    camera.updateMatrixWorld();
    const frustum = new THREE.Frustum().setFromProjectionMatrix(
      new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse),
    );
    const behind = new THREE.Mesh(new THREE.BoxGeometry(0.1, 0.1, 0.1));
    behind.position.set(0, 0, 5); // behind the camera, which looks down −z
    behind.updateMatrixWorld();
    expect(frustum.intersectsObject(behind)).toBe(false);
    drawWithoutCulling(behind);
    expect(behind.frustumCulled).toBe(false); // WebGLRenderer projects an object with frustumCulled false without the test
  });
});
