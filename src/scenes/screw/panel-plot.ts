/**
 * The `screw` panel's speed chart, on the kit's plot module (src/kit/plot.ts): the marked point's
 * speed |dx/dt| against t along ScLERP (flat) and along SLERP of the rotation with LERP of the
 * translation. DOM only; built when the poses or the language change, per frame only its cursor moves
 * (one SVGTransform, numbers in, no strings built).
 */
import { svg } from '../../kit/dom';
import { createPlot, niceMax } from '../../kit/plot';
import type { Lang } from '../../kit/types';
import type { PathModel } from './model-path';
import { PANEL } from './strings';

/** The chart's viewBox: wide, so that it reads both in the panel and below the bodies in the view. */
const CHART_W = 520;
const CHART_H = 220;

export interface SpeedChart {
  readonly element: HTMLElement;
  /** Moves the cursor to t. Allocation-free. */
  setT(t: number): void;
}

export function speedChart(p: PathModel, lang: Lang): SpeedChart {
  const top = Math.max(p.speedRange.sclerp[1], p.speedRange.lerp[1], 0.5);
  const plot = createPlot({
    ariaLabel: PANEL.speedDesc[lang],
    x: { scale: 'linear', min: 0, max: 1, label: 't' },
    y: { scale: 'linear', min: 0, max: niceMax(top * 1.12), label: PANEL.speedAxis[lang] },
    series: [
      { key: 'lerp', label: PANEL.lerp[lang], color: 'euler', dash: 'dashed', x: p.ts, y: p.speeds.lerp },
      { key: 'sclerp', label: PANEL.sclerp[lang], color: 'slerp', x: p.ts, y: p.speeds.sclerp },
    ],
    width: CHART_W,
    height: CHART_H,
  });
  // ScLERP is drawn last (on top) and listed first.
  const legend = plot.element.querySelector('.qlab-plot-legend');
  if (legend) legend.replaceChildren(...Array.from(legend.children).reverse());
  const { y0, y1 } = plot.area;
  const x0 = plot.px(0);
  const line = svg('line', { class: 'screw-cursor', x1: x0, x2: x0, y1: y0, y2: y1 - 4 });
  plot.overlay.append(line);
  const cursor = plot.svg.createSVGTransform();
  cursor.setTranslate(0, 0);
  line.transform.baseVal.appendItem(cursor);
  const span = plot.px(1) - x0;
  return {
    element: plot.element,
    setT(t) {
      cursor.setTranslate(t * span, 0);
    },
  };
}
