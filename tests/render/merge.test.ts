/**
 * src/render/merge.ts: rigid parts of one material drawn as one mesh. The merged mesh holds every
 * part's vertices where the part put them (its position, rotation and scale applied), its normals
 * turned with it and its triangles; mergeChildrenByMaterial leaves one mesh per material.
 */
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { mergeChildrenByMaterial, mergedMesh } from '../../src/render/merge';

const num = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });
const placement = fc.record({
  at: fc.tuple(num(-3, 3), num(-3, 3), num(-3, 3)),
  turn: fc.tuple(num(-Math.PI, Math.PI), num(-Math.PI, Math.PI), num(-Math.PI, Math.PI)),
  scale: num(0.2, 2),
  kind: fc.constantFrom('box', 'cylinder', 'torus'),
});

type Placement = { at: number[]; turn: number[]; scale: number; kind: string };

function part(p: Placement, material: THREE.Material): THREE.Mesh {
  const g =
    p.kind === 'box'
      ? new THREE.BoxGeometry(0.4, 0.7, 0.2)
      : p.kind === 'cylinder'
        ? new THREE.CylinderGeometry(0.1, 0.1, 0.8, 10)
        : new THREE.TorusGeometry(1, 0.05, 6, 24);
  const m = new THREE.Mesh(g, material);
  m.position.set(p.at[0], p.at[1], p.at[2]);
  m.rotation.set(p.turn[0], p.turn[1], p.turn[2]);
  m.scale.setScalar(p.scale);
  return m;
}

describe('mergedMesh', () => {
  it("holds each part's vertices, normals and triangles where the part put them", () => {
    fc.assert(
      fc.property(fc.array(placement, { minLength: 1, maxLength: 4 }), (ps) => {
        const material = new THREE.MeshStandardMaterial();
        const parts = ps.map((p) => part(p, material));
        // Expected: each part's vertices through its own matrix (three.js's Vector3.applyMatrix4),
        // its normals through the normal matrix, its triangles offset by the vertices before it.
        const want: number[] = [];
        const wantN: number[] = [];
        const wantIndex: number[] = [];
        for (const m of parts) {
          m.updateMatrix();
          const nm = new THREE.Matrix3().getNormalMatrix(m.matrix);
          const pos = m.geometry.getAttribute('position');
          const nor = m.geometry.getAttribute('normal');
          const base = want.length / 3;
          for (let i = 0; i < pos.count; i++) {
            want.push(...new THREE.Vector3().fromBufferAttribute(pos, i).applyMatrix4(m.matrix).toArray());
            wantN.push(
              ...new THREE.Vector3().fromBufferAttribute(nor, i).applyMatrix3(nm).normalize().toArray(),
            );
          }
          for (const k of m.geometry.getIndex()!.array) wantIndex.push(base + k);
        }
        const mesh = mergedMesh(parts, material, 'merged');
        expect(mesh.material).toBe(material);
        expect(mesh.name).toBe('merged');
        const got = mesh.geometry.getAttribute('position').array;
        const gotN = mesh.geometry.getAttribute('normal').array;
        expect(got.length).toBe(want.length);
        for (let i = 0; i < want.length; i++) {
          expect(got[i]).toBeCloseTo(want[i], 4);
          expect(gotN[i]).toBeCloseTo(wantN[i], 4);
        }
        expect(Array.from(mesh.geometry.getIndex()!.array)).toEqual(wantIndex);
      }),
      { numRuns: 60 },
    );
  });
});

describe('mergeChildrenByMaterial', () => {
  it('leaves one mesh per material, with all their triangles, and the other children alone', () => {
    const a = new THREE.MeshStandardMaterial();
    const b = new THREE.MeshStandardMaterial();
    const g = new THREE.Group();
    g.name = 'body';
    const pa = [0, 1, 2].map((k) => part({ at: [k, 0, 0], turn: [0, k, 0], scale: 1, kind: 'box' }, a));
    const pb = [part({ at: [0, 2, 0], turn: [0, 0, 0], scale: 1, kind: 'torus' }, b)];
    const other = new THREE.Object3D();
    const triangles = (ms: THREE.Mesh[]) => ms.reduce((n, m) => n + m.geometry.getIndex()!.count / 3, 0);
    const want = triangles([...pa, ...pb]);
    g.add(pa[0], pb[0], other, pa[1], pa[2]);
    mergeChildrenByMaterial(g);
    const meshes = g.children.filter((c): c is THREE.Mesh => (c as THREE.Mesh).isMesh);
    expect(meshes.map((m) => m.material)).toEqual([a, b]);
    expect(triangles(meshes)).toBe(want);
    expect(g.children).toContain(other);
    // The parts' world box is the merged meshes' box.
    const box = new THREE.Box3().setFromObject(g);
    const ref = new THREE.Group();
    ref.add(
      ...[0, 1, 2].map((k) => part({ at: [k, 0, 0], turn: [0, k, 0], scale: 1, kind: 'box' }, a)),
      part({ at: [0, 2, 0], turn: [0, 0, 0], scale: 1, kind: 'torus' }, b),
    );
    const refBox = new THREE.Box3().setFromObject(ref);
    expect(box.min.distanceTo(refBox.min)).toBeLessThan(1e-5);
    expect(box.max.distanceTo(refBox.max)).toBeLessThan(1e-5);
  });
});
