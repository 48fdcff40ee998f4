/**
 * The rate plot in the scene's panel, on the kit's plot module (src/kit/plot.ts): the Euler angle
 * rates needed for a unit rotation rate about x, y or z, against the middle angle (the other two
 * angles as they are), beside the quaternion's |q̇| = ½|ω|, a flat line. Only the rates fed by the
 * part of ω along the lost axis grow near the lock; the others are flat and finite to the edge.
 * Rebuilt only when what the curves depend on changes (order, outer and inner angles, axis,
 * language), and while the outer angles move at most every REBUILD_MS; the "now" marker follows
 * the middle angle at once. While an animation plays and the plot is out of view (an
 * IntersectionObserver says), it waits: it catches up as soon as it is scrolled into view, and the
 * animation's end brings it up to date in any case (the panel is not printed).
 */
import { h, setAttr, setText, svg, watchInView } from '../../kit/dom';
import { fill, fmt } from '../../kit/format';
import { createPlot, type Dash, type Plot, type SeriesSpec } from '../../kit/plot';
import { tr, type Lang } from '../../kit/types';
import { eulerRatesAlongMiddle } from '../../math';
import type { ColorToken } from '../../render/colors';
import { ANGLE_SYMBOLS, AXIS_NAMES, DEG, type GimbalModel } from './model';
import { plotTitle } from './describe';
import { PANEL_PLOT as PLOT, PANEL_RINGS } from './strings';

const Y_MAX = 6;
/** The fastest the curves are drawn again while only the outer angles move (ms). */
const REBUILD_MS = 500;
const SAMPLES = 241;
const AXIS_TOKEN: readonly ColorToken[] = ['i', 'j', 'k'];
const DASHES: readonly Dash[] = ['solid', 'dashed', 'dotted'];
const UNIT_OMEGA = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
] as const;

export interface RatePlot {
  readonly element: HTMLElement;
  /** Shows `m`; `live` (an animation's frame): a plot out of view waits until it is in view. */
  update(m: GimbalModel, axis: 0 | 1 | 2, lang: Lang, live?: boolean): void;
  /** Stops watching whether the plot is in view, and drops a rebuild still waiting. */
  dispose(): void;
}

/** The curves' points, written in place: x the middle angle (degrees), y the three rates. */
interface Samples {
  readonly x: Float64Array;
  readonly y: readonly [Float64Array, Float64Array, Float64Array];
}
const newSamples = (): Samples => ({
  x: new Float64Array(SAMPLES),
  y: [new Float64Array(SAMPLES), new Float64Array(SAMPLES), new Float64Array(SAMPLES)],
});
/** The middle angles of the samples (rad) and the three rates at each, in place. */
const _mid = new Float64Array(SAMPLES);
const _rates = new Float64Array(3 * SAMPLES);

/** The rates of θ, φ, ψ for ω = e_axis over the middle angle's range; clamped to the plot, cut where they leave it far. */
function samples(m: GimbalModel, axis: 0 | 1 | 2, x0: number, x1: number, out: Samples): Samples {
  for (let s = 0; s < SAMPLES; s++) {
    const deg = x0 + ((x1 - x0) * s) / (SAMPLES - 1);
    out.x[s] = deg;
    _mid[s] = deg * DEG;
  }
  eulerRatesAlongMiddle(UNIT_OMEGA[axis], m.anglesRad, m.order, _mid, SAMPLES, _rates);
  for (let k = 0; k < 3; k++) {
    const y = out.y[k];
    for (let s = 0; s < SAMPLES; s++) {
      const v = _rates[3 * s + k];
      y[s] = Number.isFinite(v) && Math.abs(v) <= 4 * Y_MAX ? Math.max(-Y_MAX, Math.min(Y_MAX, v)) : NaN;
    }
  }
  return out;
}

