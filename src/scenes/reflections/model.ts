/**
 * The scene's model, pure (no three.js, no DOM): the planes the state holds, what their reflections
 * compose to (src/math: composeReflections, classifyIsometry, screwOf), the motion the composite
 * plays as, and `derived` for `qlab:state`. The shell builds it once per state (`model`); view,
 * panel, derivation and describe all read it, and none computes mathematics of its own.
 *
 * Conventions (docs/lecture-notes.md §0): T = S_count ∘ … ∘ S_1, plane 1 acts first; matrices are
 * 4x4 in the lecture's layout [[1, 0], [v, A]], row-major; the plane (n, d) is x·n = d with n made
 * unit.
 */
import {
  classifyIsometry,
  composeReflections,
  fromRotationMatrix3,
  mat3Det,
  mul,
  normalizePlane,
  reflectionsOf,
  screwMatrix,
  screwOf,
  vec3Cross,
  vec3Dot,
  vec3Length,
  type IsometryInfo,
  type IsometryType,
  type MutMat,
  type Plane,
  type Quat,
  type ScrewParams,
  type Vec3,
} from '../../math';
import type { SceneState, Snapshot, Text } from '../../kit/types';
import { PLANE_COUNT, type Params } from './params';
import { fillText, PANEL_ERRORS } from './strings';
import { layoutOf, type Layout } from './model-layout';

/**
 * Below this rotation angle θ (radians) the axis is ill-conditioned: an error ε in a normal turns it
 * by up to about 2ε/θ (for two planes ε/φ, with φ = θ/2 the angle between them) and moves its point
 * p by up to about |p|·2ε/θ (docs/lecture-notes.md §4.8).
 */
export const AXIS_ILL_ANGLE_RAD = 1e-3;
/** The error ε in a normal that the conditioning note quotes: about float32's rounding. */
export const EPS_NORMAL = 1e-7;
/** Axes farther than this from the origin are not drawn (the view shows a note instead). */
export const VIEW_RADIUS = 12;

/** How two planes meet (count 2), read off the classification so that it agrees with it. */
export type PlanePair = 'intersecting' | 'parallel' | 'coincident';

export interface Composite {
  readonly count: number;
  /** All four planes of the state, made unit (the first `count` act; the view draws those). */
  readonly allPlanes: readonly Plane[];
  /** The acting planes, made unit: (n/|n|, d/|n|). */
  readonly planes: readonly Plane[];
  /** T = S_count ∘ … ∘ S_1 as a lecture-layout Mat4. */
  readonly matrix: readonly number[];
  readonly info: IsometryInfo;
  /** det of the linear part: +1 (a motion) or −1 (the other hand). */
  readonly determinant: 1 | -1;
  /**
   * Chasles' parameters for a motion (det +1); null for det −1 (no motion reaches the image). The
   * composite plays as T_t = the screw with angle·t and slide·t about the fixed axis (`motionMatrix`).
   */
  readonly screw: ScrewParams | null;
  /** For two planes: how they meet. */
  readonly pair: PlanePair | null;
  /** For two intersecting planes: the angle φ between the oriented normals, and u = n1×n2/|n1×n2|. */
  readonly phiRad: number | null;
  readonly pairAxis: Vec3 | null;
  /** The linear part's quaternion (a0 ≥ 0) for a motion; null for det −1. */
  readonly quaternion: Quat | null;
  /** For two planes through the origin: the product n2 n1 of the pure unit quaternions (2.1 f). */
  readonly n2n1: Quat | null;
  /** A rotation or screw whose angle is below AXIS_ILL_ANGLE_RAD: its axis is ill-conditioned. */
  readonly illConditioned: boolean;
  /** Distance of the axis (or fixed point) from the origin, or null when there is none. */
  readonly axisDistance: number | null;
  /** Where the body, its images and the discs stand in the figure (model-layout.ts). */
  readonly layout: Layout;
}

export type PlaneIndex = 1 | 2 | 3 | 4;

/** Plane i (1-based) of the parameters: x·n_i = d_i, made unit as src/math does, (n/|n|, d/|n|). */
export function planeOf(params: Params, i: PlaneIndex): Plane {
  return normalizePlane({ normal: params[`n${i}`], offset: params[`d${i}`] });
}

/** All four planes of the parameters (the first `count` of them act). */
export function allPlanes(params: Params): Plane[] {
  return [planeOf(params, 1), planeOf(params, 2), planeOf(params, 3), planeOf(params, 4)];
}

