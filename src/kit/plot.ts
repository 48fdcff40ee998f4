/**
 * THE small SVG plot of the app: every chart in a scene's panel is made here, so that scales, ticks,
 * axis labels and legends look and behave the same everywhere.
 *
 *   const plot = createPlot({
 *     ariaLabel: 'Angular speed against t',
 *     x: { scale: 'linear', min: 0, max: 1, label: 't' },
 *     y: { scale: 'log', min: 1e-17, max: 1, label: 'rad' },
 *     series: [{ key: 'slerp', label: 'SLERP', color: 'slerp', x: ts, y: speeds }],
 *   });
 *   panel.append(plot.element);
 *   plot.overlay.append(svg('line', { ... }));     // cursors, markers: in data units via plot.px / plot.py
 *
 * - Scales: `linear` or `log` (base 10; values ≤ 0 are left out of a log series, never drawn at −∞).
 * - Ticks: linear axes get "nice" numbers (1, 2, 2.5, 5 × 10ⁿ, `niceTicks`); log axes the powers of
 *   ten (every `logStep`-th one); or the ticks given. Labels through `format` (default: `tickLabel`).
 * - The legend is HTML above the plot, at the body text's size (it never scales with the SVG): one
 *   entry per series, a short line in the series' colour and dash beside its label.
 * - Colours come only from the colour tokens (src/render/colors.ts) as CSS variables (`--c-<token>`),
 *   set on each series as `--series`; dashes are classes. No literal colour anywhere (plot.css).
 * - Built once per change of data with `svg`/`h` (src/kit/dom.ts); nothing here runs per frame.
 *   Moving things (a cursor) go into `overlay` and are moved by the caller (e.g. SVGTransform).
 */
import type { ColorToken } from '../render/colors';
import { h, svg } from './dom';
import { fmt } from './format';
import './plot.css';

export type ScaleKind = 'linear' | 'log';

export interface AxisSpec {
  readonly scale: ScaleKind;
  /** The axis' range in data units (for `log`, both > 0). */
  readonly min: number;
  readonly max: number;
  /** The axis title (plain text). */
  readonly label: string;
  /** Tick values; default `niceTicks(min, max)` (linear) or the powers of ten (log). */
  readonly ticks?: readonly number[];
  /** For a log axis: label every n-th power of ten (default 1). */
  readonly logStep?: number;
  /** A tick's text (default `tickLabel`, which writes 10⁻⁸ for log axes). */
  readonly format?: (v: number) => string;
}

export type Dash = 'solid' | 'dashed' | 'dotted';

export interface SeriesSpec {
  /** Written as `data-series` on the polyline (tests and styles find it by this). */
  readonly key: string;
  /** The legend's text; no legend entry when empty. */
  readonly label: string;
  readonly color: ColorToken;
  /** The second cue beside colour (default solid). */
  readonly dash?: Dash;
  /** Drawn thinner and fainter (a series shown for reference). */
  readonly muted?: boolean;
  readonly x: ArrayLike<number>;
  readonly y: ArrayLike<number>;
}

export interface PlotSpec {
  /** The accessible description of the figure (role="img"). */
  readonly ariaLabel: string;
  readonly x: AxisSpec;
  readonly y: AxisSpec;
  /** Drawn in order (the last on top); the legend lists them in the same order. */
  readonly series: readonly SeriesSpec[];
  /** The SVG's viewBox size (it scales to the panel's width). Default 400 × 240. */
  readonly width?: number;
  readonly height?: number;
}

export interface Plot {
  /** The plot: the HTML legend above the SVG. */
  readonly element: HTMLDivElement;
  readonly svg: SVGSVGElement;
  /** A group above the series for the caller's cursors and markers. */
  readonly overlay: SVGGElement;
  /** Data x → SVG x (viewBox units), data y → SVG y; log values ≤ 0 map to the axis' bottom. */
  px(x: number): number;
  py(y: number): number;
  /** The plotting area in viewBox units. */
  readonly area: { readonly x0: number; readonly x1: number; readonly y0: number; readonly y1: number };
  /** Draws series `key` through new points (same scales, legend and styles: nothing else is made again). */
  setData(key: string, x: ArrayLike<number>, y: ArrayLike<number>): void;
}

/** Margins of the plotting area inside the viewBox (room for tick labels and axis titles). */
const MARGIN = { left: 58, right: 12, top: 10, bottom: 50 } as const;

/** The smallest nice number (1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10ⁿ) ≥ v; 1 when v is not positive. */
export function niceMax(v: number): number {
  if (!(v > 0) || !Number.isFinite(v)) return 1;
  const e = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10]) if (m * e >= v * (1 - 1e-12)) return m * e;
  return 10 * e;
}

/**
 * Ticks on [min, max] at a nice step (1, 2, 2.5 or 5 × 10ⁿ) that gives about `count` intervals
 * (never more than about 2·count ticks). Multiples of the step, rounded so that 0.1 + 0.2 prints 0.3.
 * @throws RangeError when the range is empty or not finite.
 */
