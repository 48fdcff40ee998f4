/**
 * The projected S³ frame (src/render/s3-frame.ts) in Node: three.js builds its objects without a
 * WebGL context, so `project` and the trace's segment logic can be checked against src/math.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { fromAxisAngle, stereographic, vec3Normalize, type Quat } from '../../src/math';
import { polarQuatDeg } from '../../src/math/double-cover';
import { createS3Frame, createS3Trace } from '../../src/render/s3-frame';

describe('createS3Frame', () => {
  const frame = createS3Frame({ bound: 3 });
  const out = new THREE.Vector3();

  it('projects with src/math inside the bound, clamps beyond it, and says infinity at −1', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
        ),
        fc.double({ min: 0.001, max: 6.28, noNaN: true }),
        (axis, angle) => {
          fc.pre(Math.hypot(...axis) > 1e-3);
          const q = fromAxisAngle(axis, angle);
          const p = stereographic(q)!;
          const len = Math.hypot(...p);
          const status = frame.project(q, out);
          if (len <= 3) {
            expect(status).toBe('finite');
            expect(out.distanceTo(new THREE.Vector3(...p))).toBeLessThan(1e-12);
          } else {
            expect(status).toBe('clamped');
            expect(out.length()).toBeCloseTo(3, 12);
            // Same direction as p(q).
            const u = vec3Normalize(p);
            expect(
              out
                .clone()
                .normalize()
                .distanceTo(new THREE.Vector3(...u)),
            ).toBeLessThan(1e-12);
          }
        },
      ),
    );
    out.set(7, 7, 7);
    expect(frame.project([-1, 0, 0, 0], out)).toBe('infinity');
    expect(out.toArray()).toEqual([7, 7, 7]);
    expect(frame.project([1, 0, 0, 0], out)).toBe('finite');
    expect(out.toArray()).toEqual([0, 0, 0]);
  });

  it('draws the frame: three lines through 1, the pure unit sphere, arrowheads at the edge', () => {
    const names: string[] = [];
    frame.group.traverse((o) => names.push(o.name));
    for (const n of ['s3-line-i', 's3-line-j', 's3-line-k', 's3-pure-sphere', 's3-pure-circles'])
      expect(names).toContain(n);
  });

  it('traces a path through infinity with a break there, never a segment across the picture', () => {
    const trace = createS3Trace(frame, { color: '#000', maxPoints: 181 });
    const quats = new Float64Array(4 * 181);
    const u = [0.3, -0.4, 0.866];
    for (let i = 0; i <= 180; i++) quats.set(polarQuatDeg(u as never, 4 * i), 4 * i); // 0 .. 720°
    trace.setPath(quats, 181);
    const count = trace.segmentCount();
    expect(count).toBeGreaterThan(100);
    expect(count).toBeLessThan(180);
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    for (let s = 0; s < count; s++) {
      trace.segmentEnds(s, a, b);
      expect(a.length()).toBeLessThanOrEqual(3 + 1e-6);
      expect(b.length()).toBeLessThanOrEqual(3 + 1e-6);
      expect(a.distanceTo(b)).toBeLessThan(3);
    }
    // A short path inside the ball is drawn whole.
    const inner = new Float64Array(4 * 3);
    [0, 20, 40].forEach((deg, i) => inner.set(polarQuatDeg([0, 0, 1], deg) as unknown as Quat, 4 * i));
    trace.setPath(inner, 3);
    expect(trace.segmentCount()).toBe(2);
    trace.dispose();
  });

  it('disposes without throwing', () => {
    expect(() => frame.dispose()).not.toThrow();
  });
});
