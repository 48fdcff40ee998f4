/**
 * The 3-sphere of unit quaternions, stereographically projected from −1 into ℝ³, as a reusable
 * gizmo: p(q) = x/(1 + a0) for q = (a0, x) (docs/lecture-notes.md §3.11; src/math `stereographic`).
 *
 * What the frame draws (a sparse, readable picture of S³):
 * - the origin, which is 1;
 * - the great circles through 1 and ±i, ±j, ±k: each passes through −1, the pole of the projection,
 *   so each projects to a whole straight line, the i, j or k axis (drawn out to the bounded region's
 *   edge, with an arrowhead there: the line goes on to −1 at infinity);
 * - the sphere of pure unit quaternions (a0 = 0), which projects to the unit sphere, with its three
 *   great circles through two of ±i, ±j, ±k (circles in the coordinate planes);
 * - labels 1, ±i, ±j, ±k on those points, and "−1 (at infinity)" at the arrowhead of the k line.
 *
 * Everything outside the ball of radius `bound` is "near −1": `project` clamps such points onto the
 * ball's surface (and says so) instead of drawing them far away, and returns 'infinity' for −1
 * itself. `createS3Trace` draws a path on S³ (a polyline of quaternions) through `project`, broken
 * where it leaves the bounded region, with no allocation per update; `reveal` then draws a prefix
 * of it (a path computed once, shown as far as an animation has gone: nothing recomputed per frame).
 *
 * Few draw objects (each costs per frame): the arrowheads and the points ±e of one unit are one mesh.
 *
 * The frame is translated only, never rotated: its i, j, k directions are the world's, so p(q) for a
 * rotation about u lies along u in the same picture as the body.
 */
