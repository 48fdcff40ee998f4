/**
 * The label layer keeps labels off a body through the body's box in its own frame (localBounds),
 * taken once, whose 8 corners it moves with the body each frame. Checked against three.js's own
 * Box3.setFromObject (the layer's earlier per-frame box) and against every vertex of the body.
 */
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { localBounds } from '../../src/render/labels-screen';

const finite = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });
const vec = (r: number) => fc.tuple(finite(-r, r), finite(-r, r), finite(-r, r));
const unitQuat = fc
  .tuple(finite(-1, 1), finite(-1, 1), finite(-1, 1), finite(-1, 1))
  .filter(([x, y, z, w]) => x * x + y * y + z * z + w * w > 0.01)
  .map(([x, y, z, w]) => new THREE.Quaternion(x, y, z, w).normalize());
const part = fc.record({
  size: vec(2).map(([a, b, c]) => [Math.abs(a) + 0.05, Math.abs(b) + 0.05, Math.abs(c) + 0.05]),
  at: vec(3),
  turn: unitQuat,
  nested: fc.boolean(),
});

/** A rigid body: parts (boxes, turned and moved, some inside another part) under one group. */
function body(
  parts: { size: number[]; at: number[]; turn: THREE.Quaternion; nested: boolean }[],
): THREE.Group {
  const g = new THREE.Group();
  let last: THREE.Object3D = g;
  for (const p of parts) {
    const m = new THREE.Mesh(new THREE.BoxGeometry(p.size[0], p.size[1], p.size[2]));
    m.position.set(p.at[0], p.at[1], p.at[2]);
    m.quaternion.copy(p.turn);
    (p.nested ? last : g).add(m);
    last = m;
  }
  return g;
}

/** Every vertex of the body, in world coordinates. */
function worldVertices(g: THREE.Object3D): THREE.Vector3[] {
  g.updateWorldMatrix(true, true);
  const out: THREE.Vector3[] = [];
  g.traverse((o) => {
    const m = o as THREE.Mesh;
    if (!m.isMesh) return;
    const pos = m.geometry.getAttribute('position');
    for (let i = 0; i < pos.count; i++)
      out.push(new THREE.Vector3().fromBufferAttribute(pos, i).applyMatrix4(m.matrixWorld));
  });
  return out;
}

describe('localBounds', () => {
  it('is three.js setFromObject while the body sits at the origin, unturned', () => {
    fc.assert(
      fc.property(fc.array(part, { minLength: 1, maxLength: 5 }), (parts) => {
        const g = body(parts);
        const mine = localBounds(g, new THREE.Box3());
        const theirs = new THREE.Box3().setFromObject(g);
        for (const k of ['x', 'y', 'z'] as const) {
          expect(mine.min[k]).toBeCloseTo(theirs.min[k], 9);
          expect(mine.max[k]).toBeCloseTo(theirs.max[k], 9);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('moved with the body (its 8 corners), still holds every vertex of it', () => {
    fc.assert(
      fc.property(
        fc.array(part, { minLength: 1, maxLength: 5 }),
        vec(5),
        unitQuat,
        finite(0.2, 3),
        unitQuat,
        (parts, at, turn, scale, later) => {
          const g = body(parts);
          g.position.set(at[0], at[1], at[2]);
          g.quaternion.copy(turn);
          g.scale.setScalar(scale);
          const box = localBounds(g, new THREE.Box3());
          // The body turns on after the box was taken (as while an animation plays).
          g.quaternion.premultiply(later);
          g.updateWorldMatrix(true, true);
          const corners = new THREE.Box3();
          for (let c = 0; c < 8; c++)
            corners.expandByPoint(
              new THREE.Vector3(
                c & 1 ? box.max.x : box.min.x,
                c & 2 ? box.max.y : box.min.y,
                c & 4 ? box.max.z : box.min.z,
              ).applyMatrix4(g.matrixWorld),
            );
          const eps = 1e-9 * (1 + scale * 10);
          for (const v of worldVertices(g)) {
            for (const k of ['x', 'y', 'z'] as const) {
              expect(v[k]).toBeGreaterThanOrEqual(corners.min[k] - eps);
              expect(v[k]).toBeLessThanOrEqual(corners.max[k] + eps);
            }
          }
        },
      ),
      { numRuns: 200 },
    );
  });

  it('is empty for a body without geometry', () => {
    const g = new THREE.Group();
    g.add(new THREE.Object3D());
    expect(localBounds(g, new THREE.Box3()).isEmpty()).toBe(true);
  });
});
