/**
 * Thick line segments as one plain mesh: three.js's LineMaterial (widths in CSS pixels, dashes,
 * opacity) on a geometry that spells out every segment's quad, instead of three.js's LineSegments2,
 * which draws one instanced quad per segment.
 *
 * Why: software WebGL (SwiftShader, what a PC without a usable GPU, a locked-down classroom machine
 * or these tests' Chromium gets) pays for every instance of an instanced draw on its own. The
 * stereographic scene's 3,200 segments took about 120 ms a frame as instances and about 45 ms as
 * this mesh (the same pixels); on a GPU both are free. The shader is three.js's own: it reads the
 * segment's ends from the attributes `instanceStart` and `instanceEnd` whether they advance per
 * instance or per vertex, so each vertex of a segment carries both ends.
 *
 * A segment is four vertices and two triangles (the quad from start to end, as wide as the line),
 * or eight and six with `caps` (the round caps half a width past each end, as LineSegments2 has
 * them: they matter only where a wide solid line ends or turns sharply). Everything is allocated
 * once, for `maxSegments`; `setPolyline` and `setPairs` write the segments in place and mark them
 * for upload (`commit`), and `show` draws a prefix. Raycasting is off: the geometry's `position` is the quad's pattern,
 * not the line; the bounding box is the segments' own, kept up to date by `commit`.
 */