export function niceTicks(min: number, max: number, count = 4): number[] {
  if (!(Number.isFinite(min) && Number.isFinite(max) && max > min))
    throw new RangeError(`niceTicks: the range must be finite with max > min (got ${min}, ${max})`);
  const raw = (max - min) / Math.max(1, count);
  const e = Math.pow(10, Math.floor(Math.log10(raw)));
  let step = 10 * e;
  for (const m of [1, 2, 2.5, 5, 10])
    if (m * e >= raw * (1 - 1e-12)) {
      step = m * e;
      break;
    }
  const out: number[] = [];
  const first = Math.ceil(min / step - 1e-9);
  const last = Math.floor(max / step + 1e-9);
  for (let i = first; i <= last; i++) out.push(Number((i * step).toPrecision(12)));
  return out;
}

/** The powers of ten in [min, max] (both > 0), every `every`-th exponent (multiples of it). */
export function logTicks(min: number, max: number, every = 1): number[] {
  if (!(min > 0 && max > min && Number.isFinite(max)))
    throw new RangeError(`logTicks: the range must satisfy 0 < min < max (got ${min}, ${max})`);
  const out: number[] = [];
  const step = Math.max(1, Math.round(every));
  for (let e = Math.ceil(Math.log10(min) - 1e-9); e <= Math.floor(Math.log10(max) + 1e-9); e++)
    if (e % step === 0) out.push(Number(`1e${e}`));
  return out;
}

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/** 10 with a superscript exponent (10⁻⁸), 1 for 10⁰, 10 for 10¹. */
export function pow10Label(exponent: number): string {
  if (exponent === 0) return '1';
  if (exponent === 1) return '10';
  return `10${String(exponent).replace(/./g, (c) => SUPERSCRIPT[c] ?? c)}`;
}

/** A tick's default text: powers of ten on log axes, `fmt` (up to 3 decimals) on linear ones. */
export function tickLabel(v: number, scale: ScaleKind): string {
  if (scale === 'log') {
    const e = Math.log10(v);
    if (Math.abs(e - Math.round(e)) < 1e-9) return pow10Label(Math.round(e));
  }
  return fmt(v, 3);
}

/** A map from data to viewBox units along one axis. */
export function scaleOf(axis: AxisSpec, from: number, to: number): (v: number) => number {
  if (axis.scale === 'log') {
    if (!(axis.min > 0 && axis.max > axis.min))
      throw new RangeError(`plot: a log axis needs 0 < min < max (got ${axis.min}, ${axis.max})`);
    const l0 = Math.log10(axis.min);
    const l1 = Math.log10(axis.max);
    return (v) => {
      const l = v > 0 ? Math.min(l1, Math.max(l0, Math.log10(v))) : l0;
      return from + ((l - l0) / (l1 - l0)) * (to - from);
    };
  }
  if (!(axis.max > axis.min))
    throw new RangeError(`plot: an axis needs max > min (got ${axis.min}, ${axis.max})`);
  return (v) => from + ((v - axis.min) / (axis.max - axis.min)) * (to - from);
}

function ticksOf(axis: AxisSpec): readonly number[] {
  if (axis.ticks) return axis.ticks;
  return axis.scale === 'log' ? logTicks(axis.min, axis.max, axis.logStep) : niceTicks(axis.min, axis.max);
}

/** The characters of a points attribute being written (grown when a series needs more), and their decoder. */
let chars = new Uint8Array(2048);
const decoder = new TextDecoder();

/**
 * Writes `v` with one decimal at `at` in `chars`, exactly as `v.toFixed(1)` spells it, and returns
 * where it ends. Digit by digit: `toFixed` makes a string a number, and a curve redrawn while the
 * gimbal sweeps is 723 numbers twice a second. Near a tie (x.x5, where the double's exact value
 * decides) and for large values it asks `toFixed` itself.
 */
function putFixed1(v: number, at: number): number {
  const neg = v < 0;
  const a10 = (neg ? -v : v) * 10;
  const fl = Math.floor(a10);
  if (!(a10 < 1e7) || Math.abs(a10 - fl - 0.5) < 1e-6) {
    const s = v.toFixed(1);
    for (let i = 0; i < s.length; i++) chars[at++] = s.charCodeAt(i);
    return at;
  }
  const t = a10 - fl > 0.5 ? fl + 1 : fl;
  if (neg) chars[at++] = 45; // '-' (toFixed writes −0.04 as -0.0 too)
  let whole = Math.floor(t / 10);
  const start = at;
  do {
    chars[at++] = 48 + (whole % 10);
    whole = Math.floor(whole / 10);
  } while (whole > 0);
  for (let i = start, j = at - 1; i < j; i++, j--) {
    const c = chars[i];
    chars[i] = chars[j];
    chars[j] = c;
  }
  chars[at++] = 46; // '.'
  chars[at++] = 48 + (t % 10);
  return at;
}

/**
 * The points attribute of a series: "x,y x,y ...", one decimal (as `toFixed(1)`); log values ≤ 0
 * are left out. Written into one buffer and decoded once: the attribute is the only string made.
 */
