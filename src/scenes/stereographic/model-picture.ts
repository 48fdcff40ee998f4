/**
 * The picture that step 3 moves by the Möbius map: a grid of lines Re ζ = c and Im ζ = c, and the
 * letter F (chiral: its mirror image is visibly another letter), sampled once as points of the plane.
 */

/** The grid: lines Re ζ = k·GRID_STEP and Im ζ = k·GRID_STEP, |k| ≤ GRID_HALF. */
const GRID_STEP = 0.5;
const GRID_HALF = 3;
const GRID_SAMPLES = 81;
const F_SAMPLES = 41;
/**
 * The letter F: three strokes in the plane, in front of the spheres (Im ζ < 0 is towards the
 * camera), away from the centre that the sphere stands over and would hide from above.
 */
const F_STROKES: readonly (readonly [number, number, number, number])[] = [
  [-1, -2, -1, -0.5],
  [-1, -0.5, -0.2, -0.5],
  [-1, -1.2, -0.4, -1.2],
];

/** The most samples of any piece. */
export const PICTURE_MAX_SAMPLES = Math.max(GRID_SAMPLES, F_SAMPLES);

/**
 * One piece of the picture, a straight segment of the plane (picture-mesh.ts draws its unmoved ghost
 * from its two ends): `count` points ζ as (re, im) pairs; `accent` for the letter's strokes.
 */
export interface PicturePiece {
  readonly zeta: Float64Array;
  readonly count: number;
  readonly accent: boolean;
}

function sampleSegment(
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  count: number,
  accent: boolean,
): PicturePiece {
  const zeta = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    const t = i / (count - 1);
    zeta[2 * i] = x0 + (x1 - x0) * t;
    zeta[2 * i + 1] = y0 + (y1 - y0) * t;
  }
  return { zeta, count, accent };
}

/** The grid's lines and the letter's strokes, in drawing order. */
export function samplePicture(): PicturePiece[] {
  const out: PicturePiece[] = [];
  const ext = GRID_HALF * GRID_STEP;
  for (let k = -GRID_HALF; k <= GRID_HALF; k++) {
    const c = k * GRID_STEP;
    out.push(sampleSegment(c, -ext, c, ext, GRID_SAMPLES, false));
    out.push(sampleSegment(-ext, c, ext, c, GRID_SAMPLES, false));
  }
  for (const [x0, y0, x1, y1] of F_STROKES) out.push(sampleSegment(x0, y0, x1, y1, F_SAMPLES, true));
  return out;
}