import * as THREE from 'three';
import type { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';

/** The quad's corners (x: side, y: 0 at the start, 1 at the end) and uvs, and its two triangles. */
const QUAD = {
  positions: [-1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0],
  uvs: [-1, 1, 1, 1, -1, -1, 1, -1],
  index: [0, 2, 1, 2, 3, 1],
};
/** With the round caps (y = 2 and y = −1: half a width past the end and the start), LineSegments2's. */
const CAPPED = {
  positions: [-1, 2, 0, 1, 2, 0, -1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0, -1, -1, 0, 1, -1, 0],
  uvs: [-1, 2, 1, 2, -1, 1, 1, 1, -1, -1, 1, -1, -1, -2, 1, -2],
  index: [0, 2, 1, 2, 3, 1, 2, 4, 3, 4, 5, 3, 4, 6, 5, 6, 7, 5],
};

export interface ThickSegmentsOptions {
  /** The round caps at both ends of every segment (see the file's comment). */
  readonly caps: boolean;
  /** Whether the distances along the line (for dashes) are kept. */
  readonly dashed: boolean;
}

export interface ThickSegments {
  readonly object: THREE.Mesh;
  readonly maxSegments: number;
  /** Segments drawn now (what the last `commit` or `show` said). */
  readonly count: number;
  /**
   * The segments of a polyline through the first `count` points of `xyz` (flat x, y, z, ...), then
   * `commit`. A dashed line is measured along its segments, each starting where the one before ended.
   */
  setPolyline(xyz: ArrayLike<number>, count: number): void;
  /** The first `n` segments from pairs of points (flat ax, ay, az, bx, by, bz, ...), then `commit`. */
  setPairs(pairs: ArrayLike<number>, n: number): void;
  /** Marks the segments written for upload and draws the first `n` (their bounding box updated). */
  commit(n: number): void;
  /** Draws only the first `n` of the segments written (nothing is uploaded again). */
  show(n: number): void;
  /** Segment `s`'s ends, as written. */
  ends(s: number, a: THREE.Vector3, b: THREE.Vector3): void;
  dispose(): void;
}

const _viewport = new THREE.Vector4();

/** A pattern of quads, as QUAD and CAPPED are. */
type Pattern = typeof QUAD;

/**
 * The geometry of `maxSegments` segments, made once: each segment's copy of the pattern (positions,
 * uvs, index), its ends `start` and `end` at each of its vertices, and with `dashed` the distances
 * along the line at its two ends.
 */
interface SegmentBuffers {
  readonly geometry: THREE.BufferGeometry;
  /** Vertices and indices of one segment. */
  readonly per: number;
  readonly perIndex: number;
  readonly start: Float32Array;
  readonly end: Float32Array;
  readonly d0s: Float32Array | null;
  readonly d1s: Float32Array | null;
  /** The attributes rewritten in place (marked for upload by `commit`). */
  readonly written: readonly THREE.BufferAttribute[];
}

function createSegmentBuffers(pattern: Pattern, maxSegments: number, dashed: boolean): SegmentBuffers {
  const per = pattern.positions.length / 3;
  const perIndex = pattern.index.length;
  const vertices = per * maxSegments;
  const positions = new Float32Array(3 * vertices);
  const uvs = new Float32Array(2 * vertices);
  const index =
    vertices > 65535 ? new Uint32Array(perIndex * maxSegments) : new Uint16Array(perIndex * maxSegments);
  for (let s = 0; s < maxSegments; s++) {
    positions.set(pattern.positions, 3 * per * s);
    uvs.set(pattern.uvs, 2 * per * s);
    for (let k = 0; k < perIndex; k++) index[perIndex * s + k] = per * s + pattern.index[k];
  }
  const start = new Float32Array(3 * vertices);
  const end = new Float32Array(3 * vertices);
  const written = [new THREE.BufferAttribute(start, 3), new THREE.BufferAttribute(end, 3)];
  const geometry = new THREE.BufferGeometry();
  geometry.setIndex(new THREE.BufferAttribute(index, 1));
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('uv', new THREE.BufferAttribute(uvs, 2));
  geometry.setAttribute('instanceStart', written[0]);
  geometry.setAttribute('instanceEnd', written[1]);
  let d0s: Float32Array | null = null;
  let d1s: Float32Array | null = null;
  if (dashed) {
    d0s = new Float32Array(vertices);
    d1s = new Float32Array(vertices);
    written.push(new THREE.BufferAttribute(d0s, 1), new THREE.BufferAttribute(d1s, 1));
    geometry.setAttribute('instanceDistanceStart', written[2]);
    geometry.setAttribute('instanceDistanceEnd', written[3]);
  }
  geometry.setDrawRange(0, 0);
  geometry.boundingBox = new THREE.Box3();
  geometry.boundingSphere = new THREE.Sphere();
  return { geometry, per, perIndex, start, end, d0s, d1s, written };
}

/**
 * Writes segments 0 … n − 1 from `src`, segment s from src[stride·s] to src[stride·s + 3] (stride 3:
 * a polyline's points; 6: pairs), into each of their vertices, with the distances along them for
 * a dashed line; returns how many it wrote (at most `maxSegments`). One loop, no call a segment (a
 * call that V8 does not inline boxes the numbers it is given).
 */
function writeSegments(
  buf: SegmentBuffers,
  maxSegments: number,
  src: ArrayLike<number>,
  stride: number,
  n: number,
): number {
  const { per, start, end, d0s, d1s } = buf;
  const segments = Math.max(0, Math.min(n, maxSegments));
  let along = 0;
  for (let s = 0; s < segments; s++) {
    const a = stride * s;
    const ax = src[a];
    const ay = src[a + 1];
    const az = src[a + 2];
    const bx = src[a + 3];
    const by = src[a + 4];
    const bz = src[a + 5];
    let o = 3 * per * s;
    for (let v = 0; v < per; v++, o += 3) {
      start[o] = ax;
      start[o + 1] = ay;
      start[o + 2] = az;
      end[o] = bx;
      end[o + 1] = by;
      end[o + 2] = bz;
    }
    if (d0s && d1s) {
      const d0 = along;
      along += Math.hypot(bx - ax, by - ay, bz - az);
      const p = per * s;
      for (let v = 0; v < per; v++) {
        d0s[p + v] = d0;
        d1s[p + v] = along;
      }
    }
  }
  return segments;
}

/** The box (and its sphere) around the first `written` segments' ends, into the geometry's own. */
function boundSegments(buf: SegmentBuffers, written: number): void {
  const { per, start, end } = buf;
  let x0 = Infinity;
  let y0 = Infinity;
  let z0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  let z1 = -Infinity;
  for (let s = 0; s < written; s++) {
    const o = 3 * per * s;
    x0 = Math.min(x0, start[o], end[o]);
    y0 = Math.min(y0, start[o + 1], end[o + 1]);
    z0 = Math.min(z0, start[o + 2], end[o + 2]);
    x1 = Math.max(x1, start[o], end[o]);
    y1 = Math.max(y1, start[o + 1], end[o + 1]);
    z1 = Math.max(z1, start[o + 2], end[o + 2]);
  }
  const box = buf.geometry.boundingBox!;
  const sphere = buf.geometry.boundingSphere!;
  box.min.set(x0, y0, z0);
  box.max.set(x1, y1, z1);
  if (written > 0) box.getBoundingSphere(sphere);
  else sphere.makeEmpty();
}

export function createThickSegments(
  maxSegments: number,
  material: LineMaterial,
  options: ThickSegmentsOptions,
): ThickSegments {
  const buf = createSegmentBuffers(options.caps ? CAPPED : QUAD, maxSegments, options.dashed);
  const { geometry, per, perIndex, start, end } = buf;

  const object = new THREE.Mesh(geometry, material);
  // The buffers are rewritten in place, so a stale bounding sphere would cull the line: never cull.
  object.frustumCulled = false;
  object.raycast = () => {};
  // What LineSegments2 does before each draw: the shader needs the viewport's size in pixels.
  object.onBeforeRender = (renderer) => {
    renderer.getViewport(_viewport);
    material.resolution.set(_viewport.z, _viewport.w);
  };

  let count = 0;
  let written = 0;
  const shownLayers = object.layers.mask;
  const show = (n: number): void => {
    count = Math.max(0, Math.min(n, written));
    geometry.setDrawRange(0, perIndex * count);
    // three.js issues a draw call even for an empty draw range: an empty line is on no layer, so no
    // camera draws it (its `visible` stays the caller's).
    object.layers.mask = count > 0 ? shownLayers : 0;
  };

  const commit = (n: number): void => {
    written = Math.max(0, Math.min(n, maxSegments));
    for (let i = 0; i < buf.written.length; i++) buf.written[i].needsUpdate = true;
    boundSegments(buf, written);
    show(written);
  };

  return {
    object,
    maxSegments,
    get count() {
      return count;
    },
    setPolyline(xyz, count) {
      commit(writeSegments(buf, maxSegments, xyz, 3, count - 1));
    },
    setPairs(pairs, n) {
      commit(writeSegments(buf, maxSegments, pairs, 6, n));
    },
    commit,
    show,
    ends(s, a, b) {
      const o = 3 * per * s;
      a.set(start[o], start[o + 1], start[o + 2]);
      b.set(end[o], end[o + 1], end[o + 2]);
    },
    dispose() {
      geometry.dispose();
    },
  };
}

/**
 * Fixed segments given as pairs of points (flat ax, ay, az, bx, by, bz, ...), written once. A dashed
 * one is measured along them, each segment starting where the one before ended (as three.js's
 * `computeLineDistances` counts).
 */
export function fixedThickSegments(
  pairs: ArrayLike<number>,
  material: LineMaterial,
  options: ThickSegmentsOptions,
): ThickSegments {
  const n = Math.floor(pairs.length / 6);
  const segs = createThickSegments(Math.max(1, n), material, options);
  segs.setPairs(pairs, n);
  return segs;
}
