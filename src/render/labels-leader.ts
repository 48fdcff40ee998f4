/**
 * Leader lines of the label layer (src/render/labels.ts): a label the declutterer had to move away
 * from its anchor, further than a spot beside it, gets a thin line from its box to the anchor, so
 * that it still names what it names. The geometry is pure and allocation-free; the layer draws the
 * lines in one <svg> under the labels (one <line> per label, made once, attributes written only
 * when they change).
 */

/**
 * A label needs a leader when its box is further than LEADER_MIN_PX from its anchor and the gap is
 * more than LEADER_SIDE of its width sideways or LEADER_ROW of its height up or down: the spots right
 * beside the anchor (a row above or below, a side, a corner) are close enough to read without one.
 */
export const LEADER_MIN_PX = 12;
export const LEADER_SIDE = 0.3;
export const LEADER_ROW = 0.8;
/** Gaps (px) left between the line and the label's box, and between the line and the anchor. */
export const LEADER_GAP_PX = 2;

/**
 * The leader of a label with anchor (cx, cy), placed with its centre at (cx + dx, cy + dy), size
 * w x h (px): writes into `out` [x1, y1, x2, y2], from the point of the box nearest the anchor to
 * the anchor (each end pulled back by LEADER_GAP_PX), and returns true; returns false (and leaves
 * `out` alone) when the box is close enough to the anchor to need none.
 */
export function leaderFor(
  cx: number,
  cy: number,
  dx: number,
  dy: number,
  w: number,
  h: number,
  out: Float64Array,
): boolean {
  const bx = cx + dx;
  const by = cy + dy;
  const px = Math.min(Math.max(cx, bx - w / 2), bx + w / 2);
  const py = Math.min(Math.max(cy, by - h / 2), by + h / 2);
  const ex = cx - px;
  const ey = cy - py;
  const d = Math.hypot(ex, ey);
  if (!(d > LEADER_MIN_PX && (Math.abs(ex) > LEADER_SIDE * w || Math.abs(ey) > LEADER_ROW * h))) return false;
  const ux = ex / d;
  const uy = ey / d;
  out[0] = px + ux * LEADER_GAP_PX;
  out[1] = py + uy * LEADER_GAP_PX;
  out[2] = cx - ux * LEADER_GAP_PX;
  out[3] = cy - uy * LEADER_GAP_PX;
  return true;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** One label's leader: its <line> and what was last written to it. */
export interface Leader {
  readonly line: SVGLineElement;
  shown: boolean;
  x1: number;
  y1: number;
  x2: number;
  y2: number;
}

/** The <svg> that holds the leaders (aria-hidden: the labels' text says it all). */
export function createLeaderSvg(): SVGSVGElement {
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'qlab-leaders');
  svg.setAttribute('aria-hidden', 'true');
  return svg;
}

/** A leader's line in `svg`, hidden until placed. */
export function createLeader(svg: SVGSVGElement): Leader {
  const line = document.createElementNS(SVG_NS, 'line');
  line.setAttribute('visibility', 'hidden');
  svg.appendChild(line);
  return { line, shown: false, x1: NaN, y1: NaN, x2: NaN, y2: NaN };
}

const r1 = (v: number): number => Math.round(v * 10) / 10;

/** Shows the leader along `out` (or hides it), writing only what changed. */
export function writeLeader(l: Leader, show: boolean, out: Float64Array): void {
  if (show !== l.shown) {
    l.line.setAttribute('visibility', show ? 'visible' : 'hidden');
    l.shown = show;
  }
  if (!show) return;
  const x1 = r1(out[0]);
  const y1 = r1(out[1]);
  const x2 = r1(out[2]);
  const y2 = r1(out[3]);
  if (x1 !== l.x1) l.line.setAttribute('x1', String((l.x1 = x1)));
  if (y1 !== l.y1) l.line.setAttribute('y1', String((l.y1 = y1)));
  if (x2 !== l.x2) l.line.setAttribute('x2', String((l.x2 = x2)));
  if (y2 !== l.y2) l.line.setAttribute('y2', String((l.y2 = y2)));
}