function linearPart(m: readonly number[]): number[] {
  return [m[5], m[6], m[7], m[9], m[10], m[11], m[13], m[14], m[15]];
}

/**
 * Composes the state's acting planes and reads off everything the view and the derivation show;
 * `keep` holds a drag's figure in place (model-layout.ts).
 */
export function compose(params: Params, keep?: Layout): Composite {
  const count = params.count;
  const all = allPlanes(params);
  const planes = all.slice(0, count);
  const matrix = Array.from(composeReflections(planes));
  const info = classifyIsometry(matrix);
  const a = linearPart(matrix);
  const determinant: 1 | -1 = mat3Det(a) > 0 ? 1 : -1;
  const screw = determinant === 1 ? screwOf(matrix) : null;

  let pair: PlanePair | null = null;
  let phiRad: number | null = null;
  let pairAxis: Vec3 | null = null;
  let n2n1: Quat | null = null;
  if (count === 2) {
    const [p1, p2] = planes;
    pair =
      info.type === 'rotation' ? 'intersecting' : info.type === 'translation' ? 'parallel' : 'coincident';
    const c = vec3Cross(p1.normal, p2.normal);
    const s = vec3Length(c);
    // φ from atan2: accurate for nearly parallel normals, where acos of the dot loses half the digits.
    phiRad = Math.atan2(s, vec3Dot(p1.normal, p2.normal));
    if (pair === 'intersecting' && s > 0) pairAxis = [c[0] / s, c[1] / s, c[2] / s];
    else phiRad = null;
    if (p1.offset === 0 && p2.offset === 0) {
      const q1: Quat = [0, p1.normal[0], p1.normal[1], p1.normal[2]];
      const q2: Quat = [0, p2.normal[0], p2.normal[1], p2.normal[2]];
      n2n1 = mul(q2, q1);
    }
  }

  const quaternion = determinant === 1 ? fromRotationMatrix3(a) : null;
  const angle = info.angleRad ?? 0;
  const illConditioned = (info.type === 'rotation' || info.type === 'screw') && angle < AXIS_ILL_ANGLE_RAD;
  const axisDistance = info.axisPoint ? vec3Length(info.axisPoint) : null;

  return {
    count,
    allPlanes: all,
    planes,
    matrix,
    info,
    determinant,
    screw,
    pair,
    phiRad,
    pairAxis,
    quaternion,
    n2n1,
    illConditioned,
    axisDistance,
    layout: layoutOf({ planes, matrix, info, pairAxis, phiRad }, keep),
  };
}

/** The scene's model of a state: what its planes compose to. */
export type Model = Composite;

/** The last model built and its params: while the motion plays only `t` moves, and the planes' model
 * (their composite and the figure's layout, a search) is the same; it is not built again. */
let last: { params: Params; model: Model } | null = null;
function sameButT(a: Params, b: Params): boolean {
  for (const k of Object.keys(b) as (keyof Params)[]) if (k !== 't' && a[k] !== b[k]) return false;
  return true;
}

/** Built once per state by the shell (and, for a drag's frames, by scene.ts from the dragged planes). */
export function model(state: SceneState<Params>): Model {
  const params = state.params;
  if (last && sameButT(last.params, params)) return last.model;
  const built = compose(params);
  last = { params, model: built };
  return built;
}

/** `qlab:state`'s `derived`. */
export function derive(snap: Snapshot<Params, Model>): Record<string, unknown> {
  return deriveFrom(snap.model);
}

const _screw: ScrewParams = { angleRad: 0, axisDirection: null, axisPoint: null, slide: 0 };

/**
 * The motion at time t in [0, 1], written into `out` without allocating: the screw with angle·t and
 * slide·t about the same axis, T_t(x) = R_t(x − p) + p + t h u (Chasles, docs/lecture-notes.md W5). For two
 * intersecting planes with φ ≤ 90° this is the turn by 2φt about n1×n2; beyond 90° the same end
 * the short way. At t = 1 it equals the composite up to rounding; the view uses the composed matrix
 * itself there.
 */
export function motionMatrix<T extends MutMat>(screw: ScrewParams, t: number, out: T): T {
  _screw.angleRad = screw.angleRad * t;
  _screw.axisDirection = screw.axisDirection;
  _screw.axisPoint = screw.axisPoint;
  _screw.slide = screw.slide * t;
  return screwMatrix(_screw, out);
}

/** Rounds for JSON: keeps `derived` readable and stable (no −0). */
function clean(x: number): number {
  return x === 0 ? 0 : x;
}
function cleanVec(v: Vec3 | null | undefined): number[] | null {
  return v ? [clean(v[0]), clean(v[1]), clean(v[2])] : null;
}

