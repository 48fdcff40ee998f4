/**
 * Where things stand in the figure, pure (no three.js): the body's place, the discs' centres and
 * sizes, the arcs' radii and the box the view frames. Computed from the acting planes alone, so a
 * URL gives the same figure every time. The body is put off every acting plane and away from its
 * own images: beside the planes' line for two planes that meet (so that the body, S₁(F) and the
 * final image sit at three distinct angles round the axis), beside the planes for parallel ones
 * and one plane, and by a small search round the axis for three and four planes.
 */
import { mat4MulPoint, reflectionMatrix, type Plane, type Vec3 } from '../../math';
import type { Box3Like } from '../../render/framing';
import type { IsometryInfo } from '../../math';

/** Share of the view's shorter side the framed box's bounding sphere fills. */
export const FRAME_SHARE = 0.85;

/** The F's height in world units. */
export const BODY_SCALE = 1.1;
/** Radius of a sphere round the body's origin that holds the F (its boxes and nose). */
export const BODY_RADIUS = 0.62 * BODY_SCALE;
/** The traced point in the body's own frame: the tip of the F's top bar. */
export const MARKER: Vec3 = [0.3 * BODY_SCALE, 0, 0.4 * BODY_SCALE];

/** Distance of the body from a rotation axis. */
const RING = 2.7;
/** Distance of the body from the nearest plane, one plane or parallel ones. */
const STANDOFF = BODY_RADIUS + 0.45;
/** Sideways shift of the body from the planes' common normal line (keeps it clear of handles). */
const SIDE = 1.25;
/** How far a disc's centre sits from the action, within its plane. */
const DISC_SHIFT = 0.8;
const DISC_MIN = 1.6;
const DISC_MAX = 3.0;

export interface Layout {
  /** Where the body's own origin stands (it is translated there, then moved by the matrices). */
  readonly body: Vec3;
  /** The traced point (the bar's tip) at the start. */
  readonly tracePoint: Vec3;
  /** The centre of the first image S₁(F) and of the final image T(F) (the body's origin moved). */
  readonly s1: Vec3;
  readonly image: Vec3;
  /** Per acting plane: its disc's centre (on the plane) and radius. */
  readonly discCentres: readonly Vec3[];
  readonly discRadii: readonly number[];
  /** The centre of the axis drawing (the body's foot on the axis), for two planes that meet. */
  readonly axisFoot: Vec3 | null;
  /** Radius of the arc the body's angle is drawn on (round `axisFoot`). */
  readonly ringRadius: number;
  /** What the view frames: the body, its images, the discs' centres, the axis' foot. */
  readonly box: Box3Like;
}

type V = [number, number, number];
const add = (a: readonly number[], b: readonly number[], k = 1): V => [
  a[0] + k * b[0],
  a[1] + k * b[1],
  a[2] + k * b[2],
];
const dot = (a: readonly number[], b: readonly number[]): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: readonly number[], b: readonly number[]): V => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const len = (a: readonly number[]): number => Math.hypot(a[0], a[1], a[2]);
const unit = (a: readonly number[]): V => {
  const l = len(a);
  return [a[0] / l, a[1] / l, a[2] / l];
};
const dist = (a: readonly number[], b: readonly number[]): number =>
  Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** A unit vector perpendicular to n, leaning towards +z where it can (then towards −y). */
function perpendicular(n: readonly number[]): V {
  const up: V = Math.abs(n[2]) < 0.9 ? [0, 0, 1] : [0, -1, 0];
  return unit(add(up, n, -dot(up, n)));
}

/** Distance of a point from plane (n, d), n unit. */
const planeGap = (p: Plane, x: readonly number[]): number => Math.abs(dot(p.normal, x) - p.offset);

export interface LayoutInput {
  readonly planes: readonly Plane[];
  readonly matrix: readonly number[];
  readonly info: IsometryInfo;
  /** For two planes that meet: u = n1×n2/|n1×n2| and the angle φ between the normals. */
  readonly pairAxis: Vec3 | null;
  readonly phiRad: number | null;
}

