/**
 * updateOnlyWhenMoved: a camera whose updateMatrixWorld does nothing while it has not moved. Checked
 * against a plain three.js camera put through the same moves (the oracle), and shown to skip: a view
 * matrix tampered with between two updates of a still camera stays tampered (the work was skipped),
 * and is put right by any move, by `force`, or by matrixWorldNeedsUpdate.
 */
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { updateOnlyWhenMoved } from '../../src/render/camera-matrices';

const finite = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });

/** One thing a scene, OrbitControls or the framing does to a camera, or an update, or nothing. */
const move = fc.oneof(
  fc.record({
    kind: fc.constant('position' as const),
    v: fc.tuple(finite(-9, 9), finite(-9, 9), finite(-9, 9)),
  }),
  fc.record({
    kind: fc.constant('lookAt' as const),
    v: fc.tuple(finite(-2, 2), finite(-2, 2), finite(-2, 2)),
  }),
  fc.record({
    kind: fc.constant('scale' as const),
    v: fc.tuple(finite(0.5, 2), finite(0.5, 2), finite(0.5, 2)),
  }),
  fc.record({ kind: fc.constant('update' as const), v: fc.constant([0, 0, 0] as [number, number, number]) }),
  fc.record({ kind: fc.constant('still' as const), v: fc.constant([0, 0, 0] as [number, number, number]) }),
);

function apply(c: THREE.PerspectiveCamera, m: { kind: string; v: [number, number, number] }): void {
  if (m.kind === 'position') c.position.set(...m.v);
  else if (m.kind === 'lookAt') c.lookAt(...m.v);
  else if (m.kind === 'scale') c.scale.set(...m.v);
  else if (m.kind === 'update') c.updateMatrixWorld();
}

const camera = (): THREE.PerspectiveCamera => {
  const c = new THREE.PerspectiveCamera(45, 1.5, 0.05, 500);
  c.position.set(4.5, 3.2, 5.5);
  c.up.set(0, 0, 1);
  return c;
};

describe('updateOnlyWhenMoved', () => {
  it('gives the world and view matrices a plain camera has after the same moves', () => {
    fc.assert(
      fc.property(fc.array(move, { maxLength: 30 }), (moves) => {
        const plain = camera();
        const held = updateOnlyWhenMoved(camera());
        for (const m of moves) {
          apply(plain, m);
          apply(held, m);
          // The renderer's call before each frame.
          plain.updateMatrixWorld();
          held.updateMatrixWorld();
          for (let i = 0; i < 16; i++) {
            expect(held.matrixWorld.elements[i]).toBe(plain.matrixWorld.elements[i]);
            expect(held.matrixWorldInverse.elements[i]).toBe(plain.matrixWorldInverse.elements[i]);
          }
        }
      }),
    );
  });

  it('skips the work while the camera is still, and does it after a move, with force or when asked', () => {
    const c = updateOnlyWhenMoved(camera());
    c.updateMatrixWorld();
    const right = c.matrixWorldInverse.clone();
    const tamper = (): void => void c.matrixWorldInverse.makeScale(7, 7, 7);

    tamper();
    c.updateMatrixWorld();
    expect(c.matrixWorldInverse.elements[0]).toBe(7); // still: skipped

    c.updateMatrixWorld(true);
    expect(c.matrixWorldInverse.equals(right)).toBe(true);

    tamper();
    c.matrixWorldNeedsUpdate = true;
    c.updateMatrixWorld();
    expect(c.matrixWorldInverse.equals(right)).toBe(true);

    tamper();
    c.position.x += 1e-9; // the smallest move counts
    c.updateMatrixWorld();
    expect(c.matrixWorldInverse.elements[0]).not.toBe(7);

    tamper();
    c.quaternion.set(0, 0, Math.sin(0.1), Math.cos(0.1));
    c.updateMatrixWorld();
    expect(c.matrixWorldInverse.elements[0]).not.toBe(7);
  });

  it('always updates a camera with a parent or a matrix kept by hand', () => {
    const child = updateOnlyWhenMoved(camera());
    const parent = new THREE.Group();
    parent.add(child);
    child.updateMatrixWorld();
    parent.position.set(1, 2, 3);
    parent.updateMatrixWorld(); // moves the child's world through its parent, with force
    expect(child.matrixWorld.elements[12]).toBeCloseTo(4.5 + 1, 12);

    const byHand = updateOnlyWhenMoved(camera());
    byHand.matrixAutoUpdate = false;
    byHand.updateMatrixWorld();
    byHand.matrix.makeTranslation(0, 0, 10);
    byHand.matrixWorldNeedsUpdate = true; // as three.js asks of a matrix set by hand
    byHand.updateMatrixWorld();
    expect(byHand.matrixWorldInverse.elements[14]).toBeCloseTo(-10, 12);
  });
});
