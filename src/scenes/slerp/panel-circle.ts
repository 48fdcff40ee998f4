/**
 * The `slerp` panel's great-circle figure: the circle that the plane of ℝ⁴ through 0, q_s and q_f
 * cuts from S³, with q_s, −q_s, q_f and −q_f marked, the SLERP arc, the arc not taken, the Euler
 * path's projection (inside the circle) and the moving q_t (disc), NLERP (square) and Euler (triangle).
 * DOM only, built when the path changes; per frame `setSample` moves the three markers through
 * cached SVGTransforms (numbers in, no strings built).
 */
import { svg } from '../../kit/dom';
import { fmt } from '../../kit/format';
import type { Lang } from '../../kit/types';
import { planeCoordinates } from '../../math/interpolation';
import { SAMPLES, showsEuler, showsNlerp, type PathModel, type Sample } from './model';
import type { Compare } from './params';
import { movable } from './panel-charts';
import { PANEL, richParts } from './strings';

const CX = 200;
const CY = 150;
const R = 112;

export interface CircleFigure {
  readonly element: SVGSVGElement;
  /** Moves q_t, NLERP and Euler to the sample's orientations. Allocation-free. */
  setSample(sample: Sample): void;
}

/** SVG text with `x_y` set as subscripts (a smaller tspan shifted down, then back up). */
export function richText(attrs: Readonly<Record<string, string | number>>, text: string): SVGTextElement {
  const el = svg('text', attrs);
  let down = false;
  for (const p of richParts(text)) {
    if (typeof p !== 'string') {
      el.append(svg('tspan', { class: 'slerp-sub', dy: 5 }, p.sub));
      down = true;
    } else if (down) {
      el.append(svg('tspan', { dy: -5 }, p));
      down = false;
    } else el.append(p);
  }
  return el;
}

function pts(xy: ArrayLike<number>, n: number): string {
  const out: string[] = [];
  for (let k = 0; k < n; k++)
    out.push(`${(CX + R * xy[2 * k]).toFixed(1)},${(CY - R * xy[2 * k + 1]).toFixed(1)}`);
  return out.join(' ');
}

export function circleFigure(m: PathModel, compare: Compare, lang: Lang): CircleFigure {
  const s = svg('svg', {
    class: 'slerp-circle-svg',
    viewBox: '0 0 400 300',
    role: 'img',
    'aria-label': PANEL.circleDesc[lang].replace(/_/g, ''),
  });
  s.append(
    svg('circle', { class: 'slerp-great-circle', cx: CX, cy: CY, r: R }),
    svg('line', { class: 'slerp-circle-axis', x1: CX - R - 12, x2: CX + R + 12, y1: CY, y2: CY }),
    svg('line', { class: 'slerp-circle-axis', x1: CX, x2: CX, y1: CY - R - 12, y2: CY + R + 12 }),
  );
  // The arc not taken (only when q_s·q_f < 0): from q_s to the other of ±q_f.
  const endOther = m.arc.flipped ? m.circle.qf : m.arc.dot < 0 ? m.circle.minusQf : null;
  if (endOther) {
    const a1 = Math.atan2(endOther[1], endOther[0]);
    const xy = new Float64Array(122);
    for (let k = 0; k <= 60; k++) {
      xy[2 * k] = Math.cos((k / 60) * a1);
      xy[2 * k + 1] = Math.sin((k / 60) * a1);
    }
    s.append(svg('polyline', { class: 'slerp-arc-other', 'data-arc': 'other', points: pts(xy, 61) }));
    const mid = a1 / 2;
    s.append(
      svg(
        'text',
        {
          class: 'slerp-arc-other-label',
          x: CX + (R - 28) * Math.cos(mid),
          y: CY - (R - 28) * Math.sin(mid) + 6,
          'text-anchor': 'middle',
        },
        PANEL.otherArc[lang],
      ),
    );
  }
  if (showsEuler(compare))
    s.append(
      svg('polyline', {
        class: 'slerp-arc-euler',
        'data-arc': 'euler',
        points: pts(m.circle.euler, SAMPLES),
      }),
    );
  s.append(
    svg('polyline', { class: 'slerp-arc-slerp', 'data-arc': 'slerp', points: pts(m.circle.slerp, SAMPLES) }),
  );
  const mark = (x: number, y: number, label: string, cls: string): void => {
    s.append(svg('circle', { class: `slerp-mark ${cls}`, cx: CX + R * x, cy: CY - R * y, r: 7 }));
    const n = Math.hypot(x, y) || 1;
    const ux = x / n;
    const uy = y / n;
    const anchor = ux > 0.35 ? 'start' : ux < -0.35 ? 'end' : 'middle';
    const lx = CX + (R + 14) * ux;
    const ly = CY - (R + 14) * uy + (uy > 0.35 ? -2 : uy < -0.35 ? 16 : 6);
    s.append(richText({ class: `slerp-mark-label ${cls}`, x: lx, y: ly, 'text-anchor': anchor }, label));
  };
  mark(1, 0, 'q_s', 'is-qs');
  mark(-1, 0, '−q_s', 'is-minus-qs');
  mark(m.circle.qf[0], m.circle.qf[1], 'q_f', 'is-qf');
  mark(m.circle.minusQf[0], m.circle.minusQf[1], '−q_f', 'is-minus-qf');
  let markE: SVGTransform | null = null;
  let markN: SVGTransform | null = null;
  if (showsEuler(compare)) {
    const tri = svg('polygon', { class: 'slerp-marker is-euler', points: '0,-10 9,7 -9,7' });
    s.append(tri);
    markE = movable(s, tri);
  }
  if (showsNlerp(compare)) {
    const sq = svg('rect', { class: 'slerp-marker is-nlerp', x: -7, y: -7, width: 14, height: 14 });
    s.append(sq);
    markN = movable(s, sq);
  }
  const disc = svg('circle', { class: 'slerp-marker is-slerp', cx: 0, cy: 0, r: 9 });
  s.append(disc);
  const markS = movable(s, disc);
  const th = (m.arc.theta * 180) / Math.PI;
  const long = 2 * m.arc.theta > Math.PI + 1e-12;
  s.append(
    svg(
      'text',
      { class: 'slerp-circle-caption', x: 8, y: 292 },
      `θ = ${fmt(th, 1, { trim: false })}°,  2θ = ${fmt(2 * th, 1, { trim: false })}°${long ? ` — ${PANEL.longWay[lang]}` : ''}`,
    ),
  );
  const xy: [number, number] = [0, 0];
  const place = (tr: SVGTransform | null, q: Sample['slerp']): void => {
    if (!tr) return;
    planeCoordinates(m.basis, q, xy);
    tr.setTranslate(CX + R * xy[0], CY - R * xy[1]);
  };
  return {
    element: s,
    setSample(sample) {
      place(markS, sample.slerp);
      place(markN, sample.nlerp);
      place(markE, sample.euler);
    },
  };
}
