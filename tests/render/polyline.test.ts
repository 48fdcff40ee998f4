import fc from 'fast-check';
import * as THREE from 'three';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { describe, expect, it } from 'vitest';
import { createPolyline, lineMaterial } from '../../src/render/polyline';
import { createThickSegments, fixedThickSegments } from '../../src/render/thick-segments';

const coord = fc.double({ min: -5, max: 5, noNaN: true });
const points = fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 12 });

/** three.js's own line for the same points (LineSegments2 with computeLineDistances), the oracle. */
function threeLine(flat: number[], count: number): { start: number[]; end: number[]; dist: number[] } {
  const segs: number[] = [];
  for (let i = 0; i < count - 1; i++) segs.push(...flat.slice(3 * i, 3 * i + 6));
  const g = new LineSegmentsGeometry();
  g.setPositions(segs);
  new LineSegments2(g, undefined).computeLineDistances();
  const s = g.getAttribute('instanceStart') as THREE.InterleavedBufferAttribute;
  const e = g.getAttribute('instanceEnd') as THREE.InterleavedBufferAttribute;
  const d0 = g.getAttribute('instanceDistanceStart') as THREE.InterleavedBufferAttribute;
  const d1 = g.getAttribute('instanceDistanceEnd') as THREE.InterleavedBufferAttribute;
  const out = { start: [] as number[], end: [] as number[], dist: [] as number[] };
  for (let i = 0; i < count - 1; i++) {
    out.start.push(s.getX(i), s.getY(i), s.getZ(i));
    out.end.push(e.getX(i), e.getY(i), e.getZ(i));
    out.dist.push(d0.getX(i), d1.getX(i));
  }
  return out;
}

describe('createPolyline', () => {
  it('a dashed line: the segments and distances three.js makes, written in the same buffers every time', () => {
    const line = createPolyline({ color: 0xffffff, maxPoints: 12, dashed: true });
    const g = line.object.geometry;
    const names = ['instanceStart', 'instanceEnd', 'instanceDistanceStart', 'instanceDistanceEnd'];
    const attrs = names.map((n) => g.getAttribute(n) as THREE.BufferAttribute);
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    fc.assert(
      fc.property(points, (pts) => {
        const flat = pts.flat();
        const versions = attrs.map((x) => x.version);
        line.setPoints(flat, pts.length);
        // No new attribute or array: the same ones, marked for upload.
        names.forEach((n, k) => expect(g.getAttribute(n)).toBe(attrs[k]));
        attrs.forEach((x, k) => expect(x.version).toBeGreaterThan(versions[k]));
        expect(line.segmentCount()).toBe(pts.length - 1);
        const want = threeLine(flat, pts.length);
        // A dashed line has no caps: four vertices a segment, each with both ends and both distances.
        for (let s = 0; s < pts.length - 1; s++) {
          line.segmentEnds(s, a, b);
          expect(a.toArray()).toEqual(want.start.slice(3 * s, 3 * s + 3));
          expect(b.toArray()).toEqual(want.end.slice(3 * s, 3 * s + 3));
          for (let v = 4 * s; v < 4 * s + 4; v++) {
            expect(attrs[2].getX(v)).toBeCloseTo(want.dist[2 * s], 4);
            expect(attrs[3].getX(v)).toBeCloseTo(want.dist[2 * s + 1], 4);
          }
        }
        // Drawn: two triangles a segment.
        expect(g.drawRange.count).toBe(6 * (pts.length - 1));
      }),
    );
    line.dispose();
  });

  it('a solid line has no distances; setVisibleCount draws a prefix, never more than was set', () => {
    const line = createPolyline({ color: 0xffffff, maxPoints: 4, widthPx: 3 });
    line.setPoints([0, 0, 0, 1, 0, 0, 1, 1, 0], 3);
    expect(line.object.geometry.getAttribute('instanceDistanceStart')).toBeUndefined();
    expect(line.segmentCount()).toBe(2);
    // 3 px: with caps, six triangles a segment.
    expect(line.object.geometry.drawRange.count).toBe(2 * 18);
    line.setVisibleCount(2);
    expect(line.segmentCount()).toBe(1);
    line.setVisibleCount(9);
    expect(line.segmentCount()).toBe(2);
    // An empty line is on no layer (three.js would issue an empty draw call); a drawn one on layer 0.
    const camera = new THREE.PerspectiveCamera();
    expect(line.object.layers.test(camera.layers)).toBe(true);
    line.setVisibleCount(1);
    expect(line.segmentCount()).toBe(0);
    expect(line.object.layers.test(camera.layers)).toBe(false);
    line.setVisibleCount(3);
    expect(line.object.layers.test(camera.layers)).toBe(true);
    // The bounding box is the segments', not the quad pattern's.
    const box = line.object.geometry.boundingBox!;
    expect(box.min.toArray()).toEqual([0, 0, 0]);
    expect(box.max.toArray()).toEqual([1, 1, 0]);
    line.dispose();
  });
});