export function createRatePlot(): RatePlot {
  const heading = h('p', { class: 'gimbal-plot-heading' });
  const element = h('div', { class: 'gimbal-plot' }, heading);
  let plot: Plot | null = null;
  let key = '';
  const now = svg('line', { class: 'gimbal-plot-now' });
  const nowLabel = svg('text', { class: 'gimbal-plot-now-label', 'text-anchor': 'middle' });

  const points = newSamples();

  function build(m: GimbalModel, axis: 0 | 1 | 2, lang: Lang, x0: number, x1: number): Plot {
    const { x, y } = samples(m, axis, x0, x1, points);
    const rings = [m.seq.outer, m.seq.middle, m.seq.inner];
    const series: SeriesSpec[] = [0, 1, 2].map((k) => ({
      key: `rate-${k}`,
      label: fill(tr(PLOT.series, lang), {
        rate: `${ANGLE_SYMBOLS[k]}̇`,
        ring: tr(PANEL_RINGS[rings.findIndex((g) => g.angleIndex === k)], lang),
      }),
      color: AXIS_TOKEN[m.seq.axes[k]],
      dash: DASHES[k],
      x,
      y: y[k],
    }));
    series.push({ key: 'q', label: '|q̇| = ½', color: 'q', x: [x0, x1], y: [0.5, 0.5] });
    const p = createPlot({
      ariaLabel: '',
      width: 420,
      height: 250,
      x: {
        scale: 'linear',
        min: x0,
        max: x1,
        label: fill(tr(PLOT.xLabel, lang), { sym: ANGLE_SYMBOLS[1] }),
        ticks: [x0, x0 + 45, x0 + 90, x0 + 135, x1],
        format: (d) => `${fmt(d, 0)}°`,
      },
      y: { scale: 'linear', min: -Y_MAX, max: Y_MAX, label: tr(PLOT.yLabel, lang), ticks: [-6, -3, 0, 3, 6] },
      series,
    });
    // The lock: a band at both ends of the range.
    for (const d of [x0, x1])
      p.overlay.append(
        svg('line', { class: 'gimbal-plot-lock', x1: p.px(d), x2: p.px(d), y1: p.area.y0, y2: p.area.y1 }),
      );
    p.overlay.append(now, nowLabel);
    return p;
  }

  /** When the curves were last drawn; a rebuild the outer angles alone asked for, waiting. */
  let builtAt = -Infinity;
  let kind = '';
  let waiting: ReturnType<typeof setTimeout> | null = null;
  let latest: [GimbalModel, 0 | 1 | 2, Lang, boolean] | null = null;

  /** Whether the plot is in view; a live update that waited while it was not. */
  let deferred: [GimbalModel, 0 | 1 | 2, Lang] | null = null;
  const seen = watchInView(element, () => {
    if (!deferred) return;
    const d = deferred;
    deferred = null;
    update(d[0], d[1], d[2], true);
  });

  function update(m: GimbalModel, axis: 0 | 1 | 2, lang: Lang, live = false): void {
    if (live && !seen.inView && plot) {
      deferred = [m, axis, lang];
      return;
    }
    deferred = null;
    const x0 = m.seq.proper ? 0 : -90;
    const x1 = x0 + 180;
    const k = `${m.order}|${m.anglesRad[0]}|${m.anglesRad[2]}|${axis}|${lang}`;
    const kindNow = `${m.order}|${axis}|${lang}`;
    if (k !== key || !plot) {
      const nowMs = performance.now();
      // While the outer angles move (a sweep, a drag) the curves are drawn again in place, at most
      // every REBUILD_MS, the last state always; the order, the axis or the language: a new plot.
      if (plot && kindNow === kind && nowMs - builtAt < REBUILD_MS) {
        latest = [m, axis, lang, live];
        waiting ??= setTimeout(
          () => {
            waiting = null;
            if (latest) update(...latest);
          },
          REBUILD_MS - (nowMs - builtAt),
        );
      } else {
        const same = plot && kindNow === kind;
        key = k;
        kind = kindNow;
        builtAt = nowMs;
        latest = null;
        if (same && plot) {
          samples(m, axis, x0, x1, points);
          for (let j = 0; j < 3; j++) plot.setData(`rate-${j}`, points.x, points.y[j]);
        } else {
          plot?.element.remove();
          plot = build(m, axis, lang, x0, x1);
          element.append(plot.element);
        }
      }
    }
    setText(heading, fill(tr(PLOT.heading, lang), { axis: AXIS_NAMES[axis] }));
    // Where we are now (each attribute written only when it moves: see setAttr).
    const mid = m.anglesDeg[1];
    const inside = mid >= x0 && mid <= x1;
    const display = inside ? '' : 'none';
    if (now.style.display !== display) {
      now.style.display = display;
      nowLabel.style.display = display;
    }
    if (inside) {
      const px = plot.px(mid);
      setAttr(now, 'x1', String(px));
      setAttr(now, 'x2', String(px));
      setAttr(now, 'y1', String(plot.area.y0));
      setAttr(now, 'y2', String(plot.area.y1));
      setAttr(nowLabel, 'x', String(Math.min(plot.area.x1 - 24, Math.max(plot.area.x0 + 24, px))));
      setAttr(nowLabel, 'y', String(plot.area.y0 - 6));
      setText(nowLabel, tr(PLOT.now, lang));
    }
    setAttr(plot.svg, 'aria-label', plotTitle(m, axis, lang));
    setAttr(element, 'data-axis', AXIS_NAMES[axis]);
  }

  function dispose(): void {
    seen.dispose();
    if (waiting) clearTimeout(waiting);
    waiting = null;
    latest = null;
    deferred = null;
  }

  return { element, update, dispose };
}
