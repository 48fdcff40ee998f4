/**
 * The rate plot (inline SVG in the scene's panel): the Euler angle rates needed for a unit rotation
 * rate about x, y or z, against the middle angle, with the other two angles as they are, beside the
 * quaternion's |q̇| = ½|ω|, a flat line. Built with `svg` (app/dom.ts) and textContent only. The
 * curves are redrawn only when what they depend on changes (order, outer and inner angles, axis);
 * the "now" marker and the readout follow the middle angle.
 */
import { svg } from '../../app/dom';
import { fill, fmt } from '../../app/format';
import { tr, type Lang } from '../../app/types';
import { eulerRatesFor } from '../../math';
import { COLORS } from '../../render/colors';
import { ANGLE_SYMBOLS, AXIS_NAMES, DEG, type GimbalModel } from './model';
import { PLOT } from './strings';

const W = 420;
const H = 260;
const M = { left: 46, right: 14, top: 34, bottom: 40 };
const Y_MAX = 6;
const SAMPLES = 241;
const AXIS_COLOR = [COLORS.i, COLORS.j, COLORS.k];
const DASHES = ['', '9 5', '2.5 4'];
const DASH_GLYPHS = ['—', '– –', '···'];
const UNIT_OMEGA = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
] as const;

function put<K extends keyof SVGElementTagNameMap>(
  parent: Element,
  tag: K,
  attrs: Readonly<Record<string, string | number>> = {},
): SVGElementTagNameMap[K] {
  return parent.appendChild(svg(tag, attrs));
}

function setAttrs(e: Element, attrs: Readonly<Record<string, string | number>>): void {
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
}

export interface RatePlot {
  readonly element: SVGSVGElement;
  update(m: GimbalModel, axis: 0 | 1 | 2, lang: Lang, projector: boolean): void;
}

