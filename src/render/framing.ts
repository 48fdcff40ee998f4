/**
 * Camera framing, pure (no renderer): how far a perspective camera must stand for a bounding sphere
 * to fill a given share of the view's shorter side. `Viewport.frameBox` uses it; tests run in Node.
 */

/** Share of the view's shorter side that a framed box's bounding sphere fills by default. */
export const FRAME_FILL = 0.8;

/**
 * The distance from the sphere's centre at which a sphere of `radius` spans `fill` of the view's
 * shorter side, for a camera with vertical field of view `fovDeg` and aspect `aspect` (width/height).
 * The sphere's silhouette has angular radius asin(r/d); it must equal atan(fill·tan(fov/2)), with
 * fov the narrower of the vertical and horizontal fields.
 */
export function fitDistance(
  radius: number,
  fovDeg: number,
  aspect: number,
  fill: number = FRAME_FILL,
): number {
  if (!(radius > 0) || !Number.isFinite(radius))
    throw new RangeError('fitDistance: the radius must be a positive number');
  if (!(fill > 0 && fill <= 1)) throw new RangeError('fitDistance: fill must be in (0, 1]');
  const halfV = (fovDeg * Math.PI) / 180 / 2;
  const halfH = Math.atan(Math.tan(halfV) * Math.max(aspect, 1e-6));
  const half = Math.min(halfV, halfH);
  return radius / Math.sin(Math.atan(fill * Math.tan(half)));
}

/** An axis-aligned box, as `frameBox` takes it. */
export interface Box3Like {
  readonly min: readonly [number, number, number];
  readonly max: readonly [number, number, number];
}

/** The centre and radius of a box's bounding sphere (radius at least `minRadius`). */
export function boundingSphere(
  box: Box3Like,
  minRadius = 1e-3,
): { centre: [number, number, number]; radius: number } {
  const c: [number, number, number] = [
    (box.min[0] + box.max[0]) / 2,
    (box.min[1] + box.max[1]) / 2,
    (box.min[2] + box.max[2]) / 2,
  ];
  const r = Math.hypot(box.max[0] - c[0], box.max[1] - c[1], box.max[2] - c[2]);
  return { centre: c, radius: Math.max(r, minRadius) };
}

/** The smallest box holding all the given points (each [x, y, z]). */
export function boxOfPoints(points: readonly (readonly number[])[]): Box3Like {
  if (points.length === 0) throw new RangeError('boxOfPoints: no points');
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const p of points)
    for (let i = 0; i < 3; i++) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  return { min, max };
}
