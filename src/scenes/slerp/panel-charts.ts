/**
 * The `slerp` panel's two charts, both on the kit's plot module (src/kit/plot.ts): the angular speed
 * |ω(t)| of SLERP, NLERP and Euler-angle LERP against t (with the total angle each turns the body
 * through), and the precision experiment, the rotation error against the frame number, log–log.
 * DOM only. Built when the data change; per frame only the speed chart's cursor moves (one
 * SVGTransform, numbers in, no strings built).
 */
import { h, svg } from '../../kit/dom';
import { fill, fmt } from '../../kit/format';
import { createPlot, niceMax, type SeriesSpec } from '../../kit/plot';
import type { Lang } from '../../kit/types';
import type { PrecisionDrift } from '../../math/interpolation';
import { maxOf, showsEuler, showsNlerp, type PathModel } from './model';
import type { Compare, Precision } from './params';
import { PANEL, VIEW } from './strings';

type Method = 'slerp' | 'nlerp' | 'euler';
const DASH = { slerp: 'solid', nlerp: 'dashed', euler: 'dotted' } as const;
/** The charts' viewBox: wide, so that they read both in the panel and below the bodies in the view. */
const CHART_W = 520;
const CHART_H = 230;

/** A translate transform on `el` whose numbers the frame loop sets without building strings. */
export function movable(owner: SVGSVGElement, el: SVGGraphicsElement): SVGTransform {
  const tr = owner.createSVGTransform();
  tr.setTranslate(0, 0);
  el.transform.baseVal.appendItem(tr);
  return tr;
}

export interface SpeedChart {
  readonly element: HTMLElement;
  /** Moves the cursor to t. Allocation-free. */
  setT(t: number): void;
}

/** The speed chart for a path, with the comparisons `compare` shows. */
export function speedChart(m: PathModel, compare: Compare, lang: Lang): SpeedChart {
  const methods: Method[] = ['slerp'];
  if (showsNlerp(compare)) methods.push('nlerp');
  if (showsEuler(compare)) methods.push('euler');
  // At least 0.5 rad per pass: q_f = ±q_s gives speeds of 0 (or of rounding noise).
  let top = 0;
  for (const k of methods) top = Math.max(top, maxOf(m.speedSamples[k]));
  const max = niceMax(Math.max(0.5, top * 1.12));
  // SLERP drawn last, on top; the legend lists SLERP first.
  const series: SeriesSpec[] = methods
    .map((k) => ({
      key: k,
      label: VIEW.method[k][lang],
      color: k,
      dash: DASH[k],
      x: m.ts,
      y: m.speedSamples[k],
    }))
    .reverse();
  const plot = createPlot({
    ariaLabel: PANEL.speedDesc[lang],
    x: { scale: 'linear', min: 0, max: 1, label: 't' },
    y: { scale: 'linear', min: 0, max, label: PANEL.speedAxis[lang] },
    series,
    width: CHART_W,
    height: CHART_H,
  });
  // The legend in SLERP-first order.
  const legend = plot.element.querySelector('.qlab-plot-legend');
  if (legend) legend.replaceChildren(...Array.from(legend.children).reverse());
  const { y0, y1 } = plot.area;
  const x0 = plot.px(0);
  const line = svg('line', { class: 'slerp-cursor', x1: x0, x2: x0, y1: y0, y2: y1 - 4 });
  plot.overlay.append(line);
  const cursor = movable(plot.svg, line);
  const totals = h('p', { class: 'slerp-totals' }, h('strong', {}, `${PANEL.totals[lang]}:`));
  for (const k of methods)
    totals.append(
      h(
        'span',
        { class: `slerp-total is-${k}`, 'data-total': k },
        `${VIEW.method[k][lang]} ${fmt((m.totals[k] * 180) / Math.PI, 1, { trim: false })}°`,
      ),
    );
  const element = h('div', { class: 'slerp-chart' }, plot.element, totals);
  const span = plot.px(1) - x0;
  return {
    element,
    setT(t) {
      cursor.setTranslate(t * span, 0);
    },
  };
}

/** The precision chart: direct float32, accumulated float32 and float64, against the frame. */
export function precisionChart(d: PrecisionDrift, precision: Precision, lang: Lang): HTMLElement {
  const on32 = precision === '32';
  const frames = Float64Array.from(d.frames);
  const last = frames[frames.length - 1];
  const plot = createPlot({
    ariaLabel: PANEL.precisionDesc[lang],
    x: { scale: 'log', min: 1, max: last, label: PANEL.frames[lang] },
    y: { scale: 'log', min: 1e-17, max: 1, label: PANEL.errorAxis[lang], logStep: 4 },
    series: [
      {
        key: 'acc64',
        label: PANEL.acc64[lang],
        color: 'float64',
        dash: 'dashed',
        muted: on32,
        x: frames,
        y: d.accumulated64,
      },
      {
        key: 'acc32',
        label: PANEL.acc32[lang],
        color: 'float32',
        dash: 'dashed',
        muted: !on32,
        x: frames,
        y: d.accumulated32,
      },
      {
        key: 'direct32',
        label: PANEL.direct32[lang],
        color: 'float32',
        muted: !on32,
        x: frames,
        y: d.direct32,
      },
    ],
  });
  // 1 px at a 1000 px radius: 1e-3 rad.
  const y = plot.py(1e-3);
  plot.overlay.append(
    svg('line', { class: 'slerp-pixel', x1: plot.area.x0, x2: plot.area.x1, y1: y, y2: y }),
    svg('text', { class: 'slerp-pixel-label', x: plot.area.x0 + 6, y: y - 6 }, PANEL.onePixel[lang]),
  );
  const note = h('p', {}, fill(PANEL.bodyIn[lang], { arith: `float${precision}` }));
  return h('div', { class: 'slerp-chart' }, plot.element, note);
}