export function createRatePlot(): RatePlot {
  const root = svg('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', class: 'gimbal-plot' });
  const titleEl = put(root, 'title');
  const bg = put(root, 'g');
  const curves = [0, 1, 2].map((k) =>
    put(root, 'path', { fill: 'none', 'stroke-linejoin': 'round', 'stroke-dasharray': DASHES[k] }),
  );
  const qLine = put(root, 'line', { stroke: COLORS.q });
  const qLabel = put(root, 'text', { fill: COLORS.q, 'font-weight': 700, 'text-anchor': 'end' });
  const now = put(root, 'line', { stroke: 'currentColor', 'stroke-dasharray': '3 3' });
  const nowLabel = put(root, 'text', { fill: 'currentColor', 'text-anchor': 'middle' });
  const heading = put(root, 'text', { x: M.left, y: 16, fill: 'currentColor', 'font-weight': 700 });
  const legend = [0, 1, 2].map(() => put(root, 'text', { 'font-weight': 700 }));
  const xLabel = put(root, 'text', {
    x: (M.left + W - M.right) / 2,
    y: H - 6,
    'text-anchor': 'middle',
    fill: 'currentColor',
  });
  const rates: [number, number, number] = [0, 0, 0];
  const sample: [number, number, number] = [0, 0, 0];
  let gridKey = '';
  let curveKey = '';

  function drawGrid(x0: number, x1: number, sx: (d: number) => number, sy: (v: number) => number): void {
    bg.replaceChildren();
    put(bg, 'rect', {
      x: M.left,
      y: M.top,
      width: W - M.left - M.right,
      height: H - M.top - M.bottom,
      fill: 'none',
      stroke: 'currentColor',
      'stroke-opacity': 0.35,
    });
    for (const v of [-Y_MAX, -3, 0, 3, Y_MAX]) {
      const y = sy(v);
      put(bg, 'line', {
        x1: M.left,
        x2: W - M.right,
        y1: y,
        y2: y,
        stroke: 'currentColor',
        'stroke-opacity': v === 0 ? 0.6 : 0.15,
      });
      put(bg, 'text', { x: M.left - 6, y: y + 4, 'text-anchor': 'end', fill: 'currentColor' }).textContent =
        fmt(v, 0);
    }
    for (let d = x0; d <= x1; d += 45) {
      put(bg, 'line', {
        x1: sx(d),
        x2: sx(d),
        y1: M.top,
        y2: H - M.bottom,
        stroke: 'currentColor',
        'stroke-opacity': 0.15,
      });
      put(bg, 'text', {
        x: sx(d),
        y: H - M.bottom + 15,
        'text-anchor': 'middle',
        fill: 'currentColor',
      }).textContent = `${fmt(d, 0)}°`;
    }
    // The lock: a band at both ends of the range.
    for (const d of [x0, x1])
      put(bg, 'line', {
        x1: sx(d),
        x2: sx(d),
        y1: M.top,
        y2: H - M.bottom,
        stroke: COLORS.minusQ,
        'stroke-width': 4,
        'stroke-opacity': 0.6,
      });
  }

  function drawCurves(
    m: GimbalModel,
    axis: 0 | 1 | 2,
    x0: number,
    x1: number,
    sx: (d: number) => number,
    sy: (v: number) => number,
  ): void {
    // The rates of θ, φ, ψ for ω = e_axis, as the middle angle runs over the range.
    const paths = ['', '', ''];
    const open = [false, false, false];
    for (let s = 0; s < SAMPLES; s++) {
      const deg = x0 + ((x1 - x0) * s) / (SAMPLES - 1);
      sample[0] = m.anglesRad[0];
      sample[1] = deg * DEG;
      sample[2] = m.anglesRad[2];
      eulerRatesFor(UNIT_OMEGA[axis], sample, m.order, rates);
      for (let k = 0; k < 3; k++) {
        const v = rates[k];
        if (!Number.isFinite(v) || Math.abs(v) > 4 * Y_MAX) {
          open[k] = false;
          continue;
        }
        const c = Math.max(-Y_MAX, Math.min(Y_MAX, v));
        paths[k] += `${open[k] ? 'L' : 'M'}${sx(deg).toFixed(1)} ${sy(c).toFixed(1)}`;
        open[k] = true;
      }
    }
    for (let k = 0; k < 3; k++) curves[k].setAttribute('d', paths[k]);
  }

  function update(m: GimbalModel, axis: 0 | 1 | 2, lang: Lang, projector: boolean): void {
    const x0 = m.seq.proper ? 0 : -90;
    const x1 = x0 + 180;
    const sx = (deg: number): number => M.left + ((deg - x0) / (x1 - x0)) * (W - M.left - M.right);
    const sy = (v: number): number => M.top + ((Y_MAX - v) / (2 * Y_MAX)) * (H - M.top - M.bottom);
    const stroke = projector ? 4 : 2.5;
    root.style.fontSize = `${projector ? 15 : 13}px`;

    const gk = `${m.seq.proper}`;
    if (gk !== gridKey) {
      gridKey = gk;
      drawGrid(x0, x1, sx, sy);
    }
    const ck = `${m.order}|${m.anglesRad[0]}|${m.anglesRad[2]}|${axis}`;
    if (ck !== curveKey) {
      curveKey = ck;
      drawCurves(m, axis, x0, x1, sx, sy);
    }
    for (let k = 0; k < 3; k++) {
      const color = AXIS_COLOR[m.seq.axes[k]];
      setAttrs(curves[k], { stroke: color, 'stroke-width': stroke });
      setAttrs(legend[k], { fill: color, x: M.left + 8 + k * 66, y: M.top + 16 });
      legend[k].textContent = `${ANGLE_SYMBOLS[k]}̇ ${DASH_GLYPHS[k]}`;
    }
    // The quaternion: |q̇| = ½ for a unit ω, whatever the angles.
    setAttrs(qLine, { x1: M.left, x2: W - M.right, y1: sy(0.5), y2: sy(0.5), 'stroke-width': stroke + 1 });
    setAttrs(qLabel, { x: W - M.right - 4, y: sy(0.5) - 6 });
    qLabel.textContent = '|q̇| = ½';

    // Where we are now.
    const mid = m.anglesDeg[1];
    const inside = mid >= x0 && mid <= x1;
    now.style.display = inside ? '' : 'none';
    nowLabel.style.display = inside ? '' : 'none';
    if (inside) {
      setAttrs(now, { x1: sx(mid), x2: sx(mid), y1: M.top, y2: H - M.bottom });
      setAttrs(nowLabel, {
        x: Math.min(W - M.right - 24, Math.max(M.left + 24, sx(mid))),
        y: H - M.bottom - 6,
      });
      nowLabel.textContent = tr(PLOT.now, lang);
    }
    const ax = AXIS_NAMES[axis];
    heading.textContent = fill(tr(PLOT.heading, lang), { axis: ax });
    xLabel.textContent = fill(tr(PLOT.xLabel, lang), { sym: ANGLE_SYMBOLS[1] });

    eulerRatesFor(UNIT_OMEGA[axis], m.anglesRad, m.order, rates);
    const values = rates.every(Number.isFinite)
      ? rates.map((v, k) => `${ANGLE_SYMBOLS[k]}̇ = ${fmt(v, 2)}`).join(', ')
      : tr(PLOT.lost, lang);
    titleEl.textContent = fill(tr(PLOT.title, lang), {
      axis: ax,
      sym: ANGLE_SYMBOLS[1],
      deg: fmt(mid, 1),
      values,
    });
    root.setAttribute('aria-label', titleEl.textContent);
  }

  return { element: root, update };
}
