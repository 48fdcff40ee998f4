/**
 * Where the label layer (src/render/labels.ts) puts each label: pure, on preallocated buffers. Labels
 * are placed in priority order, each at the first spot beside its anchor that overlaps no label
 * placed before it and no body the scene asked labels to keep clear of.
 */
/** Where a label may go relative to its anchor, in units of its own width / height (tried in order). */
export const CANDIDATES: readonly (readonly [number, number])[] = [
  [0, 0],
  [0, -1.05],
  [0, 1.05],
  [0.75, 0],
  [-0.75, 0],
  [0.7, -1.05],
  [-0.7, -1.05],
  [0.7, 1.05],
  [-0.7, 1.05],
  [0, -2.1],
  [0, 2.1],
];

/** The buffers placement works on; one slot per label, in priority order. */
export interface Placement {
  count: number;
  /** Anchor on screen (px), the label's size (px), whether it is to be shown at all. */
  cx: Float64Array;
  cy: Float64Array;
  w: Float64Array;
  h: Float64Array;
  want: Uint8Array;
  /** Out: the chosen candidate (-1: hidden) and its offset. Also in: last frame's choice, tried first. */
  choice: Int16Array;
  dx: Float64Array;
  dy: Float64Array;
  /**
   * Scratch of `placeLabels`: the view's width and height, then the box being tried (x0, y0, x1, y1).
   * The helpers below read their numbers from here, not from arguments: a double passed to a call
   * that V8 has not inlined (code still in its first tiers, a motion's first seconds) is boxed, a
   * new heap number per argument, and placing a dozen labels past two bodies makes hundreds of calls.
   */
  scratch: Float64Array;
}

export function createPlacement(capacity: number): Placement {
  return {
    count: 0,
    cx: new Float64Array(capacity),
    cy: new Float64Array(capacity),
    w: new Float64Array(capacity),
    h: new Float64Array(capacity),
    want: new Uint8Array(capacity),
    choice: new Int16Array(capacity).fill(0),
    dx: new Float64Array(capacity),
    dy: new Float64Array(capacity),
    scratch: new Float64Array(6),
  };
}

/** Overlap allowed between two boxes (px): a touch is not a collision. */
const SLACK = 1;

/** Whether the box in `p.scratch[2..5]` overlaps a label placed before slot `upTo`, or an obstacle. */
function hits(p: Placement, upTo: number, obstacles: Float64Array, obstacleCount: number): boolean {
  const b = p.scratch;
  const x0 = b[2];
  const y0 = b[3];
  const x1 = b[4];
  const y1 = b[5];
  for (let j = 0; j < upTo; j++) {
    if (p.choice[j] < 0 || !p.want[j]) continue;
    const ax0 = p.cx[j] + p.dx[j] - p.w[j] / 2;
    const ay0 = p.cy[j] + p.dy[j] - p.h[j] / 2;
    if (x0 < ax0 + p.w[j] - SLACK && x1 > ax0 + SLACK && y0 < ay0 + p.h[j] - SLACK && y1 > ay0 + SLACK)
      return true;
  }
  for (let k = 0; k < obstacleCount; k++) {
    const o = k * 4;
    if (x0 < obstacles[o + 2] && x1 > obstacles[o] && y0 < obstacles[o + 3] && y1 > obstacles[o + 1])
      return true;
  }
  return false;
}

/** Gap (px) between a label moved off a body and the body's box. */
const OFF_BODY_GAP = 3;

/** Tries candidate `c` for slot `i` (offsets into dx/dy); true when it is free. */
function tryCandidate(
  p: Placement,
  i: number,
  c: number,
  obstacles: Float64Array,
  obstacleCount: number,
  useObstacles: boolean,
): boolean {
  const b = p.scratch;
  const w = p.w[i];
  const h = p.h[i];
  let ox: number;
  let oy: number;
  if (c < CANDIDATES.length) {
    ox = CANDIDATES[c][0] * w;
    oy = CANDIDATES[c][1] * h;
  } else {
    // Just outside obstacle k, on side s (above, below, right, left), nearest the anchor.
    const k = (c - CANDIDATES.length) >> 2;
    const s = (c - CANDIDATES.length) & 3;
    if (k >= obstacleCount) return false;
    const o = k * 4;
    ox = 0;
    oy = 0;
    if (s === 0) oy = obstacles[o + 1] - OFF_BODY_GAP - h / 2 - p.cy[i];
    else if (s === 1) oy = obstacles[o + 3] + OFF_BODY_GAP + h / 2 - p.cy[i];
    else if (s === 2) ox = obstacles[o + 2] + OFF_BODY_GAP + w / 2 - p.cx[i];
    else ox = obstacles[o] - OFF_BODY_GAP - w / 2 - p.cx[i];
  }
  const x0 = p.cx[i] + ox - w / 2;
  const y0 = p.cy[i] + oy - h / 2;
  // The anchor's own spot may run off the edge; a moved label must stay inside.
  if (c !== 0 && (x0 < 0 || y0 < 0 || x0 + w > b[0] || y0 + h > b[1])) return false;
  b[2] = x0;
  b[3] = y0;
  b[4] = x0 + w;
  b[5] = y0 + h;
  if (hits(p, i, obstacles, useObstacles ? obstacleCount : 0)) return false;
  p.dx[i] = ox;
  p.dy[i] = oy;
  return true;
}

/**
 * Places labels in slot order (the most important first): each takes the first spot that overlaps
 * no label placed before it and no obstacle (boxes `x0, y0, x1, y1` in `obstacles`: the bodies) and
 * stays inside `width` x `height`: its anchor, last frame's spot, the spots around the anchor, then
 * just outside each body. With none free of both, the first spot free of labels (over a body, rather
 * than gone); with none at all it is hidden (`choice` -1). Allocation-free.
 */
export function placeLabels(
  p: Placement,
  width: number,
  height: number,
  obstacles: Float64Array,
  obstacleCount: number,
): void {
  const total = CANDIDATES.length + 4 * obstacleCount;
  p.scratch[0] = width;
  p.scratch[1] = height;
  for (let i = 0; i < p.count; i++) {
    const prev = p.choice[i];
    p.choice[i] = -1;
    if (!p.want[i]) continue;
    for (let pass = 0; pass < 2 && p.choice[i] < 0; pass++) {
      const useObstacles = pass === 0;
      if (tryCandidate(p, i, 0, obstacles, obstacleCount, useObstacles)) p.choice[i] = 0;
      else if (prev > 0 && prev < total && tryCandidate(p, i, prev, obstacles, obstacleCount, useObstacles))
        p.choice[i] = prev;
      else
        for (let c = 1; c < total; c++) {
          if (c === prev) continue;
          if (tryCandidate(p, i, c, obstacles, obstacleCount, useObstacles)) {
            p.choice[i] = c;
            break;
          }
        }
    }
  }
}