/** The values of `qlab:state`'s `derived` (plain JSON). */
export function deriveFrom(c: Composite): Record<string, unknown> {
  const info = c.info;
  const type: IsometryType = info.type;
  return {
    type,
    count: c.count,
    orientation: c.determinant === 1 ? 'preserving' : 'reversing',
    determinant: c.determinant,
    angleRad: info.angleRad ?? 0,
    axisPoint: cleanVec(info.axisPoint),
    axisDirection: cleanVec(info.axisDirection),
    translation: cleanVec(info.translation),
    slide: info.slide ?? 0,
    plane: info.plane ? { normal: cleanVec(info.plane.normal), offset: clean(info.plane.offset) } : null,
    matrix: c.matrix.map(clean),
    screw: c.screw
      ? {
          angleRad: c.screw.angleRad,
          axisDirection: cleanVec(c.screw.axisDirection),
          axisPoint: cleanVec(c.screw.axisPoint),
          slide: c.screw.slide,
        }
      : null,
    planes: c.planes.map((p) => ({ normal: cleanVec(p.normal), offset: clean(p.offset) })),
    pair: c.pair,
    phiRad: c.phiRad,
    quaternion: c.quaternion ? c.quaternion.map(clean) : null,
    n2n1: c.n2n1 ? c.n2n1.map(clean) : null,
    illConditioned: c.illConditioned,
    axisDistance: c.axisDistance,
    axisInView: c.axisDistance === null ? null : c.axisDistance <= VIEW_RADIUS,
    body: cleanVec(c.layout.body),
    firstImage: c.count >= 2 ? cleanVec(c.layout.s1) : null,
    image: cleanVec(c.layout.image),
  };
}

/** Bounds of the "rigid motion into four planes" input, so that every plane's |d| stays ≤ 5. */
export const DECOMPOSE_MAX_POINT = 3;
export const DECOMPOSE_MAX_SLIDE = 5;

/** Pads a decomposition to exactly four planes with pairs of one plane (S ∘ S = identity). */
export function padToFour(planes: readonly Plane[]): Plane[] {
  const out = planes.slice(0, PLANE_COUNT);
  const filler: Plane = { normal: [0, 0, 1], offset: 0 };
  while (out.length < PLANE_COUNT) out.push(filler);
  return out;
}

export type DecomposeResult =
  { ok: true; params: Partial<Params>; planes: Plane[] } | { ok: false; error: Text };

const round = (x: number, digits: number): number => {
  const k = 10 ** digits;
  const r = Math.round(x * k) / k;
  return r === 0 ? 0 : r;
};

/**
 * A rigid motion set by the user (axis direction u, a point p of the axis, angle in degrees, slide
 * h along u) as four planes (Lecture 2.1 c): reflectionsOf(screwMatrix(...)), padded to four with a
 * coincident pair where fewer are needed, as the scene's parameters n1..n4, d1..d4, count = 4.
 */
export function decomposeMotion(axis: Vec3, point: Vec3, angleDeg: number, slide: number): DecomposeResult {
  const all = [...axis, ...point, angleDeg, slide];
  if (!all.every((x) => Number.isFinite(x))) {
    return { ok: false, error: PANEL_ERRORS.number };
  }
  if (!(vec3Length(axis) > 1e-9)) {
    return { ok: false, error: PANEL_ERRORS.zeroAxis };
  }
  if (vec3Length(point) > DECOMPOSE_MAX_POINT || Math.abs(slide) > DECOMPOSE_MAX_SLIDE) {
    return {
      ok: false,
      error: fillText(PANEL_ERRORS.range, { p: DECOMPOSE_MAX_POINT, h: DECOMPOSE_MAX_SLIDE }),
    };
  }
  const m = screwMatrix({
    angleRad: (angleDeg * Math.PI) / 180,
    axisDirection: axis,
    axisPoint: point,
    slide,
  });
  const planes = padToFour(reflectionsOf(m));
  const n = (i: number): readonly [number, number, number] => {
    const v = planes[i].normal;
    return [round(v[0], 6), round(v[1], 6), round(v[2], 6)];
  };
  const d = (i: number): number => round(planes[i].offset, 6);
  const params: Partial<Params> = {
    count: PLANE_COUNT,
    n1: n(0),
    d1: d(0),
    n2: n(1),
    d2: d(1),
    n3: n(2),
    d3: d(2),
    n4: n(3),
    d4: d(3),
  };
  return { ok: true, params, planes };
}
