/**
 * The stereographic rig's picture (model-picture.ts: the grid and the letter F in the plane), drawn
 * three times: in the plane as its Möbius map moves it ("after", in the colour of q, which moves
 * it: the grid, and the F thick), its ghost where it starts ("before", in the body's grey), and
 * lifted onto the sphere (turned as one by the rig): the F in q's colour, the grid faint, so the
 * sphere's lines do not cover the plane's.
 *
 * The 17 pieces are drawn in two batches, the grid and the F's strokes, and each drawing of a batch
 * is one mesh of segments (ThickSegments.setPairs): one draw instead of one a piece, since each
 * object drawn costs three.js its own work every frame. Buffers are made once; `lift` and `move`
 * write in place. The plane is the rig's x₃ = 0, its complex coordinate ζ = x₁ + i x₂.
 */
import type * as THREE from 'three';
import type { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import {
  inverseStereographicS2,
  mobiusApply,
  type Complex,
  type Mobius,
  type MutComplex,
  type MutVec3,
} from '../../math';
import { COLORS } from '../../render/colors';
import { lineMaterial, wantsCaps } from '../../render/polyline';
import { createThickSegments, type ThickSegments } from '../../render/thick-segments';
import { samplePicture } from './model-picture';

/** One line of the picture (a grid line or a stroke of the F), sampled. */
interface Piece {
  /** Points ζ in the plane, flat re, im. */
  zeta: Float64Array;
  count: number;
}

/** The three drawings of one batch: after (the plane), before (its ghost), on the sphere. */
type Drawing = 'plane' | 'ghost' | 'sphere';

/** The pieces of one kind, and the three meshes that draw them. */
interface Batch {
  readonly accent: boolean;
  readonly pieces: Piece[];
  readonly meshes: Record<Drawing, ThickSegments>;
  readonly materials: Record<Drawing, LineMaterial>;
}

/**
 * Widths (CSS px) of each drawing for the theme's line width w, and their opacities: the plane's
 * picture the figure's subject, its ghost lighter, the sphere's grid faint.
 */
function widthOf(d: Drawing, accent: boolean, w: number): number {
  if (d === 'plane') return accent ? w + 2 : w;
  if (d === 'ghost') return accent ? w + 1 : Math.max(1, 0.75 * w);
  return accent ? w + 0.5 : 1;
}
const OPACITY: Record<Drawing, { grid: number; accent: number }> = {
  plane: { grid: 0.95, accent: 1 },
  ghost: { grid: 0.6, accent: 0.9 },
  sphere: { grid: 0.3, accent: 1 },
};

export interface PictureMesh {
  /**
   * The picture lifted onto the rig's sphere, whose centre is over c (`liftToSphereOver`, in the
   * sphere's own frame: p⁻¹(ζ − c)), and the ghost where the picture starts.
   */
  lift(c: Complex): void;
  /**
   * The plane's picture moved by the Möbius map `m` (flat [a, b, γ, δ]): a segment between two
   * neighbouring samples that both lie in the disc of radius `bound`, unless they are farther apart
   * than `bound` (the image went through infinity between them).
   */
  move(m: Mobius, bound: number): void;
  /** The theme's line width. */
  setWidth(widthPx: number): void;
  setVisible(v: boolean): void;
  dispose(): void;
}

const _z: MutComplex = [0, 0];
const _w: MutComplex = [0, 0];
const _y: MutVec3 = [0, 0, 0];

/** The picture's meshes: the plane's and the ghost's under `planeParent`, the sphere's under `sphereParent`. */
export function createPictureMesh(planeParent: THREE.Object3D, sphereParent: THREE.Object3D): PictureMesh {
  const segmentsOf = (pieces: Piece[]): number => pieces.reduce((n, p) => n + p.count - 1, 0);
  const DRAWINGS: readonly Drawing[] = ['plane', 'ghost', 'sphere'];
  function createBatch(pieces: Piece[], accent: boolean): Batch {
    const materials = {} as Record<Drawing, LineMaterial>;
    const meshes = {} as Record<Drawing, ThickSegments>;
    for (const d of DRAWINGS) {
      const widthPx = widthOf(d, accent, 2);
      materials[d] = lineMaterial({
        color: d === 'ghost' ? COLORS.body : COLORS.q,
        widthPx,
        opacity: OPACITY[d][accent ? 'accent' : 'grid'],
      });
      // Straight in the plane: each piece's ghost is one segment, between its two ends.
      const most = d === 'ghost' ? pieces.length : segmentsOf(pieces);
      meshes[d] = createThickSegments(Math.max(1, most), materials[d], {
        caps: wantsCaps(false, widthPx),
        dashed: false,
      });
    }
    // The ghost under the moved picture; the F over the grid.
    meshes.ghost.object.renderOrder = accent ? 1 : 0;
    meshes.plane.object.renderOrder = accent ? 3 : 2;
    planeParent.add(meshes.ghost.object, meshes.plane.object);
    sphereParent.add(meshes.sphere.object);
    return { accent, pieces, meshes, materials };
  }
  const picture = samplePicture();
  const batches: Batch[] = [false, true].map((accent) =>
    createBatch(
      picture.filter((p) => p.accent === accent).map((p) => ({ zeta: p.zeta, count: p.count })),
      accent,
    ),
  );
  /** Segments as pairs of points (flat ax, ay, az, bx, by, bz), for the largest drawing of a batch. */
  const pairs = new Float32Array(6 * Math.max(...batches.map((b) => segmentsOf(b.pieces))));

  /** Each lifted point to the next (the rig turns the sphere's picture as one). */
  function liftBatch(b: Batch, c: Complex): void {
    let n = 0;
    for (const s of b.pieces) {
      for (let i = 0; i < s.count; i++) {
        _z[0] = s.zeta[2 * i] - c[0];
        _z[1] = s.zeta[2 * i + 1] - c[1];
        inverseStereographicS2(_z, _y);
        if (i > 0) for (let k = 0; k < 3; k++) pairs[6 * n + 3 + k] = _y[k];
        if (i > 0) n++;
        if (i + 1 < s.count) for (let k = 0; k < 3; k++) pairs[6 * n + k] = _y[k];
      }
    }
    b.meshes.sphere.setPairs(pairs, n);
    // The ghosts: each piece is straight in the plane, so one segment between its two ends draws it.
    let g = 0;
    for (const s of b.pieces) {
      const last = 2 * (s.count - 1);
      pairs[6 * g] = s.zeta[0];
      pairs[6 * g + 1] = s.zeta[1];
      pairs[6 * g + 2] = 0;
      pairs[6 * g + 3] = s.zeta[last];
      pairs[6 * g + 4] = s.zeta[last + 1];
      pairs[6 * g + 5] = 0;
      g++;
    }
    b.meshes.ghost.setPairs(pairs, g);
  }

  function moveBatch(b: Batch, m: Mobius, bound: number): void {
    const r2 = bound * bound;
    let n = 0;
    for (const s of b.pieces) {
      let inPrev = false;
      let px = 0;
      let py = 0;
      for (let i = 0; i < s.count; i++) {
        _z[0] = s.zeta[2 * i];
        _z[1] = s.zeta[2 * i + 1];
        const w = mobiusApply(m, _z, _w);
        if (w === null || w[0] * w[0] + w[1] * w[1] > r2) {
          inPrev = false;
          continue;
        }
        const x = w[0];
        const y = w[1];
        if (inPrev && (x - px) * (x - px) + (y - py) * (y - py) <= r2) {
          const o = 6 * n++;
          pairs[o] = px;
          pairs[o + 1] = py;
          pairs[o + 2] = 0;
          pairs[o + 3] = x;
          pairs[o + 4] = y;
          pairs[o + 5] = 0;
        }
        inPrev = true;
        px = x;
        py = y;
      }
    }
    b.meshes.plane.setPairs(pairs, n);
  }

  return {
    lift(c) {
      for (const b of batches) liftBatch(b, c);
    },
    move(m, bound) {
      for (const b of batches) moveBatch(b, m, bound);
    },
    setWidth(w) {
      for (const b of batches) for (const d of DRAWINGS) b.materials[d].linewidth = widthOf(d, b.accent, w);
    },
    setVisible(v) {
      for (const b of batches) for (const d of DRAWINGS) b.meshes[d].object.visible = v;
    },
    dispose() {
      for (const b of batches)
        for (const d of DRAWINGS) {
          b.meshes[d].object.removeFromParent();
          b.meshes[d].dispose();
          b.materials[d].dispose();
        }
    },
  };
}
