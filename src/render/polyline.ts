/**
 * A thick polyline (three.js's LineMaterial on the plain mesh of `thick-segments.ts`) whose points
 * can be rewritten every frame without allocating: the buffers are made once, for `maxPoints`
 * points, and `setPoints` writes into them and marks them for upload. Used for arcs, helices and
 * traces; `visibleCount` draws a prefix (a trace that grows as an animation plays). The width is in
 * CSS pixels, so it stays thick on a projector. A dashed line's distances along it (what the dashes
 * are measured by) are written with the points, into buffers made once too (three.js's
 * `computeLineDistances` makes a new array, buffer and two attributes on every call, and never
 * deletes the WebGL buffers of the attributes it replaces).
 */
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { createThickSegments } from './thick-segments';

export interface PolylineOptions {
  color: THREE.ColorRepresentation;
  /** The most points the line will ever hold (its buffer is this big, made once). */
  maxPoints: number;
  /** Line width in CSS pixels. Default 3. */
  widthPx?: number;
  dashed?: boolean;
  /** Dash length in world units when dashed. */
  dashSize?: number;
  /** Gap length in world units when dashed (default: as long as a dash). */
  gapSize?: number;
  opacity?: number;
}

export interface Polyline {
  /** A mesh with the line's material (`thick-segments.ts`): add it to the scene, show or hide it. */
  readonly object: THREE.Mesh;
  /**
   * Writes `count` points from `xyz` (flat x, y, z, ...) into the line; no allocation. Draws all of
   * them until `setVisibleCount` says otherwise.
   */
  setPoints(xyz: ArrayLike<number>, count: number): void;
  /** Draws only the first `count` points (at least 0, at most the number set). */
  setVisibleCount(count: number): void;
  setWidth(px: number): void;
  setColor(color: THREE.ColorRepresentation): void;
  /** Segments drawn now, and segment s's ends (for tests and checks). */
  segmentCount(): number;
  segmentEnds(s: number, a: THREE.Vector3, b: THREE.Vector3): void;
  dispose(): void;
}

/**
 * The one way a thick line's material is made (polylines, the S³ frame and its traces, the gimbal
 * rings' axes, the scenes' own segments): the colour, the width in CSS pixels (default 3), dashes of
 * `dashSize` world units (default 0.12) and gaps of `gapSize` (default as long), opacity.
 */
export function lineMaterial(options: Omit<PolylineOptions, 'maxPoints'>): LineMaterial {
  return new LineMaterial({
    color: new THREE.Color(options.color).getHex(),
    linewidth: options.widthPx ?? 3,
    dashed: options.dashed ?? false,
    dashSize: options.dashSize ?? 0.12,
    gapSize: options.gapSize ?? options.dashSize ?? 0.12,
    transparent: (options.opacity ?? 1) < 1,
    opacity: options.opacity ?? 1,
  });
}

/** Widths (CSS px) from which a solid line keeps its round caps (see thick-segments.ts). */
export const CAPS_FROM_PX = 2;

/** Whether a line of these options keeps its caps: a dashed line's shader discards them anyway. */
export const wantsCaps = (dashed: boolean, widthPx: number): boolean => !dashed && widthPx >= CAPS_FROM_PX;

export function createPolyline(options: PolylineOptions): Polyline {
  const maxSegments = Math.max(1, options.maxPoints - 1);
  const dashed = options.dashed ?? false;
  const material = lineMaterial(options);
  const segs = createThickSegments(maxSegments, material, {
    caps: wantsCaps(dashed, options.widthPx ?? 3),
    dashed,
  });
  let pointCount = 0;

  return {
    object: segs.object,
    setPoints(xyz, count) {
      pointCount = Math.min(count, maxSegments + 1);
      segs.setPolyline(xyz, pointCount);
    },
    setVisibleCount(count) {
      segs.show(Math.min(count, pointCount) - 1);
    },
    setWidth(px) {
      material.linewidth = px;
    },
    setColor(color) {
      material.color.set(color);
    },
    segmentCount: () => segs.count,
    segmentEnds: (s, a, b) => segs.ends(s, a, b),
    dispose() {
      segs.dispose();
      material.dispose();
    },
  };
}