export function pointsOf(
  series: Pick<SeriesSpec, 'x' | 'y'>,
  px: (x: number) => number,
  py: (y: number) => number,
  yLog: boolean,
): string {
  const n = Math.min(series.x.length, series.y.length);
  let at = 0;
  for (let i = 0; i < n; i++) {
    const y = series.y[i];
    if (!Number.isFinite(y) || (yLog && !(y > 0))) continue;
    // Room for two numbers as toFixed may spell them (up to 23 characters each), a comma, a space.
    if (at + 64 > chars.length) {
      const grown = new Uint8Array(2 * chars.length + 64);
      grown.set(chars.subarray(0, at));
      chars = grown;
    }
    if (at > 0) chars[at++] = 32; // ' '
    at = putFixed1(px(series.x[i]), at);
    chars[at++] = 44; // ','
    at = putFixed1(py(y), at);
  }
  return decoder.decode(chars.subarray(0, at));
}

function seriesStyle(s: SeriesSpec): string {
  return `--series: var(--c-${s.color})`;
}

function seriesClass(s: SeriesSpec, base: string): string {
  return `${base} is-${s.dash ?? 'solid'}${s.muted ? ' is-muted' : ''}`;
}

/** Builds a plot (see the file's comment). */
export function createPlot(spec: PlotSpec): Plot {
  const width = spec.width ?? 400;
  const height = spec.height ?? 240;
  const area = {
    x0: MARGIN.left,
    x1: width - MARGIN.right,
    y0: height - MARGIN.bottom,
    y1: MARGIN.top,
  };
  const px = scaleOf(spec.x, area.x0, area.x1);
  const py = scaleOf(spec.y, area.y0, area.y1);
  const root = svg('svg', {
    class: 'qlab-plot-svg',
    viewBox: `0 0 ${width} ${height}`,
    role: 'img',
    'aria-label': spec.ariaLabel,
  });
  const grid = svg('g', { class: 'qlab-plot-grid' });
  const tickText = svg('g', { class: 'qlab-plot-ticks' });
  for (const v of ticksOf(spec.y)) {
    const y = py(v);
    grid.append(svg('line', { x1: area.x0, x2: area.x1, y1: y, y2: y }));
    const label = (spec.y.format ?? ((u: number) => tickLabel(u, spec.y.scale)))(v);
    tickText.append(svg('text', { x: area.x0 - 8, y: y + 5, 'text-anchor': 'end' }, label));
  }
  for (const v of ticksOf(spec.x)) {
    const x = px(v);
    grid.append(svg('line', { x1: x, x2: x, y1: area.y0, y2: area.y1 }));
    const label = (spec.x.format ?? ((u: number) => tickLabel(u, spec.x.scale)))(v);
    tickText.append(svg('text', { x, y: area.y0 + 20, 'text-anchor': 'middle' }, label));
  }
  const frame = svg('rect', {
    class: 'qlab-plot-frame',
    x: area.x0,
    y: area.y1,
    width: area.x1 - area.x0,
    height: area.y0 - area.y1,
  });
  const titles = svg(
    'g',
    { class: 'qlab-plot-axis-title' },
    svg('text', { x: (area.x0 + area.x1) / 2, y: height - 6, 'text-anchor': 'middle' }, spec.x.label),
    svg(
      'text',
      {
        x: 0,
        y: 0,
        'text-anchor': 'middle',
        transform: `translate(14 ${(area.y0 + area.y1) / 2}) rotate(-90)`,
      },
      spec.y.label,
    ),
  );
  const lines = svg('g', { class: 'qlab-plot-lines' });
  const yLog = spec.y.scale === 'log';
  const polylines = new Map<string, SVGPolylineElement>();
  for (const s of spec.series) {
    const line = svg('polyline', {
      class: seriesClass(s, 'qlab-plot-series'),
      style: seriesStyle(s),
      'data-series': s.key,
      points: pointsOf(s, px, py, yLog),
    });
    polylines.set(s.key, line);
    lines.append(line);
  }
  const overlay = svg('g', { class: 'qlab-plot-overlay' });
  root.append(grid, frame, tickText, titles, lines, overlay);

  const legend = h('ul', { class: 'qlab-plot-legend' });
  for (const s of spec.series) {
    if (!s.label) continue;
    const swatch = svg(
      'svg',
      { class: 'qlab-plot-swatch', viewBox: '0 0 32 12', 'aria-hidden': 'true' },
      svg('line', {
        class: seriesClass(s, 'qlab-plot-series'),
        style: seriesStyle(s),
        x1: 2,
        x2: 30,
        y1: 6,
        y2: 6,
      }),
    );
    legend.append(h('li', { 'data-series': s.key }, swatch, s.label));
  }
  const element = h('div', { class: 'qlab-plot' }, legend, root);
  function setData(key: string, x: ArrayLike<number>, y: ArrayLike<number>): void {
    polylines.get(key)?.setAttribute('points', pointsOf({ x, y }, px, py, yLog));
  }
  return { element, svg: root, overlay, px, py, area, setData };
}
