/**
 * The stereographic rig's picture (picture.ts: the grid and the letter F in the plane), drawn three
 * times: in the plane as the Möbius map of q moves it (only what lies inside the drawn disc), its
 * ghost (the plane's picture where it starts) and lifted onto the sphere (turned as one by the rig).
 *
 * The 21 pieces are drawn in two batches, the grid and the F's strokes (thicker, in the accent
 * colour), and each drawing of a batch is one mesh of segments (ThickSegments.setPairs): one draw
 * instead of one a piece, since each object drawn costs three.js its own work every frame. Buffers
 * are made once; `lift` and `move` write in place.
 */
import * as THREE from 'three';
import type { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import {
  inverseStereographicS2,
  mobiusApply,
  type Mobius,
  type MutComplex,
  type MutVec3,
  type Vec3,
} from '../../math';
import { COLORS } from '../../render/colors';
import { lineMaterial, wantsCaps } from '../../render/polyline';
import { createThickSegments, type ThickSegments } from '../../render/thick-segments';
import { samplePicture } from './model-picture';

/** One line of the picture (a grid line or a stroke of the F), sampled. */
interface Piece {
  /** Points ζ in the plane, flat re, im. */
  zeta: Float64Array;
  /** The same points lifted onto the sphere by the rig's projection (flat xyz). */
  lifted: Float64Array;
  count: number;
}

/** The pieces of one kind, and the three meshes that draw them. */
interface Batch {
  readonly accent: boolean;
  readonly pieces: Piece[];
  readonly plane: ThickSegments;
  readonly ghost: ThickSegments;
  readonly sphere: ThickSegments;
  readonly materials: { plane: LineMaterial; ghost: LineMaterial; sphere: LineMaterial };
}

/** The rig's plane: ζ = re + i im to the point re·e1 + im·e2 (in the rig's frame). */
export type ToPlane = (w: MutComplex, out: MutVec3) => MutVec3;

export interface PictureMesh {
  /**
   * The picture for the rig's frame (e1, e2 span the plane, en is the pole): lifted onto the sphere
   * by the inverse projection (p⁻¹(ζ) in that frame), and the ghost where the picture starts.
   */
  lift(e1: Vec3, e2: Vec3, en: Vec3, toPlane: ToPlane): void;
  /**
   * The plane's picture moved by the Möbius map `m` (mobiusOfQuatFromPole's [a, b, c, d], flat):
   * a segment between two neighbouring samples that both lie in the disc of radius `bound`, unless
   * they are farther apart than `bound` (the image went through infinity between them).
   */
  move(m: Mobius, bound: number, toPlane: ToPlane): void;
  /** The grid's colours (the F keeps the accent) and the theme's line width. */
  setColors(grid: string, ghost: string, widthPx: number): void;
  setVisible(v: boolean): void;
  dispose(): void;
}

const _z: MutComplex = [0, 0];
const _w: MutComplex = [0, 0];
const _x: MutVec3 = [0, 0, 0];
const _y: MutVec3 = [0, 0, 0];

/** The picture's meshes: the plane's and the ghost's under `planeParent`, the sphere's under `sphereParent`. */
export function createPictureMesh(planeParent: THREE.Object3D, sphereParent: THREE.Object3D): PictureMesh {
  const segmentsOf = (pieces: Piece[]): number => pieces.reduce((n, p) => n + p.count - 1, 0);
  function segments(maxSegments: number, material: LineMaterial, widthPx: number): ThickSegments {
    return createThickSegments(Math.max(1, maxSegments), material, {
      caps: wantsCaps(false, widthPx),
      dashed: false,
    });
  }
  function createBatch(pieces: Piece[], accent: boolean): Batch {
    const color = accent ? COLORS.bodyAccent : COLORS.body;
    const widths = { plane: accent ? 3 : 1.5, ghost: 1, sphere: accent ? 2.5 : 1.2 };
    const materials = {
      plane: lineMaterial({ color, widthPx: widths.plane }),
      // Straight in the plane: each piece's ghost is one segment, between its two ends.
      ghost: lineMaterial({ color, widthPx: widths.ghost, opacity: 0.35 }),
      sphere: lineMaterial({ color, widthPx: widths.sphere }),
    };
    const b: Batch = {
      accent,
      pieces,
      plane: segments(segmentsOf(pieces), materials.plane, widths.plane),
      ghost: segments(pieces.length, materials.ghost, widths.ghost),
      sphere: segments(segmentsOf(pieces), materials.sphere, widths.sphere),
      materials,
    };
    planeParent.add(b.plane.object, b.ghost.object);
    sphereParent.add(b.sphere.object);
    return b;
  }
  const picture = samplePicture();
  const batches: Batch[] = [false, true].map((accent) =>
    createBatch(
      picture
        .filter((p) => p.accent === accent)
        .map((p) => ({ zeta: p.zeta, lifted: new Float64Array(3 * p.count), count: p.count })),
      accent,
    ),
  );
  /** Segments as pairs of points (flat ax, ay, az, bx, by, bz), for the largest drawing of a batch. */
  const pairs = new Float32Array(6 * Math.max(...batches.map((b) => segmentsOf(b.pieces))));

  return {
    lift(e1, e2, en, toPlane) {
      for (const b of batches) {
        let nSphere = 0;
        for (const s of b.pieces) {
          for (let i = 0; i < s.count; i++) {
            _z[0] = s.zeta[2 * i];
            _z[1] = s.zeta[2 * i + 1];
            const l = inverseStereographicS2(_z, _y);
            // lifted = R_r(p⁻¹(ζ)): the frame's columns e1, e2, en.
            s.lifted[3 * i] = e1[0] * l[0] + e2[0] * l[1] + en[0] * l[2];
            s.lifted[3 * i + 1] = e1[1] * l[0] + e2[1] * l[1] + en[1] * l[2];
            s.lifted[3 * i + 2] = e1[2] * l[0] + e2[2] * l[1] + en[2] * l[2];
          }
          // Each lifted point to the next (the rig turns the sphere's picture as one).
          for (let i = 0; i + 1 < s.count; i++, nSphere++)
            for (let k = 0; k < 6; k++) pairs[6 * nSphere + k] = s.lifted[3 * i + k];
        }
        b.sphere.setPairs(pairs, nSphere);
        // The ghosts: each piece is straight in the plane (and toPlane is linear), so one segment
        // between its two ends draws it.
        let nGhost = 0;
        for (const s of b.pieces) {
          for (let e = 0; e < 2; e++) {
            const i = e === 0 ? 0 : s.count - 1;
            _z[0] = s.zeta[2 * i];
            _z[1] = s.zeta[2 * i + 1];
            toPlane(_z, _x);
            pairs[6 * nGhost + 3 * e] = _x[0];
            pairs[6 * nGhost + 3 * e + 1] = _x[1];
            pairs[6 * nGhost + 3 * e + 2] = _x[2];
          }
          nGhost++;
        }
        b.ghost.setPairs(pairs, nGhost);
      }
    },
    move(m, bound, toPlane) {
      const r2 = bound * bound;
      for (const b of batches) {
        let n = 0;
        for (const s of b.pieces) {
          let inPrev = false;
          let px = 0;
          let py = 0;
          let pz = 0;
          for (let i = 0; i < s.count; i++) {
            _z[0] = s.zeta[2 * i];
            _z[1] = s.zeta[2 * i + 1];
            const w = mobiusApply(m, _z, _w);
            if (w === null || w[0] * w[0] + w[1] * w[1] > r2) {
              inPrev = false;
              continue;
            }
            toPlane(w, _x);
            const x = _x[0];
            const y = _x[1];
            const z = _x[2];
            if (inPrev && (x - px) * (x - px) + (y - py) * (y - py) + (z - pz) * (z - pz) <= r2) {
              const o = 6 * n++;
              pairs[o] = px;
              pairs[o + 1] = py;
              pairs[o + 2] = pz;
              pairs[o + 3] = x;
              pairs[o + 4] = y;
              pairs[o + 5] = z;
            }
            inPrev = true;
            px = x;
            py = y;
            pz = z;
          }
        }
        b.plane.setPairs(pairs, n);
      }
    },
    setColors(grid, ghost, w) {
      for (const b of batches) {
        if (!b.accent) {
          b.materials.plane.color.set(grid);
          b.materials.sphere.color.set(grid);
          b.materials.ghost.color.set(ghost);
        }
        b.materials.plane.linewidth = b.accent ? w + 1 : Math.max(1, w * 0.75);
        b.materials.sphere.linewidth = b.accent ? w : Math.max(1, w * 0.6);
      }
    },
    setVisible(v) {
      for (const b of batches) b.plane.object.visible = b.ghost.object.visible = b.sphere.object.visible = v;
    },
    dispose() {
      for (const b of batches) {
        for (const segs of [b.plane, b.ghost, b.sphere]) {
          segs.object.removeFromParent();
          segs.dispose();
        }
        for (const mat of Object.values(b.materials)) mat.dispose();
      }
    },
  };
}