describe('thick segments', () => {
  it('with caps, a segment is LineSegments2’s own quad and caps: the same corners, uvs and triangles', () => {
    const segs = createThickSegments(3, lineMaterial({ color: 0 }), { caps: true, dashed: false });
    const g = segs.object.geometry;
    const ref = new LineSegmentsGeometry();
    const refPos = Array.from(ref.getAttribute('position').array);
    const refUv = Array.from(ref.getAttribute('uv').array);
    const refIndex = Array.from(ref.getIndex()!.array);
    for (let s = 0; s < 3; s++) {
      expect(Array.from(g.getAttribute('position').array.slice(24 * s, 24 * s + 24))).toEqual(refPos);
      expect(Array.from(g.getAttribute('uv').array.slice(16 * s, 16 * s + 16))).toEqual(refUv);
      expect(Array.from(g.getIndex()!.array.slice(18 * s, 18 * s + 18))).toEqual(
        refIndex.map((i) => i + 8 * s),
      );
    }
    segs.dispose();
  });

  it('without caps, the quad between start and end: LineSegments2’s middle four corners', () => {
    const segs = createThickSegments(2, lineMaterial({ color: 0 }), { caps: false, dashed: false });
    const g = segs.object.geometry;
    const ref = new LineSegmentsGeometry();
    // LineSegments2's vertices 2..5 are the quad (y = 1 at the end, y = 0 at the start).
    expect(Array.from(g.getAttribute('position').array.slice(0, 12))).toEqual(
      Array.from(ref.getAttribute('position').array.slice(6, 18)),
    );
    expect(Array.from(g.getAttribute('uv').array.slice(0, 8))).toEqual(
      Array.from(ref.getAttribute('uv').array.slice(4, 12)),
    );
    expect(Array.from(g.getIndex()!.array.slice(0, 12))).toEqual([0, 2, 1, 2, 3, 1, 4, 6, 5, 6, 7, 5]);
    segs.dispose();
  });

  it('fixed segments measure a dashed line along them; raycasting finds nothing', () => {
    const mat = lineMaterial({ color: 0, dashed: true });
    const segs = fixedThickSegments([0, 0, 0, 3, 4, 0, 3, 4, 0, 3, 4, 12], mat, {
      caps: false,
      dashed: true,
    });
    const d1 = segs.object.geometry.getAttribute('instanceDistanceEnd') as THREE.BufferAttribute;
    expect(d1.getX(0)).toBe(5);
    expect(d1.getX(4)).toBe(17);
    expect(segs.count).toBe(2);
    const hits: THREE.Intersection[] = [];
    segs.object.raycast(new THREE.Raycaster(new THREE.Vector3(0, 0, 5), new THREE.Vector3(0, 0, -1)), hits);
    expect(hits).toEqual([]);
    segs.dispose();
  });
});
