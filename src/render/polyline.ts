/**
 * A thick polyline (three.js Line2 machinery) whose points can be rewritten every frame without
 * allocating: the segment buffer is made once, for `maxPoints` points, and `setPoints` writes into it
 * and marks it for upload. Used for arcs, helices and traces; `visibleCount` draws a prefix (a trace
 * that grows as an animation plays). The width is in CSS pixels, so it stays thick on a projector.
 * A dashed line's distances along it (what the dashes are measured by) live in a buffer made once too
 * and are written with the points: three.js's `computeLineDistances` makes a new array, buffer and two
 * attributes on every call, and the WebGL buffers of the attributes it replaces are never deleted.
 */
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';

export interface PolylineOptions {
  color: THREE.ColorRepresentation;
  /** The most points the line will ever hold (its buffer is this big, made once). */
  maxPoints: number;
  /** Line width in CSS pixels. Default 3. */
  widthPx?: number;
  dashed?: boolean;
  /** Dash and gap length in world units when dashed. */
  dashSize?: number;
  opacity?: number;
}

export interface Polyline {
  readonly object: LineSegments2;
  /**
   * Writes `count` points from `xyz` (flat x, y, z, ...) into the line; no allocation. Draws all of
   * them until `setVisibleCount` says otherwise.
   */
  setPoints(xyz: ArrayLike<number>, count: number): void;
  /** Draws only the first `count` points (at least 0, at most the number set). */
  setVisibleCount(count: number): void;
  setWidth(px: number): void;
  setColor(color: THREE.ColorRepresentation): void;
  dispose(): void;
}

/**
 * The material of a thick line (also the S³ traces' in s3-frame.ts): the colour, the width in CSS
 * pixels (default 3), dashes of `dashSize` world units (default 0.12) and gaps as long, opacity.
 */
export function lineMaterial(options: Omit<PolylineOptions, 'maxPoints'>): LineMaterial {
  return new LineMaterial({
    color: new THREE.Color(options.color).getHex(),
    linewidth: options.widthPx ?? 3,
    dashed: options.dashed ?? false,
    dashSize: options.dashSize ?? 0.12,
    gapSize: options.dashSize ?? 0.12,
    transparent: (options.opacity ?? 1) < 1,
    opacity: options.opacity ?? 1,
  });
}

/**
 * The distance along a line at each end of its first `count` segments (flat [ax, ay, az, bx, by, bz]
 * per segment) into `out` (d0, d1 per segment): each segment starts where the one before ended, as
 * three.js's `LineSegments2.computeLineDistances` counts them, in place.
 */
function writeLineDistances(segments: ArrayLike<number>, count: number, out: Float32Array): void {
  let along = 0;
  for (let s = 0; s < count; s++) {
    const o = 6 * s;
    out[2 * s] = along;
    along += Math.hypot(
      segments[o + 3] - segments[o],
      segments[o + 4] - segments[o + 1],
      segments[o + 5] - segments[o + 2],
    );
    out[2 * s + 1] = along;
  }
}

export function createPolyline(options: PolylineOptions): Polyline {
  const maxSegments = Math.max(1, options.maxPoints - 1);
  const segments = new Float32Array(maxSegments * 6);
  const geometry = new LineSegmentsGeometry();
  geometry.setPositions(segments);
  const start = geometry.getAttribute('instanceStart') as THREE.InterleavedBufferAttribute;
  const buffer = start.data as THREE.InstancedInterleavedBuffer;
  const dashed = options.dashed ?? false;
  const distances = dashed ? new Float32Array(maxSegments * 2) : null;
  const distanceBuffer = distances ? new THREE.InstancedInterleavedBuffer(distances, 2, 1) : null;
  if (distanceBuffer) {
    geometry.setAttribute(
      'instanceDistanceStart',
      new THREE.InterleavedBufferAttribute(distanceBuffer, 1, 0),
    );
    geometry.setAttribute('instanceDistanceEnd', new THREE.InterleavedBufferAttribute(distanceBuffer, 1, 1));
  }
  const material = lineMaterial(options);
  const object = new LineSegments2(geometry, material);
  // The buffer is rewritten in place, so a stale bounding sphere would cull it: never cull.
  object.frustumCulled = false;
  let pointCount = 0;
  geometry.instanceCount = 0;

  return {
    object,
    setPoints(xyz, count) {
      const n = Math.min(count, maxSegments + 1);
      pointCount = n;
      for (let s = 0; s < n - 1; s++) {
        const a = 3 * s;
        const o = 6 * s;
        segments[o] = xyz[a];
        segments[o + 1] = xyz[a + 1];
        segments[o + 2] = xyz[a + 2];
        segments[o + 3] = xyz[a + 3];
        segments[o + 4] = xyz[a + 4];
        segments[o + 5] = xyz[a + 5];
      }
      buffer.needsUpdate = true;
      geometry.instanceCount = Math.max(0, n - 1);
      if (distances && distanceBuffer) {
        writeLineDistances(segments, n - 1, distances);
        distanceBuffer.needsUpdate = true;
      }
    },
    setVisibleCount(count) {
      geometry.instanceCount = Math.max(0, Math.min(count, pointCount) - 1);
    },
    setWidth(px) {
      material.linewidth = px;
    },
    setColor(color) {
      material.color.set(color);
    },
    dispose() {
      geometry.dispose();
      material.dispose();
    },
  };
}