/** Axes farther than this from the origin are not laid out around (the body stays near it). */
const NEAR_AXIS = 6;

/** Clear enough: a copy this far from every plane, and copies twice this far apart, read well. */
const CLEAR = BODY_RADIUS + 0.4;

/** The direction the view looks from at first (the viewport's default camera, towards the origin). */
const VIEW_FROM = unit([4.5, 3.2, 5.5]);

/** Distance of two points as the first view sees them (across its line of sight). */
function seenApart(a: readonly number[], b: readonly number[]): number {
  const d = add(a, b, -1);
  return len(add(d, VIEW_FROM, -dot(d, VIEW_FROM)));
}

/**
 * How well a body at `x` reads: its and its images' distance from the planes, half their distance
 * from each other and their distance from the handles' gathering point `hub`, both as the first
 * view sees them, counted up to CLEAR (beyond that, nearer and more compact is better).
 */
function score(
  planes: readonly Plane[],
  copies: readonly (readonly number[])[],
  hub: readonly number[],
): number {
  let s = Infinity;
  for (const c of copies) {
    for (const p of planes) s = Math.min(s, planeGap(p, c));
    s = Math.min(s, seenApart(c, hub));
  }
  for (let i = 0; i < copies.length; i++)
    for (let j = i + 1; j < copies.length; j++) s = Math.min(s, seenApart(copies[i], copies[j]) / 2);
  return Math.min(s, CLEAR) + 0.01 * Math.min(s, 2 * CLEAR);
}

function bodyFor(inp: LayoutInput): { body: V; foot: V | null; centre: V } {
  const { planes, matrix, info } = inp;
  const s1m = reflectionMatrix(planes[0]);
  const copiesOf = (x: V): V[] => {
    const out: V[] = [x, mat4MulPoint(matrix, x, [0, 0, 0])];
    if (planes.length >= 2) out.push(mat4MulPoint(s1m, x, [0, 0, 0]));
    return out;
  };
  const axisPoint = info.axisPoint;
  const axisDir = info.axisDirection;
  const hasAxis =
    (info.type === 'rotation' || info.type === 'screw') &&
    axisPoint !== undefined &&
    axisDir !== undefined &&
    len(axisPoint) < NEAR_AXIS;
  if (hasAxis) {
    // Round the axis, in the plane ⊥ u through the axis point (for a screw also a little up or
    // down it): the place where the body and its images are farthest from the planes and apart.
    const u = unit(inp.pairAxis ?? axisDir);
    const e1 = perpendicular(u);
    const e2 = cross(u, e1);
    let best: V = add(axisPoint, e1, RING);
    let bestFoot: V = [axisPoint[0], axisPoint[1], axisPoint[2]];
    let bestScore = -Infinity;
    const heights = info.type === 'screw' ? [-1, -0.5, 0, 0.5, 1] : [0];
    for (const hgt of heights) {
      const foot = add(axisPoint, u, hgt);
      for (let k = 0; k < 72; k++) {
        const a = (k * Math.PI) / 36;
        const x = add(add(foot, e1, RING * Math.cos(a)), e2, RING * Math.sin(a));
        const s = score(planes, copiesOf(x), axisPoint) - 0.02 * Math.abs(hgt);
        if (s > bestScore + 1e-9) {
          bestScore = s;
          best = x;
          bestFoot = foot;
        }
      }
    }
    return { body: best, foot: info.type === 'rotation' ? bestFoot : null, centre: bestFoot };
  }
  // One plane, parallel planes, three planes, a far axis: beyond the planes along plane 1's normal,
  // shifted sideways, on the side that reads best.
  const n = planes[0].normal;
  const base: V = [n[0] * planes[0].offset, n[1] * planes[0].offset, n[2] * planes[0].offset];
  const side = perpendicular(n);
  let best: V = add(base, n, STANDOFF);
  let bestScore = -Infinity;
  for (const along of [
    STANDOFF,
    -STANDOFF,
    1.5 * STANDOFF,
    -1.5 * STANDOFF,
    2.2 * STANDOFF,
    -2.2 * STANDOFF,
  ]) {
    for (const k of [1, 0.5, -1]) {
      const x = add(add(base, n, along), side, SIDE * k);
      const s = score(planes, copiesOf(x), base) - 0.05 * Math.abs(along);
      if (s > bestScore + 1e-9) {
        bestScore = s;
        best = x;
      }
    }
  }
  return { body: best, foot: null, centre: base };
}

