import fc from 'fast-check';
import * as THREE from 'three';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { describe, expect, it } from 'vitest';
import { createPolyline } from '../../src/render/polyline';

const coord = fc.double({ min: -5, max: 5, noNaN: true });
const points = fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 12 });

/** three.js's own distances for the same points (a fresh line, computeLineDistances), the oracle. */
function threeDistances(flat: number[], count: number): number[] {
  const segs: number[] = [];
  for (let i = 0; i < count - 1; i++) segs.push(...flat.slice(3 * i, 3 * i + 6));
  const g = new LineSegmentsGeometry();
  g.setPositions(segs);
  const line = new LineSegments2(g, undefined);
  line.computeLineDistances();
  const d0 = g.getAttribute('instanceDistanceStart') as THREE.InterleavedBufferAttribute;
  const d1 = g.getAttribute('instanceDistanceEnd') as THREE.InterleavedBufferAttribute;
  const out: number[] = [];
  for (let i = 0; i < count - 1; i++) out.push(d0.getX(i), d1.getX(i));
  return out;
}

describe('createPolyline, dashed', () => {
  it('writes the distances three.js computes, into the same buffer on every call', () => {
    const line = createPolyline({ color: 0xffffff, maxPoints: 12, dashed: true });
    const g = line.object.geometry;
    const start = g.getAttribute('instanceDistanceStart') as THREE.InterleavedBufferAttribute;
    const end = g.getAttribute('instanceDistanceEnd') as THREE.InterleavedBufferAttribute;
    const data = start.data;
    fc.assert(
      fc.property(points, (pts) => {
        const flat = pts.flat();
        const version = data.version;
        line.setPoints(flat, pts.length);
        // No new attribute, no new buffer: the same ones, marked for upload.
        expect(g.getAttribute('instanceDistanceStart')).toBe(start);
        expect(g.getAttribute('instanceDistanceEnd')).toBe(end);
        expect(start.data).toBe(data);
        expect(data.version).toBeGreaterThan(version);
        const want = threeDistances(flat, pts.length);
        for (let i = 0; i < pts.length - 1; i++) {
          expect(start.getX(i)).toBeCloseTo(want[2 * i], 4);
          expect(end.getX(i)).toBeCloseTo(want[2 * i + 1], 4);
        }
      }),
    );
    line.dispose();
  });

  it('a solid line has no distance attributes', () => {
    const line = createPolyline({ color: 0xffffff, maxPoints: 4 });
    line.setPoints([0, 0, 0, 1, 0, 0, 1, 1, 0], 3);
    expect(line.object.geometry.getAttribute('instanceDistanceStart')).toBeUndefined();
    expect(line.object.geometry.instanceCount).toBe(2);
    line.dispose();
  });
});