import * as THREE from 'three';
import type { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { stereographic } from '../math';
import type { MutVec3, Quat } from '../math/types';
import { COLORS } from './colors';
import { LABEL_PRIORITY, type LabelLayer, setLabelColor } from './labels';
import { lineMaterial, wantsCaps } from './polyline';
import { createThickSegments, fixedThickSegments } from './thick-segments';
import { disposeObject } from './dispose';

/** Where `project` put a point: inside the ball, clamped onto its surface, or at −1 (infinity). */
export type S3ProjectStatus = 'finite' | 'clamped' | 'infinity';

export interface S3FrameOptions {
  /** Radius of the bounded region, in world units (the pure unit quaternions are the unit sphere). Default 3. */
  bound?: number;
  /** Width of the frame's thick lines, CSS pixels. Default 2 (use THEME_VIEW[theme].lineWidthPx). */
  lineWidthPx?: number;
  /** When given, the frame labels its points in this layer (CSS2D text, a second cue beside colour). */
  labels?: LabelLayer;
  /** The label of the point at infinity, in the reader's language. Default "−1 (at infinity)". */
  infinityText?: string;
  /** Colour of the neutral labels (1, −1) and of the sphere's circles; default a mid grey. */
  neutralColor?: THREE.ColorRepresentation;
  /** Opacity of the sphere of pure unit quaternions. Default 0.12. */
  sphereOpacity?: number;
}

export interface S3Frame {
  /** Everything the frame draws; add it to the scene (translate it where it should sit). */
  readonly group: THREE.Group;
  /** Radius of the bounded region. */
  readonly bound: number;
  /**
   * p(q) for a unit quaternion q, in the frame's own coordinates (add `group.position` for world
   * coordinates, or parent your points to `group`), written into `out`. Beyond `bound` the point is
   * clamped onto the bounding sphere along its direction ('clamped'); at q = −1 'infinity' is
   * returned and `out` is left unchanged. No allocation.
   */
  project(q: Quat, out: THREE.Vector3): S3ProjectStatus;
  setLineWidth(px: number): void;
  setInfinityText(text: string): void;
  /** The neutral colour of the sphere's circles and the 1 mark, and (when given) of the 1 and −1 labels. */
  setNeutralColor(color: THREE.ColorRepresentation, labelColor?: string): void;
  /** Disposes the frame's geometries, materials and labels (and removes the group from its parent). */
  dispose(): void;
}

const _p: MutVec3 = [0, 0, 0];

/** A thick line through fixed segments given as pairs of points (flat xyz xyz ...). */
function fixedSegments(points: number[], color: THREE.ColorRepresentation, widthPx: number): FixedLine {
  const material = lineMaterial({ color, widthPx });
  const segments = fixedThickSegments(points, material, { caps: wantsCaps(false, widthPx), dashed: false });
  return Object.assign(segments.object, { lineMaterial: material });
}
/** A fixed line's mesh, with its material typed. */
type FixedLine = THREE.Mesh & { lineMaterial: LineMaterial };

/** A circle of radius r in the plane spanned by the unit vectors a and b, as segment pairs. */
function circleSegments(r: number, a: readonly number[], b: readonly number[], n = 96): number[] {
  const out: number[] = [];
  for (let s = 0; s < n; s++) {
    for (const t of [s, s + 1]) {
      const phi = (2 * Math.PI * t) / n;
      const c = Math.cos(phi) * r;
      const sn = Math.sin(phi) * r;
      out.push(c * a[0] + sn * b[0], c * a[1] + sn * b[1], c * a[2] + sn * b[2]);
    }
  }
  return out;
}

/** What the frame's parts add to it: its thick lines (for their widths) and its labels. */
interface FrameParts {
  readonly group: THREE.Group;
  readonly lines: FixedLine[];
  readonly labels: CSS2DObject[];
  readonly layer: LabelLayer | undefined;
}

/**
 * The three great circles through 1 and ±e, e = i, j, k: lines through the origin out to the
 * bounded region's edge, each with its arrowheads there (the line runs on to −1 at infinity) and the
 * points ±e on the unit sphere, one mesh per unit, and the labels ±e.
 */
function addUnitLines(
  parts: FrameParts,
  bound: number,
  widthPx: number,
  dotGeometry: THREE.BufferGeometry,
): void {
  const units = [
    { name: 'i', dir: [1, 0, 0], color: COLORS.i },
    { name: 'j', dir: [0, 1, 0], color: COLORS.j },
    { name: 'k', dir: [0, 0, 1], color: COLORS.k },
  ] as const;
  const headGeometry = new THREE.ConeGeometry(0.07, 0.22, 16);
  const up = new THREE.Vector3(0, 1, 0);
  const place = new THREE.Matrix4();
  const turn = new THREE.Quaternion();
  const unit = new THREE.Vector3(1, 1, 1);
  for (const { name, dir, color } of units) {
    const [x, y, z] = dir;
    const line = fixedSegments(
      [-bound * x, -bound * y, -bound * z, bound * x, bound * y, bound * z],
      color,
      widthPx,
    );
    line.name = `s3-line-${name}`;
    parts.lines.push(line);
    parts.group.add(line);
    const pieces: THREE.BufferGeometry[] = [];
    for (const sign of [1, -1]) {
      const d = new THREE.Vector3(sign * x, sign * y, sign * z);
      turn.setFromUnitVectors(up, d);
      pieces.push(
        headGeometry.clone().applyMatrix4(place.compose(d.clone().multiplyScalar(bound), turn, unit)),
      );
      pieces.push(dotGeometry.clone().translate(d.x, d.y, d.z));
      if (parts.layer) {
        const text = sign > 0 ? name : `−${name}`;
        // The axes' names give way to the labels of what a scene puts on the frame.
        parts.labels.push(
          parts.layer.add(parts.group, text, color, d.clone().multiplyScalar(1.16), {
            priority: LABEL_PRIORITY.axis,
          }),
        );
      }
    }
    const marks = new THREE.Mesh(mergeGeometries(pieces), new THREE.MeshBasicMaterial({ color }));
    for (const g of pieces) g.dispose();
    marks.name = `s3-marks-${name}`;
    parts.group.add(marks);
  }
  headGeometry.dispose();
}

/**
 * The sphere of pure unit quaternions. 40 × 26 facets: a sphere 200 px across is within 0.8 px of
 * round at its rim (software WebGL pays for each triangle every frame; 48 × 32 drew 45 % more).
 */
function pureSphere(
  neutral: THREE.Color,
  opacity: number,
): THREE.Mesh<THREE.SphereGeometry, THREE.MeshBasicMaterial> {
  const sphere = new THREE.Mesh(
    new THREE.SphereGeometry(1, 40, 26),
    new THREE.MeshBasicMaterial({
      color: neutral,
      transparent: true,
      opacity,
      depthWrite: false,
      side: THREE.DoubleSide,
      // One pass for both sides: three.js's two-pass transparent double side rebuilds the program's
      // parameters every frame (it flips `side` and `needsUpdate`); with depthWrite off, one pass looks the same.
      forceSinglePass: true,
    }),
  );
  sphere.name = 's3-pure-sphere';
  sphere.renderOrder = -1;
  return sphere;
}

/** The labels of 1 (at the origin) and of −1 (at infinity, above the k line's arrowhead). */
function neutralLabels(
  parts: FrameParts,
  css: string,
  bound: number,
  infinityText: string | undefined,
): { one: CSS2DObject | null; infinity: CSS2DObject | null } {
  const layer = parts.layer;
  if (!layer) return { one: null, infinity: null };
  const one = layer.add(parts.group, '1', css, new THREE.Vector3(0.12, -0.12, -0.16));
  parts.labels.push(one);
  // An empty `infinityText` leaves the label out (a figure that has no room for it).
  if (infinityText === '') return { one, infinity: null };
  const infinity = layer.add(
    parts.group,
    infinityText ?? '−1 (at infinity)',
    css,
    new THREE.Vector3(0, 0, bound + 0.62),
    // The longest label of the frame, and the least needed: it gives way to every other.
    { priority: LABEL_PRIORITY.axis - 10 },
  );
  parts.labels.push(infinity);
  return { one, infinity };
}

/** p(q) clamped to the ball of radius `bound` (S3Frame.project). */
function projectInBall(q: Quat, bound: number, out: THREE.Vector3): S3ProjectStatus {
  const p = stereographic(q, _p);
  if (p === null) return 'infinity';
  const len = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (!Number.isFinite(len)) return 'infinity';
  if (len > bound) {
    const k = bound / len;
    out.set(p[0] * k, p[1] * k, p[2] * k);
    return 'clamped';
  }
  out.set(p[0], p[1], p[2]);
  return 'finite';
}

/** Creates the projected S³ frame (see the file's comment). */
export function createS3Frame(options: S3FrameOptions = {}): S3Frame {
  const bound = options.bound ?? 3;
  const widthPx = options.lineWidthPx ?? 2;
  const neutral = new THREE.Color(options.neutralColor ?? COLORS.body);
  const group = new THREE.Group();
  group.name = 's3-frame';
  const parts: FrameParts = { group, lines: [], labels: [], layer: options.labels };
  const dotGeometry = new THREE.SphereGeometry(0.05, 16, 12);
  addUnitLines(parts, bound, widthPx, dotGeometry);

  // 1 at the origin.
  const oneMaterial = new THREE.MeshBasicMaterial({ color: neutral });
  group.add(new THREE.Mesh(dotGeometry, oneMaterial));

  // The sphere of pure unit quaternions, and its three great circles through ±i, ±j, ±k.
  const sphere = pureSphere(neutral, options.sphereOpacity ?? 0.12);
  group.add(sphere);
  const circles = fixedSegments(
    [
      ...circleSegments(1, [1, 0, 0], [0, 1, 0]),
      ...circleSegments(1, [0, 1, 0], [0, 0, 1]),
      ...circleSegments(1, [0, 0, 1], [1, 0, 0]),
    ],
    neutral,
    Math.max(1, widthPx / 2),
  );
  circles.name = 's3-pure-circles';
  parts.lines.push(circles);
  group.add(circles);

  const { one: oneLabel, infinity: infinityLabel } = neutralLabels(
    parts,
    `#${neutral.getHexString()}`,
    bound,
    options.infinityText,
  );
  const layer = parts.layer;

  return {
    group,
    bound,
    project: (q, out) => projectInBall(q, bound, out),
    setLineWidth(px) {
      for (const l of parts.lines) l.lineMaterial.linewidth = l === circles ? Math.max(1, px / 2) : px;
    },
    setInfinityText(text) {
      if (layer && infinityLabel) layer.setText(infinityLabel, text);
    },
    setNeutralColor(color, labelColor) {
      neutral.set(color);
      oneMaterial.color.set(neutral);
      sphere.material.color.set(neutral);
      circles.lineMaterial.color.set(neutral);
      const css = labelColor ?? `#${neutral.getHexString()}`;
      if (oneLabel) setLabelColor(oneLabel, css);
      if (infinityLabel) setLabelColor(infinityLabel, css);
    },
    dispose() {
      for (const l of parts.labels) {
        l.removeFromParent();
        l.element.remove();
      }
      parts.labels.length = 0;
      group.removeFromParent();
      disposeObject(group);
    },
  };
}

export interface S3TraceOptions {
  color: THREE.ColorRepresentation;
  /** The most quaternions a path will hold (the buffers are this big, made once). */
  maxPoints: number;
  widthPx?: number;
  /** Dashed (a second cue beside colour); dash length in world units. */
  dashed?: boolean;
  dashSize?: number;
}

export interface S3Trace {
  /** A mesh with the trace's line material (render/thick-segments.ts). */
  readonly object: THREE.Mesh;
  /**
   * Draws the path through the first `count` quaternions of `quats` (flat a0, a1, a2, a3, ...),
   * projected with `frame.project`: a segment is left out where it touches −1 or runs outside the
   * bounded region at both ends, or where its ends are farther apart than the region's radius
   * (the path jumped through infinity between two samples). No allocation.
   */
  setPath(quats: ArrayLike<number>, count: number): void;
  /**
   * Draws only the part of the last `setPath` path through its first `count` quaternions (all of
   * it for count ≥ the path's length): the segments computed once are kept, nothing is recomputed
   * and nothing allocated. `setPath` draws the whole path again.
   */
  reveal(count: number): void;
  setWidth(px: number): void;
  /** Segments drawn now, and segment s's ends (for tests and checks). */
  segmentCount(): number;
  segmentEnds(s: number, a: THREE.Vector3, b: THREE.Vector3): void;
  dispose(): void;
}

const _qa: [number, number, number, number] = [1, 0, 0, 0];
const _pa = new THREE.Vector3();
const _pb = new THREE.Vector3();

/** A path on S³ drawn in the projected frame (add `object` to `frame.group`). */
export function createS3Trace(frame: S3Frame, options: S3TraceOptions): S3Trace {
  const maxSegments = Math.max(1, options.maxPoints - 1);
  /** For each segment written, the index of its end point in the path; the segments' ends. */
  const segmentEnd = new Int32Array(maxSegments);
  const pairs = new Float32Array(6 * maxSegments);
  let segmentCount = 0;
  const material = lineMaterial(options);
  const dashed = options.dashed ?? false;
  const segs = createThickSegments(maxSegments, material, {
    caps: wantsCaps(dashed, options.widthPx ?? 3),
    dashed,
  });
  const object = segs.object;
  const bound = frame.bound;

  function load(quats: ArrayLike<number>, i: number, out: THREE.Vector3): S3ProjectStatus {
    _qa[0] = quats[4 * i];
    _qa[1] = quats[4 * i + 1];
    _qa[2] = quats[4 * i + 2];
    _qa[3] = quats[4 * i + 3];
    return frame.project(_qa, out);
  }

  return {
    object,
    setPath(quats, count) {
      const n = Math.min(count, maxSegments + 1);
      let written = 0;
      let prev: S3ProjectStatus = n > 0 ? load(quats, 0, _pa) : 'infinity';
      for (let i = 1; i < n; i++) {
        const cur = load(quats, i, _pb);
        const skip =
          prev === 'infinity' ||
          cur === 'infinity' ||
          (prev === 'clamped' && cur === 'clamped') ||
          _pa.distanceTo(_pb) > bound;
        if (!skip) {
          const o = 6 * written;
          pairs[o] = _pa.x;
          pairs[o + 1] = _pa.y;
          pairs[o + 2] = _pa.z;
          pairs[o + 3] = _pb.x;
          pairs[o + 4] = _pb.y;
          pairs[o + 5] = _pb.z;
          segmentEnd[written] = i;
          written++;
        }
        _pa.copy(_pb);
        prev = cur;
      }
      segmentCount = written;
      // Measured along the drawn segments (for dashes), as if they were one line.
      segs.setPairs(pairs, written);
    },
    reveal(count) {
      // The segments are in path order: the first one whose end lies beyond `count - 1` (binary search).
      let lo = 0;
      let hi = segmentCount;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (segmentEnd[mid] < count) lo = mid + 1;
        else hi = mid;
      }
      segs.show(lo);
    },
    setWidth(px) {
      material.linewidth = px;
    },
    segmentCount: () => segs.count,
    segmentEnds: (s, a, b) => segs.ends(s, a, b),
    dispose() {
      object.removeFromParent();
      segs.dispose();
      material.dispose();
    },
  };
}