/**
 * The figure's layout for the acting planes and what they compose to. With `keep` (a drag in
 * progress) the body, the discs' sizes and their centres (moved onto the planes as they are now)
 * stay where they were, so that nothing runs away under the pointer.
 */
export function layoutOf(inp: LayoutInput, keep?: Layout): Layout {
  const { body, foot, centre } = keep
    ? {
        body: keep.body as V,
        foot: keep.axisFoot ? (keep.axisFoot as V) : null,
        centre: (keep.axisFoot ?? keep.body) as V,
      }
    : bodyFor(inp);
  const tracePoint = add(body, MARKER);
  const image = mat4MulPoint(inp.matrix, body, [0, 0, 0]) as V;
  const s1 = mat4MulPoint(reflectionMatrix(inp.planes[0]), body, [0, 0, 0]) as V;
  const copies: V[] = inp.planes.length >= 2 ? [body, s1, image] : [body, image];
  // The discs gather round the axis' foot, or the foot of the origin on plane 1.
  const action = centre;

  // Each disc: centred a little way from the action inside its own plane, in the direction that
  // keeps its handles away from the copies and the other discs' handles; sized to reach the copies.
  const discCentres: V[] = [];
  const discRadii: number[] = [];
  inp.planes.forEach((p, i) => {
    const n = p.normal;
    if (keep && keep.discCentres[i]) {
      const k = keep.discCentres[i];
      discCentres.push(add(k, n, p.offset - dot(n, k)));
      discRadii.push(keep.discRadii[i]);
      return;
    }
    const onPlane = add(action, n, p.offset - dot(n, action));
    const e1 = perpendicular(n);
    const e2 = cross(n, e1);
    let best = onPlane;
    let bestScore = -Infinity;
    for (let k = 0; k < 8; k++) {
      const a = (k * Math.PI) / 4;
      const c = add(add(onPlane, e1, DISC_SHIFT * Math.cos(a)), e2, DISC_SHIFT * Math.sin(a));
      let s = Infinity;
      for (const x of copies) s = Math.min(s, dist(c, x));
      for (const o of discCentres) s = Math.min(s, 1.5 * dist(c, o));
      if (s > bestScore + 1e-9) {
        bestScore = s;
        best = c;
      }
    }
    let r = DISC_MIN;
    for (const x of copies) {
      const proj = add(x, n, p.offset - dot(n, x));
      r = Math.max(r, dist(proj, best) + 0.5 * BODY_RADIUS);
    }
    discCentres.push(best);
    discRadii.push(Math.min(DISC_MAX, r));
  });

  const ringRadius = foot ? dist(body, foot) : RING;
  const pts: V[] = [];
  for (const c of copies)
    for (const s of [-1, 1]) {
      pts.push(add(c, [1, 0, 0], s * BODY_RADIUS), add(c, [0, 1, 0], s * BODY_RADIUS));
      pts.push(add(c, [0, 0, 1], s * BODY_RADIUS));
    }
  for (const c of discCentres) pts.push(c);
  if (foot) pts.push(foot);
  const min: V = [Infinity, Infinity, Infinity];
  const max: V = [-Infinity, -Infinity, -Infinity];
  for (const p of pts)
    for (let i = 0; i < 3; i++) {
      min[i] = Math.min(min[i], p[i]);
      max[i] = Math.max(max[i], p[i]);
    }
  return {
    body,
    tracePoint,
    s1,
    image,
    discCentres,
    discRadii,
    axisFoot: foot,
    ringRadius,
    box: { min, max },
  };
}
